#!/usr/bin/env bash
# The test suite again, in the sanitized tree (tests/cli/sanitized_build.sh): any
# AddressSanitizer report (out-of-bounds access, use after free, leak) or UndefinedBehavior-
# Sanitizer report (overflow, bad shift, misaligned or null access, bad enum or bool value)
# fails the test that triggered it. The tree lists every test but those that build other trees
# (fuzz.short, build.without_sim, this one) and the style check. Left out here, unless --all:
# the end-to-end repeats labelled `slow` (both Freiburg logs in full, every scenario hashed
# twice, the determinism triple run, the 3D odometry's command-line checks, the two ray casters'
# whole runs compared, the 30-run sweep test and the Slurm sweep), which take 20 minutes or more
# under the sanitizers while their code runs in the other tests, and the 3D odometry's 40 s
# drive in building_parking (two minutes here; LidarOdometry3dTest runs the same code). The
# tests that render through EGL (the RGB-D camera, a recording of every sensor, the viewer's
# window) run without leak checking: Mesa's driver leaves 112 bytes allocated in a module it
# unloads, which LeakSanitizer cannot attribute (and so cannot suppress).
set -eu
build_dir=$1
skip=(-LE slow)
if [ "${2:-}" = --all ]; then skip=(); fi
supp=$(cd "$(dirname "$0")" && pwd)/sanitizer_suppressions
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
renders='RgbdCamera|cli.recording|cli.viewer|MessagePathTest.ARecordingHoldsWhatEachSensorDeclares|ObstacleSensingTest.TheCameraSeesAPersonBetweenItAndTheWall'
long_drives='ScenarioRunTest.LidarOdometry3dFollowsTheParkingDeck'
if [ "${2:-}" = --all ]; then long_drives='^$'; fi
ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1" \
  ctest --test-dir "$build_dir" -j2 --output-on-failure "${skip[@]}" -E "$renders|$long_drives"
ASAN_OPTIONS="detect_leaks=0:strict_string_checks=1:check_initialization_order=1" \
  ctest --test-dir "$build_dir" -j2 --output-on-failure "${skip[@]}" -R "$renders"
