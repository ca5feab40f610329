r"""The TTMM stepper: a shaft line's run-up by the Transient Transfer Matrix Method (paper section 4, ref. [35]).

Newmark average-acceleration steps, each solved by a transfer-matrix sweep over the stations (kernel
:mod:`antiresonance.solvers.ttmm`), with speed-dependent bearing coefficients modulated as in
:mod:`antiresonance.bearings.excitation`, gyroscopic moments at the current speed and the unbalance at the
angle :math:`\varphi = \int\Omega\,dt`.  :class:`TransferNewmark` is a
:class:`~antiresonance.analysis.transient.stepper.Stepper`; :func:`ttmm_run_up` runs it through the run-up driver
(:func:`antiresonance.analysis.transient.driver.integrate`).

Step rule: that of :mod:`antiresonance.analysis.transient.stepper` without a stability bound (the scheme is
unconditionally stable, so the stiff high modes of a finely lumped shaft cost nothing; ``stability_factor``
does not apply).  Newmark's period error is :math:`(\omega h)^2/12` (0.8% at N = 20 for the fastest forcing),
so step halving (:func:`antiresonance.analysis.transient.runup.peak_changes`) is the accuracy check.

:func:`newmark_reference` is the plain-NumPy reference of the kernel on the assembled matrices (dense
solve instead of the sweep); it also takes a nonlinear bearing force hook, iterated to convergence within
each step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...bearings.excitation import SAME, Excitation
from ...errors import InputError, require
from ...models.shaft_line import ShaftLine
from ...solvers.step_rule import StepControl, step_rule
from ...solvers.ttmm import TransferOperands, ttmm_chunk
from ...solvers.waveform import waveform_values
from ..linear.transfer_matrix import Chain, steady_amplitudes, steady_criticals
from ..periodic.floquet import growth_rate
from .driver import RunUpResult, integrate
from .stepper import RunUp, Steady, forcing_frequencies


def bearing_tables(line: ShaftLine, span: tuple[float, float] | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(table index per station (N,), common speed grid (ns,), coefficients (nt, ns, 8)).

    The piecewise-linear tables (carried over ``span`` = the run's (start, end) rad/s where one extrapolates
    linearly, :meth:`~antiresonance.models.shaft_line.StationBearing.table`) are resampled on the union of their
    breakpoints, which is exact.  Tables 0..nb-1 are the bearings'; a seal is added to the table of the bearing
    at its station, or is a table of its own after them (nt > nb) at a station without one."""
    bearing_of = -np.ones(line.n_stations, dtype=np.int64)
    rows = [b.table(span) for b in line.bearings] + [s.table(span) for s in line.seals]
    grid = np.unique(np.concatenate([r[:, 0] for r in rows])) if rows else np.zeros(1)
    tables = [np.column_stack([np.interp(grid, r[:, 0], r[:, c]) for c in range(1, 9)]) for r in rows]
    table = tables[:len(line.bearings)]
    for j, bearing in enumerate(line.bearings):
        k = line.index(bearing.station)
        require(bearing_of[k] < 0, "bearing.station", bearing.station, "one bearing per station")
        bearing_of[k] = j
    for seal, own in zip(line.seals, tables[len(line.bearings):]):
        k = line.index(seal.station)
        if bearing_of[k] >= 0:
            table[bearing_of[k]] = table[bearing_of[k]] + own
        else:
            bearing_of[k] = len(table)
            table.append(own)
    return bearing_of, grid, np.array(table).reshape(len(table), grid.size, 8)


