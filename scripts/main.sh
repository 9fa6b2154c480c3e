#!/usr/bin/env bash
# The main job: install, build, and run the paper's Fig. 2 pipeline in quick mode (simulate, solve,
# compare, fit, plot); prints where its PNG and HDF5 files are.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target granflux
bash examples/fig2/run.sh quick out
echo "main: done in $(( $(date +%s) - start )) s"
