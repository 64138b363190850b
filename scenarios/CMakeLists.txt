# slamsim_scenario: scenario files (load, validate) and the lockstep run of one scenario.
add_library(slamsim_scenario
  src/ScenarioConfig.cpp
  src/DatasetRun.cpp
  src/OutputStaging.cpp
  src/ScenarioRunner.cpp
  src/SensorRecorder.cpp
)
target_include_directories(slamsim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_scenario PUBLIC slamsim_sensors slamsim_sim slam_core nlohmann_json::nlohmann_json)
target_compile_definitions(slamsim_scenario PRIVATE
  SLAMSIM_VERSION="${PROJECT_VERSION}" SLAMSIM_GIT_REVISION="${SLAMSIM_GIT_REVISION}")
