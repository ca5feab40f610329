r"""Finite-length Reynolds solver for a journal bearing of one or more pads.

The film force on the journal, for journal position :math:`(e_y, e_z)`, velocity :math:`(\dot e_y, \dot e_z)`
and pad displacements :math:`d_k` moving at :math:`\dot d_k`, is

.. math::

    \mathbf F = -\int_0^L\!\!\int_{pads} p\,(\cos\theta, \sin\theta)\,R\,d\theta\,dz
              = \frac{6\mu\omega R^4}{c^2}\,\bar{\mathbf F},

where p solves the isoviscous Reynolds equation with the Reynolds (Swift-Stieber) cavitation condition,
:math:`p \ge 0` and zero flux gradient at the film rupture boundary.  The method (central differences,
projected SOR) and its convergence criterion are described in :mod:`antiresonance.solvers.reynolds_kernels`;
the grid is a :class:`~antiresonance.bearings.grid.Grid`.  Velocities are made dimensionless with cω and enter through the squeeze term
:math:`12\mu\,\partial h/\partial t`; ω must be > 0.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import require
from ..solvers import reynolds_kernels as kernels
from .geometry import JournalBearing
from .grid import Grid


class FilmContact(ArithmeticError):
    """The journal (or a pad) touches the bore: the film thickness is ≤ 0 somewhere."""


class FilmNotConverged(ArithmeticError):
    """Projected SOR did not reach its tolerance within ``max_sweeps``."""


class FilmModel:
    """The discretised film of one bearing with its pressure field kept as a warm start between calls.

    Not thread-safe (it owns work arrays); create one per worker.
    """

    def __init__(self, bearing: JournalBearing, grid: Grid = Grid()):
        self.bearing = bearing
        self.grid = grid
        c = bearing.clearance
        if bearing.periodic:
            rows = [(0.0, 2 * math.pi / grid.n_theta, 1.0, 0.0, 0.0, 0.0, 0.0)]
            nt = [grid.n_theta]
        else:
            rows, nt = [], []
            for pad in bearing.pads:
                cells = max(8, math.ceil(grid.n_theta * pad.extent / (2 * math.pi)))
                cp = 1.0 / (1.0 - pad.preload)
                rows.append((pad.start, pad.extent / cells, cp, cp - 1.0, pad.centre_line,
                             pad.displacement / c, 0.0))
                nt.append(cells + 1)
        self.pads = np.array(rows, dtype=float)
        self.static_displacement = self.pads[:, 5].copy()
        self.nt = np.array(nt, dtype=np.int64)
        self.start = np.concatenate([[0], np.cumsum(self.nt)[:-1]]).astype(np.int64)
        self.nz = grid.n_axial
        self.dz = (bearing.length / bearing.diameter) / grid.n_axial
        total = int(self.nt.sum())
        self.pressure = np.zeros((total, self.nz))
        self._hn = np.zeros(total)
        self._hf3 = np.zeros(total)
        self._rhs = np.zeros(total)
        self._state = np.zeros(4)
        self._out = np.zeros(2)
        self.info = np.zeros(3)
        self.omegas = np.array([kernels.sor_factor(int(n), self.nz, row[1], self.dz, bearing.periodic)
                                for n, row in zip(self.nt, self.pads)])
        self.sweeps = 0
        self.solves = 0

    @property
    def base_displacements(self) -> np.ndarray:
        """Static pad displacements d_k, m."""
        return np.array([pad.displacement for pad in self.bearing.pads])

    def force_scale(self, speed: float) -> float:
        """6μωR⁴/c², N per unit dimensionless force."""
        b = self.bearing
        return 6.0 * b.viscosity * speed * b.radius ** 4 / b.clearance ** 2

    def dimensionless_force(self, position, velocity=(0.0, 0.0), displacement=None, rate=None) -> np.ndarray:
        """F̄ for journal position e/c, velocity ė/(cω), pad displacements d/c and rates ḋ/(cω) (per pad;
        ``None``: the bearing's static displacements, at rest).

        Raises :class:`FilmContact` or :class:`FilmNotConverged`."""
        self._state[0], self._state[1] = position
        self._state[2], self._state[3] = velocity
        if not self.bearing.periodic:
            self.pads[:, 5] = self.static_displacement if displacement is None else displacement
            self.pads[:, 6] = 0.0 if rate is None else rate
        g = self.grid
        kernels.film_force(self.pads, self.nt, self.start, self.nz, self.dz, self.bearing.periodic, self._state,
                           self.pressure, self._hn, self._hf3, self._rhs, self.omegas, g.tol, g.max_sweeps,
                           g.cavitation, self._out, self.info)
        self.sweeps += int(self.info[1])
        self.solves += 1
        status = int(self.info[0])
        if status == kernels.STATUS_CONTACT:
            self.pressure[:] = 0.0
            raise FilmContact(f"film thickness ≤ 0 at journal position e/c = ({position[0]:.4g}, "
                              f"{position[1]:.4g})")
        if status == kernels.STATUS_NOT_CONVERGED:
            raise FilmNotConverged(f"projected SOR did not converge to tol = {g.tol:g} in {g.max_sweeps} sweeps "
                                   f"per pad at e/c = ({position[0]:.4g}, {position[1]:.4g})")
        return self._out.copy()

    def force(self, speed: float, position, velocity=(0.0, 0.0), displacement=None, rate=None) -> np.ndarray:
        """Film force on the journal (F_y, F_z), N, for position (m), velocity (m/s), pad displacements (m)
        and pad velocities (m/s) at journal speed ω (rad/s, > 0)."""
        require(math.isfinite(speed) and speed > 0, "speed", speed, "must be > 0 rad/s")
        c = self.bearing.clearance
        scaled = (None if displacement is None else np.asarray(displacement, dtype=float) / c,
                  None if rate is None else np.asarray(rate, dtype=float) / (c * speed))
        return self.force_scale(speed) * self.dimensionless_force(
            np.asarray(position, dtype=float) / c, np.asarray(velocity, dtype=float) / (c * speed), *scaled)

    def pressure_field(self, speed: float) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per pad (θ nodes in rad, p in Pa on the half length, shape (nodes, n_axial)) of the last solve."""
        b = self.bearing
        scale = 6.0 * b.viscosity * speed * b.radius ** 2 / b.clearance ** 2
        return [(row[0] + row[1] * np.arange(n), scale * self.pressure[s:s + n].copy())
                for row, n, s in zip(self.pads, self.nt, self.start)]
