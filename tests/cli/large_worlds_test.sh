#!/usr/bin/env bash
# The survey scenarios of the three large worlds run to the end of their routes (their
# expectations: the route completes within 5 cm of its goal), the robot stands still at each
# checkpoint for its dwell, climbs to the upper deck of building_parking, and the spinning
# lidar delivers every scan and the total station's setups see the prism most of the time. Each
# is run twice: the two runs' outputs are byte-identical (cli.outputs_survive leaves these
# worlds to this test).
set -eu
bin=$1
scenarios=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/output_digest.sh"
for world in building_parking underground_parking flyover; do
  "$bin" run "$scenarios/$world.yaml" --out "$work/$world" >/dev/null
  "$bin" run "$scenarios/$world.yaml" --out "$work/$world-again" >/dev/null
  if [ "$(output_digest "$work/$world")" != "$(output_digest "$work/$world-again")" ]; then
    echo "FAIL $world: two runs differ"; exit 1
  fi
  python3 - "$work/$world" "$scenarios/$world.yaml" "$world" <<'PY'
import json, math, sys
out, scenario, world = sys.argv[1], sys.argv[2], sys.argv[3]
m = json.load(open(f"{out}/metrics.json"))
run = json.load(open(f"{out}/run.json"))["config"]
assert m["route"]["completed"], m["route"]
gt = [list(map(float, l.split()[:4])) for l in open(f"{out}/gt.tum")]
route = run["route"]
# Each checkpoint: the base stands within 5 cm of the waypoint, moving less than 5 mm, for
# (nearly) its dwell.
def stands_still(i, dwell):
    window = [p for p in gt[i:] if p[0] <= gt[i][0] + dwell - 0.05]
    return max(math.hypot(p[1] - gt[i][1], p[2] - gt[i][2]) for p in window) < 0.005
for c in route["checkpoints"]:
    wx, wy = route["waypoints"][c["waypoint"]]
    near = [i for i, p in enumerate(gt) if math.hypot(p[1] - wx, p[2] - wy) < 0.05]
    assert near, f"{world}: never at checkpoint {c}"
    assert any(stands_still(i, c["dwell"]) for i in near), f"{world}: no stop at {c}"
top = max(p[3] for p in gt)
if world == "building_parking":
    assert top > 3.0, f"never reached the upper deck (highest base {top:.3f} m)"
else:
    assert top < 0.1, top
s = m["sensors"]
assert s["lidar3d_scans"] >= 10 * m["sim_duration_s"] - 1, s
seen = s.get("total_station_prism", 0)
print(f"{world}: {m['route']['length_m']:.0f} m in {m['route']['completion_time_s']:.0f} s, "
      f"top {top:.2f} m, prism seen {seen} times, lost {s.get('total_station_prism_lost', 0)}")
# The setups together see the prism over most of the route.
assert seen >= 0.6 * (seen + s.get("total_station_prism_lost", 0)), s
PY
done
echo "3 passed, 0 failed"
