#!/usr/bin/env bash
# slamsim sweep end to end: a 3 x 3-seed study completes with one row per run; --jobs 1 and
# --jobs 2 give the same results; each run is exactly the `slamsim run` it stands for; a second
# call recomputes nothing; an interrupted sweep keeps its finished runs, leaves no partial file
# and resumes with only the rest; a killed worker is reported, the others finish, and the sweep
# says so in its exit code.
set -u
bin=$1
tests=$2
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
failures=0
pass() { echo "ok   $1"; }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }
study=$tests/cli/studies/living_room_3x3.yaml
no_wall() { cut -d, -f"1-$(($(head -1 "$1" | tr ',' '\n' | wc -l) - 3))" "$1"; }  # drops the cost columns
partials() { find "$1" -name '*.partial-*' | wc -l; }

# 1. The study on one worker, then on two.
"$bin" sweep "$study" --out "$work/a" --jobs 1 >"$work/a.out" 2>"$work/a.err"
code=$?
rows=$(($(wc -l <"$work/a/results.csv") - 1))
if [ $code -eq 0 ] && [ "$rows" -eq 9 ] && [ "$(grep -c ',finished,' "$work/a/results.csv")" -eq 9 ]; then
  pass "3 x 3 sweep: exit 0, 9 finished rows"
else
  fail "3 x 3 sweep: exit $code, $rows rows"; cat "$work/a.out" "$work/a.err"
fi
# 3 points x 2 metrics in summary.csv, a plot per metric and parameter, the report.
if [ "$(($(wc -l <"$work/a/summary.csv") - 1))" -eq 6 ] && [ "$(ls "$work/a/plots" | wc -l)" -eq 2 ] &&
   [ -s "$work/a/report.html" ] && head -1 "$work/a/summary.csv" | grep -q 'n,mean,std,median,min,max,ci95_low,ci95_high'; then
  pass "summary.csv, plots and report.html"
else
  fail "summary.csv/plots/report.html"; cat "$work/a/summary.csv"; ls "$work/a/plots"
fi
"$bin" sweep "$study" --out "$work/b" --jobs 2 >"$work/b.out" 2>"$work/b.err" || fail "--jobs 2 sweep failed"
if cmp -s <(no_wall "$work/a/results.csv") <(no_wall "$work/b/results.csv") &&
   cmp -s "$work/a/summary.csv" "$work/b/summary.csv"; then
  pass "--jobs 1 and --jobs 2: identical results.csv (but wall time) and summary.csv"
else
  fail "--jobs 1 and --jobs 2 differ"; diff <(no_wall "$work/a/results.csv") <(no_wall "$work/b/results.csv") | head
fi

# 2. A run of the sweep is the `slamsim run` with its --set values.
id=$(sed -n 2p "$work/a/results.csv" | cut -d, -f1)
mapfile -t sets < <(python3 -c "import json,sys; r=[r for r in json.load(open('$work/a/sweep.json'))['runs'] if r['id']=='$id'][0]; print('\n'.join(r['set'])); print(r['seed'], file=sys.stderr)" 2>"$work/seed")
args=()
for s in "${sets[@]}"; do args+=(--set "$s"); done
"$bin" run living_room_slam "${args[@]}" --seed "$(cat "$work/seed")" --out "$work/single" >/dev/null 2>&1
same=1
for f in gt.tum estimate.tum estimate_online.tum map.pgm overlay.png report.html run.json; do
  cmp -s "$work/single/$f" "$work/a/runs/$id/$f" || { same=0; echo "  $f differs"; }
done
if [ $same -eq 1 ]; then pass "run $id equals slamsim run with its --set values"; else fail "sweep run differs from slamsim run"; fi

# 3. A second call recomputes nothing.
before=$(stat -c %Y "$work/a/runs/$id/metrics.json")
"$bin" sweep "$study" --out "$work/a" --jobs 2 >"$work/a2.out" 2>&1
if grep -q "9 runs: 9 already finished, 0 ran, 0 failed" "$work/a2.out" &&
   [ "$(stat -c %Y "$work/a/runs/$id/metrics.json")" = "$before" ] &&
   cmp -s <(no_wall "$work/a/results.csv") <(no_wall "$work/b/results.csv"); then
  pass "resumed sweep skips the 9 finished runs"
