#!/usr/bin/env bash
# The sandbox's speed on this machine: the viewer's frame rate, what the viewer's code costs a
# headless run, and a replay against its live run.
#   bash bench/sandbox_speed.sh [BASELINE_SLAMSIM]
# 1. Frames per second of `slamsim view` under Xvfb (llvmpipe, 1280 x 720), real-time speed,
#    20 s of living_room_slam (2D lidar overlay, map panel) and 10 s of underground_parking
#    (spinning 3D lidar overlay too): the window's own count of frames over their drawing time.
# 2. `slamsim run` of living_room_slam (150 s), median of 5 wall times, against the same run of
#    BASELINE_SLAMSIM (e.g. a build from before the viewer) when one is given, alternating.
# 3. `slamsim replay` of a recorded living_room_faults run (graph, 150 s) against the live run
#    that recorded it, median of 3 each.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
slamsim=${SLAMSIM:-$root/build/bin/slamsim}
baseline=${1:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "999 quit" > "$work/quit.txt"
for spec in "living_room_slam duration=20" "underground_parking duration=10"; do
  set -- $spec
  xvfb-run -a -s "-screen 0 1280x720x24" "$slamsim" view "$root/scenarios/$1.yaml" \
    --set "$2" --set 'expect={}' --script "$work/quit.txt" --speed 1 > "$work/view.log" 2>&1
  echo "$1 ($2), real time: $(grep '^viewer:' "$work/view.log")"
done
wall() {  # BINARY: wall seconds of one headless run
  rm -rf "$work/run"
  /usr/bin/time -f "%e" "$1" run "$root/scenarios/living_room_slam.yaml" --out "$work/run" \
    2>&1 >/dev/null | tail -1
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$(( ($# + 1) / 2 ))p"; }
if [ -n "$baseline" ]; then
  new=(); old=()
  for round in 1 2 3 4 5; do  # alternating, so that a busy moment hits both
    new+=("$(wall "$slamsim")")
    old+=("$(wall "$baseline")")
  done
  n=$(median "${new[@]}")
  o=$(median "${old[@]}")
  echo "slamsim run living_room_slam: median $n s wall, baseline $o s (ratio $(python3 -c "print(f'{$n/$o:.3f}')"))"
fi
live=(); replayed=()
for i in 1 2 3; do
  rm -rf "$work/rec" "$work/rep"
  live+=("$(/usr/bin/time -f "%e" "$slamsim" run "$root/scenarios/living_room_faults.yaml" \
    --record-sensors --out "$work/rec" 2>&1 >/dev/null | tail -1)")
  replayed+=("$(/usr/bin/time -f "%e" "$slamsim" replay "$work/rec" --out "$work/rep" \
    2>&1 >/dev/null | tail -1)")
done
l=$(median "${live[@]}")
r=$(median "${replayed[@]}")
echo "living_room_faults (graph, 150 s): live run with recording $l s, replay $r s (ratio $(python3 -c "print(f'{$r/$l:.3f}')")), recording $(du -m "$work/rec/sensors/slam_inputs.bin" | cut -f1) MB"
