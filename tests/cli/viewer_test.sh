#!/usr/bin/env bash
# slamsim view on a virtual display (Xvfb), driven by a script of timed key events:
# - the robot moves as the keys command (forward, then sideways);
# - screenshots show the robot, the scan, the trajectories and the map panel, and a toggle
#   takes its overlay away (pixels are counted, not only files checked);
# - the saved session replays headless to byte-identical ground truth and estimates;
# - a session nobody drives gives the same outputs as `slamsim run`;
# - bad scripts, a missing display and an existing session file end in exit 2, writing nothing.
set -eu
slamsim=$1
scenarios=$2
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is missing (bash ci/install-deps.sh installs xvfb)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
view() { xvfb-run -a -s "-screen 0 1280x720x24" "$slamsim" view "$@"; }
scenario=$scenarios/living_room_slam.yaml

# 1. A scripted session: 2 s forward, 2 s strafing left, screenshots before and after turning
# the 2D scan (1) and the estimate (4) off.
cat > "$work/drive.txt" <<SCRIPT
0.5 press W
2.5 release W
2.5 press A
4.5 release A
5.0 screenshot $work/all.png
5.0 tap 1
5.0 tap 4
5.0 screenshot $work/toggled.png
5.0 quit
SCRIPT
view "$scenario" --set 'expect={}' --script "$work/drive.txt" --speed max \
  --save-session "$work/session.yaml" --out "$work/live" > "$work/view.log" 2>&1 || { cat "$work/view.log"; fail "scripted session"; }
grep -q "session: 3 drive commands over 5.000 s" "$work/view.log" || fail "session summary"
python3 - "$work/live/gt.tum" <<'PY' || fail "the robot did not move as the keys commanded"
import sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
at = lambda t: min(rows, key=lambda r: abs(r[0] - t))
def moved(t0, t1):
    return at(t1)[1] - at(t0)[1], at(t1)[2] - at(t0)[2]
dx, dy = moved(0.6, 2.5)
assert dx > 0.5 and abs(dy) < 0.05, ("forward", dx, dy)  # 0.4 m/s for 2 s, yaw 0
dx, dy = moved(2.6, 4.5)
assert dy > 0.5 and abs(dx) < 0.05, ("strafe left", dx, dy)
print(f"forward then left: ok")
PY
python3 "$here/png_regions.py" "$work/all.png" > "$work/all.txt"
python3 "$here/png_regions.py" "$work/toggled.png" > "$work/toggled.txt"
grep -q "^size 1280 720$" "$work/all.txt" || fail "screenshot size: $(head -1 "$work/all.txt")"
at_least() {  # FILE REGION COLOUR MIN
  local n
  n=$(awk -v r="$2" -v c="$3" '$1 == r && $2 == c {print $3}' "$1")
  [ "$n" -ge "$4" ] || fail "$(basename "$1"): $2 $3 has $n pixels, expected >= $4"
}
at_most() {
  local n
  n=$(awk -v r="$2" -v c="$3" '$1 == r && $2 == c {print $3}' "$1")
  [ "$n" -le "$4" ] || fail "$(basename "$1"): $2 $3 has $n pixels, expected <= $4"
}
at_least "$work/all.txt" all lidar_hit 2000      # the scan's hit points
at_least "$work/all.txt" centre robot 300        # the followed robot, mid-frame
at_least "$work/all.txt" panel map_free 3000     # the map panel: free space ...
at_least "$work/all.txt" panel map_occupied 200  # ... and walls
at_least "$work/all.txt" all estimate 20
at_most "$work/toggled.txt" all lidar_hit 50     # 1 took the scan away
at_least "$work/toggled.txt" centre truth 200    # 4 uncovered the ground truth under it

# 2. The saved session, headless: the same bytes.
"$slamsim" run "$work/session.yaml" --out "$work/replay" > "$work/replay.log" 2>&1 ||
  { cat "$work/replay.log"; fail "replaying the session"; }
