#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing, builds, then
#   scripts/setup.sh demo   opens the viewer on the knob task (a headless run without a display)
#   scripts/setup.sh test   runs the whole test suite (ctest), viewer test under Xvfb included
#   scripts/setup.sh build  only installs and builds
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-demo}"
case "$mode" in demo|test|build) ;; *) echo "usage: scripts/setup.sh [demo|test|build]" >&2; exit 2 ;; esac

packages=(cmake make g++ pkg-config libode-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
          libgtest-dev libbenchmark-dev libglfw3-dev libimgui-dev libstb-dev libepoxy-dev
          xvfb xauth libgl1-mesa-dri ffmpeg libtinyxml2-dev python3-matplotlib
          libopenmpi-dev openmpi-bin libnanoflann-dev zlib1g-dev)
scripts/install_packages.sh "${packages[@]}"

build_dir="${FINGERGAIT_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$(nproc)"

case "$mode" in
  demo)
    if [ -n "${DISPLAY:-}" ]; then
      exec "$build_dir/app/fingergait" view --task knob
    else
      echo "no DISPLAY: running the headless demo instead of the viewer"
      exec "$build_dir/app/fingergait" run --task knob --pose power --seconds 5
    fi
    ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 600
    ;;
esac
