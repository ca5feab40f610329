"""Bearing speed tables on disk: NetCDF (``.nc``) or CSV (``.csv``), exactly as ``antiresonance bearing --out``
writes them, and back as a :class:`~antiresonance.bearings.speed_table.SpeedTable`."""

from __future__ import annotations

from pathlib import Path

from ..bearings.speed_table import SpeedTable
from ..errors import InputError
from .results import with_provenance, write_netcdf, write_text
from .toml_input import read_input

SUFFIXES = (".nc", ".csv")


def _suffix(path: Path, key: str) -> str:
    if path.suffix not in SUFFIXES:
        raise InputError(key, str(path), f"a bearing table is {' or '.join(SUFFIXES)}")
    return path.suffix


def read_bearing_table(path: str | Path, extrapolate: str = "error", key: str = "bearing table") -> SpeedTable:
    """The table in ``path`` (NetCDF or CSV by its suffix); errors name ``key``."""
    path = Path(path)
    suffix = _suffix(path, key)
    if suffix != ".csv" and not path.is_file():  # a CSV is checked by read_input, a NetCDF here
        raise InputError(key, str(path), "file not found or not a regular file")
    try:
        if suffix == ".csv":
            return SpeedTable.from_csv(read_input(path, key).decode("utf-8"), extrapolate)
        import xarray as xr

        with xr.open_dataset(path, engine="netcdf4") as dataset:
            return SpeedTable.from_xarray(dataset.load(), extrapolate)
    except InputError as error:
        raise InputError(key, str(path), f"{error.key} = {error.value!r}: {error.allowed}") from None
    except (OSError, ValueError) as error:
        raise InputError(key, str(path), f"not a readable bearing table: {error}") from None


def write_bearing_table(table: SpeedTable, path: str | Path, source: dict | None = None) -> Path:
    """Write ``table`` to ``path`` atomically, NetCDF (with the bearing file as provenance) or CSV."""
    path = Path(path)
    if _suffix(path, "--out") == ".csv":
        return write_text(table.to_csv(), path)
    return write_netcdf(with_provenance(table.to_xarray(), {}, source), path)
