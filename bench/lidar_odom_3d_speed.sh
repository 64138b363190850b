#!/usr/bin/env bash
# lidar_odom_3d's cost for docs/PERFORMANCE.md: the first 60 s of building_parking's survey
# (physics, 16 x 1800 spinning lidar at 10 Hz, 2D lidar, IMU, encoders; total station off)
# without SLAM, with lidar_odom_3d, and with lidar_odom_3d without its outlier removal,
# alternated three times; medians of the real-time factor, the odometry's time per 3D scan
# (difference of wall times / scans) and peak memory. One run at a time.
# Usage: bench/lidar_odom_3d_speed.sh [build/bin/slamsim]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--set duration=60 --set expect={} --set sensors.total_station.enabled=false)
variants=("none|--set slam.pipeline=none"
          "lidar_odom_3d|--set slam.pipeline=lidar_odom_3d"
          "no_outlier_removal|--set slam.pipeline=lidar_odom_3d --set slam.outlier_neighbours=0")
for repeat in 1 2 3; do
  for v in "${variants[@]}"; do
    name=${v%%|*}
    read -r -a args <<<"${v#*|}"
    "$bin" run "$root/scenarios/building_parking.yaml" "${common[@]}" "${args[@]}" \
      --out "$work/$name-$repeat" >/dev/null 2>&1
  done
done
python3 - "$work" <<'PY'
import json, statistics, sys
work = sys.argv[1]
def runs(name):
    return [json.load(open(f"{work}/{name}-{r}/metrics.json")) for r in (1, 2, 3)]
base = runs("none")
base_wall = statistics.median(m["timing"]["wall_time_s"] for m in base)
print("| run | × real time (median of 3) | per 3D scan | peak RSS |")
print("|---|---|---|---|")
for name in ["none", "lidar_odom_3d", "no_outlier_removal"]:
    ms = runs(name)
    rtf = [m["timing"]["real_time_factor"] for m in ms]
    wall = statistics.median(m["timing"]["wall_time_s"] for m in ms)
    scans = ms[0]["sensors"]["lidar3d_scans"]
    per_scan = "—" if name == "none" else f"{1000 * (wall - base_wall) / scans:.1f} ms"
    rss = statistics.median(m["timing"]["peak_rss_mb"] for m in ms)
    print(f"| {name} | {statistics.median(rtf):.2f} ({', '.join(f'{x:.2f}' for x in rtf)}) "
          f"| {per_scan} | {rss:.0f} MB |")
PY
