# The harness in rooms, one CMake target each (docs/ARCHITECTURE.md). The first six need no
# simulator, so a SLAM developer builds `slamsim dataset` and its reports without MuJoCo.
add_subdirectory(outputs)    # slamsim_outputs: output staging, process usage
add_subdirectory(dataset)    # slamsim_dataset: CARMEN logs through any pipeline
add_subdirectory(report)     # slamsim_report: plots, HTML pages, summaries
add_subdirectory(faults)     # slamsim_faults: fault plans, the injector, delivery, assessment
add_subdirectory(recording)  # slamsim_recording: sensor recordings and the SLAM input log
add_subdirectory(results)    # slamsim_results: what a run produced, what a scenario expects
if(SLAMSIM_WITH_SIM)
  add_subdirectory(scenario)  # slamsim_scenario: scenario files, the sensor registry
  add_subdirectory(run)       # slamsim_run: live runs, the SLAM feed, replays, run outputs
  add_subdirectory(sweep)     # slamsim_sweep: studies, sweeps, their reports, Slurm arrays
  # Everything a scenario run and its sweeps need, for the CLI, the viewer and the tests.
  add_library(slamsim_harness INTERFACE)
  target_link_libraries(slamsim_harness INTERFACE slamsim_sweep slamsim_run slamsim_scenario slamsim_dataset)
endif()
