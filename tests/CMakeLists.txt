include(GoogleTest)

# One gtest binary per part; each test file sits in the folder of the part it checks.
function(slamsim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SLAMSIM_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMSIM_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# An end-to-end check of the slamsim binary: `bash cli/SCRIPT SLAMSIM ARGS...`, or with
# SLAMSIM_IN_ENV `bash cli/SCRIPT ARGS...` with the binary in $SLAMSIM (the scripts that take
# folders of cases as their arguments).
function(slamsim_cli_test name script)
  cmake_parse_arguments(T "SLAMSIM_IN_ENV" "" "" ${ARGN})
  if(T_SLAMSIM_IN_ENV)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -E env SLAMSIM=$<TARGET_FILE:slamsim>
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} ${T_UNPARSED_ARGUMENTS})
  else()
    add_test(NAME ${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} $<TARGET_FILE:slamsim>
                     ${T_UNPARSED_ARGUMENTS})
  endif()
endfunction()

slamsim_test(config_tests
  SOURCES
    config/ConfigFieldsTest.cpp
    config/ConfigNodeTest.cpp
  LIBS slamsim_config)

slamsim_test(slam_core_tests
  SOURCES
    slam_core/BranchAndBoundMatcherTest.cpp
    slam_core/Trajectory3dMetricsTest.cpp
    slam_core/CarmenLogReaderTest.cpp
    slam_core/CarmenLogWriterTest.cpp
    slam_core/G2oFileTest.cpp
    slam_core/GraphSlamPipelineTest.cpp
    slam_core/LidarOdometry3dTest.cpp
    slam_core/LoopClosureLabelsTest.cpp
    slam_core/LoopClosureSearchTest.cpp
    slam_core/OdometryBufferTest.cpp
    slam_core/PipelineRegistryTest.cpp
    slam_core/SlamMessageTest.cpp
    slam_core/ScanArchiveTest.cpp
    slam_core/PoseGraph2dTest.cpp
    slam_core/PoseGraph3dTest.cpp
    slam_core/MapServerFormatTest.cpp
    slam_core/MecanumKinematicsMathTest.cpp
    slam_core/OccupancyGridTest.cpp
    slam_core/GridRayTest.cpp
    slam_core/PointToLineIcpTest.cpp
    slam_core/MotionPriorTest.cpp
    slam_core/LidarOdometryTest.cpp
    slam_core/PathUncertaintyTest.cpp
    slam_core/SeenFreeSpaceTest.cpp
    slam_core/SparseSurfaceSamplesTest.cpp
    slam_core/PoseEkf2dTest.cpp
    slam_core/InertialOdometryEkf2dTest.cpp
    slam_core/EkfOdometryTest.cpp
    slam_core/MecanumOdometryModelTest.cpp
    slam_core/DifferentialDriveOdometryModelTest.cpp
    slam_core/DriveKindDetectorTest.cpp
    slam_core/Pose2Test.cpp
    slam_core/RelationMatchTest.cpp
    slam_core/RelationsMetricTest.cpp
    slam_core/TrajectoryInterpolationTest.cpp
    slam_core/TumTrajectoryTest.cpp
    slam_core/PngImageTest.cpp
    slam_core/PcdFileTest.cpp
    slam_core/MapImageTest.cpp
    slam_core/LocalMap2dTest.cpp
    slam_core/KldSamplingTest.cpp
    slam_core/LowVarianceResamplerTest.cpp
    slam_core/PoseGaussianTest.cpp
    slam_core/SharedTileMapTest.cpp
    slam_core/RbpfScanMatcherTest.cpp
    slam_core/ParticleConvergenceTest.cpp
    slam_core/RbpfFilterTest.cpp
    slam_core/ParticleSnapshotTest.cpp
    slam_core/GmappingPipelineTest.cpp
  LIBS slam_core ZLIB::ZLIB pcl_filters pcl_common)

slamsim_test(dataset_tests
  SOURCES
    harness/DatasetRunTest.cpp
    harness/OutputStagingTest.cpp
  LIBS slamsim_dataset)

slamsim_test(harness_report_tests
  SOURCES
    harness/ExpectationsTest.cpp
    harness/HtmlPageTest.cpp
    harness/LinePlotTest.cpp
    harness/ProgressMeterTest.cpp
    harness/SampleSummaryTest.cpp
  LIBS slamsim_report slamsim_results)

