#!/usr/bin/env bash
# Installs the Debian packages that building, testing and the demo need.
# With --fuzz also clang and its libFuzzer runtime (for `make fuzz`); with
# --bench also matplotlib and GNU time (`make bench`).
# Idempotent: packages already present are skipped, and apt is not touched
# at all when nothing is missing. Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  g++ cmake ninja-build make pkg-config git
  # numerics, config, command line
  libeigen3-dev libyaml-cpp-dev libcli11-dev
  # MRPT: rawlogs, poses, maps (ICP baseline), 3-D scenes; apps + sample datasets
  libmrpt-obs-dev libmrpt-maps-dev libmrpt-slam-dev libmrpt-poses-dev
  libmrpt-opengl-dev libmrpt-serialization-dev libmrpt-io-dev
  libmrpt-system-dev libmrpt-config-dev libmrpt-math-dev
  mrpt-apps mrpt-common
  # transport: LCM library, lcm-gen, lcm-logplayer
  liblcm-dev liblcm-bin
  # JSON output, gzip rawlogs
  nlohmann-json3-dev zlib1g-dev
  # pictures, 3-D occupancy
  libopencv-dev liboctomap-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # tools the tests call
  gzip
  # the HTML report opened in a real browser by its test (headless)
  chromium
  # batches on a Dask cluster (scripts/dask_batch.py)
  python3-distributed
)
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang libclang-rt-14-dev)
fi
if [ "${1:-}" = "--bench" ]; then
  PACKAGES+=(python3-matplotlib time)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
