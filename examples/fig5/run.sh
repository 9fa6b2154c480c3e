#!/usr/bin/env bash
# Paper Fig. 5: kappa and mu / eps against alpha (Lx = 20, N / Ly = 10.24, v_drive = eps) from fits of
# the measured q_x, dT/dx, dn/dx over the whole box, the inner and the outer half (`granflux fit` on
# each point), with kappa0 of jenkins-richman and garzo-dufty at phi0 and the measured T0.
#   quick: 4 alphas x 4e6 collisions;  full: 9 alphas x 1e8 collisions
# usage: examples/fig5/run.sh [quick|full] [OUTDIR]
source "$(dirname "$0")/../figure_common.sh"
if [ "$mode" = quick ]; then alphas="[0.8, 0.9, 0.95, 0.99]"; coll=4000000
else alphas="[0.6, 0.7, 0.8, 0.9, 0.93, 0.96, 0.98, 0.99, 0.995]"; coll=100000000; fi
cp "$root/examples/fig2.toml" "$out/fig5_base.toml"
cat >"$out/fig5_$mode.toml" <<SWEEP
[sweep]
scene = "fig5_base.toml"
run = ["simulate"]
[grid]
"system.alpha" = $alphas
"simulation.collisions" = [$coll]
SWEEP
"$G" sweep "$out/fig5_$mode.toml" >/dev/null
fit_points "$out/fig5_$mode.d"
/usr/bin/python3 "$root/scripts/plots/plot_fig5.py" "$out/fig5_$mode.d" "$out/fig5_$mode.png"
echo "fig5 ($mode): PNG $out/fig5_$mode.png, fits in $out/fig5_$mode.d/point_*/fit.{json,h5}"
