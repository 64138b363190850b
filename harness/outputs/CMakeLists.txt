# Output staging (a run's files appear all at once or not at all) and the process's usage.
add_library(slamsim_outputs
  src/OutputStaging.cpp
  src/ProcessUsage.cpp
  src/SlamOutputs.cpp
)
target_include_directories(slamsim_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_outputs PUBLIC slam_core nlohmann_json::nlohmann_json)