else
  fail "second call recomputed"; cat "$work/a2.out"
fi

# On a terminal, a bar redrawn in place (util-linux `script` gives the sweep a terminal).
script -qec "$bin sweep $study --out $work/a --jobs 2" /dev/null >"$work/tty.out" 2>&1
if grep -q $'\r\[########################\] 9/9 runs' "$work/tty.out"; then
  pass "progress bar on a terminal"
else
  fail "no progress bar on a terminal"; cat -A "$work/tty.out" | head -5
fi

# 4. Interrupted mid-way with SIGINT, then resumed.
long=(living_room_slam --vary route.speed=0.3,0.35,0.4,0.45,0.5,0.55 --seeds 1 --set duration=40 --set 'expect={}')
"$bin" sweep "${long[@]}" --out "$work/c" --jobs 1 >"$work/c.out" 2>"$work/c.err" &
sweep=$!
for _ in $(seq 600); do
  [ "$(find "$work/c/runs" -name metrics.json 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.1
done
sleep 1  # into the third run
kill -INT $sweep
wait $sweep
code=$?
done_before=$(find "$work/c/runs" -name metrics.json | wc -l)
logs=$(find "$work/c/logs" -name '*.log' | wc -l)
if [ $code -eq 130 ] && [ "$(partials "$work/c")" -eq 0 ] && [ "$done_before" -ge 2 ] &&
   [ "$done_before" -lt 6 ] && [ "$logs" -eq "$done_before" ] && [ ! -e "$work/c/results.csv" ] &&
   grep -q "interrupted: $done_before of 6 runs finished and kept" "$work/c.err"; then
  pass "SIGINT: exit 130, $done_before finished runs kept, no partial file"
else
  fail "interrupt: exit $code, $done_before finished, $logs logs, $(partials "$work/c") partials"
  cat "$work/c.err"; find "$work/c"
fi
"$bin" sweep "${long[@]}" --out "$work/c" --jobs 1 >"$work/c2.out" 2>&1
code=$?
if [ $code -eq 0 ] && grep -q "6 runs: $done_before already finished, $((6 - done_before)) ran, 0 failed" "$work/c2.out"; then
  pass "resumed after the interrupt: ran only the $((6 - done_before)) missing runs"
else
  fail "resume after interrupt: exit $code"; cat "$work/c2.out"
fi

# 5. A worker killed with SIGKILL is a failed run; the others finish; the exit code says so.
"$bin" sweep "${long[@]}" --out "$work/d" --jobs 2 >"$work/d.out" 2>"$work/d.err" &
sweep=$!
victim=""
for _ in $(seq 600); do
  victim=$(pgrep -f -- "--out $work/d/runs/" | head -1)
  [ -n "$victim" ] && break
  sleep 0.05
done
sleep 0.5
kill -KILL "$victim"
wait $sweep
code=$?
failed=$(grep -c ',failed,137,' "$work/d/results.csv")
if [ $code -eq 1 ] && [ "$failed" -eq 1 ] && [ "$(grep -c ',finished,' "$work/d/results.csv")" -eq 5 ] &&
   grep -q "killed by signal 9" "$work/d.err" && [ "$(ls "$work/d/failed" | wc -l)" -eq 1 ]; then
  pass "killed worker: reported (exit 137), 5 others finished, sweep exit 1"
else
  fail "killed worker: exit $code, $failed failed rows"; cat "$work/d.out" "$work/d.err"
fi
"$bin" sweep "${long[@]}" --out "$work/d" --jobs 2 >"$work/d2.out" 2>&1
if [ $? -eq 0 ] && grep -q "6 runs: 5 already finished, 1 ran, 0 failed" "$work/d2.out" &&
   [ "$(ls "$work/d/failed" | wc -l)" -eq 0 ]; then
  pass "the failed run reruns on the next call"
else
  fail "rerun of the failed run"; cat "$work/d2.out"
fi

echo "$failures failed"
[ "$failures" -eq 0 ]
