#!/usr/bin/env bash
# What accuracy costs in time, both halves side by side (docs/accuracy_cost.png and a table on stdout):
#  continuum: error against solver time per method and tolerance (bench_solver_accuracy);
#  simulation: the error bars of q_x (outer quarters) and of the fitted kappa against collisions and CPU
#  seconds on the Fig. 2 scene (they should fall as 1/sqrt(time)), and the stripe width dx: the bias of
#  q_outer against the finest stripes next to its noise.
# usage: bench/accuracy_cost.sh [quick|full] [OUTDIR]   (needs the release build)
set -euo pipefail
mode="${1:-quick}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/out/accuracy}"
G="$root/build/release/app/granflux"
mkdir -p "$out"
case "$mode" in
  quick) lengths="1000000 2000000 4000000 8000000 16000000" ;;
  full) lengths="1000000 2000000 4000000 8000000 16000000 32000000 64000000 128000000" ;;
  *) echo "usage: $0 [quick|full] [OUTDIR]" >&2; exit 2 ;;
esac
"$root/build/release/bench/bench_solver_accuracy" "$out/solver.csv" >/dev/null
echo "collisions cpu_seconds q_outer q_outer_error kappa kappa_error" >"$out/simulation.txt"
for c in $lengths; do
  "$G" simulate "$root/examples/fig2.toml" -o "$out/run_$c.h5" --set simulation.collisions=$c --json 2>/dev/null >"$out/run_$c.json"
  "$G" fit "$out/run_$c.h5" -o "$out/fit_$c.h5" --json 2>/dev/null >"$out/fit_$c.json"
  /usr/bin/python3 - "$out" "$c" >>"$out/simulation.txt" <<'PY'
import json, sys
out, c = sys.argv[1], sys.argv[2]
r = json.load(open(f"{out}/run_{c}.json")); f = json.load(open(f"{out}/fit_{c}.json"))["fits"]["whole"]
import h5py
g = h5py.File(f"{out}/run_{c}.h5")["/observables/global/q_outer"]
print(r["collisions"], r["cpu_seconds"], g["value"][0], g["error"][0], f["kappa"], f["kappa_error_jackknife"])
PY
done
echo "dx q_outer q_outer_error" >"$out/stripes.txt"
for dx in 0.5 1 2 4; do
  "$G" simulate "$root/examples/fig2.toml" -o "$out/dx_$dx.h5" --set simulation.collisions=8000000 --set measure.stripe_width=$dx >/dev/null 2>&1
  /usr/bin/python3 -c "import h5py; g=h5py.File('$out/dx_$dx.h5')['/observables/global/q_outer']; print($dx, g['value'][0], g['error'][0])" >>"$out/stripes.txt"
done
/usr/bin/python3 "$root/scripts/plots/plot_accuracy_cost.py" "$out" "$root/docs/accuracy_cost.png"
cat "$out/simulation.txt" "$out/stripes.txt"
