image: floorplan.pgm
resolution: 0.05
origin: [-0.3]
