#!/usr/bin/env bash
# Installs the Debian 12 packages shadeproof builds and runs with. Idempotent: installs only
# what is missing, and runs apt-get update only when something is. Must run as root.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git
  libeigen3-dev libboost-dev libmpfr-dev libgmp-dev libopenexr-dev libhwy-dev
  nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpng-dev
  python3 python3-jsonschema python3-matplotlib python3-numpy
  povray libosmesa6-dev openimageio-tools
  clang libclang-rt-14-dev   # scripts/fuzz.sh: libFuzzer and the sanitizer runtimes of clang 14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root to install them" >&2
  exit 2
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
