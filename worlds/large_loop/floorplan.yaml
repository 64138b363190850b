image: floorplan.pgm
resolution: 0.050000
origin: [-13.300000, -5.300000, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
