add_executable(slamsim slamsim_main.cpp)
target_link_libraries(slamsim PRIVATE slamsim_scenario CLI11::CLI11)
