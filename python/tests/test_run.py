"""magsim.run / check / orbit against the CLI's files (bit for bit), and their errors."""
import json
import os

import numpy as np
import pytest

import magsim
from conftest import cli_error, read_csv, run_cli

# Short enough for a test, long enough to cover the settling of the maneuver's first minutes.
SHORT = ["duration_s=900", "output.log_digits=17"]

# configs/paper_maneuver.yaml as a dict (its comments left out): the same document for run().
PAPER_DICT = {
    "epoch": "2016-01-01T00:00:00Z", "duration_s": 12000, "step_s": 0.5,
    "orbit": {"altitude_km": 500, "sun_synchronous": True, "raan_deg": 0, "arg_latitude_deg": 0,
              "j2_raan_drift": True},
    "spacecraft": {"inertia_kgm2": [30, 40, 20], "initial_attitude_deg": [0, 0, 0], "initial_rate_deg_s": [0, 0, 0]},
    "controller": {"roll": {"P": 0.001, "D_s": 2000, "N_rad_s": 1}, "pitch": {"P": 0.0015, "D_s": 1100, "N_rad_s": 1},
                   "yaw": {"P": 0.0015, "D_s": 1100, "N_rad_s": 1}, "control_period_s": 0.5,
                   "derivative_on": "error"},
    "commands": [{"time_s": 0, "roll_deg": 5, "pitch_deg": 0, "yaw_deg": -3}],
    "actuators": {"rods": {"max_dipole_Am2": float("inf")},
                  "wheel": {"max_torque_Nm": float("inf"), "max_momentum_Nms": float("inf")}},
    "allocation": {"method": "eq24", "singular_fraction": 1.0e-3},
    "disturbances": {"gravity_gradient": False, "residual_dipole_Am2": [0, 0, 0]},
    "field": {"truth": {"model": "IGRF12", "kind": "reference"}},
    "loops": [{"name": "ideal", "actuation": "ideal"},
              {"name": "dipole", "actuation": "allocation", "model": {"model": "IGRF12", "kind": "dipole"}},
              {"name": "igrf", "actuation": "allocation", "model": {"model": "IGRF12", "kind": "reference"}}],
    "output": {"log_interval_s": 1, "log_digits": 9},
    "metrics": {"settling_band_deg": 0.1, "convergence_tolerance_deg": 1.0},
}


def _without_wall_time(summary):
    s = dict(summary)
    s.pop("wall_time_s")  # the only value that depends on the machine, not on the inputs
    return s


def _cli_run(cli, repo, tmp_path, config, sets, name="cli"):
    out = tmp_path / name
    flags = [a for s in sets for a in ("--set", s)]
    status, _, err = run_cli(cli, "run", config, "--quiet", "--output", out, *flags, cwd=repo)
    assert status == 0, err
    return out


def _assert_logs_equal_csv(logs, directory):
    # Truth: the CLI's CSV logs written with 17 significant digits, which read back to the exact doubles.
    for loop, columns in logs.items():
        header, rows = read_csv((directory / f"{loop}.csv").read_text())
        assert list(columns) == header
        assert len(rows) > 0
        for k, name in enumerate(header):
            cells = [row[k] for row in rows]
            if isinstance(columns[name], list):
                assert columns[name] == cells
            else:
                assert columns[name].dtype == np.float64
                assert np.array_equal(columns[name], np.array([float(c) for c in cells]), equal_nan=True), name


