#!/usr/bin/env bash
# Installs, by Debian package name, everything cdprbound needs to build, test and benchmark.
# Idempotent: packages already present are left alone. Must run as root on Debian 12.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libceres-dev
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev libmpfr-dev libboost-dev
  clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib
  libtinyxml2-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
