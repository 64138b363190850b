#!/usr/bin/env bash
# A short libFuzzer run of every fuzz target (fuzz/), as CI's smoke check of the readers: runs
# each target of the sanitized tree (tests/cli/sanitized_build.sh: clang, address + undefined-
# behaviour sanitizers) for SECONDS seconds from the seed corpus in fuzz/corpus/ (copied, so the
# repository is never written). A crash, a leak, a sanitizer report or an uncaught exception
# fails the test.
set -eu
source_dir=$1
build_dir=$2
seconds=${3:-15}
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
