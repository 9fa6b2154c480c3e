"""The learnt-closure study's tables from the files examples/learn/run.sh wrote (usage: summarise.py DIR).

Prints what was learnt, the held-out ranking (raw chi2/dof from each run's jackknife covariance,
the calibrated chi2/dof with its dof and p-value, and the kappa resolution: the smallest change of
kappa the runs could have seen), and T0 and the wall pressure with exact-flux walls.
"""
import glob
import json
import os
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def label(closure):
    if not closure.startswith("learnt:"):
        return closure
    return "learnt, mu learnt" if closure.endswith("learnt_mu.h5") else "learnt"


def main(w):
    learnt = load(os.path.join(w, "learnt.json"))
    print(f"learnt from {learnt['runs']} runs in {learnt['seconds']:.1f} s; base {learnt['base']}; "
          f"phi in [{learnt['phi_lo']:.3f}, {learnt['phi_hi']:.3f}], alpha in "
          f"[{learnt['alpha_lo']}, {learnt['alpha_hi']}]; not learnt from: {learnt['skipped']}")
    for fn in ("pstar", "zeta", "transport"):
        r = learnt[fn]
        print(f"  {fn:9s} degree ({r['degree_phi']}, {r['degree_alpha']}), {r['points']} stripes, "
              f"fit chi2/dof {r['chi2_dof']:.2f}, held-out chi2 per stripe {r['cv_chi2_point']:.2f}")
    print(f"  mu: {learnt['mu_from']}")
    mu = load(os.path.join(w, "learnt_mu.json"))["transport"]
    print(f"  with --mu learnt: transport degree ({mu['degree_phi']}, {mu['degree_alpha']}), "
          f"fit chi2/dof {mu['chi2_dof']:.2f}, held-out chi2 per stripe {mu['cv_chi2_point']:.2f}")
    print()
    for tag, title in (("a09", "alpha = 0.9, Lx = 20, 30, 14 and N = 128 (4 runs)"),
                       ("a085", "alpha = 0.85, Lx = 20 (1 run)")):
        print(f"held out: {title}")
        print(f"  {'closure':24s} {'walls':10s} {'raw chi2/dof':>12s} {'chi2/dof':>9s} {'dof':>5s} "
              f"{'p':>9s} {'kappa res.':>10s}  EOS amplitude")
        for b in ("measured", "exact-flux"):
            for c in load(os.path.join(w, f"held_out_{tag}_{b}.json")):
                name = label(c["closure"])
                if c["error"]:
                    print(f"  {name:24s} {b:10s} failed: {c['error']}")
                    continue
                e = c["eos"]
                print(f"  {name:24s} {b:10s} {c['chi2_raw_dof']:12.1f} {c['chi2_dof_bulk']:9.2f} "
                      f"{c['dof']:5d} {c['p_value']:9.1e} {c['kappa_resolution']:10.4f}  "
                      f"{e['amplitude']:.4f} +- {e['amplitude_error']:.4f}")
        print()
    print("exact-flux walls: theory against measurement, (theory - measured)/measured")
    print(f"  {'run':12s} {'closure':18s} {'T0':>8s} {'P':>8s}")
    for d in sorted(glob.glob(os.path.join(w, "held_out.d", "point_*"))):
        for c in load(os.path.join(d, "compare.json")):
            name = label(c["closure"])
            t0 = c["T0_theory"] / c["T0_measured"] - 1
            p = c["P_theory"] / c["P_measured"] - 1
            print(f"  {os.path.basename(d):12s} {name:18s} {100 * t0:+7.2f}% {100 * p:+7.2f}%")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: summarise.py DIR (the directory examples/learn/run.sh wrote)")
    main(sys.argv[1])
