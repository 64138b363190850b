image: floorplan.pgm
resolution: 0.05
origin: [-0.3, -0.3, 0.0]
occupied_thresh: 0.196
free_thresh: 0.65
