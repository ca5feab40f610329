"""A bearing's nonlinear film as a model holds it (:class:`FilmSource`): its file, read only when a nonlinear run
asks, and its movable pads' motion.  No film is solved or tabulated here (that is
:mod:`antiresonance.bearings.film_table`), so a model loads without the compiled kernels."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ..errors import require

if TYPE_CHECKING:
    from .geometry import JournalBearing
    from .grid import Grid


@dataclass(frozen=True, eq=False)
class FilmSource:
    """A bearing's nonlinear film as a model holds it: ``read()`` → (geometry, grid), called only when a
    nonlinear-film run asks (a model file's bearing file is read then, not when the model is loaded), ``name``
    the file (and ``overrides``, KEY=VALUE) it reads, and its movable pads' motion: ``pad_amplitude`` d0 (m)
    and one phase per pad (``pad_phases_deg``), d0 sin(Ω_ex t + phase).  The canonical form of a model
    (:mod:`antiresonance.models.canonical`) holds the file's name and overrides, not the reader."""

    read: Callable[[], tuple[JournalBearing, Grid]] = field(metadata={"canonical": False})
    name: str = ""
    overrides: tuple[str, ...] = ()
    pad_amplitude: float = 0.0
    pad_phases_deg: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        require(math.isfinite(self.pad_amplitude) and self.pad_amplitude >= 0, "pad_amplitude", self.pad_amplitude,
                "must be ≥ 0 m")

    def geometry(self) -> tuple[JournalBearing, Grid]:
        """(geometry, grid); the pad amplitude checked against the clearance."""
        geometry, grid = self.read()
        require(self.pad_amplitude < geometry.clearance, "pad_amplitude", self.pad_amplitude,
                f"must be below the clearance c = {geometry.clearance:g} m of {self.name or geometry.name}")
        return geometry, grid
