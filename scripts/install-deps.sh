#!/usr/bin/env bash
# Installs the Debian packages polarscan needs, only when one is missing (needs root on Debian bookworm).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libpcl-dev libeigen3-dev libflann-dev
  libboost-program-options-dev libboost-iostreams-dev zlib1g-dev
  librosbag-storage-dev libsensor-msgs-dev
  libceres-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  python3-venv python3-setuptools python3-wheel
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
