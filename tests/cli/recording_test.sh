#!/usr/bin/env bash
# --record-sensors: every stream is written with its header, the same seed gives byte-identical
# recordings (CARMEN log, CSVs, PCD, PNG), another seed gives different noise; without EGL the
# RGB-D camera fails with exit 2, one message and no output.
set -eu
bin=$1
scenario=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# One simulated second; the route is not finished by then, which the expectation is told.
run() {
  "$bin" run "$scenario" --record-sensors --set duration=1.0 --set expect.route_complete=false \
    "$@" >/dev/null
}
run --out "$work/a"
run --out "$work/b"
run --out "$work/c" --seed 2
for f in log.clf imu.csv encoders.csv total_station.csv lidar3d.csv rgbd.csv; do
  test -s "$work/a/sensors/$f" || { echo "FAIL missing sensors/$f"; exit 1; }
done
head -1 "$work/a/sensors/imu.csv" | grep -qx 't,ax,ay,az,gx,gy,gz'
head -1 "$work/a/sensors/total_station.csv" | grep -qx 't,target,hz_rad,v_rad,slope_m,x,y,z'
grep -q '^ROBOTLASER1 ' "$work/a/sensors/log.clf"
grep -q '^ODOM ' "$work/a/sensors/log.clf"
grep -q '^TRUEPOS ' "$work/a/sensors/log.clf"
ls "$work/a/sensors/lidar3d/"*.pcd "$work/a/sensors/depth/"*.png "$work/a/sensors/rgb/"*.png >/dev/null
diff -r "$work/a/sensors" "$work/b/sensors"
cmp "$work/a/gt.tum" "$work/b/gt.tum"
if diff -rq "$work/a/sensors" "$work/c/sensors" >/dev/null; then
  echo "FAIL another seed gave the same recording"; exit 1
fi
# The recorded CARMEN log replays through `slamsim dataset` without physics: one pose per scan.
"$bin" dataset "$work/a/sensors/log.clf" --out "$work/replay" >/dev/null
scans=$(grep -c '^ROBOTLASER1 ' "$work/a/sensors/log.clf")
[ "$(wc -l <"$work/replay/estimate.tum")" -eq "$scans" ] || { echo "FAIL replay pose count"; exit 1; }
# As CARMEN consumers read it (OpenSLAM GMapping derives the resolution from fov and n): the
# derived resolution gives the simulator's beam angles; stamps never go back in file order;
# the mount is in PARAM lines; every scan has its beam times in the sidecar.
python3 - "$work/a/sensors/log.clf" "$work/a/sensors/laser_beam_times.csv" "$work/a/run.json" <<'PY'
import json, math, sys
lines = [l.split() for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
lidar = json.load(open(sys.argv[3]))["config"]["sensors"]["lidar2d"]
true_step = lidar["fov"] / lidar["beams"]
params = {l[1] for l in lines if l[0] == "PARAM"}
assert {"robot_frontlaser_offset", "robot_frontlaser_side_offset",
        "robot_frontlaser_angular_offset"} <= params, params
stamps = [float(l[-3]) for l in lines if l[0] != "PARAM"]
assert all(b >= a for a, b in zip(stamps, stamps[1:])), "stamps go back in file order"
scans = 0
for l in lines:
    if l[0] != "ROBOTLASER1":
        continue
    start, fov, n = float(l[2]), float(l[3]), int(l[8])
    derived = fov / (n - 1)
    for i in (0, n // 2, n - 1):
        assert abs((start + i * derived) - (lidar["angle_min"] + i * true_step)) < 1e-5, (i, derived)
    assert max(float(r) for r in l[9:9 + n]) <= float(l[5]) + 1e-9, "reading beyond max range"
    scans += 1
rows = open(sys.argv[2]).read().splitlines()
assert rows[0] == "t,beams,first_offset_s,last_offset_s" and len(rows) - 1 == scans, len(rows)
print(f"ok   CARMEN consumers: {scans} scans, angles from fov/(n-1), {len(stamps)} stamps in order")
PY
# No EGL vendor: glvnd finds none when pointed at a file that does not exist.
set +e
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$bin" run "$scenario" --out "$work/noegl" \
  --set duration=0.1 >"$work/stdout" 2>"$work/stderr"
code=$?
set -e
[ "$code" -eq 2 ] || { echo "FAIL without EGL: exit $code"; cat "$work/stderr"; exit 1; }
[ "$(wc -l <"$work/stderr")" -eq 1 ] || { echo "FAIL without EGL: not one line"; cat "$work/stderr"; exit 1; }
grep -q "rgbd: no EGL display" "$work/stderr"
[ ! -e "$work/noegl" ] && ! ls "$work" | grep -q partial
echo "5 passed, 0 failed"
