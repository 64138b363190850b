#!/usr/bin/env bash
# slam_core and `slamsim dataset` build and pass their tests without the simulator: a SLAM
# developer needs no MuJoCo. Configures a second tree with SLAMSIM_WITH_SIM=OFF, builds the
# CLI and the dataset tests there, runs them, and checks that nothing links MuJoCo.
set -eu
source_dir=$1
build_dir=$2
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSLAMSIM_WITH_SIM=OFF \
  -DSLAMSIM_BUILD_BENCH=OFF >"$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
cmake --build "$build_dir" -j2 --target slamsim dataset_tests >"$build_dir.build.log" 2>&1 ||
  { tail -30 "$build_dir.build.log"; exit 1; }
"$build_dir/bin/dataset_tests" --gtest_brief=1
if ldd "$build_dir/bin/slamsim" | grep -qi mujoco; then
  echo "FAIL: slamsim built without the simulator links MuJoCo"; exit 1
fi
# Only `dataset` exists there; `run` is an unknown subcommand (exit 2, one line).
"$build_dir/bin/slamsim" --help | grep -q dataset
if "$build_dir/bin/slamsim" run x.yaml --out y 2>/dev/null; then
  echo "FAIL: run accepted without the simulator"; exit 1
fi
echo "1 passed, 0 failed"
