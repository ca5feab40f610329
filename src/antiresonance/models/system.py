r"""The assembled linear rotor-bearing system that every analysis works on.

.. math::

    M\ddot q + \bigl(C_r + a_C(t)\,C_b\bigr)\dot q + \bigl(K_r + a_K(t)\,K_b\bigr) q = f(t), \qquad
    f(t) = \operatorname{Re}\bigl[u\, e^{i\varphi(t)}\,(\Omega^2 - i\dot\Omega)\bigr]

* :math:`q` (n,) generalised displacements (m), y vertical and z horizontal at each station;
* :math:`K_r, C_r` the rotor's own (unmodulated) stiffness and damping, :math:`K_b, C_b` the assembled bearing
  matrices that the modulation multiplies by :math:`a_K = 1 + \varepsilon_K w`, :math:`a_C = 1 + \varepsilon_C w`;
* :math:`u` (n,) complex unbalance vector (kg·m), :math:`\varphi = \int\Omega\,dt` the angle of rotation.  An
  unbalance :math:`m\delta` at a station has :math:`u_y = i\,m\delta`, :math:`u_z = m\delta`, the paper's
  :math:`F_Y = -m\delta\Omega^2\sin\varphi`, :math:`F_Z = m\delta\Omega^2\cos\varphi` (eq. 1) plus the tangential
  term :math:`m\delta\dot\Omega(\cos\varphi, \sin\varphi)` that the paper neglects (relative size
  :math:`\dot\Omega/\Omega^2`, about 1e-4 at the 1st critical).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Station:
    """A named point of the rotor whose y and z displacements are outputs (indices into q); ``clearance``: the
    radial clearance of a bearing there, m (inf: none known), which a run-up's orbit must not pass."""

    name: str
    iy: int
    iz: int
    clearance: float = math.inf


def output_names(stations) -> list[str]:
    """Output names ``<station>_<y|z|r>`` of ``stations``, r being the orbit radius (or major semi-axis)."""
    return [f"{s.name}_{c}" for s in stations for c in ("y", "z", "r")]


@dataclass(frozen=True)
class BearingSlot:
    """Where one bearing's 2×2 (y, z) matrices enter the system: rows/columns (iy, iz), ``count`` identical
    bearings acting there (2 for the Jeffcott rotor's two journals moving alike)."""

    name: str
    iy: int
    iz: int
    count: float = 1.0


def place_bearings(n_dof: int, slots, per_slot) -> np.ndarray:
    """The n×n matrix with slot s's 2×2 matrix ``per_slot[s]`` (× its count) at its DOFs (y, z)."""
    out = np.zeros((n_dof, n_dof))
    for slot, matrix in zip(slots, per_slot, strict=True):
        index = [slot.iy, slot.iz]
        out[np.ix_(index, index)] += slot.count * np.asarray(matrix, dtype=float)
    return out


@dataclass(frozen=True, eq=False)
class RotorSystem:
    """Matrices of the linear rotor-bearing system (SI units); see the module docstring.

    A RotorSystem is also a model (:class:`~antiresonance.models.protocol.RotorModel`), fixed at the speed it
    was assembled for: :meth:`system` returns itself."""

    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    bearing_stiffness: np.ndarray
    bearing_damping: np.ndarray
    unbalance: np.ndarray
    stations: tuple[Station, ...]
    parameters: dict = field(default_factory=dict)
    bearing_slots: tuple[BearingSlot, ...] = ()

    @property
    def n_dof(self) -> int:
        return self.mass.shape[0]

    @property
    def dof_names(self) -> list[str]:
        """Output names ``<station>_<y|z|r>``, r being the orbit radius (or major semi-axis)."""
        return output_names(self.stations)

    speed_range = (0.0, math.inf)  # its matrices are those of one speed, used at every speed
    speed_dependent = False
    reference_speed = None

    def system(self, speed: float | None = None) -> "RotorSystem":
        """Itself: the matrices do not change with ``speed``."""
        return self

    def place_bearings(self, per_slot) -> np.ndarray:
        """The n×n matrix with slot s's 2×2 matrix ``per_slot[s]`` (× its count) at its DOFs."""
        return place_bearings(self.n_dof, self.bearing_slots, per_slot)

    def matrices(self, a_k: float = 1.0, a_c: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C, K) with the bearing matrices scaled by a_C and a_K."""
        return (self.mass, self.damping + a_c * self.bearing_damping,
                self.stiffness + a_k * self.bearing_stiffness)

    def state_matrix(self, a_k: float = 1.0, a_c: float = 1.0) -> np.ndarray:
        r"""First-order matrix A of :math:`\dot x = A x`, :math:`x = [q, \dot q]`."""
        mass, damping, stiffness = self.matrices(a_k, a_c)
        n = self.n_dof
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.eye(n)
        a[n:, :n] = -np.linalg.solve(mass, stiffness)
        a[n:, n:] = -np.linalg.solve(mass, damping)
        return a
