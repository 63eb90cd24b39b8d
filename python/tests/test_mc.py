"""magsim.mc against `magsim mc`: the same runs.csv and summary.json, whatever the threads."""
import json

import numpy as np
import pytest

import magsim
from conftest import cli_error, run_cli


def _table_equal(a, b):
    assert list(a) == list(b)
    for name in a:
        if isinstance(a[name], list):
            assert a[name] == b[name], name
        else:
            assert np.array_equal(a[name], b[name], equal_nan=True), name


@pytest.mark.parametrize("threads", [1, 2])
def test_mc_equals_cli(cli, repo, tmp_path, threads):
    # Truth: the CLI's files for the same campaign (results depend only on the seed and run index).
    spec = repo / "configs" / "mc_orbits.yaml"
    sets = ["duration_s=300", "output.log_interval_s=0"]
    flags = [a for s in sets for a in ("--set", s)]
    status, _, err = run_cli(cli, "mc", spec, "--runs", 6, "--threads", 1, "--quiet", "--output", tmp_path / "cli", *flags)
    assert status == 0, err
    result = magsim.mc(spec, runs=6, threads=threads, set=sets, output=tmp_path / "py")
    expected_runs = magsim._table(tmp_path / "cli" / "runs.csv")
    _table_equal(result.runs, expected_runs)
    assert np.array_equal(result.runs["index"], np.arange(6))
    assert result.summary == json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert (tmp_path / "py" / "runs.csv").read_bytes() == (tmp_path / "cli" / "runs.csv").read_bytes()
    in_memory = magsim.mc(spec, runs=6, threads=threads, set=sets)
    _table_equal(in_memory.runs, expected_runs)
    assert in_memory.files == []


def test_mc_errors(cli, repo, tmp_path):
    spec = repo / "configs" / "mc_orbits.yaml"
    expected = cli_error(cli, "mc", spec, "--runs", 0, "--output", tmp_path / "o")
    with pytest.raises(magsim.InputError) as e:
        magsim.mc(spec, runs=0)
    assert str(e.value) == expected
    with pytest.raises(magsim.InputError, match=r"threads=-1: must be within \[0, 1024\]"):
        magsim.mc(spec, threads=-1)


def test_ctrl_c_stops_a_campaign(repo, tmp_path):
    # No new run starts after Ctrl-C; the campaign's result files are not written (the journal of
    # the finished runs stays, for --resume).
    import _thread
    import threading
    import time
    spec = repo / "configs" / "mc_orbits.yaml"
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        magsim.mc(spec, runs=100000, threads=2, output=tmp_path / "out")
    assert time.monotonic() - start < 60
    timer.join()
    assert (tmp_path / "out").is_dir()
    assert not (tmp_path / "out" / "runs.csv").exists()
