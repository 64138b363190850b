#!/usr/bin/env bash
# Every SLAM pipeline runs the fault scenario (every sensor and transport fault type in turn)
# to the end: exit 0, no NaN or infinity in any output, and metrics.json reports each fault
# with the messages it touched and the error before, during and after it. Graph SLAM must
# still map the room.
set -u
bin=$1
scenario=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

for pipeline in lidar_odom ekf_le ekf_lei graph; do
  out="$work/$pipeline"
  if ! "$bin" run "$scenario" --set slam.pipeline=$pipeline --out "$out" >"$work/log" 2>&1; then
    echo "FAIL $pipeline: run exited $?:"; cat "$work/log"; failures=$((failures + 1)); continue
  fi
  # Text outputs only; nlohmann::json writes a NaN as null.
  if grep -liE '\b(nan|-?inf(inity)?|null)\b' "$out"/*.tum "$out"/*.json "$out"/*.yaml \
      $(ls "$out"/*.g2o 2>/dev/null) >"$work/bad"; then
    echo "FAIL $pipeline: non-finite values in $(tr '\n' ' ' <"$work/bad")"; failures=$((failures + 1))
  fi
  if ! python3 - "$out/metrics.json" "$out/run.json" "$pipeline" <<'PY'
import json, sys
metrics = json.load(open(sys.argv[1]))
faults = json.load(open(sys.argv[2]))["config"]["faults"]
pipeline = sys.argv[3]
problems = []
if list(metrics["faults"]) != list(faults):
    problems.append("metrics.json lists other faults than run.json")
for name, f in metrics["faults"].items():
    if f["affected_messages"] <= 0:
        problems.append(f"{name} touched no message")
    for estimate in ("slam", "slam_online"):
        for window in ("before", "during", "after"):
            if f[estimate][window]["poses"] <= 0:
                problems.append(f"{name}: no {estimate} pose {window} the fault")
if pipeline == "graph":
    if metrics["slam"]["ate_rmse_m"] > 0.03:
        problems.append(f"graph ATE {metrics['slam']['ate_rmse_m']:.4f} m > 0.03 m")
    if metrics["slam"]["map"]["iou"] < 0.9:
        problems.append(f"graph map IoU {metrics['slam']['map']['iou']:.3f} < 0.9")
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
PY
  then
    echo "FAIL $pipeline: metrics above"; failures=$((failures + 1))
  else
    echo "ok   $pipeline: $(grep -m1 '^slam' "$work/log")"
  fi
done
[ "$failures" -eq 0 ]
