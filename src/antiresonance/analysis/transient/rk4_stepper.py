r"""The RK4 stepper: a run-up of an assembled :class:`~antiresonance.models.system.RotorSystem` by the compiled
fixed-step kernel :func:`antiresonance.solvers.rk4.runup_chunk` (a :class:`~antiresonance.analysis.transient.stepper.Stepper`).

Step: the rule of :mod:`antiresonance.analysis.transient.stepper` with λ the eigenvalues of the system with its
bearing coefficients at their extreme modulation (1 ± ε), overdamped ones included; RK4 is stable to κ ≈ 2.78
on the negative real axis.  The defaults (N = 16, κ = 2) are the accuracy target: peak amplitudes within 1e-4
relative of the converged value (measured on the paper's full Jeffcott run-up: ≤ 1.1e-5 at ε = 0 and
≤ 5.8e-5 at ε = 0.8, against a run at N = 160, κ = 0.25), which
:func:`~antiresonance.analysis.transient.runup.check_convergence` verifies for any model by rerunning at half the step.
The stiff (overdamped) modes only need stability: once transients have decayed the solution is as smooth as
the forcing, so its local error is set by the forcing and modal frequencies, not by max|λ|.

The stable step (for telling a numerical blow-up from an unstable system) is the largest h for which every
decaying eigenvalue's :math:`h\lambda` lies in RK4's stability region :math:`|1 + z + z^2/2 + z^3/6 + z^4/24|
\le 1`.

The excitation is an :class:`~antiresonance.bearings.excitation.Excitation` or any law with
``kernel_matrices(system)`` returning the modulated matrices and their packed waveform rows (e.g.
:class:`~antiresonance.bearings.periodic.PeriodicCoefficients`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import require
from ...models.system import RotorSystem
from ...solvers.rk4 import AssembledOperands, runup_chunk
from ...solvers.sparse import sparse_rows
from ...solvers.step_rule import StepControl, step_rule
from ..linear.modes import critical_speeds, modes
from ..linear.response import unbalance_response
from ..periodic.floquet import growth_rate
from .stepper import RunUp, Steady, forcing_frequencies


def assembled_operands(system: RotorSystem, excitation) -> AssembledOperands:
    """The :class:`AssembledOperands` of ``system`` under ``excitation``: sparse M⁻¹K, M⁻¹C with their
    waveforms, and M⁻¹u."""
    require(not excitation.induces_force, "excitation.induced_force", "given",
            "the pads' induced force is applied by a shaft line's TTMM run-up only")
    mass, damping, stiffness = system.matrices()
    inv = np.linalg.inv(mass)
    k_terms, wave_k, c_terms, wave_c = excitation.kernel_matrices(system)
    force = inv @ system.unbalance
    return AssembledOperands(sparse_rows(inv @ stiffness, inv @ k_terms), wave_k,
                             sparse_rows(inv @ damping, inv @ c_terms), wave_c,
                             np.ascontiguousarray(force.real), np.ascontiguousarray(force.imag))


def extreme_eigenvalues(system: RotorSystem, excitation) -> list[np.ndarray]:
    """The system's eigenvalues (1/s) with the bearing coefficients unmodulated and at each extreme 1 ± ε."""
    factors = {(1.0, 1.0)}
    if excitation.active:
        for sk in (-1, 1):
            for sc in (-1, 1):
                factors.add((1 + sk * excitation.eps, 1 + sc * excitation.eps_damping))
    return [modes(system, a_k, a_c).eigenvalues for a_k, a_c in factors]


def rk4_stability_radius(angle: np.ndarray) -> np.ndarray:
    """Distance from 0 to the edge of RK4's stability region along the rays ``angle`` (rad, left half-plane)."""
    radii = np.linspace(1e-3, 4.0, 4000)
    z = radii[None, :] * np.exp(1j * np.asarray(angle, dtype=float))[:, None]
    growth = np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)
    outside = growth > 1 + 1e-12
    first = np.where(outside.any(axis=1), outside.argmax(axis=1), radii.size - 1)
    return radii[np.maximum(first - 1, 0)]


@dataclass(frozen=True, eq=False)
class AssembledState:
    """The RK4 stepper's state: x = [q, q̇] (m, m/s) and the kernel's rotating phasors."""

    x: np.ndarray
    phasors: np.ndarray
    operands: AssembledOperands
    runup: RunUp
    omega_ex: float
    h: float


class SystemStations:
    """The output stations of a stepper's assembled ``system``: names and (ns, 2) indices of y and z."""

    @property
    def station_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.system.stations)

    @property
    def stations(self) -> np.ndarray:
        return np.array([[s.iy, s.iz] for s in self.system.stations], dtype=np.int64).reshape(-1, 2)


@dataclass(frozen=True, eq=False)
class AssembledRK4(SystemStations):
    """RK4 on the assembled matrices of ``system`` (module docstring)."""

    system: RotorSystem
    name: str = "rk4"

    @property
    def clearances(self) -> np.ndarray:
        """The radial clearance at each station (m; inf where none is known)."""
        return np.array([s.clearance for s in self.system.stations], dtype=float)

    @property
    def parameters(self) -> dict:
        return dict(self.system.parameters)

    def step(self, excitation, runup: RunUp, control: StepControl) -> tuple[float, dict]:
        if control.step is not None:
            return control.step, {"rule": "fixed", "step_s": control.step}
        rule = step_rule(control.points_per_period, control.stability_factor,
                         forcing_frequencies(excitation, runup), extreme_eigenvalues(self.system, excitation))
        return rule.step, {"rule": "min(kappa/|lambda|max, 2pi/(N omega_max))", "lambda_max_per_s": rule.lambda_max,
                           "omega_max_rad_s": rule.omega_max, "kappa": rule.stability_factor,
                           "N": rule.points_per_period, "limited_by": rule.limited_by}

    def steady(self, excitation, runup: RunUp) -> Steady:
        speeds = np.linspace(runup.speed_start, runup.speed_end, 401)
        labelled = [(f"mode {k + 1}", float(w)) for k, w in enumerate(critical_speeds(self.system))]
        if excitation.active:
            labelled.append(("excitation", excitation.omega_ex))
        return Steady(speeds, unbalance_response(self.system, speeds).amplitude[:, :, 2], labelled)

    def stable_step(self, excitation) -> float:
        lam = np.concatenate(extreme_eigenvalues(self.system, excitation))
        lam = lam[(lam.real < 0) & (np.abs(lam) > 0)]
        if lam.size == 0:
            return np.inf
        return float(np.min(rk4_stability_radius(np.angle(lam)) / np.abs(lam)))

    speed_dependent = False  # the system is assembled at one speed

    def growth_rate(self, speed: float, excitation) -> float:
        return growth_rate(self.system, excitation, speed)

    def start(self, excitation, runup: RunUp, h: float, initial_state=None) -> tuple[AssembledState, float]:
        n = self.system.n_dof
        x = np.zeros(2 * n) if initial_state is None else np.array(initial_state, dtype=float)
        require(x.shape == (2 * n,), "initial_state", x.shape, f"must have {2 * n} entries [q, q̇]")
        state = AssembledState(x, np.full(6, np.nan), assembled_operands(self.system, excitation), runup,
                               excitation.omega_ex, h)
        return state, float(np.max(np.abs(x)))

    def advance(self, state: AssembledState, begin: int, end: int, recorder) -> int:
        return runup_chunk(state.operands, state.runup.speed_start, state.runup.acceleration, state.omega_ex,
                           state.h, begin, end, state.x, state.phasors, recorder)
