# Studies and sweeps: plans, runners, results, reports and Slurm job arrays.
add_library(slamsim_sweep
  src/StudySpec.cpp
  src/SweepPlan.cpp
  src/SweepRunner.cpp
  src/SweepResults.cpp
  src/SweepReport.cpp
  src/SlurmArray.cpp
)
target_include_directories(slamsim_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_sweep PUBLIC slamsim_run slamsim_scenario slamsim_report slamsim_outputs nlohmann_json::nlohmann_json)
