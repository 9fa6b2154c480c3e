#!/usr/bin/env bash
# What accuracy costs in time, both halves side by side (docs/accuracy_cost.png and a table on stdout):
#  continuum: error against solver time per method and tolerance (bench_solver_accuracy);
#  simulation: the error bars of q_x (outer quarters) and of the fitted kappa against collisions and CPU
#  seconds on the Fig. 2 scene (they should fall as 1/sqrt(time)), and the stripe width dx: the bias of
#  the flux over one fixed region (|x| in [6, 10], the outermost stripe at dx = 4; bench_stripe_width)
#  against the finest stripes, next to its noise;
#  verdicts: the kappa resolution of compare (exact-flux and measured families) and of the local flux
#  test against the simulation's CPU time at alpha = 0.99 and 0.9, and the CPU time to +-1 %.
# usage: bench/accuracy_cost.sh [quick|full] [OUTDIR]   (needs the release build)
set -euo pipefail
mode="${1:-quick}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/out/accuracy}"
G="$root/build/release/app/granflux"
mkdir -p "$out"
case "$mode" in
  quick) lengths="1000000 2000000 4000000 8000000 16000000"; verdicts="1000000 2000000 4000000 8000000" ;;
  full) lengths="1000000 2000000 4000000 8000000 16000000 32000000 64000000 128000000"
        verdicts="1000000 4000000 16000000 64000000 100000000" ;;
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
for dx in 0.5 1 2 4; do
  "$G" simulate "$root/examples/fig2.toml" -o "$out/dx_$dx.h5" --set simulation.collisions=8000000 --set measure.stripe_width=$dx >/dev/null 2>&1
done
"$root/build/release/bench/bench_stripe_width" "$out"/dx_0.5.h5 "$out"/dx_1.h5 "$out"/dx_2.h5 "$out"/dx_4.h5 >"$out/stripes.txt"
echo "alpha collisions cpu_seconds kres_exact kres_measured local_ratio_error" >"$out/verdicts.txt"
for alpha in 0.99 0.9; do
  for c in $verdicts; do
    r="$out/verdict_${alpha}_$c"
    "$G" simulate "$root/examples/fig2.toml" -o "$r.h5" --set simulation.collisions=$c --set system.alpha=$alpha --json 2>/dev/null >"$r.json"
    "$G" compare "$r.h5" --local -o "$r.exact.h5" --json 2>/dev/null >"$r.exact.json"
    "$G" compare "$r.h5" --set 'boundary.family="measured"' -o "$r.measured.h5" --json 2>/dev/null >"$r.measured.json"
    /usr/bin/python3 - "$r" "$alpha" >>"$out/verdicts.txt" <<'PY'
import json, sys
r, alpha = sys.argv[1], sys.argv[2]
run = json.load(open(r + ".json")); e = json.load(open(r + ".exact.json"))[0]; m = json.load(open(r + ".measured.json"))[0]
print(alpha, run["collisions"], run["cpu_seconds"], e["kappa_resolution"], m["kappa_resolution"],
      e["local"]["whole"]["ratio_error"])
PY
  done
done
/usr/bin/python3 "$root/scripts/plots/plot_accuracy_cost.py" "$out" "$root/docs/accuracy_cost.png"
cat "$out/simulation.txt" "$out/stripes.txt" "$out/verdicts.txt"
# CPU time to a +-1 % kappa resolution: interpolated (log-log) between the runs that bracket it,
# else extrapolated from the longest run as 1/sqrt(t).
/usr/bin/python3 - "$out/verdicts.txt" <<'PY'
import sys
import numpy as np
v = np.loadtxt(sys.argv[1], skiprows=1, ndmin=2)
for alpha in sorted(set(v[:, 0]), reverse=True):
    w = v[v[:, 0] == alpha]
    w = w[np.argsort(w[:, 2])]
    for col, name in ((3, "compare exact-flux"), (4, "compare measured"), (5, "local test (2.58 x ratio error)")):
        t, res = w[:, 2], w[:, col] * (2.576 if col == 5 else 1.0)
        below = np.nonzero(res <= 0.01)[0]
        if len(below) and below[0] > 0:
            i = below[0]
            f = np.log(0.01 / res[i - 1]) / np.log(res[i] / res[i - 1])
            how = f"{np.exp(np.log(t[i - 1]) + f * np.log(t[i] / t[i - 1])):.3g} s (interpolated)"
        elif len(below):
            how = f"below {t[0]:.3g} s (the shortest run already resolves 1 %)"
        else:
            how = f"{t[-1] * (res[-1] / 0.01) ** 2:.3g} s (extrapolated as 1/sqrt(t))"
        print(f"alpha = {alpha:g}: {name}: {res[-1]:.3g} at {t[-1]:.3g} s; +-1 % at {how}")
PY
