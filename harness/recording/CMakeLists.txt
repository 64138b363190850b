# What a run records: sensor streams (CARMEN, CSV, PCD, PNG) and the SLAM input log.
add_library(slamsim_recording
  src/SensorRecorder.cpp
  src/SensorRecords.cpp
  src/SlamInputLog.cpp
)
target_include_directories(slamsim_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_recording PUBLIC slam_core)
