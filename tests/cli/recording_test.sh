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
