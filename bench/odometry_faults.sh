#!/usr/bin/env bash
# Odometry-fault tables for docs/RESULTS.md, seed 42: the two odometry-fault scenarios
# (living_room_odometry_stall, living_room_odometry_spike) with each 2D pipeline that takes
# wheel odometry, against the same runs without the faults and graph without any odometry;
# then graph under stalls of growing length (each corner's window keeps its start and holds
# exactly its stall) and under spikes of growing rotation. Prints markdown tables.
# Usage: bench/odometry_faults.sh [build/bin/slamsim]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stall=$root/scenarios/living_room_odometry_stall.yaml
spike=$root/scenarios/living_room_odometry_spike.yaml
run() {  # OUT SCENARIO [--set ...]
  local out=$1 scenario=$2
  shift 2
  "$bin" run "$scenario" "$@" --out "$work/$out" >/dev/null 2>&1 || true
}
pipelines=(graph lidar_odom ekf_le gmapping)
for p in "${pipelines[@]}"; do
  run "stall.$p" "$stall" --set slam.pipeline=$p
  run "spike.$p" "$spike" --set slam.pipeline=$p
  run "clean.$p" "$stall" --set slam.pipeline=$p --set 'faults={}'
done
run "clean.no_odometry" "$stall" --set 'faults={}' --set sensors.encoders.enabled=false
# The stall's windows, lengthened with the stall: each keeps its start and holds N readings.
stall_faults() {
  python3 - "$work/stall.graph/run.json" "$1" <<'PY'
import json, sys
faults = json.load(open(sys.argv[1]))["config"]["faults"]
n = int(sys.argv[2])
for f in faults.values():
    f["messages"] = n
    f["end"] = round(f["start"] + 0.02 * n, 2)  # 50 Hz readings
print(json.dumps(faults))
PY
}
stall_lengths=(15 30 35 40 45 50 75 110)
for n in "${stall_lengths[@]}"; do run "ladder.stall.$n" "$stall" --set "faults=$(stall_faults "$n")"; done
spike_rotations=(0.2 0.3 0.4 0.5 0.8)
for r in "${spike_rotations[@]}"; do run "ladder.spike.$r" "$spike" --set faults.spikes.rotation=$r; done
python3 - "$work" "${pipelines[@]}" <<'PY'
import json, math, os, sys
work, pipelines = sys.argv[1], sys.argv[2:]
def metrics(name):
    return json.load(open(os.path.join(work, name, "metrics.json")))
def cell(m):
    s = m["slam"]
    return f"{s['ate_rmse_m']:.4f} / {s['online']['ate_rmse_m']:.4f} / {s['map']['iou']:.3f}"
def jumps(m):
    f = m["faults"].values()
    return max(x["largest_jump_m"] for x in f), math.degrees(max(x["largest_jump_rad"] for x in f))
print("| pipeline | stall: ATE / online ATE (m) / IoU | spike | without the faults |")
print("|---|---|---|---|")
for p in pipelines:
    print(f"| {p} | {cell(metrics('stall.' + p))} | {cell(metrics('spike.' + p))} | {cell(metrics('clean.' + p))} |")
print(f"| graph without odometry | | | {cell(metrics('clean.no_odometry'))} |")
print()
print("| graph, stall per corner | frozen scans (16 Hz) | largest jump (m, deg) | ATE / online ATE (m) / IoU |")
print("|---|---|---|---|")
for d in sorted((d for d in os.listdir(work) if d.startswith("ladder.stall.")), key=lambda d: int(d.split(".")[-1])):
    n = int(d.split(".")[-1]); m = metrics(d); jm, jr = jumps(m)
    print(f"| {n} readings, {0.02 * n:.2f} s | {n * 16 / 50:.0f} | {jm:.2f}, {jr:.0f} | {cell(m)} |")
print()
print("| graph, spike rotation | spiked readings | largest jump (m, deg) | ATE / online ATE (m) / IoU |")
print("|---|---|---|---|")
for d in sorted((d for d in os.listdir(work) if d.startswith("ladder.spike.")), key=lambda d: float(d.split(".", 2)[-1])):
    r = float(d.split(".", 2)[-1]); m = metrics(d); jm, jr = jumps(m)
    print(f"| {r:g} rad ({math.degrees(r):.0f} deg) | {m['faults']['spikes']['affected_messages']} | {jm:.2f}, {jr:.0f} | {cell(m)} |")
PY
