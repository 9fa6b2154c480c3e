"""Reliability of the Python API (beside test_reliability.sh, which holds the command line's): a script
with a PythonClosure exits, with its own status and within 10 s, however its solve ended (success,
InputError, NoSolution, an exception or KeyboardInterrupt inside the callable), with a closure registered
and never used, and after a simulate stopped by SIGINT; an interpreter the module was not built for gets
one line naming the one it was built for."""
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import pytest

SCENE = str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "fig2.toml")

PRELUDE = textwrap.dedent("""
    import sys, numpy as np, granflux
    S = granflux.Scene.load(sys.argv[1])
    good = dict(kappa=lambda n, T, a: 0.3 * np.sqrt(T) + 0 * n, mu=lambda n, T, a: 0 * n,
                zeta=lambda n, T, a: -0.05 * n * n * T ** 1.5, pressure=lambda n, T, a: n * T * (1 + 2 * n))
    def fails(e):
        def f(n, T, a):
            raise e
        return f
""")

CASES = {
    "success": ("c = granflux.PythonClosure(**good, name='ok'); granflux.solve(S, closure=c)", 0),
    "input_error": ("c = granflux.PythonClosure(**dict(good, kappa=lambda n, T, a: [1.0, 2.0]), name='bad')\n"
                    "try:\n    granflux.solve(S, closure=c)\nexcept granflux.InputError as e:\n    print(e)", 0),
    "no_solution": ("c = granflux.PythonClosure(**dict(good, zeta=lambda n, T, a: np.nan * n), name='nan')\n"
                    "try:\n    granflux.solve(S, closure=c)\nexcept granflux.NoSolution as e:\n    print(e)", 0),
    "raises": ("c = granflux.PythonClosure(**dict(good, kappa=fails(RuntimeError('boom'))), name='boom')\n"
               "try:\n    granflux.solve(S, closure=c)\nexcept granflux.InputError as e:\n"
               "    assert 'boom' in str(e), e", 0),
    # Uncaught, as a user's Ctrl-C: Python ends by SIGINT (status 130 in a shell).
    "keyboard_interrupt": ("c = granflux.PythonClosure(**dict(good, kappa=fails(KeyboardInterrupt())), name='ki')\n"
                           "granflux.solve(S, closure=c)", -signal.SIGINT),
    "never_used": ("c = granflux.PythonClosure(**good, name='unused')", 0),
}


def child(body):
    return [sys.executable, "-c", PRELUDE + body + "\nprint('end', flush=True)", SCENE]


@pytest.mark.parametrize("case", sorted(CASES))
def test_a_script_with_a_python_closure_exits(case):
    body, status = CASES[case]
    try:
        r = subprocess.run(child(body), capture_output=True, text=True, timeout=10, env=os.environ.copy())
    except subprocess.TimeoutExpired:
        pytest.fail(f"{case}: the interpreter did not exit within 10 s")
    assert r.returncode == status, (case, r.returncode, r.stderr[-2000:])
    if status == 0:
        assert r.stdout.rstrip().endswith("end"), (case, r.stdout, r.stderr[-2000:])
    else:
        assert "KeyboardInterrupt" in r.stderr


def test_a_closures_callables_are_released_while_the_interpreter_lives():
    # A traceback keeps the PythonClosure alive to the end; its callables must still be released (their
    # finalizer runs) before the interpreter finalises, not left to C++ exit handlers.
    body = textwrap.dedent("""
        class Kappa:
            def __call__(self, n, T, a):
                return [1.0, 2.0]
            def __del__(self):
                print('released', flush=True)
        c = granflux.PythonClosure(**dict(good, kappa=Kappa()), name='held')
        try:
            granflux.solve(S, closure=c)
        except granflux.InputError as e:
            kept = e
    """)
    r = subprocess.run(child(body), capture_output=True, text=True, timeout=10, env=os.environ.copy())
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.split() == ["end", "released"], (r.stdout, r.stderr[-2000:])


def test_an_interrupted_simulate_exits(tmp_path):
    body = textwrap.dedent(f"""
        c = granflux.PythonClosure(**good, name='held')
        print('start', flush=True)
        try:
            granflux.simulate(S, collisions=10**10, output={str(tmp_path / 'run.h5')!r})
        except KeyboardInterrupt:
            print('interrupted', flush=True)
    """)
    p = subprocess.Popen(child(body), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=os.environ.copy())
    try:
        assert p.stdout.readline().strip() == "start"
        import time
        time.sleep(1.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("the interpreter did not exit within 10 s of SIGINT")
    assert p.returncode == 0, err[-2000:]
    assert out.split() == ["interrupted", "end"], (out, err[-2000:])
    assert (tmp_path / "run.h5").exists()


def test_an_interpreter_without_the_modules_needs_is_told_which_one_to_use():
    # numpy made unimportable stands for an interpreter the module was not built for.
    r = subprocess.run([sys.executable, "-c", "import sys; sys.modules['numpy'] = None; import granflux"],
                       capture_output=True, text=True, timeout=30, env=os.environ.copy())
    last = r.stderr.strip().splitlines()[-1]
    assert r.returncode == 1
    assert last.startswith("ImportError: granflux was built for "), r.stderr
    assert "-DPython3_EXECUTABLE=" in last and sys.executable in last
