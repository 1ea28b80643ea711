#!/usr/bin/env bash
# Installs the Debian 12 packages inpipe builds and tests with, if any is missing.
# Only Debian packages are fetched (the build itself fetches three.js with npm, src/view). Uses sudo when not run as root.
set -euo pipefail
packages=(cmake g++ make pkg-config libbullet-dev libeigen3-dev libyaml-cpp-dev
          nlohmann-json3-dev libgtest-dev liboctomap-dev libfcl-dev gnuplot-nox chromium libpng-dev
          libmujoco-dev liburdfdom-tools pybind11-dev python3-dev python3-numpy python3-pytest
          libnlopt-dev)
# libmujoco-dev and liburdfdom-tools: the export tests (MuJoCo loads the MJCF, check_urdf the URDF)
# and the cross-engine check; pybind11-dev, python3-dev, python3-numpy, python3-pytest: the Python
# bindings (python/) and their tests. Each is optional at build time: without it those parts skip.
# libnlopt-dev: the design study's derivative-free search (src/design), required.
# The viewer's build fetches three.js with npm: Debian's npm only when no npm is on the machine
# (a Node.js from elsewhere brings its own, which Debian's package would conflict with).
command -v npm >/dev/null 2>&1 || packages+=(npm)
# --sanitizers: also what .ci/run's sanitizer and fuzzing steps build with (clang and libFuzzer).
if [ "${1:-}" = "--sanitizers" ]; then
  packages+=(clang-14 libclang-rt-14-dev)
elif [ $# -gt 0 ]; then
  echo "usage: install-deps.sh [--sanitizers]" >&2
  exit 1
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
