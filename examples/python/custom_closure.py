"""A closure defined in Python: the Jenkins-Richman kappa times a factor c fitted to a short simulation.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/custom_closure.py [OUT_DIR] [COLLISIONS]

Simulates the Fig. 2 scene, then chooses c so that the theory's centre temperature matches the measured
bulk (stripes more than two diameters from the walls, weighted by their errors), solves with c kappa_JR,
and draws both theories against the measurement to OUT_DIR/custom_closure.png.
"""
import os
import sys

import numpy as np

import granflux
import jenkins_richman as jr

HERE = os.path.dirname(os.path.abspath(__file__))


def scaled_closure(c):
    return granflux.PythonClosure(name=f"jr-kappa-x{c:.4f}", kappa=lambda n, T, a: c * jr.kappa(n, T, a),
                                  mu=jr.mu, zeta=jr.zeta, pressure=jr.pressure)


def bulk_chi2(run, closure):
    cmp = granflux.compare(run, closure=closure)
    return cmp.fields["T"]["chi2_dof_bulk"], cmp


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    collisions = int(sys.argv[2]) if len(sys.argv) > 2 else 2_000_000
    scene = granflux.Scene.load(os.path.join(HERE, "..", "fig2.toml"))
    run = granflux.simulate(scene, collisions=collisions)
    print(f"simulated {run.summary['collisions']} collisions: T0 = {run.summary['mean_kinetic_energy_per_particle']:.5g}")

    # One parameter, a golden-section search of the bulk chi^2 of T over c in [0.5, 2].
    lo, hi, g = 0.5, 2.0, (np.sqrt(5) - 1) / 2
    a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    fa, fb = bulk_chi2(run, scaled_closure(a))[0], bulk_chi2(run, scaled_closure(b))[0]
    for _ in range(12):
        if fa < fb:
            hi, b, fb = b, a, fa
            a = hi - g * (hi - lo)
            fa = bulk_chi2(run, scaled_closure(a))[0]
        else:
            lo, a, fa = a, b, fb
            b = lo + g * (hi - lo)
            fb = bulk_chi2(run, scaled_closure(b))[0]
    c = 0.5 * (lo + hi)
    best = scaled_closure(c)
    chi_best, cmp_best = bulk_chi2(run, best)
    chi_jr, cmp_jr = bulk_chi2(run, "jenkins-richman")
    print(f"kappa = c kappa_JR with c = {c:.4f}: bulk chi2/dof of T {chi_best:.3g} (jenkins-richman: {chi_jr:.3g})")

    sol = granflux.solve(scene, closure=best)
    print(f"solved with {best.name}: P = {sol.pressure:.6g}, error estimate {sol.error_estimate:.1e}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    T = cmp_jr.fields["T"]
    ax.errorbar(cmp_jr.x, T["measured"], yerr=T["error"], fmt="o", ms=3, color="k", label="simulation")
    ax.plot(cmp_jr.x, T["theory"], "-", label=f"jenkins-richman (bulk $\\chi^2$/dof {chi_jr:.3g})")
    ax.plot(cmp_best.x, cmp_best.fields["T"]["theory"], "--",
            label=f"{c:.3f} $\\kappa_{{JR}}$ (bulk $\\chi^2$/dof {chi_best:.3g})")
    ax.set_xlabel("x / a")
    ax.set_ylabel("T / (m $v_0^2$)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "custom_closure.png")
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
