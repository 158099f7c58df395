#!/usr/bin/env bash
# Installs the Debian packages capmesh needs to build and test, if missing.
# Safe to run repeatedly: it only calls apt-get when something is absent.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev
  libtbb-dev libeigen3-dev libcgal-dev libboost-dev nlohmann-json3-dev libspdlog-dev libcli11-dev catch2 gmsh zlib1g-dev
  python3 python3-jsonschema
  python3-meshio python3-gmsh  # the writers' tests read every file back with them
  python3-dev pybind11-dev python3-numpy python3-pytest python3-distributed  # the Python module and its tests
  clang libclang-rt-14-dev  # the "fuzz" preset: libFuzzer
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "capmesh: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "capmesh: run as root (or install: ${missing[*]})" >&2; exit 2
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
