#!/usr/bin/env bash
# Fusion comparison for docs/RESULTS.md: lidar_odom, ekf_le and ekf_lei on the same simulated
# runs (living_room_slam with an IMU added, seeds 1-5): ATE, RPE and map IoU, mean +- std.
# Usage: bench/fusion_comparison.sh [build/bin/slamsim]
set -euo pipefail
bin=${1:-build/bin/slamsim}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
imu='sensors.imu={rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}'
for pipeline in lidar_odom ekf_le ekf_lei; do
  for seed in 1 2 3 4 5; do
    "$bin" run "$root/scenarios/living_room_slam.yaml" --out "$work/$pipeline-$seed" --seed "$seed" \
      --set slam.pipeline=$pipeline --set "$imu" >/dev/null || true
  done
done
python3 - "$work" <<'PY'
import json, statistics, sys, os
work = sys.argv[1]
print("| pipeline | ATE RMSE (m) | ATE aligned (m) | RPE (m/m) | RPE per s (m) | map IoU |")
print("|---|---|---|---|---|---|")
for p in ["lidar_odom", "ekf_le", "ekf_lei"]:
    rows = [json.load(open(os.path.join(work, f"{p}-{s}", "metrics.json")))["slam"] for s in range(1, 6)]
    def f(key, sub=None):
        v = [r[sub][key] if sub else r[key] for r in rows]
        return f"{statistics.mean(v):.4f} ± {statistics.stdev(v):.4f}"
    print(f"| {p} | {f('ate_rmse_m')} | {f('ate_rmse_aligned_m')} | {f('rpe_per_m')} | {f('rpe_per_s_m')} | {f('iou', 'map')} |")
PY
