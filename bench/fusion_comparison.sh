#!/usr/bin/env bash
# Pipeline comparison for docs/RESULTS.md, seeds 1-5, mean +- std, two runs at a time (graph,
# the pose-graph back end, runs beside the front ends):
#  1. living_room_slam with a 200 Hz IMU added: lidar_odom, ekf_le, ekf_lei and ekf_lei with the
#     accelerometer de-weighted (slam.imu_noise.accel_noise_density 10): ATE, RPE, map IoU.
#  2. office_corridor_slam (scan matching degenerate along x): the same four, RMSE along the
#     corridor axis, ATE and heading RMSE.
# Usage: bench/fusion_comparison.sh [build/bin/slamsim]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
imu='sensors.imu={rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}'
no_accel='slam.imu_noise={accel_noise_density: 10}'
jobs=()
for seed in 1 2 3 4 5; do
  for variant in lidar_odom ekf_le ekf_lei ekf_lei_no_accel graph; do
    jobs+=("room $variant $seed" "corridor $variant $seed")
  done
done
run_one() {  # scene variant seed
  local scene=$1 variant=$2 seed=$3 scenario extra=()
  if [ "$scene" = room ]; then
    scenario=$root/scenarios/living_room_slam.yaml
    extra=(--set "$imu")
  else
    scenario=$root/scenarios/office_corridor_slam.yaml
  fi
  local pipeline=${variant%_no_accel}
  [ "$variant" = ekf_lei_no_accel ] && extra+=(--set "$no_accel")
  "$bin" run "$scenario" --out "$work/$scene-$variant-$seed" --seed "$seed" \
    --set slam.pipeline="$pipeline" "${extra[@]}" >/dev/null 2>"$work/$scene-$variant-$seed.log" ||
    { [ $? -eq 1 ] || { cat "$work/$scene-$variant-$seed.log" >&2; exit 1; }; }  # 1: an expectation
}
export -f run_one
export bin root work imu no_accel
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c 'run_one $0 $1 $2'
python3 - "$work" <<'PY'
import bisect, json, math, os, statistics, sys
work = sys.argv[1]
variants = ["lidar_odom", "ekf_le", "ekf_lei", "ekf_lei_no_accel", "graph"]
def ms(v):
    return f"{statistics.mean(v):.4f} ± {statistics.stdev(v):.4f}"
def tum(path):
    return [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith("#")]
def yaw(r):
    return 2.0 * math.atan2(r[6], r[7])
def axis_and_heading(run):
    # Ground truth interpolated at each estimate's time (gt.tum is at 50 Hz).
    gt, est = tum(os.path.join(run, "gt.tum")), tum(os.path.join(run, "estimate.tum"))
    times = [g[0] for g in gt]
    sx = sh = 0.0
    for e in est:
        j = min(max(bisect.bisect_left(times, e[0]), 1), len(gt) - 1)
        a, b = gt[j - 1], gt[j]
        w = 0.0 if b[0] == a[0] else min(max((e[0] - a[0]) / (b[0] - a[0]), 0.0), 1.0)
        x = a[1] + w * (b[1] - a[1])
        ya, yb = yaw(a), yaw(b)
        y = ya + w * math.remainder(yb - ya, 2 * math.pi)
        sx += (e[1] - x) ** 2
        sh += math.remainder(yaw(e) - y, 2 * math.pi) ** 2
    return math.sqrt(sx / len(est)), math.sqrt(sh / len(est))
print("Living room (two laps, 47 m):\n")
print("| pipeline | ATE RMSE (m) | ATE aligned (m) | RPE (m/m) | RPE per s (m) | map IoU |")
print("|---|---|---|---|---|---|")
for p in variants:
    rows = [json.load(open(os.path.join(work, f"room-{p}-{s}", "metrics.json")))["slam"] for s in range(1, 6)]
    f = lambda key, sub=None: ms([r[sub][key] if sub else r[key] for r in rows])
    print(f"| {p} | {f('ate_rmse_m')} | {f('ate_rmse_aligned_m')} | {f('rpe_per_m')} | {f('rpe_per_s_m')} | {f('iou', 'map')} |")
print("\nOffice corridor (67 m out and back, 6 m lidar):\n")
print("| pipeline | RMSE along the axis (m) | ATE RMSE (m) | heading RMSE (mrad) |")
print("|---|---|---|---|")
for p in variants:
    runs = [os.path.join(work, f"corridor-{p}-{s}") for s in range(1, 6)]
    axis, heading = zip(*[axis_and_heading(r) for r in runs])
    ate = [json.load(open(os.path.join(r, "metrics.json")))["slam"]["ate_rmse_m"] for r in runs]
    print(f"| {p} | {ms(axis)} | {ms(ate)} | {ms([1000 * h for h in heading])} |")
PY