for f in gt.tum estimate.tum estimate_online.tum map.pgm; do
  cmp "$work/live/$f" "$work/replay/$f" || fail "replay differs in $f"
done

# 3. Watching changes nothing: a session nobody drives equals slamsim run.
echo "999 quit   # at the run's end" > "$work/watch.txt"
view "$scenario" --set duration=6 --set 'expect={}' --script "$work/watch.txt" --speed max \
  --out "$work/watched" \
  > "$work/watch.log" 2>&1 || { cat "$work/watch.log"; fail "watching"; }
"$slamsim" run "$scenario" --set duration=6 --set 'expect={}' --out "$work/headless" \
  > /dev/null 2>&1 || fail "headless run"
for f in gt.tum estimate.tum estimate_online.tum map.pgm; do
  cmp "$work/watched/$f" "$work/headless/$f" || fail "the viewer changed $f"
done
strip_timing() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j.pop("timing"); print(json.dumps(j))' "$1"; }
[ "$(strip_timing "$work/watched/metrics.json")" = "$(strip_timing "$work/headless/metrics.json")" ] ||
  fail "the viewer changed metrics.json"

# A script that runs out before the run does not leave the session hanging: it ends with the run.
echo "0.5 tap 3" > "$work/noquit.txt"
timeout 300 xvfb-run -a -s "-screen 0 1280x720x24" "$slamsim" view "$scenario" \
  --set duration=2 --set 'expect={}' --script "$work/noquit.txt" --speed max \
  > "$work/noquit.log" 2>&1 || { cat "$work/noquit.log"; fail "a script without quit"; }

# Reset with the RGB-D camera rendering through EGL beside the window: the old camera's context
# goes, a new one comes, and the window keeps drawing.
cat > "$work/reset.txt" <<SCRIPT
0.5 tap BACKSPACE
0.5 screenshot $work/reset.png
0.5 quit
SCRIPT
view "$scenarios/all_sensors.yaml" --set duration=3 --set 'expect={}' --script "$work/reset.txt" \
  --speed max > "$work/reset.log" 2>&1 || { cat "$work/reset.log"; fail "reset with RGB-D"; }
python3 "$here/png_regions.py" "$work/reset.png" > "$work/reset.txt.out"
at_least "$work/reset.txt.out" centre robot 300

# 4. Bad input: one message, exit 2, nothing written.
bad() {  # EXPECTED_MESSAGE ARGS...
  local want=$1 code=0
  shift
  "$@" > "$work/bad.log" 2>&1 || code=$?
  [ "$code" = 2 ] || { cat "$work/bad.log"; fail "exit $code, not 2, for: $*"; }
  grep -q -- "$want" "$work/bad.log" || { cat "$work/bad.log"; fail "no '$want' for: $*"; }
}
printf '1 press W\n2 jump\n' > "$work/bad_script.txt"
bad "bad_script.txt:2: unknown action 'jump'" \
  view "$scenario" --script "$work/bad_script.txt" --out "$work/never1"
[ ! -e "$work/never1" ] || fail "a bad script left outputs"
bad "cannot open a window" env -u DISPLAY -u WAYLAND_DISPLAY "$slamsim" view "$scenario" \
  --out "$work/never2"
[ ! -e "$work/never2" ] || fail "a missing display left outputs"
bad "exists (--force replaces it)" \
  view "$scenario" --script "$work/watch.txt" --save-session "$work/session.yaml"
bad "--speed: 'fast'" view "$scenario" --speed fast
printf '1 screenshot %s/nowhere/shot.png\n' "$work" > "$work/bad_shot.txt"
bad "bad_shot.txt:1: no directory $work/nowhere" view "$scenario" --script "$work/bad_shot.txt" \
  --out "$work/never3"
[ ! -e "$work/never3" ] || fail "a bad screenshot path left outputs"
bad "is a directory" view "$scenario" --save-session "$work"
bad "--screenshot-dir: no directory" view "$scenario" --screenshot-dir "$work/nowhere"
echo "viewer: scripted drive, screenshots, replay, watch-only and bad input: ok"
