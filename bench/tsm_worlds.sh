#!/usr/bin/env bash
# tsm next to lidar_odom_3d on the survey routes of building_parking and flyover, for
# docs/RESULTS.md: the 3D trajectory against the ground truth (ATE without and with SE(3)
# alignment, drift per 100 m, the error rate = end-point error / distance travelled), the
# planar ATE, tsm's prism factors and outliers (weight below one half), and the run's CPU time. One run at a time, seeds as given
# (default 1); a run that fails stops the script.
# Usage: bench/tsm_worlds.sh [build/bin/slamsim] [seed...]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
shift || true
seeds=("$@")
[ "${#seeds[@]}" -gt 0 ] || seeds=(1)
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
worlds=(building_parking flyover)
pipelines=(lidar_odom_3d tsm)
for world in "${worlds[@]}"; do
  for pipeline in "${pipelines[@]}"; do
    for seed in "${seeds[@]}"; do
      # Exit 1 (an expectation of the survey scenario failed) still leaves the run's outputs.
      "$bin" run "$root/scenarios/$world.yaml" --seed "$seed" --set slam.pipeline="$pipeline" \
        --out "$work/$world-$pipeline-$seed" >/dev/null 2>&1 || test $? -eq 1
    done
  done
done
python3 - "$work" "${seeds[*]}" "${worlds[*]}" "${pipelines[*]}" <<'PY'
import json, statistics, sys
work, seeds, worlds, pipelines = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4].split()
def cell(values, digits):
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"
print("| world | pipeline | route (m) | 3D ATE (m) | aligned (m) | drift per 100 m (m) "
      "| error rate (%) | planar ATE (m) | prism factors / outliers | CPU (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for world in worlds:
    for pipeline in pipelines:
        runs = [json.load(open(f"{work}/{world}-{pipeline}-{s}/metrics.json")) for s in seeds]
        d3 = [r["slam"]["3d"] for r in runs]
        counters = [r["slam"]["pipeline"] for r in runs]
        prism = "—"
        if pipeline == "tsm":
            prism = (f"{cell([c['prism_factors'] for c in counters], 0)} / "
                     f"{cell([c['prism_outliers'] for c in counters], 0)}")
        print(f"| {world} | {pipeline} | {d3[0]['distance_m']:.0f} "
              f"| {cell([d['ate_rmse_m'] for d in d3], 3)} "
              f"| {cell([d['ate_rmse_aligned_m'] for d in d3], 3)} "
              f"| {cell([d['drift_per_100m_m'] for d in d3], 3)} "
              f"| {cell([100 * d['error_rate'] for d in d3], 3)} "
              f"| {cell([r['slam']['ate_rmse_m'] for r in runs], 3)} | {prism} "
              f"| {cell([r['timing']['cpu_time_s'] for r in runs], 0)} |")
PY
