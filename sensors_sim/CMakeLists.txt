# slamsim_sensors: simulated sensors. Read mjData, return slam_core message types.
add_library(slamsim_sensors
  src/EglContext.cpp
  src/EmbreeWorldScene.cpp
  src/ImuSensor.cpp
  src/Lidar2dSensor.cpp
  src/Lidar3dSensor.cpp
  src/RayCaster.cpp
  src/RayVisibleGeoms.cpp
  src/RgbdCamera.cpp
  src/Survey.cpp
  src/TotalStationSensor.cpp
  src/WheelEncoderSensor.cpp
  src/WorldSurfaceSampler.cpp
  src/noise/RangeNoise.cpp
  src/noise/ScalarNoise.cpp
)
target_include_directories(slamsim_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
slamsim_require_package(OpenGL COMPONENTS OpenGL EGL DEBIAN "libopengl-dev libegl-dev")
slamsim_require_package(embree 3 DEBIAN libembree-dev)
target_link_libraries(slamsim_sensors PUBLIC slamsim_sim slam_core embree PRIVATE Threads::Threads OpenGL::EGL)
