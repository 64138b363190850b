#!/usr/bin/env bash
# The Slurm path of `slamsim sweep` on a real single-node Slurm (slurmctld, slurmd and munged
# started on localhost by slurm_local.sh): --emit-slurm writes an array of 2 shards, sbatch runs
# them, each shard writes only its own runs, and --collect gives the same results.csv and
# summary.csv as a local sweep of the same study. Exit 77 (skipped, with the reason) when Slurm
# cannot start here.
set -u
bin=$(realpath "$1")
tests=$(realpath "$2")
# shellcheck source=slurm_local.sh
source "$tests/cli/slurm_local.sh"
work=$(mktemp -d /tmp/slurm-sweep.XXXXXX)
trap 'slurm_local_stop; rm -rf "$work"' EXIT
if ! slurm_local_start "$work/slurm"; then
  echo "skipped: Slurm could not start on this machine (reason above)"
  exit 77
fi
failures=0
study=$tests/cli/studies/pipelines_2x2.yaml
no_wall() { cut -d, -f"1-$(($(head -1 "$1" | tr ',' '\n' | wc -l) - 3))" "$1"; }  # drops the cost columns

"$bin" sweep "$study" --out "$work/local" --jobs 2 >"$work/local.out" 2>&1 ||
  { echo "FAIL local sweep"; cat "$work/local.out"; exit 1; }

"$bin" sweep "$study" --out "$work/array" --emit-slurm --shards 2 >"$work/emit.out" 2>&1
script=$work/array/slurm/sweep.sbatch
if [ -f "$script" ] && [ -f "$work/array/sweep.json" ] && grep -q '^#SBATCH --array=0-1$' "$script" &&
   [ ! -d "$work/array/runs" ]; then
  echo "ok   --emit-slurm: manifest and a 2-task array script, nothing run"
else
  echo "FAIL --emit-slurm"; cat "$work/emit.out"; failures=$((failures + 1))
fi
sbatch "$script" >"$work/sbatch.out" 2>&1 || { echo "FAIL sbatch"; cat "$work/sbatch.out"; exit 1; }
if ! slurm_local_wait_jobs 600; then
  echo "FAIL the array did not finish"; slurm_local_logs; exit 1
fi
ran=0
for k in 0 1; do
  out=$work/array/slurm/shard-$k.out
  n=$(sed -n 's/^\([0-9]*\) runs: 0 already finished, \([0-9]*\) ran, 0 failed.*/\2/p' "$out")
  if [ "$n" = 4 ]; then
    echo "ok   shard $k ran its 4 runs"; ran=$((ran + n))
  else
    echo "FAIL shard $k:"; cat "$out"; failures=$((failures + 1))
  fi
done
if [ ! -e "$work/array/results.csv" ] && [ "$(ls "$work/array/runs" | wc -l)" -eq 8 ]; then
  echo "ok   shards wrote only runs (8), no shared results file"
else
  echo "FAIL shards wrote more than their runs"; ls "$work/array"; failures=$((failures + 1))
fi
"$bin" sweep --collect "$work/array" >"$work/collect.out" 2>&1
code=$?
if [ $code -eq 0 ] && cmp -s <(no_wall "$work/local/results.csv") <(no_wall "$work/array/results.csv") &&
   cmp -s "$work/local/summary.csv" "$work/array/summary.csv" && [ -s "$work/array/report.html" ]; then
  echo "ok   --collect: results.csv and summary.csv equal to the local sweep's, report.html"
else
  echo "FAIL --collect (exit $code)"; cat "$work/collect.out"
  diff <(no_wall "$work/local/results.csv") <(no_wall "$work/array/results.csv") | head
  failures=$((failures + 1))
fi
echo "$failures failed"
[ "$failures" -eq 0 ]
