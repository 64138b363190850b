# CARMEN logs through any pipeline; slam_core only, so it builds without MuJoCo.
add_library(slamsim_dataset
  src/DatasetRun.cpp
  src/MatcherOption.cpp
)
target_include_directories(slamsim_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_dataset PUBLIC slamsim_outputs slamsim_report slam_core slamsim_config nlohmann_json::nlohmann_json)