@pytest.mark.parametrize("config", ["configs/paper_maneuver.yaml", "configs/detumble_then_point.yaml"])
def test_run_equals_cli_bit_for_bit(cli, repo, tmp_path, config, monkeypatch):
    # Truth: `magsim run` of the same file and overrides: summary.json equal (except the wall time),
    # every log number equal, the mode column (flight modes) equal as text.
    monkeypatch.chdir(repo)
    sets = SHORT if "paper" in config else ["duration_s=1800", "output.log_digits=17", "output.log_interval_s=5"]
    result = magsim.run(config, set=sets)
    directory = _cli_run(cli, repo, tmp_path, config, sets)
    expected = json.loads((directory / "summary.json").read_text())
    assert _without_wall_time(result.summary) == _without_wall_time(expected)
    assert result.penalty == expected["penalty_percent"]
    assert set(result.logs) == {loop["name"] for loop in expected["loops"]}
    _assert_logs_equal_csv(result.logs, directory)
    assert result.files == []
    if "detumble" in config:
        assert "mode" in next(iter(result.logs.values()))


def test_output_directory_holds_the_cli_files(cli, repo, tmp_path, monkeypatch):
    # Truth: the CLI's files for the same run, byte for byte (summary.json apart from its wall time).
    monkeypatch.chdir(repo)
    directory = _cli_run(cli, repo, tmp_path, "configs/paper_maneuver.yaml", SHORT)
    out = tmp_path / "py"
    result = magsim.run("configs/paper_maneuver.yaml", set=SHORT, output=out)
    names = sorted(os.listdir(out))
    assert names == sorted(os.listdir(directory))
    assert sorted(os.path.basename(f) for f in result.files) == names
    for name in names:
        if name == "summary.json":
            a, b = (json.loads((d / name).read_text()) for d in (out, directory))
            assert _without_wall_time(a) == _without_wall_time(b)
        else:
            assert (out / name).read_bytes() == (directory / name).read_bytes(), name


def test_dict_equals_the_file(repo, monkeypatch):
    # Truth: the file the dict transcribes, run by path (only the configuration's name differs).
    monkeypatch.chdir(repo)
    from_file = magsim.run("configs/paper_maneuver.yaml", set=SHORT)
    from_dict = magsim.run(PAPER_DICT, set=SHORT)
    a, b = _without_wall_time(from_file.summary), _without_wall_time(from_dict.summary)
    assert b["config_file"] == "<dict>"
    for s in (a, b):
        s.pop("config_file")
    assert a == b
    for loop in from_file.logs:
        for column, values in from_file.logs[loop].items():
            assert np.array_equal(values, from_dict.logs[loop][column], equal_nan=True), (loop, column)