if(SLAMSIM_WITH_SIM)
  slamsim_test(sim_tests
    SOURCES
      sim/ContactPruningTest.cpp
      sim/FloorPlanTest.cpp
      sim/LockstepSchedulerTest.cpp
      sim/MecanumKinematicsTest.cpp
      sim/MovingObstacleTest.cpp
      sim/ObstaclePathTest.cpp
      sim/RouteFollowerTest.cpp
      sim/RobotDescriptionTest.cpp
      sim/SceneTest.cpp
      sim/StartPoseCheckTest.cpp
      sim/TwistScheduleTest.cpp
    LIBS slamsim_sim)
  slamsim_test(sensors_tests
    SOURCES
      sensors/ImuSensorTest.cpp
      sensors/Lidar2dSensorTest.cpp
      sensors/Lidar3dSensorTest.cpp
      sensors/NoiseTest.cpp
      sensors/ObstacleSensingTest.cpp
      sensors/RangeNoiseTest.cpp
      sensors/RgbdCameraTest.cpp
      sensors/TotalStationSensorTest.cpp
      sensors/WheelEncoderSensorTest.cpp
      sensors/RayCasterTest.cpp
      sensors/EmbreeWorldSceneTest.cpp
      sensors/WorldSurveyTest.cpp
      sensors/WorldSurfaceSamplerTest.cpp
    LIBS slamsim_sensors)
  slamsim_test(harness_tests
    SOURCES
      harness/DeliveryQueueTest.cpp
      harness/FaultInjectorTest.cpp
      harness/FaultPlanTest.cpp
      harness/FaultReportTest.cpp
      harness/LiveRunTest.cpp
      harness/MessagePathTest.cpp
      harness/ObstaclesConfigTest.cpp
      harness/RunMetricsTest.cpp
      harness/ScenarioConfigTest.cpp
      harness/ScenarioRunTest.cpp
      harness/SensorRegistryTest.cpp
      harness/SensorRecorderTest.cpp
      harness/SlamInputLogTest.cpp
      harness/SlurmArrayTest.cpp
      harness/SweepResultsTest.cpp
    LIBS slamsim_harness)
  slamsim_test(viewer_tests
    SOURCES
      viewer/OverlaySceneTest.cpp
      viewer/SessionScenarioTest.cpp
      viewer/TeleopInputTest.cpp
      viewer/ViewerScriptTest.cpp
    LIBS slamsim_viewer glfw)
  # End-to-end checks of the slamsim binary (exit codes, messages, outputs).
  slamsim_cli_test(cli.bad_scenarios bad_scenarios_test.sh SLAMSIM_IN_ENV
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
  slamsim_cli_test(cli.bad_resources bad_resources_test.sh SLAMSIM_IN_ENV
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_resources ${CMAKE_SOURCE_DIR})
  slamsim_cli_test(cli.bad_logs bad_logs_test.sh ${CMAKE_CURRENT_SOURCE_DIR})
  slamsim_cli_test(cli.faults faults_test.sh ${CMAKE_SOURCE_DIR}/scenarios/living_room_faults.yaml)
  # Real robots' odometry stalls and spikes: the graph front end must hold through both.
  slamsim_cli_test(cli.odometry_faults expectations_hold_test.sh
                   ${CMAKE_SOURCE_DIR}/scenarios/living_room_odometry_stall.yaml
                   ${CMAKE_SOURCE_DIR}/scenarios/living_room_odometry_spike.yaml)
  # People and a cart moving along the corridor: the front end that rejects moving points.
  slamsim_cli_test(cli.moving_people expectations_hold_test.sh
                   ${CMAKE_SOURCE_DIR}/scenarios/office_corridor_people.yaml)
  slamsim_cli_test(cli.outputs_survive outputs_survive_test.sh ${CMAKE_SOURCE_DIR})
  slamsim_cli_test(cli.basics basics_test.sh)
  slamsim_cli_test(cli.determinism determinism_test.sh
                   ${CMAKE_SOURCE_DIR}/scenarios/living_room_loop.yaml)
  slamsim_cli_test(cli.raycaster_backends raycaster_test.sh ${CMAKE_SOURCE_DIR}/scenarios)
  slamsim_cli_test(cli.large_worlds large_worlds_test.sh ${CMAKE_SOURCE_DIR}/scenarios)
  slamsim_cli_test(cli.lidar_odom_3d lidar_odom_3d_test.sh ${CMAKE_SOURCE_DIR}/scenarios)
  slamsim_cli_test(cli.replay replay_test.sh ${CMAKE_SOURCE_DIR}/scenarios)
  slamsim_cli_test(cli.viewer viewer_test.sh ${CMAKE_SOURCE_DIR}/scenarios)
  set_tests_properties(cli.viewer PROPERTIES SKIP_RETURN_CODE 77)
  slamsim_cli_test(cli.recording recording_test.sh ${CMAKE_SOURCE_DIR}/scenarios/all_sensors.yaml)
  slamsim_cli_test(cli.dataset_freiburg dataset_test.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.dataset_freiburg PROPERTIES SKIP_RETURN_CODE 77)
  # End-to-end repeats that take 20 minutes under the sanitizers; sanitize.suite leaves them out
  # (their code runs there in the other tests: the 3D odometry in LidarOdometry3dTest, both ray
  # casters in RayCasterTest and EmbreeWorldSceneTest).
  set_tests_properties(cli.dataset_freiburg cli.outputs_survive cli.determinism cli.large_worlds
                       cli.lidar_odom_3d cli.raycaster_backends PROPERTIES LABELS slow)
  # Studies: bad study files, the sweep end to end (resume, interrupt, killed worker), the
  # reports in a real browser, the Slurm array on a real single-node Slurm.
  slamsim_cli_test(cli.bad_studies bad_studies_test.sh SLAMSIM_IN_ENV
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_studies ${CMAKE_SOURCE_DIR})
  slamsim_cli_test(cli.sweep sweep_test.sh ${CMAKE_CURRENT_SOURCE_DIR})
  slamsim_cli_test(cli.report_html report_html_test.sh ${CMAKE_CURRENT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test_out/screenshots)
  slamsim_cli_test(cli.slurm_sweep slurm_sweep_test.sh ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.report_html cli.slurm_sweep PROPERTIES SKIP_RETURN_CODE 77)
  # 30 runs, and a repeat of a sweep on Slurm; under the sanitizers cli.report_html's sweep
  # covers the same code with fewer runs.
  set_tests_properties(cli.sweep cli.slurm_sweep PROPERTIES LABELS slow)
  slamsim_cli_test(cli.floorplans_up_to_date floorplan_test.sh ${CMAKE_SOURCE_DIR})
  add_test(NAME cli.default_scenario
           COMMAND $<TARGET_FILE:slamsim> run ${CMAKE_SOURCE_DIR}/scenarios/living_room_loop.yaml --force
                   --out ${CMAKE_BINARY_DIR}/test_out/living_room_loop)
endif()

# Checks that build trees of their own; not repeated inside those trees.
if(SLAMSIM_WITH_SIM AND NOT SLAMSIM_FUZZ AND NOT SLAMSIM_SANITIZE)
  # One clang tree instrumented with ASan + UBSan serves the fuzzers and the sanitized suite.
  add_test(NAME sanitize.build
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sanitized_build.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/sanitized)
  set_tests_properties(sanitize.build PROPERTIES FIXTURES_SETUP sanitized_tree)
  add_test(NAME fuzz.short
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fuzz_short_test.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/sanitized 15)
  add_test(NAME sanitize.suite
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sanitized_suite_test.sh
                   ${CMAKE_BINARY_DIR}/sanitized)
  set_tests_properties(fuzz.short sanitize.suite PROPERTIES FIXTURES_REQUIRED sanitized_tree)
  set_tests_properties(sanitize.build sanitize.suite PROPERTIES TIMEOUT 3000)
  # The instrumented build and then its suite are the longest chain (about 14 minutes of the
  # 25): a high cost starts them first, so the rest of the suite runs beside them. ctest orders
  # by cost, and a fresh tree has no measured costs: without these it would start the chain
  # after the tests declared before it.
  set_tests_properties(sanitize.build PROPERTIES COST 100000)
  set_tests_properties(sanitize.suite PROPERTIES COST 90000)
  add_test(NAME build.without_sim
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/without_sim_test.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/without_sim)
endif()

find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT AND NOT SLAMSIM_FUZZ)
  add_test(NAME style.clang_format
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/clang_format_test.sh ${CLANG_FORMAT}
                   ${CMAKE_SOURCE_DIR})
endif()
