#!/usr/bin/env bash
# Parallel speed-up of `slamsim sweep`: the same 8 runs (living_room_slam, 60 s simulated, four
# route speeds x two seeds) with --jobs 1, then --jobs 2, each into a new folder; prints the
# wall times and their ratio, and checks that both give the same results.csv (but wall time).
# Usage: bench/sweep_speedup.sh [build/bin/slamsim]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sweep=(living_room_slam --vary route.speed=0.3,0.35,0.4,0.45 --seeds 2 --set duration=60
       --set 'expect={}')
declare -A wall
for jobs in 1 2; do
  start=$(date +%s.%N)
  "$bin" sweep "${sweep[@]}" --jobs "$jobs" --out "$work/j$jobs" >/dev/null 2>&1
  wall[$jobs]=$(python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
  echo "--jobs $jobs: ${wall[$jobs]} s"
done
no_wall() { cut -d, -f"1-$(($(head -1 "$1" | tr ',' '\n' | wc -l) - 1))" "$1"; }
cmp <(no_wall "$work/j1/results.csv") <(no_wall "$work/j2/results.csv")
echo "speed-up: $(python3 -c "print(f'{${wall[1]} / ${wall[2]}:.2f}')")x (results identical)"
