image: floorplan.pgm
resolution: 0.05
origin: [.nan, -0.3, 0.0]
