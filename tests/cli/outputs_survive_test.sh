#!/usr/bin/env bash
# Outputs survive: SIGKILL in the middle of a run leaves no output directory (only its staging
# folder, which the next run into the same place removes), and every shipped scenario, run
# twice, gives byte-identical outputs (hashes of every file but the wall-clock "timing" block).
# The three large worlds are run twice and compared by cli.large_worlds, which runs them anyway;
# large_loop (1.2 km of driving) is left out.
set -u
bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
"$bin" run living_room_slam --out "$work/killed" >/dev/null 2>&1 &
pid=$!
sleep 3
kill -9 "$pid"
wait "$pid" 2>/dev/null
if [ -e "$work/killed" ]; then
  echo "FAIL SIGKILL left an output directory"; failures=$((failures + 1))
elif ! ls "$work" | grep -q '^killed.partial-'; then
  echo "FAIL no staging folder was in use (killed too late?)"; failures=$((failures + 1))
else
  "$bin" run living_room_loop --set duration=1 --set expect={} --out "$work/killed" >/dev/null 2>&1
  if ls "$work" | grep -q '^killed.partial-'; then
    echo "FAIL the next run left the killed run's staging folder"; failures=$((failures + 1))
  else
    echo "ok   SIGKILL leaves no output; the next run clears its staging folder"
  fi
fi
source "$(dirname "$0")/output_digest.sh"
for scenario in "$root"/scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  case $name in building_parking | underground_parking | flyover | large_loop) continue ;; esac
  extra=()
  # The all-sensors scenario renders RGB-D and records 3D clouds: its first 5 s are enough.
  [ "$name" = all_sensors ] && extra=(--set duration=5 --set expect={} --record-sensors)
  "$bin" run "$scenario" "${extra[@]}" --out "$work/$name-1" >/dev/null 2>&1
  "$bin" run "$scenario" "${extra[@]}" --out "$work/$name-2" >/dev/null 2>&1
  if [ ! -e "$work/$name-1/run.json" ]; then
    echo "FAIL $name did not run"; failures=$((failures + 1))
  elif [ "$(output_digest "$work/$name-1")" != "$(output_digest "$work/$name-2")" ]; then
    echo "FAIL $name: two runs differ"; failures=$((failures + 1))
  else
    echo "ok   $name: $(output_digest "$work/$name-1" | wc -l) files hashed equal twice"
  fi
done
echo "$((failures == 0 ? 1 : 0)) passed, $failures failed"
[ "$failures" -eq 0 ]
