r"""A Reynolds bearing as the rotor sees it: a geometry under a static load, linearised at each speed.

:class:`FluidFilmBearing` implements :class:`~antiresonance.bearings.protocol.Bearing` by solving the finite-length
Reynolds film (:mod:`antiresonance.bearings.reynolds`) for the static equilibrium under ``load`` at the asked
speed and differentiating the film force there (:func:`~antiresonance.bearings.equilibrium.bearing_coefficients`):
exact, but one solve per call (15-50 ms on the default grid).  Rotor kernels therefore take its
:meth:`FluidFilmBearing.table` over the speeds of a run, a :class:`~antiresonance.bearings.speed_table.SpeedTable`
with the equilibrium of every speed, which is itself a bearing.  The film carries no load at rest: Ω > 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import require
from .equilibrium import bearing_coefficients, coefficient_table
from .frames import load_vector
from .geometry import JournalBearing
from .grid import Grid
from .reynolds import FilmModel
from .speed_table import SpeedTable


@dataclass(frozen=True, eq=False)
class FluidFilmBearing:
    """``geometry`` carrying ``load`` (W_y, W_z), N, solved on ``grid``; ``speeds`` (rad/s) are the breakpoints
    a rotor kernel tabulates it at (:meth:`breakpoints`)."""

    geometry: JournalBearing
    load: np.ndarray
    grid: Grid = Grid()
    speeds: np.ndarray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "load", load_vector(self.load))
        if self.speeds is not None:
            speeds = np.asarray(self.speeds, dtype=float).reshape(-1)
            require(speeds.size >= 1 and np.all(speeds > 0) and np.all(np.diff(speeds) > 0), "speeds",
                    speeds.tolist()[:5], "must be > 0 rad/s and strictly increasing")
            object.__setattr__(self, "speeds", speeds)

    @property
    def name(self) -> str:
        return self.geometry.name or self.geometry.kind

    @property
    def speed_range(self) -> tuple[float, float]:
        """Every speed Ω > 0 (the film needs motion to carry the load)."""
        return 0.0, math.inf

    def coefficients(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) at ``speed`` (rad/s, > 0) from one equilibrium solve."""
        result = bearing_coefficients(FilmModel(self.geometry, self.grid), float(speed), self.load)
        return result.stiffness, result.damping

    def table(self, speeds=None, progress=None) -> SpeedTable:
        """The coefficients at ``speeds`` (default: :attr:`speeds`), equilibrium included."""
        speeds = self.speeds if speeds is None else np.asarray(speeds, dtype=float)
        require(speeds is not None, "speeds", None, "a Reynolds bearing is tabulated at given speeds (rad/s)")
        return coefficient_table(FilmModel(self.geometry, self.grid), self.load, speeds, self.name, progress)

    def breakpoints(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.table().breakpoints()
