# Python's readers against the file as h5py reads it, on an asymmetric box (a driven left wall, an
# elastic right one, 16 stripes): every time series and profile the Run holds equals its dataset by name,
# so a swapped side, a shifted stripe or another field fails; the elastic wall delivers no energy.
import h5py
import numpy as np
import pytest

import granflux

SCENE = """[system]
N = 64
Lx = 16.0
Ly = 10.0
alpha = 0.85
[walls.left]
kind = "sawtooth"
[walls.right]
kind = "elastic"
[simulation]
collisions = 60000
sample_interval = 0.5
seed = 3
[measure]
observers = "all"
warmup = 2.0
"""


@pytest.fixture(scope="module")
def asymmetric_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("asym")
    (d / "asym.toml").write_text(SCENE)
    out = str(d / "asym.h5")
    granflux.simulate(granflux.Scene.load(str(d / "asym.toml")), output=out)
    return out


def test_time_series_keep_their_sides(asymmetric_run):
    run = granflux.load_run(asymmetric_run)
    ts = run.timeseries
    with h5py.File(asymmetric_run) as f:
        for name, values in ts.items():
            np.testing.assert_array_equal(values, f["/simulation/timeseries/" + name][()], err_msg=name)
    assert ts["wall_energy_left"][-1] > 0
    assert np.all(ts["wall_energy_right"] == 0)


def test_profiles_and_stripes_equal_their_datasets(asymmetric_run):
    run = granflux.load_run(asymmetric_run)
    with h5py.File(asymmetric_run) as f:
        np.testing.assert_allclose(run.x, f["/observables/stripes/centres"][()], rtol=0, atol=1e-12)
        assert len(run.x) == 16
        for name in ("n", "T", "q_x", "zeta", "p_xx"):
            p = run.profiles[name]
            np.testing.assert_allclose(p.value, f[f"/observables/{name}/value"][()], rtol=1e-12, atol=0,
                                       err_msg=name)
            np.testing.assert_allclose(p.error, f[f"/observables/{name}/error"][()], rtol=1e-12, atol=0,
                                       err_msg=name)
        g = run.globals
        assert g["wall_power_right"].value[0] == 0
        assert g["wall_power_left"].value[0] > 0
        np.testing.assert_allclose(g["wall_power_left"].value, f["/observables/global/wall_power_left/value"][()],
                                   rtol=1e-12)
    # Density falls toward the hot, driven wall: the left half holds fewer disks than the right.
    n = run.profiles["n"].value
    assert n[:8].sum() < n[8:].sum()
