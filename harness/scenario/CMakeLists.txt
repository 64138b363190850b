# Scenario files: loading, validation and the sensor registry. Needs the simulator.
add_library(slamsim_scenario
  src/DriveSection.cpp
  src/ObstaclesConfig.cpp
  src/RouteSection.cpp
  src/ScenarioConfig.cpp
  src/SensorsConfig.cpp
  src/SensorRegistry.cpp
)
target_include_directories(slamsim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_scenario PUBLIC slamsim_results slamsim_faults slamsim_recording slamsim_sensors slamsim_sim slam_core slamsim_config nlohmann_json::nlohmann_json)
