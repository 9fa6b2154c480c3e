#!/usr/bin/env bash
# Installs, builds and runs every test: release build (quick + long labels), then an ASan/UBSan
# build running the quick tests. Warnings are errors in both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release -L "quick|long" -j2
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
ctest --preset sanitize -L quick -j2
