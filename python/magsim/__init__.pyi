# Type stubs of the magsim package; units in brackets (docs/python.md has the full reference).
from os import PathLike
from typing import Any, Mapping, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

class InputError(ValueError):
    """Bad input; the text is the CLI's message after "magsim: error: "."""

_Points = npt.ArrayLike  # scalars or arrays broadcasting to one shape S
_Config = str | PathLike[str] | Mapping[str, Any]
_Sets = str | Sequence[str]

def field(
    model: str | PathLike[str],   # model name (IGRF14, WMM2025, …) or .SHC/.COF path
    decimal_year: _Points,        # [year]
    lat_deg: _Points,             # geodetic or geocentric latitude [deg], [-90, 90]
    lon_deg: _Points,             # east longitude [deg]
    alt_km: _Points,              # height above WGS-84 [km] (geodetic) or radius [km] (geocentric)
    *,
    degree: int | None = ...,     # truncation degree ≥ 1
    kind: str | None = ...,       # named truncation (dipole, centered_dipole, …)
    coords: str = ...,            # "geodetic" | "geocentric"
    data_dir: str | PathLike[str] | None = ...,
    allow_outside_validity: bool = ...,
) -> npt.NDArray[np.float64]: ...  # shape S + (3,): north, east, down [nT]

def field_frames(
    model: str | PathLike[str],
    decimal_year: _Points,
    lat_deg: _Points,
    lon_deg: _Points,
    alt_km: _Points,
    *,
    degree: int | None = ...,
    kind: str | None = ...,
    coords: str = ...,
    data_dir: str | PathLike[str] | None = ...,
    allow_outside_validity: bool = ...,
) -> dict[str, npt.NDArray[np.float64]]: ...  # "ned", "ecef", "inertial": shape S + (3,) [nT]

class Result:
    summary: dict[str, Any]                          # summary.json
    logs: dict[str, dict[str, Any]]                  # loop → CSV column (unit suffix) → float64 array (or list[str] for mode)
    penalty: dict[str, Any]                          # summary["penalty_percent"] [%]
    files: list[str]                                 # written files (empty without output)

def run(config: _Config, *, set: _Sets = ..., output: str | PathLike[str] | None = ...) -> Result: ...
def check(config: _Config, *, set: _Sets = ...) -> dict[str, Any]: ...
def orbit(
    config: _Config,
    *,
    set: _Sets = ...,
    interval_s: float | None = ...,                  # [s]; None: output.log_interval_s or step_s
) -> dict[str, Any]: ...                             # time_s [s], utc (list[str]), *_km, *_km_s, *_deg
def data_search_path(data_dir: str = ...) -> list[str]: ...

class CampaignResult:
    runs: dict[str, Any]                             # runs.csv: column → float64 array (or list[str])
    summary: dict[str, Any]                          # the campaign's summary.json
    files: list[str]

def mc(
    spec: _Config,                                   # campaign YAML (configs/mc_*.yaml) or its content as a dict
    *,
    runs: int | None = ...,                          # 1 … 10⁷
    threads: int | None = ...,                       # 0 … 1024; 0/None: all cores
    set: _Sets = ...,
    output: str | PathLike[str] | None = ...,
) -> CampaignResult: ...
