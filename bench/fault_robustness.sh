#!/usr/bin/env bash
# Fault robustness table for docs/RESULTS.md: living_room_faults (every sensor and transport
# fault type in turn, seed 42) with each pipeline, and the same run without faults as the
# baseline. Prints, per fault, each pipeline's online position RMSE during the fault and in the
# settle window after it, and each run's overall ATE.
# Usage: bench/fault_robustness.sh [build/bin/slamsim]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pipelines=(lidar_odom ekf_le ekf_lei graph)
for p in "${pipelines[@]}"; do
  "$bin" run "$root/scenarios/living_room_faults.yaml" --set slam.pipeline=$p --out "$work/$p" \
    >/dev/null 2>&1
  "$bin" run "$root/scenarios/living_room_faults.yaml" --set slam.pipeline=$p --set 'faults={}' \
    --out "$work/$p.clean" >/dev/null 2>&1
done
python3 - "$work" "${pipelines[@]}" <<'PY'
import json, sys
work, pipelines = sys.argv[1], sys.argv[2:]
runs = {p: json.load(open(f"{work}/{p}/metrics.json")) for p in pipelines}
clean = {p: json.load(open(f"{work}/{p}.clean/metrics.json")) for p in pipelines}
print("| fault (interval) | " + " | ".join(f"{p} during / after (m)" for p in pipelines) + " |")
print("|---|" + "---|" * len(pipelines))
for name, f in runs[pipelines[0]]["faults"].items():
    cells = []
    for p in pipelines:
        w = runs[p]["faults"][name]["slam_online"]
        cells.append(f"{w['during']['position_rmse_m']:.3f} / {w['after']['position_rmse_m']:.3f}")
    print(f"| `{name}` {f['type']} ({f['start_s']:g}–{f['end_s']:g} s) | " + " | ".join(cells) + " |")
print("| whole run, ATE with faults | " + " | ".join(f"{runs[p]['slam']['ate_rmse_m']:.3f}" for p in pipelines) + " |")
print("| whole run, ATE without faults | " + " | ".join(f"{clean[p]['slam']['ate_rmse_m']:.3f}" for p in pipelines) + " |")
PY
