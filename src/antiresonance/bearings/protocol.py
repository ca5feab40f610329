r"""The bearing a rotor sees: one contract for constant, tabulated and Reynolds bearings.

A *bearing* is anything that answers, at a journal speed Ω (rad/s), the 2×2 film stiffness K (N/m) and damping
C (N·s/m) on (y, z) — y vertical (up), z horizontal, restoring (:mod:`antiresonance.bearings.frames`):

.. math::

    \begin{bmatrix}F_Y\\F_Z\end{bmatrix} = -K(\Omega)\begin{bmatrix}y_j\\z_j\end{bmatrix}
    - C(\Omega)\begin{bmatrix}\dot y_j\\\dot z_j\end{bmatrix}.

Implementations:

=================================================  =============================================================
:class:`~antiresonance.bearings.linear.LinearBearing`          constant K, C at every speed
:class:`~antiresonance.bearings.speed_table.SpeedTable`        K, C tabulated over speed, linear or PCHIP between
:class:`~antiresonance.bearings.fluid_film.FluidFilmBearing`   a Reynolds geometry under a load, solved at the speed
=================================================  =============================================================

A new kind of bearing implements :class:`Bearing`: ``name``, ``speed_range``, ``coefficients(speed)`` and
``breakpoints()``, the piecewise-linear form in speed that the compiled run-up kernels interpolate (exact for
a linear table, within a stated tolerance for a PCHIP one, one point for a constant bearing).
:meth:`~antiresonance.bearings.speed_table.SpeedTable.sampled` turns any bearing into a table, so a Reynolds
result *is* a bearing a rotor can use.

The periodic part of an adjustable bearing — its coefficients varying at the pad frequency Ω_ex — is not a
property of the bearing but of how it is driven: an :class:`~antiresonance.bearings.excitation.Excitation`
per bearing (or one for the whole rotor), see :mod:`antiresonance.bearings.periodic`.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Bearing(Protocol):
    """The contract of a bearing (module docstring).

    ``speed_range`` is the closed interval (rad/s) on which ``coefficients`` answers; outside it
    ``coefficients`` raises :class:`~antiresonance.errors.InputError` naming the bearing and the range (unless
    the bearing was built to hold its end values).  ``breakpoints()`` returns ``(speeds (n,), K (n, 2, 2),
    C (n, 2, 2))`` whose linear interpolation, held constant beyond the ends, is the bearing."""

    name: str

    @property
    def speed_range(self) -> tuple[float, float]: ...

    def coefficients(self, speed: float) -> tuple[np.ndarray, np.ndarray]: ...

    def breakpoints(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...


def coefficients_over(bearing: Bearing, speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(K (m, 2, 2), C (m, 2, 2)) of ``bearing`` at each of ``speeds`` rad/s: one vectorised interpolation for a
    table (:meth:`~antiresonance.bearings.speed_table.SpeedTable.rows`, on its ``speed_range``: a speed outside
    gets ``coefficients``' own error), else ``coefficients`` at each speed."""
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if hasattr(bearing, "rows") and speeds.size:
        low, high = bearing.speed_range
        outside = ~(np.isfinite(speeds) & (speeds >= low) & (speeds <= high))
        if outside.any():
            bearing.coefficients(float(speeds[outside][0]))  # raises the InputError naming the bearing and range
        rows = bearing.rows(speeds)
        return rows[:, :4].reshape(-1, 2, 2), rows[:, 4:].reshape(-1, 2, 2)
    pairs = [bearing.coefficients(float(w)) for w in speeds]
    return (np.array([k for k, _ in pairs]).reshape(-1, 2, 2), np.array([c for _, c in pairs]).reshape(-1, 2, 2))
