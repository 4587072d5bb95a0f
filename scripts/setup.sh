#!/usr/bin/env bash
# Installs the Debian 12 packages photomodel needs to build, test and report. Idempotent: packages
# already present are skipped, and apt-get update runs only when something is missing.
# Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3
  libopencv-dev libeigen3-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools   # the tools are needed: OIIO's CMake config references them
  libhwy-dev                             # run-time SIMD dispatch of the fitness hot loop
  libpagmo-dev                           # CMA-ES, DE, PSO, SGA peers of the paper's GA
  libboost-math-dev                      # reports' statistics: distributions, quantiles (docs/statistics.md)
  libnlopt-cxx-dev                       # BOBYQA / Nelder-Mead local refinement (kind "accurate")
  libcli11-dev                           # the command line: positionals in usage, validators, --help per command
  zlib1g-dev                             # crc32 for the PNG chunk check before decoding (datasets/png_structure.h)
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox                            # report figures
  gstreamer1.0-plugins-base              # videotestsrc/appsink for the live-capture tests (hw/)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then exec sudo "$0" "$@"; fi
  echo "setup: run as root to install: ${missing[*]}" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
