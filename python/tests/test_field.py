"""magsim.field / field_frames against the official WMM test values, the CLI, and invariants."""
import csv

import numpy as np
import pytest

import magsim
from conftest import cli_error, read_csv, run_cli

HEADER = "decimal_year,latitude_deg,longitude_deg,altitude_km"


def test_official_wmm_test_values(repo):
    # Truth: the WMM reports' official test values (tests/data/wmm_official.csv, NOAA/BGS), given to
    # 0.1 nT: half a unit of rounding plus margin, 0.06 nT, the tolerance of the C++
    # test of the model (tests/fieldmodels/wmm_official_test.cpp).
    rows = [r for r in csv.reader(open(repo / "tests" / "data" / "wmm_official.csv")) if r and not r[0].startswith("#")]
    assert len(rows) >= 12
    for model in sorted({r[0] for r in rows}):
        mine = [r for r in rows if r[0] == model]
        year, h, lat, lon = (np.array([float(r[i]) for r in mine]) for i in (1, 2, 3, 4))
        expected = np.array([[float(r[5]), float(r[6]), float(r[7])] for r in mine])
        got = magsim.field(model, year, lat, lon, h)
        assert got.shape == (len(mine), 3)
        np.testing.assert_allclose(got, expected, rtol=0, atol=0.06, err_msg=model)


def _cli_field(cli, tmp_path, points, *flags, coords="geodetic"):
    height = "altitude_km" if coords == "geodetic" else "radius_km"
    text = f"decimal_year,latitude_deg,longitude_deg,{height}\n" + "".join(
        f"{y!r},{a!r},{o!r},{h!r}\n" for y, a, o, h in points)
    path = tmp_path / "points.csv"
    path.write_text(text)
    status, out, err = run_cli(cli, "field", "--input", path, "--coords", coords, *flags)
    assert status == 0, err
    header, rows = read_csv(out)
    assert header[4:7] == ["north_nT", "east_nT", "down_nT"]
    return np.array([[float(c) for c in row[4:7]] for row in rows])


def _grid():
    rng = np.random.default_rng(20261221)
    n = 400
    lat = np.concatenate([[90.0, -90.0, 0.0, -0.0, 45.0], rng.uniform(-90, 90, n)])
    lon = np.concatenate([[0.0, 180.0, -180.0, 0.0, 359.5], rng.uniform(-360, 360, n)])
    alt = np.concatenate([[0.0, 400.0, -1000.0, 40000.0, 35786.0], rng.uniform(-10, 2000, n)])
    year = np.concatenate([[2025.0, 2025.5, 2026.0, 2029.9, 2027.25], rng.uniform(2025.0, 2029.99, n)])
    return year, lat, lon, alt


@pytest.mark.parametrize("model,kw,flags", [
    ("IGRF14", {}, []),
    ("WMM2025", {}, []),
    ("IGRF14", {"degree": 5}, ["--degree", "5"]),
    ("IGRF14", {"kind": "dipole"}, ["--kind", "dipole"]),
    ("IGRF14", {"kind": "centered_dipole"}, ["--kind", "centered_dipole"]),
])
def test_equals_cli_bit_for_bit(cli, tmp_path, model, kw, flags):
    # Truth: `magsim field` on the same points (its numbers are shortest round-trip text, so parsing
    # them gives the exact doubles it computed).
    year, lat, lon, alt = _grid()
    got = magsim.field(model, year, lat, lon, alt, **kw)
    expected = _cli_field(cli, tmp_path, zip(year, lat, lon, alt), "--model", model, *flags)
    assert np.array_equal(got, expected)


def test_geocentric_equals_cli(cli, tmp_path):
    year, lat, lon, alt = _grid()
    radius = 6371.2 + np.abs(alt)
    got = magsim.field("IGRF14", year, lat, lon, radius, coords="geocentric")
    expected = _cli_field(cli, tmp_path, zip(year, lat, lon, radius), "--model", "IGRF14", coords="geocentric")
    assert np.array_equal(got, expected)


