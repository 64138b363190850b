# The particle-convergence experiment of the improved-GMapping research: gmapping (selective
# resampling, fixed N) against gmapping_improved (selective resampling with KLD-sampling, and
# the alternating schedule) on the same simulated runs (the same seeds give the same sensor
# data) from a start the filter is unsure of: particles drawn 10 cm / 0.05 rad or 30 cm /
# 0.15 rad around it, the first scan mapped from the start. Convergence: the weighted particle
# spread at or below 3 cm and 0.02 rad for 1 s (slam.convergence). 3 cm map cells, as the
# living room's scenario test uses (docs/SLAM.md).
# docs/RESULTS.md "Improved GMapping: particle convergence".
name: gmapping_convergence
description: gmapping vs gmapping_improved from two uncertain starts in the living room, seeds 1-10
scenario: living_room_slam
vary:
  - key: slam
    values:
      - {pipeline: gmapping, initial_sigma_xy: 0.1, initial_sigma_theta: 0.05, delta: 0.03}
      - {pipeline: gmapping_improved, initial_sigma_xy: 0.1, initial_sigma_theta: 0.05, delta: 0.03}
      - {pipeline: gmapping_improved, initial_sigma_xy: 0.1, initial_sigma_theta: 0.05, delta: 0.03, kld: {schedule: alternate}}
      - {pipeline: gmapping, initial_sigma_xy: 0.3, initial_sigma_theta: 0.15, delta: 0.03}
      - {pipeline: gmapping_improved, initial_sigma_xy: 0.3, initial_sigma_theta: 0.15, delta: 0.03}
      - {pipeline: gmapping_improved, initial_sigma_xy: 0.3, initial_sigma_theta: 0.15, delta: 0.03, kld: {schedule: alternate}}
seeds: {first: 1, count: 10}
metrics:
  - slam.pipeline.convergence_time_s
  - slam.pipeline.converged
  - slam.ate_rmse_m
  - slam.ate_rmse_aligned_m
  - slam.online.ate_rmse_m
  - slam.map.iou
  - slam.pipeline.particles_mean
  - slam.pipeline.resamplings
  - slam.pipeline.map_memory_peak_mb
