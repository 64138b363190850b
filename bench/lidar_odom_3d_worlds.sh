#!/usr/bin/env bash
# lidar_odom_3d on the survey routes of the three large worlds, for docs/RESULTS.md: the 3D
# trajectory against the ground truth (ATE without and with SE(3) alignment, drift per 100 m,
# the error rate = end-point error / distance travelled), its planar ATE, and the map's
# distance to the world's surfaces (mean, 95th percentile), as mean ± std over seeds 1-3 (the
# seed draws the sensor noise). Two runs at a time; a run that fails stops the script.
# Usage: bench/lidar_odom_3d_worlds.sh [build/bin/slamsim] [extra --set arguments...]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Exit 1 (an expectation of the survey scenario failed) still leaves the run's outputs.
one() { "$bin" run "$root/scenarios/$1.yaml" --seed "$2" --set slam.pipeline=lidar_odom_3d \
          "${extra[@]}" --out "$work/$1-$2" >/dev/null 2>&1 || test $? -eq 1; }
extra=("$@")
running=0
for world in building_parking underground_parking flyover; do
  for seed in 1 2 3; do
    one "$world" "$seed" &
    running=$((running + 1))
    if [ "$running" -ge 2 ]; then wait -n; running=$((running - 1)); fi
  done
done
while [ "$running" -gt 0 ]; do wait -n; running=$((running - 1)); done
python3 - "$work" <<'PY'
import json, os, statistics, sys
work = sys.argv[1]
print("| world | route (m) | 3D ATE (m) | aligned (m) | drift per 100 m (m) | error rate (%) "
      "| planar ATE (m) | map to surfaces, mean / p95 (m) |")
print("|---|---|---|---|---|---|---|---|")
def cell(values, digits):
    return f"{statistics.mean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"
for world in ["building_parking", "underground_parking", "flyover"]:
    runs = [json.load(open(f"{work}/{world}-{s}/metrics.json")) for s in (1, 2, 3)
            if os.path.exists(f"{work}/{world}-{s}/metrics.json")]
    if len(runs) < 3:
        sys.exit(f"{world}: only {len(runs)} of 3 runs finished")
    d3 = [r["slam"]["3d"] for r in runs]
    mc = [r["slam"]["map_cloud"] for r in runs]
    print(f"| {world} | {d3[0]['distance_m']:.0f} "
          f"| {cell([d['ate_rmse_m'] for d in d3], 3)} "
          f"| {cell([d['ate_rmse_aligned_m'] for d in d3], 3)} "
          f"| {cell([d['drift_per_100m_m'] for d in d3], 3)} "
          f"| {cell([100 * d['error_rate'] for d in d3], 2)} "
          f"| {cell([r['slam']['ate_rmse_m'] for r in runs], 3)} "
          f"| {cell([m['mean_distance_m'] for m in mc], 3)} / {cell([m['p95_distance_m'] for m in mc], 3)} |")
PY
