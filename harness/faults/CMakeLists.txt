# A scenario's faults: their plan, the injector, delayed delivery and their assessment.
add_library(slamsim_faults
  src/FaultPlan.cpp
  src/FaultInjector.cpp
  src/FaultReport.cpp
  src/DeliveryQueue.cpp
)
target_include_directories(slamsim_faults PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_faults PUBLIC slam_core slamsim_config nlohmann_json::nlohmann_json)