def test_broadcasting_equals_pointwise():
    # Invariant: broadcasting only repeats inputs; every element equals the field at its own point.
    lat = np.linspace(-80, 80, 5)[:, None]
    lon = np.linspace(-170, 170, 7)[None, :]
    grid = magsim.field("IGRF14", 2026.0, lat, lon, 500.0)
    assert grid.shape == (5, 7, 3)
    for i in range(5):
        for j in range(7):
            one = magsim.field("IGRF14", [2026.0], [lat[i, 0]], [lon[0, j]], [500.0])
            assert np.array_equal(grid[i, j], one[0])
    assert magsim.field("IGRF14", 2026.0, 10.0, 20.0, 0.0).shape == (3,)
    assert magsim.field("IGRF14", [], [], [], []).shape == (0, 3)


def test_frames_are_rotations_of_one_vector():
    # Invariants: ECEF = R_EN · NED with the geodetic NED axes written out here (independent of
    # magsim's frames code), and the inertial vector is the ECEF one turned about z (same z, same
    # |B|).
    year, lat, lon, alt = (a[:50] for a in _grid())
    f = magsim.field_frames("IGRF14", year, lat, lon, alt)
    assert np.array_equal(f["ned"], magsim.field("IGRF14", year, lat, lon, alt))
    p, l = np.radians(lat), np.radians(lon)
    north = np.stack([-np.sin(p) * np.cos(l), -np.sin(p) * np.sin(l), np.cos(p)], axis=-1)
    east = np.stack([-np.sin(l), np.cos(l), np.zeros_like(l)], axis=-1)
    down = np.stack([-np.cos(p) * np.cos(l), -np.cos(p) * np.sin(l), -np.sin(p)], axis=-1)
    ecef = f["ned"][:, :1] * north + f["ned"][:, 1:2] * east + f["ned"][:, 2:3] * down
    scale = np.linalg.norm(f["ned"], axis=1, keepdims=True)
    np.testing.assert_allclose(f["ecef"] / scale, ecef / scale, rtol=0, atol=1e-12)
    np.testing.assert_allclose(f["inertial"][:, 2], f["ecef"][:, 2], rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(f["inertial"], axis=1), scale[:, 0], rtol=1e-14)


def _tail(message):
    """The rule after the argument (everything after the first ': ')."""
    return message.split(": ", 1)[1]


@pytest.mark.parametrize("column,value", [(1, 95.0), (3, -2000.0), (0, 999.0)])
def test_out_of_range_points_give_the_cli_rule(cli, column, value):
    # Truth: the CLI's message for the same value in the same column ("<file>:2: latitude_deg = 95:
    # must be within [-90, 90]"); Python names the argument and index instead of the file and line.
    point = [2026.0, 10.0, 20.0, 500.0]
    point[column] = value
    expected = cli_error(cli, "field", "--model", "IGRF14", stdin=HEADER + "\n" + ",".join(map(repr, point)) + "\n")
    with pytest.raises(magsim.InputError) as e:
        magsim.field("IGRF14", [2026.0, point[0]], [0.0, point[1]], [0.0, point[2]], [0.0, point[3]])
    name = ("decimal_year", "lat_deg", "lon_deg", "alt_km")[column]
    assert str(e.value).startswith(f"{name}[1] = ")
    assert _tail(str(e.value)) == _tail(_tail(expected))


