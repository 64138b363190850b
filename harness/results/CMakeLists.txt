# What a run produced (RunResult, metrics.json) and what a scenario expects of it.
add_library(slamsim_results
  src/Expectations.cpp
  src/RunResult.cpp
)
target_include_directories(slamsim_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_results PUBLIC slamsim_faults slamsim_outputs slam_core slamsim_config
                      nlohmann_json::nlohmann_json)
