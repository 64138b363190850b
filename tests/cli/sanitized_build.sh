#!/usr/bin/env bash
# Builds the sanitized tree that fuzz.short and sanitize.suite share: clang, every library and
# program instrumented with AddressSanitizer and UndefinedBehaviorSanitizer (SLAMSIM_FUZZ adds
# libFuzzer's coverage hooks, which the test programs simply do not use), the fuzz targets, the
# CLI and every test program. One build serves both, so CI pays for one instrumented build.
set -eu
source_dir=$1
build_dir=$2
if ! command -v clang++ >/dev/null; then
  echo "clang++ is not installed (bash ci/install-deps.sh installs it)"; exit 1
fi
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DSLAMSIM_FUZZ=ON -DSLAMSIM_BUILD_BENCH=OFF \
  >"$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
cmake --build "$build_dir" -j2 >"$build_dir.build.log" 2>&1 ||
  { tail -30 "$build_dir.build.log"; exit 1; }
echo "1 passed, 0 failed"
