r"""What a run-up is, how its step is chosen, and the contract of a run-up *stepper*.

A run-up is the machine's speed :math:`\Omega(t) = \Omega_s + \dot\Omega t` (:class:`RunUp`), integrated with a
fixed step (:class:`StepControl`).  One driver, :func:`antiresonance.analysis.transient.integrate`, owns the
step count and guards, the amplitude limit, envelope, history, chunks and progress, the verdict and the
result; a **stepper** only advances the state of one kind of model.  Steppers today:
:class:`~antiresonance.analysis.rk4_stepper.AssembledRK4` (RK4 on assembled matrices) and
:class:`~antiresonance.analysis.ttmm.TransferNewmark` (Newmark steps swept over a shaft line's stations).
A new one (a nonlinear-bearing Newmark, an exponential integrator) is one file implementing :class:`Stepper`.

The step rule, written once for every time integration of this package (run-ups and the Floquet
monodromy propagation, :func:`antiresonance.analysis.floquet.steps_per_period`):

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
from typing import NamedTuple, Protocol

import numpy as np

from ..errors import require


@dataclass(frozen=True)
class RunUp:
    """What the machine does: Ω from ``speed_start`` to ``speed_end`` (rad/s) at ``acceleration`` (rad/s²).

    ``amplitude_limit`` (m, optional): an orbit radius that the run must not exceed (a bearing clearance, a
    seal gap); a run that reaches it stops and is reported as failed at that speed."""

    speed_start: float
    speed_end: float
    acceleration: float
    amplitude_limit: float | None = None

    def __post_init__(self) -> None:
        require(math.isfinite(self.speed_start) and self.speed_start >= 0, "speed_start", self.speed_start,
                "must be finite and ≥ 0 rad/s")
        require(math.isfinite(self.speed_end) and self.speed_end > self.speed_start, "speed_end",
                self.speed_end, f"must be finite and > speed_start = {self.speed_start} rad/s")
        require(math.isfinite(self.acceleration) and self.acceleration > 0, "acceleration", self.acceleration,
                "must be finite and > 0 rad/s²")
        if self.amplitude_limit is not None:
            require(math.isfinite(self.amplitude_limit) and self.amplitude_limit > 0, "amplitude_limit",
                    self.amplitude_limit, "must be a finite orbit radius > 0 m")

    @property
    def duration(self) -> float:
        """Simulated time, s."""
        return (self.speed_end - self.speed_start) / self.acceleration

    @property
    def revolutions(self) -> float:
        return (self.speed_start + self.speed_end) / 2 * self.duration / (2 * math.pi)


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


def forcing_frequencies(excitation, runup: RunUp) -> tuple[float, float]:
    """(Ω_end, H Ω_ex) of a run-up: the unbalance at the top speed and the excitation's highest harmonic
    (0 when the bearings are not modulated)."""
    return runup.speed_end, excitation.harmonics * excitation.omega_ex if excitation.active else 0.0


class Steady(NamedTuple):
    """A stepper's steady (unmodulated) unbalance response over the run-up: ``speeds`` (k,) rad/s,
    ``radius`` (k, ns) orbit radius of each output station, m, and the labelled ``criticals`` [(label, rad/s)]
    to look for peaks at."""

    speeds: np.ndarray
    radius: np.ndarray
    criticals: list


class Stepper(Protocol):
    """The contract of a run-up stepper (module docstring).

    **Given**: the excitation law, the :class:`RunUp` and the :class:`StepControl`; then the step h (s), an
    optional initial state and a :class:`~antiresonance.solvers.envelope.Recorder`.

    **Advances**: :meth:`advance` takes the steps ``[begin, end)`` of h of its compiled kernel, the step k
    running from t = k h to (k + 1) h, staging the displacements after each step
    (:func:`antiresonance.solvers.envelope.stage`, :func:`~antiresonance.solvers.envelope.drain`), and returns
    the next step to take (earlier than ``end`` when ``drain`` stopped the run).  Slicing a run into chunks
    must not change it.

    **Reports**: ``station_names`` and ``stations`` (the (ns, 2) indices of y and z of each output station in
    the displacement vector it stages); ``clearances`` (ns,) the radial clearance at each (m, inf where none is
    known: the run stops when an orbit passes it); ``parameters`` of the model; its step (:meth:`step`, the
    step rule applied to it, with a description); the steady response (:meth:`steady`); the largest step at
    which it is stable (:meth:`stable_step`, inf if unconditionally stable); the largest real part of the
    system at a speed (:meth:`growth_rate`: of its eigenvalues, or of its Floquet exponents when the bearings
    are modulated, :func:`antiresonance.analysis.floquet.growth_rate`); whether its matrices depend on
    speed (``speed_dependent``); and its ``name``.
    """

    name: str
    station_names: tuple[str, ...]
    stations: np.ndarray
    clearances: np.ndarray
    parameters: dict
    speed_dependent: bool

    def step(self, excitation, runup: RunUp, control: StepControl) -> tuple[float, dict]: ...

    def steady(self, excitation, runup: RunUp) -> Steady: ...

    def stable_step(self, excitation) -> float: ...

    def growth_rate(self, speed: float, excitation) -> float: ...

    def start(self, excitation, runup: RunUp, h: float, initial_state=None) -> tuple[object, float]:
        """(state, amplitude of the initial state in m) at t = 0."""

    def advance(self, state, begin: int, end: int, recorder) -> int: ...
