#!/usr/bin/env bash
# Every malformed scenario in DIR (and a few bad command lines) must give exit code 2, exactly
# one line on stderr containing the text of its "# expect:" comment, and no output directory.
set -u
dir=$1
bin=${SLAMSIM:?SLAMSIM must name the slamsim binary}
source "$(dirname "$0")/rejected_input_checks.sh"

check_case_files run "$dir"
check "nonexistent file" "cannot read file" "$bin" run "$work/nope.yaml" --out "$work/out"
check "directory as scenario" "cannot read file" "$bin" run "$dir" --out "$work/out"
check "bad --set" "--set route.speed=-1: route.speed: must be in (0, 2]" \
  "$bin" run "$dir/../../../scenarios/living_room_loop.yaml" --out "$work/out" --set route.speed=-1
check "malformed --set" "expected key.path=value" \
  "$bin" run "$dir/../../../scenarios/living_room_loop.yaml" --out "$work/out" --set speed
check "unknown option" "--bogus" "$bin" run "$dir/unknown_key.yaml" --out "$work/out" --bogus

summarize_checks
