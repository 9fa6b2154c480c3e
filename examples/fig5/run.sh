#!/usr/bin/env bash
# Paper Fig. 5: kappa and mu / eps against alpha (Lx = 20, N / Ly = 10.24, v_drive = eps) from fits of
# the measured q_x, dT/dx, dn/dx over the whole box, the inner and the outer half (`granflux fit` on
# each point), with kappa0 of jenkins-richman and garzo-dufty at phi0 and the measured T0.
#   quick: 4 alphas x 4e6 collisions;  full: 9 alphas x 1e8 collisions
# usage: examples/fig5/run.sh [quick|full] [OUTDIR]
set -euo pipefail
mode="${1:-quick}"
here="$(cd "$(dirname "$0")" && pwd)"; root="$(cd "$here/../.." && pwd)"
out="${2:-$root/out}"
case "$mode" in
  quick) alphas="[0.8, 0.9, 0.95, 0.99]"; coll=4000000 ;;
  full) alphas="[0.6, 0.7, 0.8, 0.9, 0.93, 0.96, 0.98, 0.99, 0.995]"; coll=100000000 ;;
  *) echo "usage: $0 [quick|full] [OUTDIR]" >&2; exit 2 ;;
esac
mkdir -p "$out"
cp "$root/examples/fig2.toml" "$out/fig5_base.toml"
cat >"$out/fig5_$mode.toml" <<SWEEP
[sweep]
scene = "fig5_base.toml"
run = ["simulate"]
[grid]
"system.alpha" = $alphas
"simulation.collisions" = [$coll]
SWEEP
G="$root/build/release/app/granflux"
"$G" sweep "$out/fig5_$mode.toml" >/dev/null
for d in "$out/fig5_$mode.d"/point_*; do "$G" fit "$d/run.h5" -o "$d/fit.h5" --json >"$d/fit.json" 2>/dev/null; done
/usr/bin/python3 "$here/plot.py" "$out/fig5_$mode.d" "$out/fig5_$mode.png"
echo "fig5 ($mode): PNG $out/fig5_$mode.png, fits in $out/fig5_$mode.d/point_*/fit.{json,h5}"
