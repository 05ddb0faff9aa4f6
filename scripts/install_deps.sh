#!/bin/sh
# Installs, from Debian 12's packages, whatever of the build and run dependencies is missing.
set -eu
pkgs="build-essential cmake pkg-config gfortran libeigen3-dev libgsl-dev libsundials-dev
      voro++-dev libgtest-dev libgmock-dev libbenchmark-dev libopenmpi-dev openmpi-bin gnuplot-nox
      python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
      nlohmann-json3-dev libcli11-dev libtomlplusplus-dev clang libclang-rt-14-dev"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi
