add_executable(physics_bench physics_bench.cpp)
target_link_libraries(physics_bench PRIVATE slamsim_sim benchmark::benchmark)
target_compile_definitions(physics_bench PRIVATE SLAMSIM_BENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(sensors_bench sensors_bench.cpp)
target_link_libraries(sensors_bench PRIVATE slamsim_sensors benchmark::benchmark)
target_compile_definitions(sensors_bench PRIVATE SLAMSIM_BENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(pose_graph_bench pose_graph_bench.cpp)
target_link_libraries(pose_graph_bench PRIVATE slam_core benchmark::benchmark)
