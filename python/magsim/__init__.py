"""magsim from Python: the simulator's C++ core as a module for scripts and notebooks.

The functions here take what the command line takes and return what it writes, as NumPy arrays and
dicts instead of CSV and JSON files, computed by the same C++ code (docs/python.md):

    field(...)         the main field at points, NED [nT]              (magsim field)
    field_frames(...)  the same in NED, ECEF and inertial frames [nT]
    run(config)        a closed-loop scenario: summary, logs, penalty  (magsim run)
    check(config)      the resolved scenario without running it        (magsim run --check)
    orbit(config)      the scenario's orbit sampled in time            (magsim orbit)
    mc(spec)           a Monte Carlo campaign: per-run table, summary   (magsim mc)

Bad input raises InputError (a ValueError) with the text the CLI prints after "magsim: error: ".
While C++ computes, the GIL is released (other threads run, and may run magsim too); Ctrl-C stops a
long computation with KeyboardInterrupt, leaving no output behind.
"""

import csv
import json
import operator
import os
import tempfile

import numpy as np

from . import _magsim
from ._magsim import InputError, data_search_path

__version__ = _magsim.__version__
__all__ = ["CampaignResult", "InputError", "Result", "check", "data_search_path", "field", "field_frames", "mc", "orbit", "run"]

# Installed, this package is <prefix>/lib/python3/dist-packages/magsim and the coefficient files are
# in <prefix>/share/magsim/data: found from the package's own location, as the binary finds them from
# <prefix>/bin, so that a moved prefix still works. (In the build tree the directory does not exist
# and the search goes on to MAGSIM_DATA_DIR's and the repository's data.)
_magsim._set_installed_data_dir(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, os.pardir, os.pardir,
                 "share", "magsim", "data"))

_POINT_ARGUMENTS = ("decimal_year", "lat_deg", "lon_deg", "alt_km")


def _points(values):
    """The four point arguments broadcast to one shape, as 1-D float64 arrays, and that shape."""
    arrays = []
    for name, value in zip(_POINT_ARGUMENTS, values):
        try:
            arrays.append(np.asarray(value, dtype=np.float64))
        except (TypeError, ValueError) as e:
            raise InputError(f"{name}: not numbers ({e})") from None
    try:
        arrays = np.broadcast_arrays(*arrays)
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(_POINT_ARGUMENTS, arrays))
        raise InputError(f"the point arrays do not broadcast to one shape: {shapes}") from None
    shape = arrays[0].shape
    # reshape(-1) copies only what is not already one strided run (a broadcast scalar stays a
    # zero-stride view).
    return [a.reshape(-1) for a in arrays], shape


def _integer(name, value):
    if isinstance(value, bool):
        raise InputError(f"{name}={value!r}: must be an integer")
    try:
        return operator.index(value)
    except TypeError:
        raise InputError(f"{name}={str(value)[:60]}: must be an integer") from None


def _evaluate(model, points, degree, kind, coords, data_dir, allow_outside_validity, frames):
    flat, shape = _points(points)
    ned, ecef, inertial = _magsim._field(
        os.fspath(model), *flat, degree=None if degree is None else _integer("degree", degree), kind=kind, coords=coords,
        data_dir=None if data_dir is None else os.fspath(data_dir),
        allow_outside_validity=bool(allow_outside_validity), frames=frames)
    return [a.reshape(shape + (3,)) if frames or a is ned else a for a in (ned, ecef, inertial)]


def field(model, decimal_year, lat_deg, lon_deg, alt_km, *, degree=None, kind=None, coords="geodetic",
          data_dir=None, allow_outside_validity=False):
    """The main field in the local North-East-Down frame [nT], as `magsim field` computes it.

    model:         a model name (IGRF14, IGRF13, IGRF12, WMM2025, WMM2020, …) or the path of a .SHC /
                   .COF coefficient file.
    decimal_year:  epoch of each point [year, decimal], within the model's validity window unless
                   allow_outside_validity (then extrapolated, with a warning on stderr).
    lat_deg:       latitude [deg] in [-90, 90]: geodetic (WGS-84) or geocentric as `coords` says.
    lon_deg:       east longitude [deg], any finite value.
    alt_km:        height above the WGS-84 ellipsoid [km] in [-1000, 40000] (coords="geodetic"), or
                   the distance from the Earth's centre [km] (coords="geocentric").
    degree:        truncation degree ≥ 1 (at most the file's); exclusive with `kind`.
    kind:          a named truncation ("dipole", "centered_dipole", …; docs/field.md); None and no
                   degree: the full model.
    coords:        "geodetic" or "geocentric": the frame of the inputs and of the NED axes.
    data_dir:      a directory searched first for a model name (then $MAGSIM_DATA_DIR, the
                   installation's data, the repository's data/).

    The point arguments are scalars or arrays that broadcast (NumPy rules) to one shape S; the
    result has shape S + (3,): [..., 0] north, [..., 1] east, [..., 2] down, in nT — (N, 3) for 1-D
    inputs of length N. Every point is checked before any is computed (InputError names the
    argument and index, e.g. "lat_deg[3] = 95: must be within [-90, 90]").
    """
    return _evaluate(model, (decimal_year, lat_deg, lon_deg, alt_km), degree, kind, coords, data_dir,
                     allow_outside_validity, frames=False)[0]


