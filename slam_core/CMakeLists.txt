# slam_core: the SLAM side. Never links MuJoCo or includes simulator types.
add_library(slam_core
  src/eval/LoopClosureLabels.cpp
  src/eval/RelationsMetric.cpp
  src/eval/TrajectoryMetrics.cpp
  src/fusion/InertialOdometryEkf2d.cpp
  src/fusion/PoseEkf2d.cpp
  src/geometry/Pose2.cpp
  src/graph/PoseGraph2d.cpp
  src/geometry/TrajectoryInterpolation.cpp
  src/io/AtomicFile.cpp
  src/io/CarmenLogWriter.cpp
  src/io/CarmenLogReader.cpp
  src/io/G2oFile.cpp
  src/io/MapImage.cpp
  src/io/MapServerFormat.cpp
  src/io/PcdFile.cpp
  src/io/PngImage.cpp
  src/io/TumTrajectory.cpp
  src/mapping/OccupancyGrid.cpp
  src/mapping/OccupancyRaster.cpp
  src/mapping/ScanArchive.cpp
  src/odometry/MecanumKinematics.cpp
  src/odometry/OdometryBuffer.cpp
  src/odometry/WheelOdometry.cpp
  src/pipelines/EkfOdometry.cpp
  src/pipelines/EkfOdometryPipeline.cpp
  src/pipelines/GraphSlamPipeline.cpp
  src/pipelines/LidarOdometry.cpp
  src/pipelines/LidarOdometryPipeline.cpp
  src/pipelines/PipelineRegistry.cpp
  src/scan_matching/BranchAndBoundMatcher.cpp
  src/scan_matching/CorrelativeScanMatcher.cpp
  src/scan_matching/LocalMap2d.cpp
  src/scan_matching/PointToLineIcp.cpp
)
target_include_directories(slam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slam_core PUBLIC Eigen3::Eigen slamsim_config PRIVATE PNG::PNG BZip2::BZip2 nanoflann::nanoflann Ceres::ceres)
