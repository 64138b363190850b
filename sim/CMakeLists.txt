# slamsim_sim: model composition, lockstep clock, drive, route following, ground truth.
add_library(slamsim_sim
  src/ContactPruning.cpp
  src/FloorPlanRasterizer.cpp
  src/LockstepScheduler.cpp
  src/MecanumDrive.cpp
  src/MujocoAllocator.cpp
  src/MovingObstacle.cpp
  src/MujocoModel.cpp
  src/ObstaclePath.cpp
  src/ResourceLocator.cpp
  src/RobotDescription.cpp
  src/RouteFollower.cpp
  src/Scene.cpp
  src/StartPoseCheck.cpp
  src/TwistSchedule.cpp
)
target_include_directories(slamsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_sim PUBLIC slam_core mujoco::mujoco)
target_compile_definitions(slamsim_sim PRIVATE SLAMSIM_RESOURCE_ROOT="${SLAMSIM_RESOURCE_ROOT}")
