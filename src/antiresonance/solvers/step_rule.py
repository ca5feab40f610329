r"""How every time integration of this package chooses its fixed step: :class:`StepControl` and :func:`step_rule`.

Written once for the run-ups (:mod:`antiresonance.analysis.transient`) and the Floquet monodromy propagation
(:func:`antiresonance.analysis.periodic.floquet.steps_per_period`):

.. math::

    h = \min\Bigl(\frac{\kappa}{\max|\lambda|},\; \frac{2\pi}{N\,\omega_{max}}\Bigr), \qquad
    \omega_{max} = \max(\omega_{forcing},\; \max|\mathrm{Im}\,\lambda|),

λ the eigenvalues that bound an explicit method's step (none for an unconditionally stable one), κ =
``stability_factor``, N = ``points_per_period`` and :math:`\omega_{forcing}` the fastest forcing: for a run-up
:math:`\max(\Omega_{end}, H\,\Omega_{ex})`, H the number of harmonics of the excitation law (its
``harmonics``) when the bearings are modulated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import require


@dataclass(frozen=True)
class StepControl:
    """How we integrate: the step rule (module docstring) or a fixed ``step`` in s."""

    points_per_period: float = 16.0
    stability_factor: float = 2.0
    step: float | None = None

    def __post_init__(self) -> None:
        require(math.isfinite(self.points_per_period) and self.points_per_period >= 8, "points_per_period",
                self.points_per_period, "must be ≥ 8")
        require(math.isfinite(self.stability_factor) and 0 < self.stability_factor <= 2.5, "stability_factor",
                self.stability_factor, "must be in (0, 2.5] (RK4 is unstable beyond about 2.78)")
        if self.step is not None:
            require(math.isfinite(self.step) and self.step > 0, "step", self.step, "must be > 0 s")

    def halved(self) -> "StepControl":
        """The same rule at half the step."""
        if self.step is not None:
            return StepControl(self.points_per_period, self.stability_factor, self.step / 2)
        return StepControl(2 * self.points_per_period, self.stability_factor / 2)


@dataclass(frozen=True)
class StepRule:
    """The quantities that set the step (module docstring): max|λ| (1/s, 0 when no stability bound applies),
    ω_max (rad/s), κ and N."""

    lambda_max: float
    omega_max: float
    stability_factor: float
    points_per_period: float

    @property
    def step(self) -> float:
        """h, s."""
        h_accuracy = 2 * math.pi / (self.points_per_period * self.omega_max)
        if self.lambda_max <= 0:
            return h_accuracy
        return min(self.stability_factor / self.lambda_max, h_accuracy)

    def steps_over(self, span: float) -> int:
        """The number of steps of at most h that cover ``span`` s."""
        accuracy = math.ceil(self.points_per_period * span * self.omega_max / (2 * math.pi))
        if self.lambda_max <= 0:
            return accuracy
        return max(math.ceil(span * self.lambda_max / self.stability_factor), accuracy)

    @property
    def limited_by(self) -> str:
        if self.lambda_max <= 0:
            return "accuracy"
        accuracy = 2 * math.pi / (self.points_per_period * self.omega_max)
        return "stability" if self.stability_factor / self.lambda_max < accuracy else "accuracy"


def step_rule(points_per_period: float, stability_factor: float, frequencies, eigenvalues=()) -> StepRule:
    """The :class:`StepRule` for forcing ``frequencies`` (rad/s) and the arrays of ``eigenvalues`` (1/s) that
    bound the step (e.g. the system's at each extreme of the modulation; none for an unconditionally stable
    method)."""
    lam_max, omega_modes = 0.0, 0.0
    for lam in eigenvalues:
        lam = np.asarray(lam)
        lam_max = max(lam_max, float(np.max(np.abs(lam))))
        omega_modes = max(omega_modes, float(np.max(np.abs(lam.imag))))
    return StepRule(lam_max, max(max(frequencies), omega_modes), stability_factor, points_per_period)
