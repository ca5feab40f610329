"""Reynolds speed tables cached on disk by content, so that loading a model on geometry bearings twice is instant.

The key is the SHA-256 of the geometry (every pad; not its name), the load, the grid, the speeds and the code
version (the package version and the source text of the modules that compute the table), so a change to any of them
computes afresh.  Tables are CSV files (exact ``repr`` floats, read without xarray) named ``<key>.csv`` in
``$ANTIRESONANCE_CACHE`` (default ``$XDG_CACHE_HOME/antiresonance/bearings``, else
``~/.cache/antiresonance/bearings``).  A folder that cannot be written only costs the caching.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
from importlib import resources
from pathlib import Path

from .. import __version__
from ..bearings.geometry import JournalBearing
from ..bearings.grid import Grid
from ..bearings.speed_table import SpeedTable
from .bearing_table import read_bearing_table, write_bearing_table

SOURCES = {"antiresonance.bearings": ("geometry.py", "reynolds.py", "equilibrium.py", "coefficients.py",
                                      "short_bearing.py", "fluid_film.py", "speed_table.py"),
           "antiresonance.solvers": ("reynolds_kernels.py",)}


def cache_dir() -> Path:
    """The folder of cached tables (module docstring)."""
    if os.environ.get("ANTIRESONANCE_CACHE"):
        return Path(os.environ["ANTIRESONANCE_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "antiresonance" / "bearings"


def code_version() -> str:
    """Package version and a digest of the source of the table's computation."""
    digest = hashlib.sha256(__version__.encode())
    for package, names in SOURCES.items():
        for name in names:
            digest.update((resources.files(package) / name).read_bytes())
    return digest.hexdigest()


def table_key(geometry: JournalBearing, load, grid: Grid, speeds) -> str:
    """Content hash of what the table depends on (the geometry's name and kind are labels, not content)."""
    shape = {key: value for key, value in dataclasses.asdict(geometry).items() if key not in ("name", "kind")}
    content = {"geometry": shape, "load": [float(w) for w in load],
               "grid": dataclasses.asdict(grid), "speeds": [float(w) for w in speeds], "code": code_version()}
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()


def cached_table(geometry: JournalBearing, load, grid: Grid, speeds, extrapolate: str = "error"
                 ) -> tuple[SpeedTable, bool]:
    """(the Reynolds table of ``geometry`` under ``load`` (N) on ``grid`` at ``speeds`` (rad/s), whether it
    came from the cache).  The solver (and SciPy) is imported only when the table is not cached."""
    path = cache_dir() / f"{table_key(geometry, load, grid, speeds)}.csv"
    name = geometry.name or geometry.kind
    if path.is_file():
        return dataclasses.replace(read_bearing_table(path, extrapolate), name=name), True
    from ..bearings.fluid_film import FluidFilmBearing

    table = FluidFilmBearing(geometry, load, grid).table(speeds)
    try:
        write_bearing_table(table, path)
    except OSError:
        pass
    return dataclasses.replace(table, extrapolate=extrapolate, name=name), False


FILM_SOURCES = ("film_table.py", "film_table_kernels.py")


def cached_film_table(geometry: JournalBearing, grid: Grid, announce=None):
    """The :class:`~antiresonance.bearings.film_table.FilmTable` of ``geometry`` on ``grid``, built once and kept
    as ``film-<key>.npz`` beside the speed tables (same key rule, the table's own modules included);
    ``announce`` (a callable) is told before a table is built (tens of seconds)."""
    import numpy as np

    from ..bearings import film_table

    digest = hashlib.sha256(table_key(geometry, (), grid, ()).encode())
    for name in FILM_SOURCES:
        package = "antiresonance.bearings" if name == "film_table.py" else "antiresonance.solvers"
        digest.update((resources.files(package) / name).read_bytes())
    path = cache_dir() / f"film-{digest.hexdigest()}.npz"
    resolution = film_table.Resolution()
    if path.is_file():
        with np.load(path) as stored:
            # a file of another resolution was written by a process running other code under this key: rebuilt
            if tuple(stored["resolution"]) == dataclasses.astuple(resolution):
                return film_table.FilmTable(geometry, grid, resolution, stored["shapes"], stored["pads"],
                                            stored["values"], stored["sweeps"])
    if announce is not None:
        announce(f"building the film table of {geometry.name or geometry.kind} (once: cached in {cache_dir()})")
    table = film_table.build(geometry, grid, resolution)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_suffix(".partial.npz")
        np.savez(partial, resolution=np.array(dataclasses.astuple(table.resolution)), shapes=table.shapes,
                 pads=table.pads, values=table.values, sweeps=table.sweeps)
        os.replace(partial, path)
    except OSError:
        pass
    return table