def test_the_first_bad_point_is_named(cli):
    # Truth: the CLI's message for the same rows, which checks row by row and stops at the first bad
    # one: here an infinite longitude at index 1500 before a latitude out of range at 1700, and in the
    # second case a year outside WMM2025's window where the year changes at index 1000 (the module
    # checks all points in one pass first and names the point only when one fails).
    n = 2000
    lat, lon = np.linspace(-80.0, 80.0, n), np.linspace(-170.0, 170.0, n)
    alt, year = np.full(n, 500.0), np.full(n, 2026.0)
    lon[1500], lat[1700] = np.inf, 95.0
    for model, years in [("IGRF14", year), ("WMM2025", np.where(np.arange(n) < 1000, 2026.0, 2031.0))]:
        bad_lat = lat if model == "IGRF14" else np.linspace(-80.0, 80.0, n)
        bad_lon = lon if model == "IGRF14" else np.linspace(-170.0, 170.0, n)
        rows = "".join(f"{y!r},{a!r},{o!r},{h!r}\n" for y, a, o, h in zip(years, bad_lat, bad_lon, alt))
        expected = cli_error(cli, "field", "--model", model, stdin=HEADER + "\n" + rows)
        with pytest.raises(magsim.InputError) as e:
            magsim.field(model, years, bad_lat, bad_lon, alt)
        index = 1500 if model == "IGRF14" else 1000
        assert expected.startswith(f"<stdin>:{index + 2}: "), expected  # the header is line 1
        name = "lon_deg" if model == "IGRF14" else "decimal_year"
        assert str(e.value).startswith(f"{name}[{index}] = "), str(e.value)
        rule = _tail(_tail(expected)).replace("--allow-outside-validity", "allow_outside_validity=True")
        assert _tail(str(e.value)) == rule


def test_outside_validity_and_model_errors(cli):
    expected = cli_error(cli, "field", "--model", "WMM2025", stdin=HEADER + "\n2035.5,0,0,0\n")
    with pytest.raises(magsim.InputError) as e:
        magsim.field("WMM2025", 2035.5, 0.0, 0.0, 0.0)
    # The model's rule is the CLI's; only the way to extrapolate is spelled for Python.
    cli_rule = _tail(_tail(expected)).replace("--allow-outside-validity", "allow_outside_validity=True")
    assert _tail(str(e.value)) == cli_rule
    extrapolated = magsim.field("WMM2025", 2035.5, 0.0, 0.0, 0.0, allow_outside_validity=True)
    assert np.all(np.isfinite(extrapolated))

    for args, flags in [({"degree": -1}, ["--degree", "-1"]), ({"degree": 99}, ["--degree", "99"]),
                        ({"kind": "nonsense"}, ["--kind", "nonsense"])]:
        expected = cli_error(cli, "field", "--model", "IGRF14", *flags, stdin=HEADER + "\n2026,0,0,0\n")
        with pytest.raises(magsim.InputError) as e:
            magsim.field("IGRF14", 2026.0, 0.0, 0.0, 0.0, **args)
        name, value = next(iter(args.items()))
        assert str(e.value) == expected.replace(f"--{name} {value}", f"{name}={value}").replace(f"--{name}", name)
    # `--degree 0` is the CLI's "not given"; in Python None is, and 0 is refused by the CLI's rule.
    with pytest.raises(magsim.InputError, match=r"^degree=0: must be ≥ 1$"):
        magsim.field("IGRF14", 2026.0, 0.0, 0.0, 0.0, degree=0)
    expected = cli_error(cli, "field", "--model", "NOPE", stdin=HEADER + "\n2026,0,0,0\n")
    with pytest.raises(magsim.InputError) as e:
        magsim.field("NOPE", 2026.0, 0.0, 0.0, 0.0)
    # The places tried differ in one: the binary's installed data directory is found from the
    # binary, the module's from the package.
    def places(message):
        return [line for line in message.splitlines() if "/share/magsim/data" not in line]
    assert places(_tail(str(e.value))) == places(_tail(expected))
    with pytest.raises(magsim.InputError, match="do not broadcast"):
        magsim.field("IGRF14", [2026.0, 2026.0], [0.0, 1.0, 2.0], 0.0, 0.0)
    with pytest.raises(magsim.InputError, match="coords"):
        magsim.field("IGRF14", 2026.0, 0.0, 0.0, 0.0, coords="spherical")
    with pytest.raises(magsim.InputError, match="not a finite number"):
        magsim.field("IGRF14", 2026.0, 0.0, np.nan, 0.0)
