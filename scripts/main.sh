#!/usr/bin/env bash
# The main job: install, build, solve the paper's Fig. 2 scene, write HDF5 and a PNG of T, n, q.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
./build/release/app/granflux solve examples/fig2.toml -o out/fig2_theory.h5
/usr/bin/python3 scripts/plot_profile.py out/fig2_theory.h5 out/fig2_theory.png
echo "main: wrote out/fig2_theory.h5 and out/fig2_theory.png"
