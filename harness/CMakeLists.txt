# slamsim_dataset: CARMEN logs through any pipeline, and output staging. slam_core only, so a
# SLAM developer builds and tests `slamsim dataset` without MuJoCo.
add_library(slamsim_dataset
  src/DatasetRun.cpp
  src/OutputStaging.cpp
  src/ProcessUsage.cpp
)
target_include_directories(slamsim_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_dataset PUBLIC slam_core slamsim_config nlohmann_json::nlohmann_json)

# slamsim_report: PNG plots for sweeps and run reports (OpenCV drawing, byte-stable PNGs). No
# simulator, so reports can be drawn from recorded results alone.
add_library(slamsim_report
  src/HtmlPage.cpp
  src/LinePlot.cpp
  src/ProgressMeter.cpp
  src/RunReport.cpp
  src/SampleSummary.cpp
  src/SlurmArray.cpp
)
target_include_directories(slamsim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_report PUBLIC slam_core PRIVATE OpenCV::imgproc)

# slamsim_harness: scenario files (load, validate), the lockstep run of one scenario, sensor
# recording. Needs the simulator.
if(SLAMSIM_WITH_SIM)
  add_library(slamsim_harness
    src/DeliveryQueue.cpp
    src/FaultInjector.cpp
    src/FaultPlan.cpp
    src/FaultReport.cpp
    src/LiveRun.cpp
    src/ReplayRun.cpp
    src/RunMetrics.cpp
    src/ScanTruth.cpp
    src/SlamFeed.cpp
    src/SlamInputLog.cpp
    src/ScenarioConfig.cpp
    src/ScenarioRunner.cpp
    src/SensorRecorder.cpp
    src/SensorRegistry.cpp
    src/SensorsConfig.cpp
    src/StudySpec.cpp
    src/SweepPlan.cpp
    src/SweepReport.cpp
    src/SweepResults.cpp
    src/SweepRunner.cpp
  )
  target_include_directories(slamsim_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(slamsim_harness PUBLIC slamsim_dataset slamsim_report slamsim_sensors
                        slamsim_sim slam_core nlohmann_json::nlohmann_json)
  target_compile_definitions(slamsim_harness PRIVATE
    SLAMSIM_VERSION="${PROJECT_VERSION}" SLAMSIM_GIT_REVISION="${SLAMSIM_GIT_REVISION}")
endif()
