# The Python module against the command line: the same numbers bit for bit, the same errors.
import json
import math

import h5py
import numpy as np
import pytest

import granflux
from conftest import SHORT, cli

TIMING = {"solver_seconds", "cpu_seconds", "collisions_per_second"}


def without_timing(d):
    return {k: v for k, v in d.items() if k not in TIMING}


def test_version_and_exceptions():
    assert granflux.__version__.count(".") == 2
    assert issubclass(granflux.InputError, ValueError)
    assert issubclass(granflux.NoSolution, RuntimeError)
    for name in granflux.__all__:
        assert getattr(granflux, name).__doc__, name


def test_scene_keys_and_overrides(fig2_path):
    s = granflux.Scene.load(fig2_path)
    assert s["system.alpha"] == 0.9 and s["system.N"] == 256 and s["closure.name"] == "jenkins-richman"
    assert math.isclose(s["walls.left.v_drive"], 1 - 0.9 ** 2)  # the default follows eps
    t = s.with_overrides({"system.alpha": 0.8, "solver.tol": 1e-6, "system.N": 200, "closure.mu": False})
    assert (t["system.alpha"], t["solver.tol"], t["system.N"], t["closure.mu"]) == (0.8, 1e-6, 200, False)
    assert s["system.alpha"] == 0.9  # unchanged
    assert math.isclose(t["walls.left.v_drive"], 1 - 0.8 ** 2)
    assert t.with_overrides({"system.Lx": 30})["system.Lx"] == 30.0  # an int for a real key
    back = granflux.Scene.from_toml(t.to_toml())
    assert all(back[k] == t[k] for k in t.keys())
    with pytest.raises(KeyError):
        s["system.nonsense"]


@pytest.mark.parametrize("overrides, message", [
    ({"system.alpha": 2}, "scene: key 'system.alpha' = 2 is out of range (allowed: (0, 1])"),
    ({"system.alpha": "x"}, "scene: key 'system.alpha' must be a number"),
    ({"system.bogus": 1}, "scene: unknown key 'system.bogus'"),
    ({"solver.tol": float("nan")}, "solver.tol"),
    ({"system.alpha": [1.0]}, "override 'system.alpha': a value of type list"),
])
def test_bad_overrides_raise_the_cli_message(fig2_path, overrides, message):
    with pytest.raises(granflux.InputError) as e:
        granflux.Scene.load(fig2_path, overrides)
    assert message in str(e.value)
    if not isinstance(next(iter(overrides.values())), list):
        k, v = next(iter(overrides.items()))
        text = json.dumps(v) if isinstance(v, str) else repr(v)  # the value as TOML
        rc, _, err = cli("solve", fig2_path, "--set", f"{k}={text}", "-o", "/dev/null/x")
        assert rc == 2 and str(e.value) in err


def test_bad_files_raise(tmp_path):
    with pytest.raises(granflux.InputError, match="cannot open file"):
        granflux.Scene.load(tmp_path / "missing.toml")
    with pytest.raises(granflux.InputError, match="TOML syntax error"):
        granflux.Scene.from_toml("[system\nN = 1")
    (tmp_path / "x.h5").write_bytes(b"not hdf5")
    with pytest.raises(granflux.InputError):
        granflux.load_run(tmp_path / "x.h5")
    with pytest.raises(granflux.InputError, match="is not a registered closure"):
        granflux.solve(granflux.Scene.load(granflux_fig2()), closure="nonsense")


def granflux_fig2():
    import os
    return os.path.join(os.path.dirname(__file__), "..", "..", "examples", "fig2.toml")


def test_solve_equals_the_cli(fig2_path, tmp_path):
    sol = granflux.solve(granflux.Scene.load(fig2_path), tol=1e-6)
    rc, out, err = cli("solve", fig2_path, "--tol", "1e-6", "--json", "-o", str(tmp_path / "s.h5"))
    assert rc == 0, err
    assert without_timing(sol.summary) == without_timing(json.loads(out))
    assert sol.converged and sol.pressure == sol.summary["pressure"]
    assert sol.x.dtype == np.float64 and len(sol.x) == len(sol.T) == len(sol.zeta) > 10
    # evaluate at the mesh nodes gives the nodal values; the balance dq/dx = zeta holds on the mesh
    at = sol.evaluate(sol.x)
    np.testing.assert_allclose(at["T"], sol.T, rtol=1e-12)
    dq = np.gradient(sol.q, sol.x)
    assert np.max(np.abs(dq - sol.zeta)[2:-2]) < 0.02 * np.max(np.abs(sol.zeta))
    sol.save(tmp_path / "p.h5")
    h5py = pytest.importorskip("h5py")
    with h5py.File(tmp_path / "p.h5") as a, h5py.File(tmp_path / "s.h5") as b:
        np.testing.assert_array_equal(a["/continuum/profiles/T"][()], b["/continuum/profiles/T"][()])


def test_no_solution_names_the_cause(fig2_path):
    with pytest.raises(granflux.NoSolution, match="close packing") as e:
        granflux.solve(granflux.Scene.load(fig2_path, {"system.alpha": 0.3}))
    assert not e.value.solution.converged


