#!/usr/bin/env bash
# Installs every Debian 12 package slamsim needs to build and test. Idempotent: packages
# already present are skipped, and the script prints what it installs.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format python3 curl bzip2
  clang libclang-rt-14-dev   # libFuzzer and the sanitizer runtimes (fuzz/, tests/cli/fuzz_short_test.sh)
  libmujoco-dev          # physics (2.2.2 in bookworm)
  libqhull-dev           # its CMake target names /usr/include/libqhull_r
  libeigen3-dev          # linear algebra, SE(2)/SE(3)
  libyaml-cpp-dev        # scenario files
  libcli11-dev           # command line
  nlohmann-json3-dev     # run.json / metrics.json
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  libpng-dev             # map.png / overlay.png
  libopencv-core-dev libopencv-imgproc-dev   # overlay.png's legend (text and swatches)
  libbz2-dev             # CARMEN .clf.bz2 logs
  libnanoflann-dev       # k-d trees for scan matching
  libceres-dev           # pose-graph optimisation (Ceres 2.1)
  libembree-dev          # ray casting for the lidars, the total station and depth images
  libpcl-dev             # 3D lidar preprocessing: voxel grid, statistical outlier removal
  libboost-dev           # Boost.Math: chi-square and normal quantiles for KLD-sampling
  libegl-dev libgl-dev libopengl-dev   # headless OpenGL through EGL for the RGB-D camera
  libglfw3-dev           # slamsim view: the window, keyboard, mouse and gamepad
  xvfb xauth             # tests run slamsim view on a virtual display (xvfb-run)
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0   # Mesa's surfaceless EGL and llvmpipe
  chromium               # tests load report.html in a real browser (headless)
  slurm-wlm munge        # tests run a sweep as a job array on a single-node Slurm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
