# One scenario run: the lockstep run, the SLAM feed, replays, metrics and outputs.
add_library(slamsim_run
  src/LiveRun.cpp
  src/SlamFeed.cpp
  src/ScanTruth.cpp
  src/ScenarioRunner.cpp
  src/ReplayRun.cpp
  src/RunMetrics.cpp
)
target_include_directories(slamsim_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_run PUBLIC slamsim_results slamsim_scenario slamsim_faults slamsim_recording slamsim_outputs slamsim_report slamsim_sensors slamsim_sim slam_core nlohmann_json::nlohmann_json)
target_compile_definitions(slamsim_run PRIVATE
  SLAMSIM_VERSION="${PROJECT_VERSION}" SLAMSIM_GIT_REVISION="${SLAMSIM_GIT_REVISION}")
