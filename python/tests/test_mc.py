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


def _orbits_dict(repo):
    """configs/mc_orbits.yaml as a dict (its comments left out), its base given by absolute path as
    the file's relative one resolves."""
    return {
        "base": str(repo / "configs" / "paper_maneuver.yaml"),
        "runs": 2000,
        "seed": 20250601,
        "set": [
            "field.truth={model: IGRF14, kind: reference}",
            "loops=[{name: ideal, actuation: ideal}, {name: dipole, actuation: allocation, model: {model: IGRF14, kind: dipole}}, {name: igrf, actuation: allocation, model: {model: IGRF14, kind: reference}}]",
        ],
        "dispersions": [
            {"name": "inclination", "grid": [
                {"label": "sso", "set": {"orbit.sun_synchronous": True}},
                {"label": "i75", "set": {"orbit.sun_synchronous": False, "orbit.inclination_deg": 75}},
                {"label": "i60", "set": {"orbit.sun_synchronous": False, "orbit.inclination_deg": 60}},
                {"label": "i45", "set": {"orbit.sun_synchronous": False, "orbit.inclination_deg": 45}},
                {"label": "i30", "set": {"orbit.sun_synchronous": False, "orbit.inclination_deg": 30}},
            ]},
            {"key": "orbit.raan_deg", "uniform": {"min": 0, "max": 360}},
            {"key": "orbit.arg_latitude_deg", "uniform": {"min": 0, "max": 360}},
            {"key": "epoch", "date_uniform": {"from": "2015-01-01", "to": "2025-01-01"}},
        ],
    }


def test_mc_dict_equals_the_file(repo, tmp_path):
    # Truth: the shipped file the dict transcribes, run by path. Only what names the document
    # differs: summary.json's config ("<dict>") and the fingerprint (a hash of the document's text,
    # which for a dict is its YAML emission).
    spec = repo / "configs" / "mc_orbits.yaml"
    sets = ["duration_s=300", "output.log_interval_s=0"]
    from_file = magsim.mc(spec, runs=5, threads=2, set=sets, output=tmp_path / "file")
    from_dict = magsim.mc(_orbits_dict(repo), runs=5, threads=2, set=sets, output=tmp_path / "dict")
    _table_equal(from_dict.runs, from_file.runs)
    assert (tmp_path / "dict" / "runs.csv").read_bytes() == (tmp_path / "file" / "runs.csv").read_bytes()
    a, b = json.loads(json.dumps(from_file.summary)), json.loads(json.dumps(from_dict.summary))
    assert b["campaign"]["config"] == "<dict>"
    assert b["campaign"]["fingerprint"] != a["campaign"]["fingerprint"]
    for s in (a, b):
        del s["campaign"]["config"], s["campaign"]["fingerprint"]
    assert a == b


def test_mc_dict_errors_name_the_key(cli, repo, tmp_path):
    # Truth: the CLI's rule for the same value in a file (the dict has no file position: the message
    # names "<dict>" and the dotted key, then the same rule).
    spec = _orbits_dict(repo)
    spec["dispersions"][1]["uniform"]["min"] = "zero"  # a str is text, as "zero" quoted in a file
    bad_file = tmp_path / "bad.yaml"
    bad_file.write_text(f"base: {spec['base']}\nruns: 10\nseed: 1\ndispersions:\n"
                        "  - {key: orbit.raan_deg, uniform: {min: \"zero\", max: 360}}\n")
    expected = cli_error(cli, "mc", bad_file, "--output", tmp_path / "o")
    assert expected.startswith(f"{bad_file}:5:")
    rule = expected.split(": ", 1)[1]
    with pytest.raises(magsim.InputError) as e:
        magsim.mc(dict(spec, dispersions=[spec["dispersions"][1]]), runs=3)
    assert str(e.value) == "<dict>: " + rule
    with pytest.raises(magsim.InputError, match=r"^<dict>: runz = 5: unknown key \(allowed: base, dispersions, runs, seed, set\)$"):
        magsim.mc(dict(spec, runz=5))
    with pytest.raises(magsim.InputError, match=r"^<dict>: dispersions\[1\]\.uniform\.max: key 2 is not a string"):
        magsim.mc(dict(spec, dispersions=[spec["dispersions"][0], {"key": "orbit.raan_deg", "uniform": {"min": 0, "max": {2: 1}}}]))
    with pytest.raises(magsim.InputError, match=r"^spec: a path or a dict, not int$"):
        magsim.mc(5)
