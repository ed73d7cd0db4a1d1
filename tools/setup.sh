#!/usr/bin/env bash
# Installs the Debian 12 packages boomerang needs. Idempotent: installs only what is
# missing, so it is cheap to run before every build. Needs root (or sudo).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config python3
  libbullet-dev            # rigid-body physics (double-precision build: BulletConfig-float64)
  libeigen3-dev            # linear algebra for frames, filters, controllers
  libyaml-cpp-dev          # strict scenario parsing
  libcli11-dev             # the command line
  nlohmann-json3-dev       # summary.json, results, benchmark output
  libopencv-dev            # images, features, calibration, plots
  catch2                   # unit tests (v2, CTest discovery)
  clang-format             # the house style (.clang-format), checked by the source_format test
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri  # headless EGL rendering (Mesa llvmpipe)
  libopenmpi-dev openmpi-bin  # distributed Monte Carlo trials (mpirun); optional at configure time
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all packages present"
fi
