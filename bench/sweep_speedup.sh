#!/usr/bin/env bash
# Parallel speed-up of `slamsim sweep`: the same 8 runs (living_room_slam, 60 s simulated, four
# route speeds x two seeds) with --jobs 1 and --jobs 2, each into a new folder, and as a
# baseline the same 8 `slamsim run` commands started by hand one and two at a time (xargs -P):
# what two processes get from this machine at all. REPEATS rounds (default 3), alternating;
# prints every wall time and the medians' ratios, and checks that --jobs 1 and --jobs 2 give
# the same results.csv (but wall time).
# Usage: bench/sweep_speedup.sh [build/bin/slamsim] [REPEATS]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
speeds=(0.3 0.35 0.4 0.45)
sweep=(living_room_slam --vary "route.speed=$(IFS=,; echo "${speeds[*]}")" --seeds 2
       --set duration=60 --set 'expect={}')
now() { date +%s.%N; }
elapsed() { python3 -c "print(f'{$(now) - $1:.2f}')"; }
by_hand() {  # parallel processes
  local out=$work/hand
  rm -rf "$out"
  for s in "${speeds[@]}"; do for seed in 1 2; do echo "$s $seed"; done; done |
    xargs -P "$1" -L 1 bash -c '"$0" run living_room_slam --set route.speed="$2" --seed "$3" \
      --set duration=60 --set "expect={}" --out "$1/r-$2-$3" >/dev/null 2>&1' "$bin" "$out"
  [ "$(ls "$out"/*/metrics.json | wc -l)" -eq 8 ]
}
declare -a s1 s2 h1 h2
for r in $(seq "$repeats"); do
  for jobs in 1 2; do
    rm -rf "$work/j$jobs"
    start=$(now)
    "$bin" sweep "${sweep[@]}" --jobs "$jobs" --out "$work/j$jobs" >/dev/null 2>&1
    t=$(elapsed "$start")
    if [ "$jobs" = 1 ]; then s1+=("$t"); else s2+=("$t"); fi
    start=$(now)
    by_hand "$jobs"
    t=$(elapsed "$start")
    if [ "$jobs" = 1 ]; then h1+=("$t"); else h2+=("$t"); fi
  done
  echo "round $r: sweep --jobs 1 ${s1[-1]} s, --jobs 2 ${s2[-1]} s; by hand -P1 ${h1[-1]} s, -P2 ${h2[-1]} s"
done
no_wall() { cut -d, -f"1-$(($(head -1 "$1" | tr ',' '\n' | wc -l) - 1))" "$1"; }
cmp <(no_wall "$work/j1/results.csv") <(no_wall "$work/j2/results.csv")
python3 - "${s1[*]}" "${s2[*]}" "${h1[*]}" "${h2[*]}" <<'PY'
import statistics, sys
s1, s2, h1, h2 = (statistics.median(map(float, a.split())) for a in sys.argv[1:5])
print(f"medians: sweep --jobs 1 {s1:.1f} s, --jobs 2 {s2:.1f} s: speed-up {s1 / s2:.2f}x")
print(f"         by hand -P1 {h1:.1f} s, -P2 {h2:.1f} s: speed-up {h1 / h2:.2f}x")
print(f"sweep --jobs 2 against two processes by hand: {h2 / s2:.2f} (1 = no overhead)")
print("results.csv: identical for --jobs 1 and 2 (but wall time)")
PY
