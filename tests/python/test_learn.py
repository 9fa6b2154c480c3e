# granflux.learn: the same closure file and summary as `granflux learn` from the same runs; the
# learnt closure usable by name in solve and compare; bad options as InputError naming the option.
import json

import h5py
import numpy as np
import pytest

import granflux
from conftest import cli


@pytest.fixture(scope="module")
def runs(tmp_path_factory, fig2_path):
    d = tmp_path_factory.mktemp("learn")
    paths = []
    for i, a in enumerate((0.8, 0.9, 0.95, 0.85)):
        p = str(d / f"a{a}.h5")
        rc, _, err = cli("simulate", fig2_path, "-o", p, "--set", f"system.alpha={a}", "--set",
                         "simulation.collisions=400000", "--set", "measure.warmup=1000", "--set",
                         f"simulation.seed={i + 1}")
        assert rc == 0, err
        paths.append(p)
    return d, paths


def test_learn_equals_the_command_line(runs):
    d, paths = runs
    learnt = granflux.learn([granflux.load_run(p) for p in paths[:3]], d / "py.h5")
    rc, out, err = cli("learn", *paths[:3], "-o", str(d / "cli.h5"), "--json")
    assert rc == 0, err
    summary = json.loads(out)
    for k in ("base", "phi_lo", "phi_hi", "alpha_lo", "alpha_hi", "mu_from"):
        assert learnt.summary[k] == summary[k], k
    with h5py.File(d / "py.h5") as a, h5py.File(d / "cli.h5") as b:
        for f in ("pstar", "zeta", "kappa", "mu"):
            if f + "/coefficients" in b["learnt"]:
                assert np.array_equal(a[f"learnt/{f}/coefficients"][()], b[f"learnt/{f}/coefficients"][()])
    assert sorted(learnt.curves) == [0.8, 0.9, 0.95]
    c = learnt.curves[0.9]
    assert set(c["kappa"]) >= {"learnt", "learnt_error", "garzo-dufty", "jenkins-richman", "elastic-enskog"}
    assert len(c["phi"]) == len(c["pstar"]["learnt"])


def test_the_learnt_closure_solves_and_compares_by_name(runs, fig2_path):
    d, paths = runs
    learnt = granflux.learn(paths[:3], d / "named.h5")
    sol = granflux.solve(granflux.Scene.load(fig2_path), closure=learnt.closure)
    assert np.all(np.isfinite(sol.T)) and sol.summary["closure"] == learnt.closure
    cmp = granflux.compare(paths[3], closure=learnt.closure)
    assert np.isfinite(cmp.summary["chi2_dof_bulk"])


def test_bad_options_name_the_option(runs):
    d, paths = runs
    with pytest.raises(granflux.InputError, match="--max-anisotropy"):
        granflux.learn(paths[:2], d / "bad.h5", max_anisotropy=-1)
    with pytest.raises(granflux.InputError, match="--mu"):
        granflux.learn(paths[:2], d / "bad.h5", mu="sometimes")
    with pytest.raises(granflux.InputError, match="at least 2"):
        granflux.learn(paths[:1], d / "bad.h5")
