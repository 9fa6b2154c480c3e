#!/usr/bin/env bash
# Paper Fig. 4: Lx q_x against x / Lx for a range of Lx at N / Ly = 10.24, alpha = 0.99 (phi0 = 8.04 / Lx,
# from 0.4 down to 0.001 in full mode), measured and theory (jenkins-richman), stripes of Lx / 20.
#   quick: Lx = 20, 40, 100, 400 with 2e6 collisions;  full: up to Lx = 8040 with 1e7 collisions
# usage: examples/fig4/run.sh [quick|full] [OUTDIR]
set -euo pipefail
mode="${1:-quick}"
here="$(cd "$(dirname "$0")" && pwd)"; root="$(cd "$here/../.." && pwd)"
out="${2:-$root/out}"
case "$mode" in
  quick) lengths="20 40 100 400"; coll=2000000 ;;
  full) lengths="20 40 100 400 1000 2000 8040"; coll=10000000 ;;
  *) echo "usage: $0 [quick|full] [OUTDIR]" >&2; exit 2 ;;
esac
mkdir -p "$out"
cp "$root/examples/fig2.toml" "$out/fig4_base.toml"
{
  printf '[sweep]\nscene = "fig4_base.toml"\nrun = ["simulate", "solve"]\n'
  for L in $lengths; do
    printf '[[points]]\n"system.Lx" = %s.0\n"system.alpha" = 0.99\n"measure.stripe_width" = %s\n"simulation.collisions" = %s\n' \
      "$L" "$(awk "BEGIN { print $L / 20 }")" "$coll"
  done
} >"$out/fig4_$mode.toml"
G="$root/build/release/app/granflux"
"$G" sweep "$out/fig4_$mode.toml" >/dev/null
for d in "$out/fig4_$mode.d"/point_*; do "$G" fit "$d/run.h5" -o "$d/fit.h5" --json >"$d/fit.json" 2>/dev/null; done
/usr/bin/python3 "$here/plot.py" "$out/fig4_$mode.h5" "$out/fig4_$mode.png" "$out/fig4_$mode.d/point_00000"
echo "fig4 ($mode): PNG $out/fig4_$mode.png, HDF5 $out/fig4_$mode.h5"
