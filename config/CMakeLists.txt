# slamsim_config: validated reading of YAML configuration (scenarios, robots, surveys, pipeline
# settings) and its JSON echo. No simulator and no SLAM types, so every part can use it.
add_library(slamsim_config
  src/ConfigNode.cpp
)
target_include_directories(slamsim_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_config PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