def field_frames(model, decimal_year, lat_deg, lon_deg, alt_km, *, degree=None, kind=None, coords="geodetic",
                 data_dir=None, allow_outside_validity=False):
    """The field of `field` in three frames: a dict of arrays of shape S + (3,) [nT].

    "ned":      as field() returns it (north, east, down of the input coordinates);
    "ecef":     Earth-centred, Earth-fixed (x to lon 0 on the equator, z to the north pole);
    "inertial": the ECEF vector rotated by the Greenwich mean sidereal angle (IAU 1982) of the point's
                decimal year taken as UTC — magsim's inertial frame I, from E by Earth rotation only.
    Arguments as for field().
    """
    ned, ecef, inertial = _evaluate(model, (decimal_year, lat_deg, lon_deg, alt_km), degree, kind, coords,
                                    data_dir, allow_outside_validity, frames=True)
    return {"ned": ned, "ecef": ecef, "inertial": inertial}


def _config(config, name="config"):
    if isinstance(config, dict):
        return config
    try:
        return os.fspath(config)
    except TypeError:
        raise InputError(f"{name}: a path or a dict, not {type(config).__name__}") from None


def _sets(set):  # noqa: A002 (the keyword mirrors the CLI's --set)
    if isinstance(set, (str, bytes)):
        set = [set]
    flags = []
    for flag in set:
        if not isinstance(flag, str):
            raise InputError(f"set: each override is a 'dotted.key=VALUE' string, not {type(flag).__name__}")
        flags.append(flag)
    return flags


class Result:
    """What `magsim run` writes, in memory.

    summary:  the summary.json dict (metrics per loop, penalties, the resolved scenario; units in the
              key names; NaN values are None, as null in the file).
    logs:     {loop name: {CSV column name: values}}: each numeric column a float64 array in the CSV's
              unit (the name's suffix: _s, _deg, _nT, _Am2, …), the `mode` column (with flight modes)
              a list of str. Empty when output.log_interval_s is 0. With output.log_digits 17 the
              CSV holds exactly these numbers.
    penalty:  summary["penalty_percent"]: the dipole loop's penalties against the igrf loop [%]
              (roll, yaw, roll_yaw, dipole_effort, dipole_energy; None where not computed, with a note).
    files:    the files written (empty without `output`).
    """

    def __init__(self, summary, logs, files):
        self.summary = summary
        self.logs = logs
        self.penalty = summary.get("penalty_percent", {})
        self.files = list(files)

    def __repr__(self):
        loops = ", ".join(loop["name"] for loop in self.summary.get("loops", []))
        return f"<magsim.Result of {self.summary.get('config_file', '')}, loops: {loops}>"


def run(config, *, set=(), output=None):  # noqa: A002
    """Runs a closed-loop scenario, as `magsim run CONFIG [--set …] [--output DIR]` does.

    config:  the path of a scenario YAML file, or a dict with that file's content (sections as keys,
             the same key names and units; relative paths in it are taken from the working
             directory; messages name it "<dict>" and the dotted key).
    set:     overrides, each "dotted.key=VALUE" with VALUE in YAML (as --set), e.g.
             ["duration_s=600", "output.log_interval_s=0"]; a single string is one override.
    output:  a directory to write what the CLI writes (loop logs, summary.json, summary.csv,
             scenario.yaml; the directory is replaced as a whole when the run is complete). None:
             nothing is written.
    Returns a Result. Raises InputError for a bad configuration, KeyboardInterrupt on Ctrl-C (then
    nothing is written).
    """
    out = None if output is None else os.fspath(output)
    text, logs, files = _magsim._run(_config(config), _sets(set), out)
    return Result(json.loads(text), logs, files)


