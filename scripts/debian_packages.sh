#!/bin/sh
# Builds libgrainpack's Debian packages (debian/: libgrainpack0, libgrainpack-dev, grainpack-tools,
# python3-grainpack) with dpkg-buildpackage -us -uc -b from a copy of the tracked tree, checks
# them with lintian (no errors), installs them, and builds and runs the C, C++ and Fortran
# consumers (tests/consumer/project) against the installed packages: through CMake's
# find_package and through pkg-config; then the tools and the Python module from the packages.
# As root on Debian 12 (installs the build dependencies).
#   scripts/debian_packages.sh [OUT_DIR] [--keep]   (default build-deb/; the .deb files are left there)
# The packages are removed again at the end (an installed libgrainpack would stand in for a build
# tree's library that a test removes on purpose), unless --keep.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
keep=no
case "${1:-}" in --keep) keep=yes; shift ;; esac
case "${2:-}" in --keep) keep=yes ;; esac
out=$(readlink -f "${1:-$src/build-deb}")
export DEBIAN_FRONTEND=noninteractive
apt-get install -y --no-install-recommends dpkg-dev debhelper dh-python lintian fakeroot \
  cmake gfortran pkgconf libeigen3-dev libsundials-dev libgsl-dev voro++-dev libopenmpi-dev \
  nlohmann-json3-dev libcli11-dev libtomlplusplus-dev python3-dev python3-pybind11 >/dev/null
rm -rf "$out"
mkdir -p "$out/src"
# The tracked files as they are in the working tree (no build folders, no run outputs).
(cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$out/src")
cd "$out/src"
dpkg-buildpackage -us -uc -b -j"$(nproc)" > "$out/build.log" 2>&1 || { tail -40 "$out/build.log"; echo "debian_packages.sh: dpkg-buildpackage failed (log: $out/build.log)" >&2; exit 1; }
cd "$out"
ls -1 ./*.deb
lintian --fail-on error --tag-display-limit 0 ./*.changes > lintian.txt 2>&1 || { cat lintian.txt; echo "debian_packages.sh: lintian found errors" >&2; exit 1; }
echo "lintian: $(grep -c '^E:' lintian.txt || true) errors, $(grep -c '^W:' lintian.txt || true) warnings (lintian.txt)"
# --reinstall: a rebuilt package of the same version replaces the installed one.
apt-get install -y --reinstall --no-install-recommends ./*.deb >/dev/null
# The consumers, against the installed packages only (/usr).
rm -rf consumer && mkdir consumer
cmake -S "$src/tests/consumer/project" -B consumer -DWITH_FORTRAN=ON >/dev/null
cmake --build consumer >/dev/null
./consumer/c_consumer
./consumer/cpp_consumer
./consumer/f_consumer
cc -std=c99 "$src/tests/consumer/project/consumer.c" $(pkg-config --cflags --libs grainpack) -lm -o consumer/pc_consumer
./consumer/pc_consumer
gfortran "$src/tests/consumer/project/consumer.f90" $(pkg-config --cflags --libs grainpack-fortran) -o consumer/pc_f_consumer
./consumer/pc_f_consumer
grainpack version
mushy1d --help >/dev/null
gp_dem --help >/dev/null
gp_sweep --help >/dev/null
/usr/bin/python3 -c "import grainpack; t = grainpack.Table.builtin(); print('python3-grainpack:', t.family, t.packing_fraction(0.7, 10.0))"
if [ $keep = no ]; then
  apt-get remove -y $(for d in ./*.deb; do dpkg-deb -f "$d" Package; done) >/dev/null
fi
echo "debian_packages.sh: packages built, lint-clean of errors, installed, and the consumers ran against them"
