# simulate releases the GIL, and Ctrl-C stops it at a sample boundary with a complete, resumable file.
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import granflux
from conftest import cli


def test_other_threads_run_during_simulate(fig2_path):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.monotonic()
    granflux.simulate(granflux.Scene.load(fig2_path), collisions=3_000_000)
    elapsed = time.monotonic() - t0
    stop.set()
    t.join()
    # A thread blocked by the GIL would tick about once per 5 ms switch interval at best, and not at all
    # while C++ holds it; released, it ticks about once per millisecond.
    assert elapsed > 0.3 and len(ticks) > 0.2 * elapsed * 1000, (elapsed, len(ticks))


def test_sigint_stops_the_run_and_keeps_the_file(fig2_path, tmp_path):
    out = tmp_path / "run.h5"
    code = textwrap.dedent(f"""
        import granflux, sys
        try:
            granflux.simulate({fig2_path!r}, collisions=10**10, output={str(out)!r})
        except KeyboardInterrupt:
            sys.exit(130)
        sys.exit(0)
    """)
    p = subprocess.Popen([sys.executable, "-c", code], env=os.environ.copy())
    time.sleep(3.0)
    p.send_signal(signal.SIGINT)
    assert p.wait(timeout=60) == 130
    run = granflux.load_run(out)
    assert run.summary["stopped"].startswith("interrupted (SIGINT)")
    assert run.measured and run.summary["collisions"] > 0
    # the file resumes: a few more collisions from its checkpoint
    rc, _, err = cli("simulate", fig2_path, "-o", str(tmp_path / "more.h5"), "--resume", str(out), "--set",
                     f"simulation.collisions={run.summary['collisions'] + 100000}")
    assert rc == 0, err


def test_replicas_pool_into_one_run_on_any_thread_count(fig2_path):
    scene = granflux.Scene.load(fig2_path)
    a = granflux.simulate(scene, collisions=300_000, replicas=2, threads=2)
    b = granflux.simulate(scene, collisions=300_000, replicas=2, threads=1)
    assert a.summary["replicas"] == 2 and a.summary["replicas_pooled"] == 2
    assert a.summary["collisions"] >= 2 * 300_000
    for key in ("pressure", "wall_power_left", "time", "measure_blocks"):
        assert a.summary[key] == b.summary[key], key
    assert len(a.timeseries["time"]) > 0  # replica 0's series
