#!/usr/bin/env bash
# A short libFuzzer run of every fuzz target (fuzz/), as CI's smoke check of the readers: builds
# them with clang (address + undefined-behaviour sanitizers) in a tree of their own, then runs
# each for SECONDS seconds from the seed corpus in fuzz/corpus/ (copied, so the repository is
# never written). A crash, a leak, a sanitizer report or an uncaught exception fails the test.
set -eu
source_dir=$1
build_dir=$2
seconds=${3:-15}
if ! command -v clang++ >/dev/null; then
  echo "clang++ is not installed (bash ci/install-deps.sh installs it)"; exit 1
fi
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DSLAMSIM_FUZZ=ON -DSLAMSIM_BUILD_TESTS=OFF -DSLAMSIM_BUILD_BENCH=OFF \
  >"$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
cmake --build "$build_dir" -j2 --target carmen_log_fuzzer relations_fuzzer scenario_fuzzer \
  >"$build_dir.build.log" 2>&1 || { tail -30 "$build_dir.build.log"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for target in carmen_log relations scenario; do
  mkdir -p "$work/$target"
  cp "$source_dir/fuzz/corpus/$target/"* "$work/$target/"
  (cd "$work" && "$build_dir/bin/${target}_fuzzer" -max_total_time="$seconds" -max_len=4096 \
    "$work/$target" >"$work/$target.log" 2>&1) ||
    { echo "FAIL $target: a finding"; tail -40 "$work/$target.log"; exit 1; }
  echo "ok   $target: $(grep -o 'Done [0-9]* runs in [0-9]* second' "$work/$target.log")"
done
echo "1 passed, 0 failed"
