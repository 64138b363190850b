#!/usr/bin/env bash
# Every malformed study in DIR, and bad `slamsim sweep` command lines, must give exit code 2,
# exactly one line on stderr containing the text of its "# expect:" comment, the study file's
# name and line, and no sweep folder.
set -u
dir=$1
root=$2
bin=${SLAMSIM:?SLAMSIM must name the slamsim binary}
source "$(dirname "$0")/rejected_input_checks.sh"

check_case_files sweep "$dir"

scenario=$root/scenarios/living_room_slam.yaml
check "--vary without =" "expected key=v1,v2" "$bin" sweep "$scenario" --vary speed --out "$work/out"
check "--vary range of words" "--vary route.speed=a:b:c: range.start: expected a number" \
  "$bin" sweep "$scenario" --vary route.speed=a:b:c --out "$work/out"
check "--vary rejected value" "--vary route.speed=0.3,9: route.speed: the scenario rejects the value '9'" \
  "$bin" sweep "$scenario" --vary route.speed=0.3,9 --out "$work/out"
check "--vary empty range" "the range is empty" \
  "$bin" sweep "$scenario" --vary route.speed=0.5:0.3:0.1 --out "$work/out"
check "scenario without --vary" "not a study file" "$bin" sweep "$scenario" --out "$work/out"
check "unknown study" "cannot read file" "$bin" sweep no_such_study --out "$work/out"
check "--shard out of range" "--shard 3/2: need 0 <= K < N" \
  "$bin" sweep "$scenario" --vary route.speed=0.3 --shard 3/2 --out "$work/out"
check "--shard malformed" "--shard two: expected K/N" \
  "$bin" sweep "$scenario" --vary route.speed=0.3 --shard two --out "$work/out"
check "--collect without a sweep" "no sweep manifest here" "$bin" sweep --collect "$work"
mkdir -p "$work/broken" && echo '{"format": "slamsim-sweep-1", "name": 3}' >"$work/broken/sweep.json"
check "--collect of a broken manifest" "not a valid sweep manifest" \
  "$bin" sweep --collect "$work/broken"
check "--emit-slurm into a path with a space" "--emit-slurm needs a folder path without spaces" \
  "$bin" sweep "$scenario" --vary route.speed=0.3 --emit-slurm --out "$work/out dir"
check "--jobs 0" "--jobs" "$bin" sweep "$scenario" --vary route.speed=0.3 --jobs 0 --out "$work/out"

# And every shipped study is valid (planned and emitted, nothing run).
for f in "$root"/scenarios/studies/*.yaml; do
  count=$((count + 1))
  if "$bin" sweep "$f" --emit-slurm --out "$work/shipped" >/dev/null 2>"$work/stderr"; then
    echo "ok   shipped $(basename "$f")"
  else
    echo "FAIL shipped $(basename "$f"):"; cat "$work/stderr"; failures=$((failures + 1))
  fi
  rm -rf "$work/shipped"
done

summarize_checks
