r"""What a run-up is, how its step is chosen, and the contract of a run-up *stepper*.

A run-up is the machine's speed :math:`\Omega(t) = \Omega_s + \dot\Omega t` (:class:`RunUp`), integrated with a
fixed step (:class:`StepControl`).  One driver, :func:`antiresonance.analysis.transient.driver.integrate`, owns the
step count and guards, the amplitude limit, envelope, history, chunks and progress, the verdict and the
result; a **stepper** only advances the state of one kind of model.  Steppers today:
:class:`~antiresonance.analysis.transient.rk4_stepper.AssembledRK4` (RK4 on assembled matrices) and
:class:`~antiresonance.analysis.transient.ttmm.TransferNewmark` (Newmark steps swept over a shaft line's stations).
A new one (a nonlinear-bearing Newmark, an exponential integrator) is one file implementing :class:`Stepper`.

The step rule (:class:`~antiresonance.solvers.step_rule.StepControl`, :func:`~antiresonance.solvers.step_rule.step_rule`) is
written once for every time integration of the package, in :mod:`antiresonance.solvers.step_rule`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import numpy as np

from ...errors import require
from ...solvers.step_rule import StepControl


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
    are modulated, :func:`antiresonance.analysis.periodic.floquet.growth_rate`); whether its matrices depend on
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
