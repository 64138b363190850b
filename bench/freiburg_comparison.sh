#!/usr/bin/env bash
# Freiburg benchmark table for docs/RESULTS.md: lidar_odom, ekf_le and graph on the Intel and
# ACES logs with the same defaults, relations metric (Kuemmerle et al. 2009) of the final
# trajectory and of the online poses, translational (m) and rotational (deg) mean +- std, and
# the wall time. Runs one at a time, so the times are single-core figures. A failed run stops
# the script with its exit code.
# Usage: bench/freiburg_comparison.sh [build/bin/slamsim] [carmen dir]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
data=${2:-${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| log | pipeline | final trans. (m) | final rot. (deg) | online trans. (m) | raw odometry (m) | wall (s) | × real time |"
echo "|---|---|---|---|---|---|---|---|"
for log in intel aces; do
  for pipeline in lidar_odom ekf_le graph; do
    "$bin" dataset "$data/$log.clf.bz2" --pipeline "$pipeline" --out "$work/$log-$pipeline" >/dev/null
    python3 - "$work/$log-$pipeline/metrics.json" "$log" "$pipeline" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
r, o, raw, t = m["relations"], m["relations_online"], m["relations_raw_odometry"], m["timing"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {r['trans_abs_mean_m']:.4f} ± {r['trans_abs_std_m']:.4f} "
      f"| {r['rot_abs_mean_deg']:.3f} ± {r['rot_abs_std_deg']:.3f} | {o['trans_abs_mean_m']:.4f} "
      f"| {raw['trans_abs_mean_m']:.3f} | {t['wall_time_s']:.1f} | {t['real_time_factor']:.0f} |")
PY
  done
done