def check(config, *, set=()):  # noqa: A002
    """The resolved scenario and the loops' models as `magsim run --check` prints them (a dict), after
    every check a run makes before its first step; nothing is run or written. Arguments as run()."""
    return json.loads(_magsim._check(_config(config), _sets(set)))


def orbit(config, *, set=(), interval_s=None):  # noqa: A002
    """The scenario's orbit from its epoch to epoch + duration_s, as `magsim orbit` writes it.

    interval_s:  the sample interval [s] in (0, duration_s]; None (not given): output.log_interval_s
                 (step_s when that is 0). A given 0 is refused, as `--interval-s 0` is. At most 1e7
                 samples.
    Returns {column: values}: "time_s" [s], "utc" (ISO-8601 strings), position and velocity in the
    inertial frame I (x_I_km … vz_I_km_s) and in ECEF (x_E_km … vz_E_km_s) [km, km/s], WGS-84
    latitude_deg, longitude_deg [deg] and altitude_km [km], the Sun from the Earth's centre in I
    (sun_x_I_km … sun_z_I_km) [km] and the illuminated fraction [-]. Arguments as run().
    """
    interval = None
    if interval_s is not None:
        try:
            interval = float(interval_s)
        except (TypeError, ValueError):
            raise InputError(f"interval_s={str(interval_s)[:60]}: must be a number") from None
    return _magsim._orbit(_config(config), _sets(set), interval)


def _table(path):
    """A CSV file as {column: values}: float64 arrays for columns of numbers (an empty cell is NaN,
    as runs.csv leaves a value that does not exist empty), lists of str for the others."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    table = {}
    for k, name in enumerate(header):
        cells = [row[k] for row in body]
        try:
            table[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
        except ValueError:
            table[name] = cells
    return table


class CampaignResult:
    """What `magsim mc` writes, in memory.

    runs:     runs.csv as {column: values} (one entry per run, in run order; numeric columns float64
              arrays in the unit of the column name's suffix, text columns lists of str).
    summary:  the campaign's summary.json dict (distributions, groups, the campaign's inputs).
    files:    the files written (empty without `output`).
    """

    def __init__(self, runs, summary, files):
        self.runs = runs
        self.summary = summary
        self.files = files

    def __repr__(self):
        return f"<magsim.CampaignResult {len(next(iter(self.runs.values()), []))} runs>"


def mc(spec, *, runs=None, threads=None, set=(), output=None):  # noqa: A002
    """Runs a Monte Carlo campaign, as `magsim mc SPEC [--runs N] [--threads T] [--set …] --output DIR`.

    spec:     the path of a campaign YAML file (configs/mc_*.yaml; docs/montecarlo.md), or a dict
              with that file's content (the same keys; `base` and tle_catalog files relative to
              the working directory; messages name it "<dict>" and the dotted key).
    runs:     the number of runs, 1 to 10⁷ (replaces the file's `runs`); None: the file's.
    threads:  worker threads, 0 to 1024; None or 0: all cores. Results do not depend on it.
    set:      overrides applied to every run's scenario, as run()'s.
    output:   a directory for the CLI's files (journal, runs.csv, summary.json, histogram.csv); None:
              a temporary directory, removed afterwards.
    Returns a CampaignResult. Raises InputError for a bad campaign; on Ctrl-C no new run starts, the
    runs under way finish (and are journalled in `output`, which --resume continues) and
    KeyboardInterrupt is raised.
    """
    path = _config(spec, "spec")
    count = None if runs is None else _integer("runs", runs)
    workers = 0 if threads is None else _integer("threads", threads)
    if not 0 <= workers <= 1024:
        raise InputError(f"threads={workers}: must be within [0, 1024]")

    def collect(directory):
        _magsim._mc(path, _sets(set), count, workers, directory)
        with open(os.path.join(directory, "summary.json")) as f:
            summary = json.load(f)
        return _table(os.path.join(directory, "runs.csv")), summary

    if output is not None:
        directory = os.fspath(output)
        table, summary = collect(directory)
        files = [os.path.join(directory, name) for name in ("runs.csv", "summary.json", "histogram.csv")]
        return CampaignResult(table, summary, files)
    with tempfile.TemporaryDirectory(prefix="magsim-mc-") as directory:
        table, summary = collect(os.path.join(directory, "campaign"))
    return CampaignResult(table, summary, [])