def transfer_operands(line: ShaftLine, excitation: Excitation,
                      span: tuple[float, float] | None = None) -> TransferOperands:
    """The :class:`TransferOperands` of ``line``: scaled segment blocks, station M and G (the seals' added mass
    included), bearing and seal tables (:func:`bearing_tables`), waveforms and the unbalance u (real and imaginary
    parts, (N, 4)).  A seal's own table has a still waveform (a seal is not modulated); a seal at a bearing's
    station is refused when the bearings move (its coefficients would be modulated with the bearing's)."""
    chain = Chain.of(line)
    bearing_of, grid, table = bearing_tables(line, span)
    waves = excitation.coefficient_waves(len(line.bearings))
    beside = [seal.name for seal in line.seals if any(b.station == seal.station for b in line.bearings)]
    if beside and excitation.active:
        raise InputError("seal", beside[0], "at a bearing's station: the TTMM run-up would modulate it with the "
                                            "bearing's pads (run it with the bearings still, eps = 0, or move the "
                                            "seal to a station of its own)")
    extra = table.shape[0] - len(line.bearings)
    wave_rows, row, scale, force = waves.waves, waves.row, waves.scale, waves.force
    if extra:
        still = wave_rows.shape[0]  # a zero-amplitude row: no variation
        wave_rows = np.vstack([wave_rows, np.zeros((1, wave_rows.shape[1]))])
        row = np.vstack([row, np.full((extra, 8), still, dtype=np.int64)])
        scale = np.concatenate([scale, np.tile(SAME, (extra, 1, 1))]).astype(scale.dtype)
        force = np.vstack([force, -np.ones((extra, 2), dtype=force.dtype)])
    u = line.unbalance_vector() / chain.scale[None, :]
    return TransferOperands(chain.blocks, chain.mass, chain.gyro, bearing_of, grid, table, wave_rows, row,
                            scale, force, np.ascontiguousarray(u.real), np.ascontiguousarray(u.imag))


@dataclass(frozen=True, eq=False)
class TransferState:
    """The TTMM stepper's state: scaled (q, q̇, q̈), (N, 4) each, and what the kernel integrates."""

    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    operands: TransferOperands
    runup: RunUp
    omega_ex: float
    h: float


