# Ground-truth floor plans per level: `slamsim floorplan WORLD --height H --out STEM`.
levels:
  - {name: L0, height: 0.2, floorplan: floorplan}
