image: floorplan.pgm
resolution: 0.05
origin: [-50.0, -50.0, 0.0]
