#!/usr/bin/env bash
# report.html of a sweep, of a single run and of a CARMEN log's run, loaded from disk in
# headless Chromium: every image decodes (naturalWidth > 0) and a screenshot is saved to
# ARTIFACTS. Exit 77 (skipped) when no Chromium is installed.
set -u
bin=$1
tests=$2
artifacts=$3
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "skipped: no chromium (Debian package chromium; ci/install-deps.sh installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$artifacts"
failures=0
chrome() { timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars \
  --user-data-dir="$work/profile" "$@" 2>>"$work/chromium.log"; }

# Loads a copy with a probe that counts the images and those that decoded, into <body>.
check_page() {  # name, page, expected image count
  local name=$1 page=$2 expected=$3
  sed 's|</body>|<script>window.addEventListener("load",function(){var n=document.images.length,ok=0;for(var i=0;i<n;i++){var m=document.images[i];if(m.complete\&\&m.naturalWidth>0)ok++;}document.body.setAttribute("data-images",n);document.body.setAttribute("data-decoded",ok);});</script></body>|' \
    "$page" >"$work/probe.html"
  local body
  body=$(chrome --virtual-time-budget=10000 --dump-dom "file://$work/probe.html" | grep -o '<body[^>]*>')
  if [ "$body" = "<body data-images=\"$expected\" data-decoded=\"$expected\">" ]; then
    echo "ok   $name: $expected images, all decoded"
  else
    echo "FAIL $name: expected $expected decoded images, got '$body'"; failures=$((failures + 1))
  fi
  chrome --window-size=1200,3000 --screenshot="$artifacts/$name.png" "file://$page" >/dev/null
  if [ "$(stat -c %s "$artifacts/$name.png" 2>/dev/null || echo 0)" -gt 20000 ]; then
    echo "ok   $name: screenshot $artifacts/$name.png"
  else
    echo "FAIL $name: no screenshot"; failures=$((failures + 1)); tail -5 "$work/chromium.log"
  fi
}

"$bin" sweep "$tests/cli/studies/pipelines_2x2.yaml" --out "$work/sweep" --jobs 2 >/dev/null 2>&1 ||
  { echo "FAIL the sweep did not finish"; exit 1; }
plots=$(ls "$work/sweep/plots" | wc -l)
[ "$plots" -eq 4 ] || { echo "FAIL expected 4 plots, got $plots"; failures=$((failures + 1)); }
check_page sweep_report "$work/sweep/report.html" "$plots"

"$bin" run living_room_slam --set duration=20 --set 'expect={}' --out "$work/run" >/dev/null 2>&1 ||
  { echo "FAIL the run did not finish"; exit 1; }
check_page run_report "$work/run/report.html" 3  # trajectory, error over time, overlay

"$bin" dataset "$tests/data/logs/tiny.clf" --relations "$tests/data/logs/tiny_rounded.relations" \
  --pipeline graph --out "$work/dataset" >/dev/null 2>&1 || { echo "FAIL the dataset run did not finish"; exit 1; }
check_page dataset_report "$work/dataset/report.html" 2  # trajectory, map
echo "$failures failed"
[ "$failures" -eq 0 ]
