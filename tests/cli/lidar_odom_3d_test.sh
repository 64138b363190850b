#!/usr/bin/env bash
# lidar_odom_3d from the command line: a 3D estimate.tum (TUM, z and the full attitude), a
# map.pcd that PCL-style readers take (binary, fields x y z, as many points as metrics.json
# scores), the 3D expectations of `expect:`, and byte-identical outputs on a repeat.
set -eu
bin=$1
scenarios=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(run "$scenarios/building_parking.yaml" --set slam.pipeline=lidar_odom_3d --set duration=15
      --set expect.route_complete=false --set expect.route_end_error_max=1000
      --set sensors.total_station.enabled=false
      --set expect.ate_3d_rmse_max=0.08 --set expect.error_rate_max=0.02
      --set expect.map_cloud_mean_max=0.1)
"$bin" "${args[@]}" --out "$work/a" >"$work/a.log"
"$bin" "${args[@]}" --out "$work/b" >/dev/null
for f in estimate.tum estimate_online.tum map.pcd gt.tum run.json; do
  cmp "$work/a/$f" "$work/b/$f"
done
grep -q "expect ate_3d_rmse_max .* ok" "$work/a.log"
grep -q "expect error_rate_max .* ok" "$work/a.log"
grep -q "expect map_cloud_mean_max .* ok" "$work/a.log"
grep -q "map.pcd" "$work/a.log"
test ! -e "$work/a/map.pgm"  # a 3D map only
python3 - "$work/a" <<'PY'
import json, struct, sys
out = sys.argv[1]
m = json.load(open(f"{out}/metrics.json"))
data = open(f"{out}/map.pcd", "rb").read()
head, body = data.split(b"DATA binary\n", 1)
header = dict(l.split(" ", 1) for l in head.decode().splitlines() if not l.startswith("#"))
assert header["FIELDS"] == "x y z" and header["TYPE"] == "F F F", header
n = int(header["POINTS"])
assert n == m["slam"]["map_cloud"]["points"] and len(body) == 12 * n, (n, len(body))
zs = [struct.unpack_from("<f", body, 12 * i + 8)[0] for i in range(0, n, 97)]
assert min(zs) < 0.1 and max(zs) > 2.0, (min(zs), max(zs))  # the floor and the deck above
est = [list(map(float, l.split())) for l in open(f"{out}/estimate.tum") if l[0] != "#"]
assert len(est) == m["sensors"]["lidar3d_scans"] == m["slam"]["3d"]["poses"], len(est)
assert all(len(r) == 8 and abs(sum(q * q for q in r[4:]) - 1) < 1e-6 for r in est)
assert 0.03 < est[-1][3] < 0.1, est[-1]  # the base's height, not a planar z = 0
print(f"{len(est)} poses, {n} map points, "
      f"3D ATE {m['slam']['3d']['ate_rmse_m']:.4f} m, "
      f"map to surfaces {m['slam']['map_cloud']['mean_distance_m']:.3f} m")
PY
# The reference cloud on its own: `slamsim truthcloud WORLD`, and a bad world name.
"$bin" truthcloud living_room --spacing 0.1 --out "$work/truth.pcd" >/dev/null
python3 - "$work/truth.pcd" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
head, body = data.split(b"DATA binary\n", 1)
n = int([l for l in head.decode().splitlines() if l.startswith("POINTS ")][0].split()[1])
assert 20000 < n < 100000 and len(body) == 12 * n, n
PY
set +e
"$bin" truthcloud no_such_world --out "$work/none.pcd" 2>"$work/err"
rc=$?
set -e
test "$rc" -eq 2 && grep -q "unknown world 'no_such_world'" "$work/err" && test ! -e "$work/none.pcd"
echo "lidar_odom_3d: ok"
