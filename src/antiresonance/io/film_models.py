"""What a study or design on the nonlinear film needs beside the model: each film's table, the static loads the
films carry, and the same line on linear speed tables of those films under those loads (so that a linear law and
the nonlinear film differ only in what the film is)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .bearing_cache import cached_film_table, cached_table

TABLE_SPEEDS = 17


@dataclass(frozen=True, eq=False)
class FilmSetup:
    """``geometries`` [(geometry, grid)], ``tables`` their film tables, ``loads`` (W_y, W_z) N each (the static
    reactions), ``linear_line`` the line with each bearing's speed table of its film under its load (None for a
    Jeffcott rotor)."""

    geometries: list
    tables: list
    loads: list
    linear_line: object


def film_setup(line, speed_start: float, speed_end: float) -> FilmSetup:
    """The :class:`FilmSetup` of shaft line ``line`` (every bearing with a film) over [speed_start, speed_end]
    rad/s; of a Jeffcott rotor with a ``film``, its one film carrying half the weight and no ``linear_line`` (its
    linear laws are the film run-up's own, :mod:`antiresonance.analysis.transient.film_stepper`)."""
    from ..analysis.transient.film_stepper import film_geometries, film_loads
    from ..models.jeffcott import JeffcottRotor

    geometries = film_geometries(line)
    tables = [cached_film_table(geometry, grid) for geometry, grid in geometries]
    if isinstance(line, JeffcottRotor):
        return FilmSetup(geometries, tables, [line.bearing_load()], None)
    loads = film_loads(line)
    speeds = np.linspace(speed_start, speed_end, TABLE_SPEEDS)
    linear_line = replace(line, bearings=tuple(
        replace(b, bearing=cached_table(geometry, load, grid, speeds, "hold")[0])
        for b, (geometry, grid), load in zip(line.bearings, geometries, loads, strict=True)))
    return FilmSetup(geometries, tables, loads, linear_line)
