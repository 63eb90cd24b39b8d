"""The GIL is released while C++ runs: threads run scenarios in parallel with identical results,
other Python threads keep running; Ctrl-C (SIGINT) stops a long run with KeyboardInterrupt."""
import _thread
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import magsim

CONFIG_SETS = ["duration_s=600", "output.log_digits=17"]
# A run of a few seconds at least (4·10⁶ steps), logs off.
LONG = ["duration_s=2000000", "output.log_interval_s=0"]


def _key(result):
    s = dict(result.summary)
    s.pop("wall_time_s")
    return s, {loop: {c: np.asarray(v).tobytes() if not isinstance(v, list) else v for c, v in cols.items()}
               for loop, cols in result.logs.items()}


def test_threads_give_identical_results(repo):
    # Truth: the same scenario run alone, sequentially (a run is deterministic; threads must not
    # share mutable state).
    config = repo / "configs" / "paper_maneuver.yaml"
    variants = [CONFIG_SETS + [f"commands=[{{time_s: 0, roll_deg: {r}, pitch_deg: 0, yaw_deg: -3}}]"] for r in (5, 2, 5, 2)]
    sequential = [_key(magsim.run(config, set=v)) for v in variants]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda v: _key(magsim.run(config, set=v)), variants))
    assert parallel == sequential
    assert sequential[0] != sequential[1]  # the variants differ, so equality is not vacuous
    points = np.linspace(-80, 80, 20000)
    alone = magsim.field("IGRF14", 2026.0, points, points * 2, 500.0)
    with ThreadPoolExecutor(max_workers=3) as pool:
        for got in pool.map(lambda _: magsim.field("IGRF14", 2026.0, points, points * 2, 500.0), range(3)):
            assert np.array_equal(got, alone)


def test_other_threads_run_while_magsim_computes(repo):
    # With the GIL held by a C++ run, no Python bytecode of another thread could execute until it
    # returned: the counter would stay at 0.
    config = repo / "configs" / "paper_maneuver.yaml"
    done = threading.Event()
    count = 0

    def background():
        magsim.run(config, set=["duration_s=300000", "output.log_interval_s=0"])
        done.set()

    worker = threading.Thread(target=background)
    worker.start()
    while not done.is_set():
        count += 1
        time.sleep(0.001)
    worker.join()
    assert count > 10


def test_ctrl_c_interrupts_a_long_run(repo, tmp_path):
    # _thread.interrupt_main() raises SIGINT's Python handler in the main thread as a real Ctrl-C does.
    config = repo / "configs" / "paper_maneuver.yaml"
    out = tmp_path / "out"
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        magsim.run(config, set=LONG, output=out)
    assert time.monotonic() - start < 30
    timer.join()
    assert not out.exists()  # the staged outputs were removed
    # The module still works afterwards.
    assert magsim.run(config, set=["duration_s=60"]).summary["loops"][0]["status"] == "ok"


def test_ctrl_c_interrupts_a_large_field_evaluation():
    n = 5_000_000
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            for _ in range(20):  # ~tens of seconds unless interrupted
                magsim.field("IGRF14", 2026.0, np.zeros(n), 0.0, 500.0)
    finally:
        timer.cancel()
