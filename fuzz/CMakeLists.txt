# libFuzzer targets (clang only; configure with -DSLAMSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
# Every library of the tree is built with -fsanitize=fuzzer-no-link,address,undefined.
function(slamsim_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

slamsim_fuzzer(carmen_log_fuzzer slam_core)
slamsim_fuzzer(relations_fuzzer slam_core)
if(SLAMSIM_WITH_SIM)
  slamsim_fuzzer(scenario_fuzzer slamsim_harness)
endif()