def initial_state(operands: TransferOperands, runup: RunUp) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, q̇, q̈) at rest at t = 0: q = q̇ = 0, M q̈ = f(0), the unbalance and the pads' induced force at θ = 0
    (scaled, (N, 4) each)."""
    force0 = ((operands.force_re + 1j * operands.force_im)
              * (runup.speed_start**2 - 1j * runup.acceleration)).real
    for station in np.flatnonzero(operands.bearing_of >= 0):
        b = operands.bearing_of[station]
        for d in range(2):  # scaled by k_yy, k_zz (columns 0, 3 of the table)
            if operands.force_row[b, d] >= 0:
                stiffness = np.interp(runup.speed_start, operands.table_speeds, operands.table[b, :, 3 * d])
                force0[station, d] += stiffness * float(waveform_values(operands.waves[operands.force_row[b, d]], 0.0))
    zeros = np.zeros_like(operands.force_re)
    return zeros, zeros.copy(), np.linalg.solve(operands.mass, force0[:, :, None])[:, :, 0]


@dataclass(frozen=True, eq=False)
class TransferNewmark:
    """Newmark steps swept over the stations of ``line`` (module docstring).  ``criticals``: (label, rad/s)
    pairs to look for peaks at; default :func:`steady_criticals` of the steady transfer-matrix response."""

    line: ShaftLine
    criticals: tuple | None = None
    name: str = "ttmm"

    @property
    def station_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.line.outputs())

    @property
    def stations(self) -> np.ndarray:
        return np.array([[s.iy, s.iz] for s in self.line.outputs()], dtype=np.int64).reshape(-1, 2)

    @property
    def clearances(self) -> np.ndarray:
        return np.array([s.clearance for s in self.line.outputs()], dtype=float)

    @property
    def parameters(self) -> dict:
        return self.line.parameters()

    def step(self, excitation, runup: RunUp, control: StepControl) -> tuple[float, dict]:
        if control.step is not None:
            return control.step, {"rule": "fixed", "step_s": control.step, "solver": self.name}
        rule = step_rule(control.points_per_period, control.stability_factor, forcing_frequencies(excitation, runup))
        return rule.step, {"rule": "2pi/(N omega_max), Newmark average acceleration",
                           "omega_max_rad_s": rule.omega_max, "N": rule.points_per_period,
                           "limited_by": rule.limited_by, "solver": self.name}

    def steady(self, excitation, runup: RunUp) -> Steady:
        speeds = np.linspace(runup.speed_start, runup.speed_end, 801)
        amplitude = steady_amplitudes(self.line, speeds)
        criticals = steady_criticals(speeds, amplitude) if self.criticals is None else list(self.criticals)
        return Steady(speeds, amplitude[:, :, 2], criticals)

    def stable_step(self, excitation) -> float:
        return math.inf  # average-acceleration Newmark is unconditionally stable

    @property
    def speed_dependent(self) -> bool:
        return self.line.speed_dependent

    def growth_rate(self, speed: float, excitation) -> float:
        return growth_rate(self.line, excitation, speed)

    def start(self, excitation, runup: RunUp, h: float, initial_state_=None) -> tuple[TransferState, float]:
        require(initial_state_ is None, "initial_state", "given", "the TTMM run-up starts at rest")
        operands = transfer_operands(self.line, excitation, (runup.speed_start, runup.speed_end))
        q, v, a = initial_state(operands, runup)
        return TransferState(q, v, a, operands, runup, excitation.omega_ex, h), 0.0

    def advance(self, state: TransferState, begin: int, end: int, recorder) -> int:
        return ttmm_chunk(state.operands, state.runup.speed_start, state.runup.acceleration, state.omega_ex,
                          state.h, begin, end, state.q, state.v, state.a, recorder)


def ttmm_run_up(line: ShaftLine, excitation: Excitation, runup: RunUp, control: StepControl = StepControl(),
                history_interval: float | None = None, progress=None, chunks: int = 100,
                criticals=None) -> RunUpResult:
    """Integrate a run-up of ``line`` by TTMM (module docstring); ``criticals`` as :class:`TransferNewmark`."""
    line.require_speeds(runup.speed_start, runup.speed_end)  # the compiled kernel would hold a table's ends
    stepper = TransferNewmark(line, None if criticals is None else tuple(criticals))
    return integrate(stepper, excitation, runup, control, history_interval=history_interval, progress=progress,
                     chunks=chunks)


def newmark_reference(line: ShaftLine, excitation: Excitation, runup: RunUp, h: float, n_steps: int,
                      bearing_force=None, tolerance: float = 1e-10, iterations: int = 50) -> np.ndarray:
    r"""Plain-NumPy Newmark (average acceleration) on the assembled matrices; (n_steps + 1, n) displacements.

    ``bearing_force(t, q, v) -> (n,)`` is an optional extra (e.g. nonlinear film) force on the generalised
    coordinates; each step iterates :math:`q_{n+1} = A^{-1}(r + f_{nl}(q_{n+1}, \dot q_{n+1}))` until the
    change is below ``tolerance`` relative (fixed point, converging when the force's stiffness is small
    against the step's effective stiffness A)."""
    n = line.n_dof
    out = np.zeros((n_steps + 1, n))
    q, v = np.zeros(n), np.zeros(n)
    system0 = line.system(runup.speed_start)
    u = system0.unbalance

    def force(t):
        omega = runup.speed_start + runup.acceleration * t
        phi = runup.speed_start * t + 0.5 * runup.acceleration * t * t
        return (u * np.exp(1j * phi) * (omega**2 - 1j * runup.acceleration)).real

    a = np.linalg.solve(system0.mass, force(0.0) + (0.0 if bearing_force is None else bearing_force(0.0, q, v)))
    for step in range(n_steps):
        t1 = (step + 1) * h
        omega = runup.speed_start + runup.acceleration * t1
        system = line.system(omega)
        a_k, a_c = float(excitation.stiffness_factor(t1)), float(excitation.damping_factor(t1))
        mass, damping, stiffness = system.matrices(a_k, a_c)
        effective = stiffness + 4 / h**2 * mass + 2 / h * damping
        rhs = force(t1) + mass @ (4 / h**2 * q + 4 / h * v + a) + damping @ (2 / h * q + v)
        q1 = np.linalg.solve(effective, rhs)
        if bearing_force is not None:
            for _ in range(iterations):
                v1 = 2 / h * (q1 - q) - v
                new = np.linalg.solve(effective, rhs + bearing_force(t1, q1, v1))
                change = np.max(np.abs(new - q1)) / max(np.max(np.abs(new)), 1e-300)
                q1 = new
                if change < tolerance:
                    break
        a1 = 4 / h**2 * (q1 - q) - 4 / h * v - a
        v = v + h / 2 * (a + a1)
        q, a = q1, a1
        out[step + 1] = q
    return out
