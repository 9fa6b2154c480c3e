#!/usr/bin/env bash
# Installs the Debian 12 packages granflux needs (idempotent; run as root).
set -euo pipefail
pkgs=(g++ cmake ninja-build pkg-config libsundials-dev libeigen3-dev libgsl-dev libhdf5-dev
      libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
      libopenmpi-dev openmpi-bin python3 python3-h5py python3-matplotlib python3-numpy
      python3-pil ffmpeg clang clang-format libclang-rt-14-dev pybind11-dev python3-pytest)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "install-deps: all packages present" >&2
