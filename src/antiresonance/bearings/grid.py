"""The finite-difference grid and projected-SOR settings of the Reynolds film (:class:`Grid`), apart from the
solver (:mod:`antiresonance.bearings.reynolds`) so that a model file is read without the compiled kernels."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import require

MIN_THETA = 24  # nodes per 360° below which the film is not resolved
MIN_AXIAL = 4   # cells over the half length
MIN_TOL = 1e-15  # the smallest projected-SOR tolerance double precision can meet (a few ulp of max p̄)


@dataclass(frozen=True)
class Grid:
    """Finite-difference grid and solver settings.

    Parameters
    ----------
    n_theta : int
        Cells per 360° in θ (each pad gets its share, at least 8 cells).
    n_axial : int
        Cells over the half length 0 ≤ z ≤ L/2 (mid-plane symmetry).
    tol : float
        Projected-SOR stopping tolerance: max |Δp̄| per sweep ≤ tol · max p̄.
    max_sweeps : int
    cavitation : bool
        Reynolds condition p ≥ 0 (True, default) or the full-Sommerfeld film with negative pressures.
    """

    n_theta: int = 90
    n_axial: int = 10
    tol: float = 1e-10
    max_sweeps: int = 50000
    cavitation: bool = True

    def __post_init__(self) -> None:
        require(isinstance(self.n_theta, int) and self.n_theta >= MIN_THETA, "n_theta", self.n_theta,
                f"grid too coarse: need at least {MIN_THETA} cells per 360°")
        require(isinstance(self.n_axial, int) and self.n_axial >= MIN_AXIAL, "n_axial", self.n_axial,
                f"grid too coarse: need at least {MIN_AXIAL} cells over the half length")
        require(math.isfinite(self.tol) and MIN_TOL <= self.tol < 1e-3, "tol", self.tol,
                f"must be in [{MIN_TOL:g}, 1e-3) (below {MIN_TOL:g} rounding errors of the sweep exceed it)")
        require(isinstance(self.max_sweeps, int) and self.max_sweeps >= 100, "max_sweeps", self.max_sweeps,
                "must be an integer ≥ 100")

    def refined(self, factor: int = 2) -> "Grid":
        return Grid(self.n_theta * factor, self.n_axial * factor, self.tol, self.max_sweeps, self.cavitation)