def test_run_writes_nothing_without_output(repo, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = magsim.run(str(repo / "configs" / "paper_maneuver.yaml"), set=["duration_s=60"])
    assert os.listdir(tmp_path) == []
    assert result.summary["loops"][0]["status"] == "ok"


def test_logs_off_gives_no_logs(repo):
    result = magsim.run(repo / "configs" / "paper_maneuver.yaml", set=["duration_s=60", "output.log_interval_s=0"])
    assert result.logs == {}


BAD_FILES = {
    "unknown_key.yaml": "duration_s: 100\norbit:\n  altitude_kms: 500\n",
    "range.yaml": "duration_s: 100\norbit:\n  altitude_km: -5\n",
    "syntax.yaml": "duration_s: [100\n",
    "duplicate.yaml": "duration_s: 100\nduration_s: 200\n",
    "not_a_map.yaml": "- 1\n- 2\n",
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_file_raises_the_cli_message(cli, tmp_path, name):
    # Truth: the CLI's message for the same file (after "magsim: error: ", exit status 2).
    path = tmp_path / name
    path.write_text(BAD_FILES[name])
    expected = cli_error(cli, "run", path, "--quiet", "--output", tmp_path / "out")
    with pytest.raises(magsim.InputError) as e:
        magsim.run(path, output=tmp_path / "out")
    assert str(e.value) == expected
    assert not (tmp_path / "out").exists()
    with pytest.raises(magsim.InputError) as e:
        magsim.check(path)
    assert str(e.value) == expected


@pytest.mark.parametrize("flag", ["duration_s", "orbit.altitude_km=-5", "nope.key=1", "duration_s=[1"])
def test_bad_set_raises_the_cli_message(cli, repo, tmp_path, flag):
    config = repo / "configs" / "paper_maneuver.yaml"
    expected = cli_error(cli, "run", config, "--quiet", "--set", flag, "--output", tmp_path / "out")
    with pytest.raises(magsim.InputError) as e:
        magsim.run(config, set=[flag])
    assert str(e.value) == expected


def test_missing_file_raises_the_cli_message(cli, tmp_path):
    path = tmp_path / "absent.yaml"
    expected = cli_error(cli, "run", path, "--quiet")
    with pytest.raises(magsim.InputError) as e:
        magsim.run(path)
    assert str(e.value) == expected


def test_dict_errors_name_the_key(cli, repo, tmp_path):
    # Truth: the CLI's rule for the same value given by --set (the dict has no file position: the
    # message names "<dict>" and the dotted key, then the same rule).
    config = repo / "configs" / "paper_maneuver.yaml"
    expected = cli_error(cli, "run", config, "--quiet", "--set", "orbit.altitude_km=-5")
    bad = dict(PAPER_DICT, orbit=dict(PAPER_DICT["orbit"], altitude_km=-5))
    with pytest.raises(magsim.InputError) as e:
        magsim.run(bad)
    message = str(e.value)
    assert message.startswith("<dict>: orbit.altitude_km = -5: ")
    assert message.split(": ", 2)[2] == expected.split("orbit.altitude_km = -5: ", 1)[1]
    with pytest.raises(magsim.InputError, match=r"^<dict>: orbit.altitude_kms: unknown key"):
        magsim.run(dict(PAPER_DICT, orbit=dict(PAPER_DICT["orbit"], altitude_kms=500)))
    with pytest.raises(magsim.InputError, match=r"^<dict>: orbit: key 1 is not a string"):
        magsim.run(dict(PAPER_DICT, orbit={**PAPER_DICT["orbit"], 1: 500}))
    with pytest.raises(magsim.InputError, match=r"^<dict>: duration_s: a value of type object"):
        magsim.run({"duration_s": object()})
    with pytest.raises(magsim.InputError, match=r"^config: a path or a dict"):
        magsim.run(42)


def test_numpy_scalars_in_dicts_are_numbers(repo, monkeypatch):
    # Invariant: a NumPy number in a dict is the same value as the Python number.
    monkeypatch.chdir(repo)
    a = magsim.run(PAPER_DICT, set=["duration_s=60"])
    b = magsim.run(dict(PAPER_DICT, step_s=np.float64(0.5), duration_s=np.int64(12000)), set=["duration_s=60"])
    assert _without_wall_time(a.summary) == _without_wall_time(b.summary)


def test_check_equals_cli(cli, repo, monkeypatch):
    monkeypatch.chdir(repo)
    status, out, err = run_cli(cli, "run", "configs/paper_maneuver.yaml", "--check", cwd=repo)
    assert status == 0, err
    assert magsim.check("configs/paper_maneuver.yaml") == json.loads(out)


def test_orbit_equals_cli(cli, repo, monkeypatch):
    # Truth: `magsim orbit` (shortest round-trip numbers: parsing gives the exact doubles).
    monkeypatch.chdir(repo)
    status, out, err = run_cli(cli, "orbit", "configs/paper_maneuver.yaml", "--interval-s", "30", cwd=repo)
    assert status == 0, err
    header, rows = read_csv(out)
    got = magsim.orbit("configs/paper_maneuver.yaml", interval_s=30)
    assert list(got) == header
    for k, name in enumerate(header):
        cells = [row[k] for row in rows]
        if name == "utc":
            assert got[name] == cells
        else:
            assert np.array_equal(got[name], np.array([float(c) for c in cells])), name
    expected = cli_error(cli, "orbit", "configs/paper_maneuver.yaml", "--interval-s", "1e-9", cwd=repo)
    with pytest.raises(magsim.InputError) as e:
        magsim.orbit("configs/paper_maneuver.yaml", interval_s=1e-9)
    assert str(e.value) == expected.replace("--interval-s", "interval_s")