def test_closures_and_evaluate(fig2_path):
    names = [c["name"] for c in granflux.closures()]
    assert "jenkins-richman" in names and "garzo-dufty" in names
    sol = granflux.solve(granflux.Scene.load(fig2_path))
    mid = sol.evaluate([-3.0, 0.0, 4.0])
    c = granflux.Closure("jenkins-richman").evaluate(mid["n"], mid["T"], 0.9)
    np.testing.assert_allclose(c["kappa"], mid["kappa"], rtol=1e-13)
    np.testing.assert_allclose(c["pressure"], mid["pressure"], rtol=1e-7)  # P of the solve, to its tolerance
    with pytest.raises(granflux.InputError):
        granflux.Closure("jenkins-richman").evaluate([2.0], [1.0], 0.9)  # beyond phi = 1


def test_simulate_compare_fit_equal_the_cli(fig2_path, cli_run, tmp_path):
    path, cli_summary = cli_run
    run = granflux.simulate(granflux.Scene.load(fig2_path), collisions=400000, output=tmp_path / "py_run.h5")
    assert without_timing(run.summary) == without_timing(cli_summary)
    loaded = granflux.load_run(path)
    for k in run.profiles:
        np.testing.assert_array_equal(run.profiles[k].value, loaded.profiles[k].value)
        np.testing.assert_array_equal(run.profiles[k].error, loaded.profiles[k].error)
    assert len(run.x) == 20 and run.timeseries["time"].size > 10
    assert run.summary["seed"] == 1 and run.scene["system.N"] == 256

    cmp = granflux.compare(loaded, closure="jenkins-richman")
    rc, out, err = cli("compare", path, "--closure", "jenkins-richman", "--json", "-o", str(tmp_path / "c.h5"))
    assert rc == 0, err
    assert without_timing(cmp.summary) == without_timing(json.loads(out)[0])
    assert set(cmp.fields) >= {"T", "n"} and cmp.fields["T"]["theory"].shape == run.x.shape
    # The attributes are the CLI's numbers under the same names.
    c = json.loads(out)[0]
    for name in ("p_value", "dof", "kappa_resolution", "verdict", "chi2_dof_bulk", "chi2_dof_all"):
        assert getattr(cmp, name) == c[name], name
    assert cmp.eos is not None and cmp.eos["ratio"].shape == cmp.eos["pstar"].shape

    fit = granflux.fit(path, output=tmp_path / "py_fit.h5")
    rc, out, err = cli("fit", path, "--json", "-o", str(tmp_path / "f.h5"))
    with h5py.File(tmp_path / "py_fit.h5") as a, h5py.File(tmp_path / "f.h5") as b:  # one workflow
        assert a["/fit/whole/kappa"][()].tolist() == b["/fit/whole/kappa"][()].tolist()
    assert rc == 0, err
    cli_fit = json.loads(out)
    assert "granflux compare" in cli_fit.pop("feed_back")  # the command line is the CLI's own
    assert fit.summary == cli_fit
    assert set(fit.regions) == {"whole", "inner", "outer"}


def test_fit_kappa_eff_and_closure_checks(cli_run):
    path, _ = cli_run
    fit = granflux.fit(path)
    k = fit.kappa_eff
    assert set(k) == {"x", "value", "error", "closure"}
    assert all(v.shape == k["x"].shape and np.isfinite(v).all() for v in k.values())
    assert (k["error"] > 0).all()
    np.testing.assert_array_equal(k["value"], fit.summary["kappa_eff"]["value"])
    assert fit.closure == "jenkins-richman"
    assert {"kappa_bias", "mu_bias", "amplitude_A", "amplitude_A_error", "mu_identifiable"} <= set(fit["whole"])
    assert granflux.fit(path, closure="garzo-dufty").closure == "garzo-dufty"


def test_simulate_in_memory_and_unmeasured(fig2_path):
    scene = granflux.Scene.from_toml("[system]\nN = 64\nLx = 10.0\nLy = 10.0\nalpha = 0.95\n")
    run = granflux.simulate(scene, collisions=20000)
    assert run.path is None and not run.measured and run.summary["collisions"] >= 20000
    with pytest.raises(granflux.InputError, match="measured no profiles"):
        granflux.fit(run)


def test_compare_with_the_measured_family_equals_the_cli(cli_run, tmp_path):
    path, _ = cli_run
    cmp = granflux.compare(path, closure="elastic-enskog", overrides={"boundary.family": "measured"})
    rc, out, err = cli("compare", path, "--closure", "elastic-enskog", "--set", "boundary.family=measured", "--json",
                       "-o", str(tmp_path / "m.h5"))
    assert rc == 0, err
    assert cmp.summary == json.loads(out)[0]
    assert cmp.summary["boundary_family"] == "measured" and cmp.summary["measured"]["x_right"] == 5.0
    assert cmp.bulk.sum() == 10 and cmp.fields["T"]["theory_error"].shape == cmp.x.shape


def test_local_test_equals_the_cli(cli_run, tmp_path):
    path, _ = cli_run
    cmp = granflux.compare(path, closure="jenkins-richman", local=True)
    rc, out, err = cli("compare", path, "--local", "--json", "-o", str(tmp_path / "l.h5"))
    assert rc == 0, err
    assert cmp.summary == json.loads(out)[0]
    assert set(cmp.summary["local"]) == {"whole", "inner", "outer"}
    assert cmp.local["predicted"].shape == cmp.local["q"].shape == (16,)
