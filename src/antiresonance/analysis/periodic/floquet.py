r"""Floquet analysis of the rotor-bearing system with time-periodic bearing coefficients, at a fixed speed.

In first-order form :math:`x = [q, \dot q]` the free motion is

.. math::

    \dot x = A(t)\,x, \qquad A(t) = A_0 + g_K(\theta) A_K + g_C(\theta) A_C, \qquad \theta = \Omega_{ex} t,

with :math:`A_0` the state matrix of the unmodulated system (:meth:`RotorSystem.state_matrix`),
:math:`A_K = \begin{bmatrix}0&0\\-M^{-1}K_b&0\end{bmatrix}`, :math:`A_C = \begin{bmatrix}0&0\\0&-M^{-1}C_b\end{bmatrix}`
and :math:`g_K = \varepsilon_K w(\theta)`, :math:`g_C = \varepsilon_C w(\theta + \varphi_C)`
(:mod:`antiresonance.bearings.excitation`).  :math:`A` is :math:`T`-periodic, :math:`T = 2\pi/\Omega_{ex}`.
The monodromy matrix :math:`\Phi = X(T)`, :math:`\dot X = A X`, :math:`X(0) = I`, is integrated for all columns at
once by the compiled kernel :func:`antiresonance.solvers.monodromy.propagate`.  Its eigenvalues are the Floquet
multipliers :math:`\mu_k`, and the Floquet exponents

.. math::

    \rho_k = \frac{\ln|\mu_k|}{T} + i\,\frac{\arg\mu_k + 2\pi m_k}{T}

have an imaginary part defined only modulo :math:`\Omega_{ex}` (Floquet 1883; e.g. Nayfeh & Mook, *Nonlinear
Oscillations*, 1979, §5.2).  The integer :math:`m_k` and the mode each exponent belongs to are fixed by
continuation in ε: at ε = 0 the exponents are the eigenvalues :math:`\lambda_k` of :math:`A_0` (each exponent
takes its mode's number and :math:`\mathrm{Im}\,\lambda_k`), and ε is raised to its value in steps no larger than
``FloquetControl.max_eps_step``, each step's multipliers matched to the previous ones (minimum total distance)
and their angles unwrapped.  The *effective damping ratio* of an exponent is :math:`-\mathrm{Re}\,\rho/|\rho|`
with the unwrapped :math:`\rho`; the design quantity is the decay rate of the least-damped oscillatory mode,
:math:`\sigma = -\max_k \mathrm{Re}\,\rho_k` over exponents continued from oscillatory eigenvalues (or over the
exponents of one chosen mode), expressed as :math:`\zeta_{eq} = \sigma/\omega_{ref}` with :math:`\omega_{ref}` the
damped frequency at ε = 0 of that exponent's mode.  The system is asymptotically stable when every :math:`|\mu_k| < 1`.

Step.  RK4 with a whole number of steps per period,
:math:`N_T = \max(\lceil T\max|\lambda|/\kappa\rceil, \lceil N T\omega_{max}/2\pi\rceil, 48)`, λ over the state
matrices at the extreme modulation (1 ± ε), projected on the reduced basis when there is one,
:math:`\omega_{max} = \max(\max|\mathrm{Im}\,\lambda|, H\Omega_{ex})`, κ = 2 (stability), N = 40 points per
period of the fastest oscillation (accuracy).  The floor of 48 steps keeps
:math:`h|\lambda| \le 0.5` for any overdamped root still resolved by the multipliers.  Roots that decay by more
than :data:`RESOLUTION` in one period (the stiff overdamped ones) are below the resolution of Φ in double
precision: their exponents are flagged ``resolved = False`` and their real part is only an upper bound.
``floquet_convergence`` reruns at twice the steps and reports the change of every resolved exponent.

Integrator.  Where the RK4 steps are set by a stiff overdamped root rather than by the motion (the static shapes
of a Ritz basis at plain bearings: −4.4e5 1/s, 8370 steps a period on the 180-dof two-disc rotor), the monodromy
matrix is taken by the order-4 commutator-free Magnus integrator instead (:mod:`antiresonance.solvers.magnus`:
exact exponentials of the frozen system over sub-intervals, whose number the modulation sets).

* The rule (:func:`integration`, :data:`MONODROMY_METHOD` ``"auto"``): the exponential integrator when the step
  is not fixed (``FloquetControl.steps``), the RK4 count set by stability is at least :data:`EXPONENTIAL_RATIO`
  (4) times the count its accuracy rule asks for, and the RK4 steps are at least three times the cost of the
  :data:`EXPONENTIAL_START` sub-intervals the search starts from, one sub-interval costing
  :data:`SUBINTERVAL_COST` · m²/nnz RK4 steps (m states, nnz the non-zeros of A_0: the exponentials are dense,
  RK4's products sparse; measured 2 to 6 · m²/nnz on the 24- to 40-state Ritz bases, m²/nnz ≈ 1.9).  Otherwise
  RK4 as above: the turbine's steps are accuracy-limited (24 stability against 271 accuracy steps on its 8-mode
  basis at Ω_ex = 1000 rad/s) and the Jeffcott rotor's few (48), both stay on RK4.
* The number of sub-intervals (:func:`exponential_monodromy`): from :data:`EXPONENTIAL_START` (16) per
  harmonic of the modulation, doubled until the Richardson estimate of every resolved exponent's error,
  :math:`|\rho_{2N} - \rho_N|/(r - 1)` (r the observed ratio of successive changes, clipped to [2, 16]; at the
  first comparison 4, or 2 for a square wave, whose jumps make the method first order), is at most
  :math:`\mathrm{tol}\,(|\mathrm{Re}\,\rho| + 1\,\mathrm{s}^{-1})` for the complex exponent (its real part
  and its frequency both), with :math:`\mathrm{tol} =` :data:`EXPONENTIAL_TOLERANCE`
  :math:`\cdot (40/N)^4` = 1e-4 at the default N = ``points_per_period`` = 40 (``refined`` tightens it
  16-fold, as RK4's error falls): decay rates to 1e-4 of themselves plus 1e-4 1/s.  It is an estimate:
  against RK4 on the 180-dof rotor's design range (Ω_ex 150 to 900 rad/s, ε = 0.8, 8 and 16 Ritz modes) the
  largest error of a decay rate, so normalised, was 1.3e-5 to 1.5e-4, the estimate 0.6 to 1.5 times it.
  The finer matrix is kept.  Should the count pass the RK4 work (RK4 steps / the cost above), RK4 is run
  instead.  For comparison, RK4 where its accuracy rule sets the step (the turbine's 8-mode Ritz basis at
  Ω_ex = 1000 rad/s, 271 steps) changes by up to 8e-3 1/s (2.7e-5 of |Re ρ| + 1) at twice the steps
  (benchmarks/monodromy.py).
* Along a continuation in ε the count is found once, at the deepest point (the error grows with the depth: a
  constant A is integrated exactly), and used for every point.  ``n_steps`` of a result is then the number of
  sub-intervals; its ``integrator`` says which.

Reduced basis.  With ``n_modes`` set, the system is projected, :math:`\dot z = L A(t) R z`, on one of two bases
(``FloquetControl.basis``, :func:`reduced_basis`).  ``modal``: the real modal basis of the lowest ``n_modes``
oscillatory modes of :math:`A_0` and the overdamped roots no faster than the fastest kept mode (so ``n_modes`` ≥
the number of modes drops only the fast overdamped roots), R the real and imaginary parts of the kept right
eigenvectors and L the matching rows of the inverse of the full real modal matrix.  ``ritz``: the lowest
undamped modes plus the static shapes at the bearing dofs (:func:`_ritz_columns`).  The truncation is checked
by rerunning with twice as many modes (or the full system) and comparing the decay rate of the least-damped (or
chosen) mode (``truncation`` in the result).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
import scipy.linalg

from ...bearings.excitation import Excitation, excitation_attrs
from ...errors import require
from ...models.system import RotorSystem
from ...solvers.magnus import Balanced, monodromy_exponential, prepare
from ...solvers.monodromy import propagate
from ...solvers.sparse import sparse_rows
from ...solvers.step_rule import StepControl, step_rule
from ...solvers.waveform import HEADER, KIND_CODES
from ..linear.modes import OSCILLATORY
from ..linear.speed_states import kept

RESOLUTION = 1e-10  # |μ| below which a multiplier is not resolved by the double-precision monodromy matrix
MIN_STEPS = 48
BASES = ("modal", "ritz")  # reduced bases: complex modes of A0; undamped modes + static shapes at the bearings
METHODS = ("auto", "rk4", "exponential")
MONODROMY_METHOD = "auto"  # the integrator of the monodromy matrix (module docstring); benchmarks set the others
EXPONENTIAL_ORDER = 4  # the commutator-free Magnus method of solvers.magnus
EXPONENTIAL_RATIO = 4.0  # RK4 stability steps / accuracy steps from which "auto" takes the exponential integrator
SUBINTERVAL_COST = 6.0  # one order-4 sub-interval (two dense exponentials), in RK4 steps of the system, per m²/nnz
EXPONENTIAL_START = 16  # sub-intervals per harmonic of the modulation where the step halving starts
EXPONENTIAL_TOLERANCE = 1e-4  # relative error of the decay rates (floor 1e-4 1/s) at 40 points per period


@dataclass(frozen=True)
class FloquetControl:
    """Step and continuation settings (see module docstring)."""

    points_per_period: float = 40.0
    stability_factor: float = 2.0
    max_eps_step: float = 0.1
    steps: int | None = None
    basis: str = "modal"

    def __post_init__(self) -> None:
        StepControl(self.points_per_period, self.stability_factor)  # the run-up's checks of the two
        require(self.basis in BASES, "basis", self.basis, f"must be one of {', '.join(BASES)}")
        require(math.isfinite(self.max_eps_step) and 0 < self.max_eps_step <= 1, "max_eps_step",
                self.max_eps_step, "must be in (0, 1]")
        if self.steps is not None:
            require(self.steps >= 8, "steps", self.steps, "must be ≥ 8 steps per excitation period")

    def refined(self) -> "FloquetControl":
        """The same rule at twice the steps."""
        if self.steps is not None:
            return replace(self, steps=2 * self.steps)
        return replace(self, points_per_period=2 * self.points_per_period,
                       stability_factor=self.stability_factor / 2)


def first_order_terms(system: RotorSystem, excitation, basis: Basis | None = None
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""(A_0, terms (m, 2n, 2n), waves (m, width)): :math:`A(\theta) = A_0 + \sum_j g_j(\theta) A_j`, projected on
    ``basis`` when one is given (then (m, 2r, 2r)).

    The modulated matrices come from ``modulation.kernel_matrices(system)``, the contract of the run-up kernel
    (:func:`antiresonance.analysis.transient.rk4_stepper.assembled_operands`): an :class:`Excitation` gives
    :math:`A_K, A_C` of the module docstring, a table law such as
    :class:`~antiresonance.bearings.periodic.PeriodicCoefficients` one term per harmonic."""
    basis = basis or Basis(None, None, 0, 0)
    a0 = basis.state_matrix(system)
    k_terms, wave_k, c_terms, wave_c = excitation.kernel_matrices(system)
    reduced = basis.shapes is not None  # the terms reduced as they are built, else built whole and projected
    n = basis.shapes.shape[1] if reduced else system.n_dof
    terms = np.zeros((len(k_terms) + len(c_terms), 2 * n, 2 * n))

    def lower(matrix):
        return basis.lower(system.mass, matrix) if reduced else -np.linalg.solve(system.mass, matrix)

    for j, matrix in enumerate(k_terms):
        terms[j, n:, :n] = lower(matrix)
    for j, matrix in enumerate(c_terms, start=len(k_terms)):
        terms[j, n:, n:] = lower(matrix)
    if basis.right is not None and not reduced:
        terms = np.array([basis.project(t) for t in terms])
    width = max(wave_k.shape[1], wave_c.shape[1])
    waves = np.zeros((terms.shape[0], width))
    waves[:len(k_terms)] = aligned_rows(wave_k, width)
    waves[len(k_terms):] = aligned_rows(wave_c, width)
    return a0, terms, waves


def aligned_rows(rows: np.ndarray, width: int) -> np.ndarray:
    """Packed waveform rows ``[kind, A, cos φ, sin φ, a_1..a_H, b_1..b_H]`` re-laid for ``width`` columns."""
    harmonics, target = (rows.shape[1] - HEADER) // 2, (width - HEADER) // 2
    out = np.zeros((rows.shape[0], width))
    out[:, :HEADER] = rows[:, :HEADER]
    out[:, HEADER:HEADER + harmonics] = rows[:, HEADER:HEADER + harmonics]
    out[:, HEADER + target:HEADER + target + harmonics] = rows[:, HEADER + harmonics:]
    return out


@dataclass(frozen=True, eq=False)
class Basis:
    r"""Real modal basis: ``right`` (2n, r) and ``left`` (r, 2n) with left @ right = I; ``None`` for the full state.
    ``shapes``: the Q (n, m) of a Ritz basis (:func:`_ritz_columns`), whose projections are the Galerkin-reduced
    first-order forms, :math:`L A R = [[0, I], [-M_r^{-1}Q^TKQ, -M_r^{-1}Q^TCQ]]`, :math:`M_r = Q^TMQ`: built
    from the reduced matrices, without the full A (its two n×n solves were most of a check's cost)."""

    right: np.ndarray | None
    left: np.ndarray | None
    modes_kept: int
    modes_total: int
    shapes: np.ndarray | None = None

    def project(self, matrix: np.ndarray) -> np.ndarray:
        return matrix if self.right is None else self.left @ matrix @ self.right

    def state_matrix(self, system: RotorSystem, a_k: float = 1.0, a_c: float = 1.0) -> np.ndarray:
        """L A(a_k, a_c) R, the projected :meth:`RotorSystem.state_matrix` (the same to rounding)."""
        if self.shapes is None:
            return self.project(system.state_matrix(a_k, a_c))
        mass, damping, stiffness = system.matrices(a_k, a_c)
        m = self.shapes.shape[1]
        out = np.zeros((2 * m, 2 * m))
        out[:m, m:] = np.eye(m)
        out[m:, :m], out[m:, m:] = self.lower(mass, stiffness), self.lower(mass, damping)
        return out

    def lower(self, mass: np.ndarray, matrix: np.ndarray) -> np.ndarray:
        """:math:`-M_r^{-1}Q^T X Q`, the reduced block of :math:`-M^{-1}X` (Ritz bases only)."""
        q = self.shapes
        return -np.linalg.solve(q.T @ mass @ q, q.T @ matrix @ q)


def mode_labels(eigenvalues: np.ndarray) -> np.ndarray:
    """Mode number of each eigenvalue: oscillatory pairs 1, 2, … by ascending damped frequency (both members of
    a pair share it), overdamped roots 0."""
    labels = np.zeros(eigenvalues.size, dtype=np.int64)
    oscillatory = np.abs(eigenvalues.imag) > OSCILLATORY * np.abs(eigenvalues)
    upper = np.flatnonzero(oscillatory & (eigenvalues.imag > 0))
    for number, k in enumerate(upper[np.argsort(eigenvalues.imag[upper])], start=1):
        labels[k] = number
        partner = np.flatnonzero(oscillatory & (eigenvalues.imag < 0) & (labels == 0))
        labels[partner[np.argmin(np.abs(eigenvalues[partner] - np.conj(eigenvalues[k])))]] = number
    return labels


_LAST_EIGEN: tuple = (None, None)  # (system, eigen-decomposition of its state matrix) of the last reduced basis


def _state_eigen(system: RotorSystem) -> tuple[np.ndarray, np.ndarray]:
    """``np.linalg.eig(system.state_matrix())``, kept for the last ``system`` object (a frozen model): a basis
    doubling and its truncation checks build several bases of one system, and on the 488-state turbine this
    solve is 2 s of each 3 s reduced run.  Read-only: the callers copy what they take."""
    global _LAST_EIGEN
    last = _LAST_EIGEN
    if last[0] is not system:
        last = _LAST_EIGEN = (system, np.linalg.eig(system.state_matrix()))
    return last[1]


def reduced_basis(system: RotorSystem, n_modes: int | None, kind: str = "modal") -> Basis:
    """The basis of ``kind`` (:data:`BASES`: :func:`_modal_columns` or :func:`_ritz_columns`) for the lowest
    ``n_modes`` oscillatory modes; the full state if None."""
    values, vectors = _state_eigen(system)
    labels = mode_labels(values)
    total = int(np.max(labels, initial=0))
    if n_modes is None:
        return Basis(None, None, total, total)
    require(1 <= n_modes, "n_modes", n_modes, "must be ≥ 1")
    n_modes = min(n_modes, total)
    if kind == "modal":
        return Basis(*_modal_columns(values, vectors, labels, n_modes), n_modes, total)
    return _ritz_basis(system, n_modes, total)


def check_basis(system: RotorSystem, n_modes: int | None, kind: str) -> Basis:
    """:func:`reduced_basis`, without the full eigen-solve that only counts the modes where a Ritz basis of
    fewer modes than degrees of freedom is asked (the verdicts over many speeds: 0.16 s a speed on the turbine)."""
    if kind == "ritz" and n_modes is not None and n_modes < system.n_dof:
        return _ritz_basis(system, n_modes, n_modes)
    return reduced_basis(system, n_modes, kind)


def check_basis_at(model, speed: float, system: RotorSystem, n_modes: int | None, kind: str) -> Basis:
    """:func:`check_basis` of ``system`` = ``model.system(speed)``, built once per command (the design's
    candidates check the same grid speeds: :func:`~antiresonance.analysis.linear.speed_states.kept`)."""
    return kept("floquet basis", model, speed, lambda: check_basis(system, n_modes, kind), n_modes, kind)


def _modal_columns(values, vectors, labels, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
    """(R, L) of the real modal basis of the module docstring."""
    cutoff = np.max(np.abs(values[(labels >= 1) & (labels <= n_modes)]))
    columns, kept = [], []
    for k in np.argsort(np.abs(values)):
        if values[k].imag < 0 and labels[k] > 0:
            continue
        pair = [vectors[:, k].real] if labels[k] == 0 else [vectors[:, k].real, vectors[:, k].imag]
        keep = (labels[k] == 0 and abs(values[k]) <= cutoff) or 1 <= labels[k] <= n_modes
        columns.extend(pair)
        kept.extend([keep] * len(pair))
    full = np.array(columns).T
    kept = np.array(kept)
    inverse = np.linalg.inv(full)
    return full[:, kept], inverse[kept, :]


def _ritz_basis(system: RotorSystem, n_modes: int, total: int) -> Basis:
    r"""The Ritz basis (:func:`_ritz_columns`) with its shapes Q, which :meth:`Basis.state_matrix` projects by."""
    right, left, q = _ritz_columns(system, n_modes)
    return Basis(right, left, n_modes, total, q)


def _ritz_columns(system: RotorSystem, n_modes: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""(R, L, Q) of the Ritz basis: the lowest ``n_modes`` undamped modes of :math:`(K + \mathrm{sym}\,K_b, M)` and
    the static shapes :math:`(K + \mathrm{sym}\,K_b)^{-1} e_j` of unit forces at the bearing dofs,
    orthonormalised into Q.  R = diag(Q, Q) with left inverse L = diag(Qᵀ, (QᵀMQ)⁻¹QᵀM), so that L A R is the
    first-order form of the Galerkin-reduced (QᵀMQ, QᵀCQ, QᵀKQ) and the modulated bearing terms project the
    same way.  The static shapes carry the bearing motion that the modulation excites, which a few modes miss
    (on the turbine a few complex modes lose the gain that 4 modes and the static shapes keep: the mechanism table
    of docs/harmonic_balance.md)."""
    mass = system.mass
    stiffness = system.stiffness + 0.5 * (system.bearing_stiffness + system.bearing_stiffness.T)
    modes_q = scipy.linalg.eigh(stiffness, mass, subset_by_index=[0, n_modes - 1])[1]
    at_bearings = np.flatnonzero(np.any(system.bearing_stiffness != 0, axis=1)
                                 | np.any(system.bearing_damping != 0, axis=1))
    unit = np.zeros((system.n_dof, at_bearings.size))
    unit[at_bearings, np.arange(at_bearings.size)] = 1.0
    static = np.linalg.lstsq(stiffness, unit, rcond=None)[0]
    q, r = np.linalg.qr(np.column_stack([modes_q, static]))
    q = q[:, np.abs(np.diag(r)) > 1e-10 * np.max(np.abs(np.diag(r)))]  # drop shapes the modes already span
    reduced_mass = q.T @ mass @ q
    zero = np.zeros_like(q)
    right = np.block([[q, zero], [zero, q]])
    left = np.block([[q.T, zero.T], [zero.T, np.linalg.solve(reduced_mass, q.T @ mass)]])
    return right, left, q


@dataclass(frozen=True, eq=False)
class FloquetResult:
    """Floquet exponents of one (system, modulation) point.

    ``exponents`` (m,) complex, real part 1/s, imaginary part rad/s unwrapped by continuation;
    ``multipliers`` (m,) complex; ``modes`` (m,) mode numbers (0 = overdamped); ``eigenvalues`` (m,) the
    ε = 0 eigenvalues each exponent was continued from; ``resolved`` (m,) bool (see module docstring);
    ``integrator`` ``"rk4"`` (``n_steps`` RK4 steps a period) or ``"exponential"`` (``n_steps`` sub-intervals).
    """

    exponents: np.ndarray
    multipliers: np.ndarray
    modes: np.ndarray
    eigenvalues: np.ndarray
    resolved: np.ndarray
    period: float
    step: float
    n_steps: int
    excitation: Excitation
    speed: float | None
    basis: dict
    parameters: dict
    truncation: dict | None = None
    convergence: dict | None = None
    integrator: str = "rk4"

    @property
    def damping_ratios(self) -> np.ndarray:
        """Effective damping ratio −Re ρ/|ρ| of each exponent."""
        return -self.exponents.real / np.abs(self.exponents)

    @property
    def stable(self) -> bool:
        """True when every exponent has a negative real part (every multiplier inside the unit circle)."""
        return bool(np.all(self.exponents.real < 0.0))

    def mode_index(self, mode: int | None = None) -> int:
        """Index of the least-damped exponent of ``mode`` (its number at ε = 0), or over every oscillatory mode
        when ``mode`` is None."""
        candidates = np.flatnonzero(self.modes == mode if mode is not None else self.modes > 0)
        require(candidates.size > 0, "mode", mode,
                f"must be an oscillatory mode of the analysis, 1 to {int(np.max(self.modes, initial=0))}")
        return int(candidates[np.argmax(self.exponents.real[candidates])])

    @property
    def least_damped(self) -> int:
        """Index of the oscillatory exponent with the largest real part."""
        return self.mode_index()

    def decay_rate_of(self, mode: int | None = None) -> float:
        """σ = −max Re ρ over the exponents of ``mode`` (default: every oscillatory mode), 1/s (negative:
        growth)."""
        return float(-self.exponents.real[self.mode_index(mode)])

    def effective_damping_of(self, mode: int | None = None) -> float:
        """ζ_eq = σ / ω_ref of ``mode`` (default: the mode of the least-damped exponent), ω_ref that mode's
        damped frequency at ε = 0."""
        return self.decay_rate_of(mode) / abs(self.eigenvalues[self.mode_index(mode)].imag)

    @property
    def decay_rate(self) -> float:
        """σ = −max Re ρ over the oscillatory exponents, 1/s (negative: growth)."""
        return self.decay_rate_of()

    @property
    def reference_frequency(self) -> float:
        """Damped frequency at ε = 0 of the mode of the least-damped exponent, rad/s."""
        return float(abs(self.eigenvalues[self.least_damped].imag))

    @property
    def effective_damping(self) -> float:
        """ζ_eq = σ / ω_ref, the equivalent damping ratio of the least-damped exponent's mode."""
        return self.effective_damping_of()

    def to_dict(self) -> dict:
        rows = [{"real": float(r.real), "imag": float(r.imag), "mode": int(m), "damping_ratio": float(z),
                 "multiplier_abs": float(abs(mu)) if math.isfinite(self.period) else None, "resolved": bool(ok),
                 "eigenvalue_eps0": [float(l.real), float(l.imag)]}
                for r, m, z, mu, ok, l in zip(self.exponents, self.modes, self.damping_ratios, self.multipliers,
                                              self.resolved, self.eigenvalues)]
        out = {"exponents": rows, "stable": self.stable, "decay_rate_per_s": self.decay_rate,
               "effective_damping": self.effective_damping, "least_damped_mode": int(self.modes[self.least_damped]),
               "reference_frequency_rad_s": self.reference_frequency, "period_s": self.period,
               "step_s": self.step, "steps_per_period": self.n_steps, "integrator": self.integrator,
               "speed_rad_s": self.speed,
               "basis": self.basis, "excitation": excitation_attrs(self.excitation), "parameters": self.parameters}
        if self.truncation is not None:
            out["truncation"] = self.truncation
        if self.convergence is not None:
            out["convergence"] = self.convergence
        return out

    def to_xarray(self):
        import xarray as xr

        attrs = {"analysis": "floquet", "stable": int(self.stable), "decay_rate_per_s": self.decay_rate,
                 "effective_damping": self.effective_damping, "period_s": self.period, "step_s": self.step,
                 "steps_per_period": self.n_steps, "speed_rad_s": np.nan if self.speed is None else self.speed}
        attrs.update({f"excitation_{k}": v for k, v in excitation_attrs(self.excitation).items()})
        return xr.Dataset(
            {
                "exponent_real": ("exponent", self.exponents.real, {"units": "1/s"}),
                "exponent_imag": ("exponent", self.exponents.imag, {"units": "rad/s",
                                                                    "long_name": "unwrapped by continuation in eps"}),
                "multiplier_real": ("exponent", self.multipliers.real, {"units": "1"}),
                "multiplier_imag": ("exponent", self.multipliers.imag, {"units": "1"}),
                "damping_ratio": ("exponent", self.damping_ratios, {"units": "1"}),
                "mode": ("exponent", self.modes, {"long_name": "mode number at eps = 0 (0: overdamped)"}),
                "resolved": ("exponent", self.resolved.astype(np.int8)),
                "eigenvalue_real": ("exponent", self.eigenvalues.real, {"units": "1/s"}),
                "eigenvalue_imag": ("exponent", self.eigenvalues.imag, {"units": "rad/s"}),
            },
            coords={"exponent": np.arange(self.exponents.size)}, attrs=attrs)


def steps_per_period(system: RotorSystem, excitation: Excitation, control: FloquetControl,
                     basis: Basis | None = None) -> int:
    """N_T of the module docstring, λ those of the state matrices projected on ``basis`` (the reduced system
    is what is integrated: its step is not set by the stiff modes it leaves out)."""
    if control.steps is not None:
        return int(control.steps)
    return max(_rule(system, excitation, control, basis).steps_over(2 * math.pi / excitation.omega_ex), MIN_STEPS)


def _rule(system: RotorSystem, excitation: Excitation, control: FloquetControl, basis: Basis | None):
    basis = basis or Basis(None, None, 0, 0)
    eigenvalues = [np.linalg.eigvals(basis.state_matrix(system, 1 + s_k * excitation.eps, 1 + s_c * excitation.eps_damping))
                   for s_k in (-1, 1) for s_c in (-1, 1)]
    return step_rule(control.points_per_period, control.stability_factor,
                     (excitation.harmonics * excitation.omega_ex,), eigenvalues)


@dataclass(frozen=True)
class Integration:
    """How a monodromy matrix is integrated (module docstring, Integrator): ``method`` ``"rk4"`` with ``steps``
    RK4 steps a period, or ``"exponential"`` from ``steps`` sub-intervals (the start of the step halving), with
    ``rk4_steps`` the RK4 count it stands for (its fallback beyond ``largest`` sub-intervals) and ``tolerance``
    that of the halving."""

    method: str
    steps: int
    rk4_steps: int
    tolerance: float = EXPONENTIAL_TOLERANCE
    largest: float = math.inf


def integration(system: RotorSystem, excitation: Excitation, control: FloquetControl,
                basis: Basis | None = None, method: str | None = None) -> Integration:
    """The integrator of the monodromy matrix of ``system`` under ``excitation`` (module docstring, Integrator);
    ``method`` (default :data:`MONODROMY_METHOD`) ``"auto"``, or ``"rk4"`` / ``"exponential"`` to force one."""
    method = method or MONODROMY_METHOD
    require(method in METHODS, "method", method, f"must be one of {', '.join(METHODS)}")
    if control.steps is not None:
        return Integration("rk4", int(control.steps), int(control.steps))
    rule = _rule(system, excitation, control, basis)  # the RK4 rule once: steps_per_period's own
    period = 2 * math.pi / excitation.omega_ex
    rk4 = max(rule.steps_over(period), MIN_STEPS)
    if method == "rk4":
        return Integration("rk4", rk4, rk4)
    start = EXPONENTIAL_START * max(1, int(excitation.harmonics))
    tolerance = EXPONENTIAL_TOLERANCE * (40.0 / control.points_per_period) ** 4
    if method == "exponential":
        return Integration("exponential", start, rk4, tolerance, 2.0**16)
    accuracy = math.ceil(rule.points_per_period * period * rule.omega_max / (2 * math.pi))
    stability = math.ceil(period * rule.lambda_max / rule.stability_factor)
    if stability >= EXPONENTIAL_RATIO * accuracy:
        a0 = (basis or Basis(None, None, 0, 0)).state_matrix(system)
        cost = SUBINTERVAL_COST * a0.size / max(1, np.count_nonzero(a0))  # m²/nnz: RK4's products are sparse
        if rk4 >= 3 * cost * start:
            return Integration("exponential", start, rk4, tolerance, rk4 / cost)
    return Integration("rk4", rk4, rk4)


@dataclass(frozen=True, eq=False)
class _Operands:
    sparse: tuple
    waves: np.ndarray
    size: int
    dense: tuple  # (A_0, terms) for the exponential integrator

    @cached_property
    def balanced(self) -> Balanced:
        return prepare(*self.dense)


def _operands(system: RotorSystem, excitation, basis: Basis) -> _Operands:
    a0, terms, waves = first_order_terms(system, excitation, basis)
    return _Operands(tuple(sparse_rows(a0, terms)), waves, a0.shape[0], (a0, terms))


def monodromy(system: RotorSystem, excitation: Excitation, n_steps: int, basis: Basis | None = None,
              fraction: float = 1.0, operands: _Operands | None = None) -> np.ndarray:
    """Monodromy matrix Φ over one excitation period with the modulation depths scaled by ``fraction``, by
    ``n_steps`` RK4 steps."""
    require(excitation.omega_ex > 0, "omega_ex", excitation.omega_ex, "must be > 0 for a Floquet analysis")
    operands = operands or _operands(system, excitation, basis or Basis(None, None, 0, 0))
    waves = operands.waves.copy()
    waves[:, 1] *= fraction
    x = np.eye(operands.size)
    propagate(*operands.sparse, waves, excitation.omega_ex, 2 * math.pi / excitation.omega_ex / n_steps, 0,
              n_steps, x)
    return x


def exponential_monodromy(system: RotorSystem, excitation: Excitation, plan: Integration,
                          basis: Basis | None = None, fraction: float = 1.0, operands: _Operands | None = None,
                          sub_intervals: int | None = None) -> tuple[np.ndarray, str, int, float]:
    r"""(Φ, integrator, steps, estimated error): the monodromy matrix by the exponential integrator with the
    number of sub-intervals found by step halving from ``plan.steps`` (module docstring, Integrator; RK4 with
    ``plan.rk4_steps`` should it pass ``plan.largest``), or at ``sub_intervals`` given (no check, error NaN).
    The error is the largest estimated error of a resolved exponent, :math:`|\Delta\rho|`, over its
    tolerance's scale :math:`|\mathrm{Re}\,\rho| + 1` 1/s (≤ ``plan.tolerance`` once accepted)."""
    require(excitation.omega_ex > 0, "omega_ex", excitation.omega_ex, "must be > 0 for a Floquet analysis")
    operands = operands or _operands(system, excitation, basis or Basis(None, None, 0, 0))
    waves = operands.waves.copy()
    waves[:, 1] *= fraction
    omega_ex = excitation.omega_ex

    def run(count):
        return monodromy_exponential(operands.balanced, waves, omega_ex, count, EXPONENTIAL_ORDER)

    if sub_intervals is not None:
        return run(sub_intervals), "exponential", int(sub_intervals), math.nan
    period = 2 * math.pi / omega_ex
    largest = plan.largest
    count = plan.steps
    coarse = np.linalg.eigvals(run(count)).astype(complex)
    last_change = None
    ratio = 2.0 if np.any(waves[:, 0] == KIND_CODES["square"]) else 4.0  # a jump: order 1
    while 2 * count <= largest:
        count *= 2
        matrix = run(count)
        fine = np.linalg.eigvals(matrix).astype(complex)
        coarse = coarse[_match(fine, coarse)]
        ok = _resolved(fine) & _resolved(coarse)
        with np.errstate(divide="ignore", invalid="ignore"):
            change = np.log(fine[ok] / coarse[ok]) / period
        decay = np.log(np.abs(fine[ok])) / period
        size = float(np.max(np.abs(change), initial=0.0))
        if last_change is not None:
            ratio = min(16.0, max(2.0, last_change / size)) if size > 0 else 16.0
        error = np.abs(change) / (ratio - 1)  # of the complex exponent: its real part and its frequency
        worst = float(np.max(error / (np.abs(decay) + 1.0), initial=0.0))
        if worst <= plan.tolerance:
            return matrix, "exponential", count, worst
        last_change, coarse = size, fine
    return monodromy(system, excitation, plan.rk4_steps, basis, fraction, operands), "rk4", plan.rk4_steps, math.nan


def _monodromy_by(plan: Integration, system, excitation, basis, fraction, operands, sub_intervals=None):
    """(Φ, integrator, steps) by ``plan``."""
    if plan.method == "rk4":
        return monodromy(system, excitation, plan.steps, basis, fraction, operands), "rk4", plan.steps
    return exponential_monodromy(system, excitation, plan, basis, fraction, operands, sub_intervals)[:3]


def _match(previous: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Order of ``current`` that minimises the total distance to ``previous``."""
    from scipy.optimize import linear_sum_assignment

    _, order = linear_sum_assignment(np.abs(previous[:, None] - current[None, :]))
    return order


def scaled(excitation, scale: float):
    """``excitation`` with its modulation depths (ε_K and ε_C, or a table's harmonics) multiplied by ``scale``."""
    return excitation if scale == 1.0 else excitation.scaled(scale)


def floquet_path(system: RotorSystem, excitation: Excitation, scales=(1.0,),
                 control: FloquetControl = FloquetControl(), n_modes: int | None = None,
                 speed: float | None = None) -> list[FloquetResult]:
    """Floquet results for the modulation depths scaled by each of ``scales`` (ascending, in [0, 1]).

    One continuation from ε = 0 passes through every requested depth, inserting steps wherever the depth
    would change by more than ``control.max_eps_step`` (in ε_K or ε_C).
    """
    scales = np.asarray(scales, dtype=float)
    require(scales.size > 0 and np.all(np.diff(scales) >= 0) and scales[0] >= 0 and scales[-1] <= 1,
            "scales", scales.tolist(), "must be ascending values in [0, 1]")
    basis = reduced_basis(system, n_modes, control.basis)
    eigenvalues = np.linalg.eigvals(basis.state_matrix(system))
    labels = mode_labels(eigenvalues)
    basis_info = {"modes_kept": basis.modes_kept, "modes_total": basis.modes_total,
                  "states": int(eigenvalues.size)}

    def result(exponents, multipliers, resolved, period, n_steps, scale, integrator="rk4"):
        return FloquetResult(exponents, multipliers, labels, eigenvalues, resolved, period,
                             period / n_steps if n_steps else 0.0, n_steps, scaled(excitation, scale), speed,
                             basis_info, dict(system.parameters), integrator=integrator)

    if not excitation.omega_ex > 0:
        unmodulated = np.full(eigenvalues.size, np.nan + 0j)  # no period: no multipliers
        return [result(eigenvalues, unmodulated, np.ones(eigenvalues.size, bool), math.inf, 0, s) for s in scales]
    period = 2 * math.pi / excitation.omega_ex
    plan = integration(system, excitation, control, basis)
    operands = _operands(system, excitation, basis)
    depth = max(excitation.eps, excitation.eps_damping)
    stops = np.unique(np.concatenate([[0.0], scales]))
    path = []
    for a, b in zip(stops[:-1], stops[1:]):
        pieces = max(1, math.ceil((b - a) * depth / control.max_eps_step - 1e-9))
        path.extend(np.linspace(a, b, pieces + 1)[1:])
    multipliers = np.exp(eigenvalues * period)
    frequencies = eigenvalues.imag.copy()
    saved = {0.0: (multipliers, frequencies)}
    deepest = {}  # the exponential integrator's count is found at the deepest point (module docstring)
    if plan.method == "exponential" and path:
        matrix, integrator, n_steps = _monodromy_by(plan, system, excitation, basis, path[-1], operands)
        deepest[path[-1]] = matrix
    else:
        integrator, n_steps = "rk4", plan.steps
    for scale in path:
        if scale in deepest:
            matrix = deepest[scale]
        elif integrator == "rk4":
            matrix = monodromy(system, excitation, n_steps, fraction=scale, operands=operands)
        else:
            matrix = exponential_monodromy(system, excitation, plan, basis, scale, operands, n_steps)[0]
        current = np.linalg.eigvals(matrix)
        current = current[_match(multipliers, current)]
        with np.errstate(over="ignore", invalid="ignore"):  # unresolved (underflowed) multipliers: turn unused
            turn = np.angle(current / np.where(multipliers == 0, 1, multipliers)) / period
        frequencies = frequencies + np.where(_resolved(current), turn, 0.0)
        multipliers = current
        saved[float(scale)] = (multipliers, frequencies)
    results = []
    for scale in scales:
        mu, omega = saved[min(saved, key=lambda s: abs(s - scale))]
        exponents = np.log(np.maximum(np.abs(mu), 1e-300)) / period + 1j * omega
        results.append(result(exponents, mu, _resolved(mu), period, n_steps, float(scale), integrator))
    return results


def _resolved(multipliers: np.ndarray) -> np.ndarray:
    """Multipliers above the resolution of the monodromy matrix (module docstring)."""
    magnitude = np.abs(multipliers)
    return magnitude >= RESOLUTION * max(1.0, float(np.max(magnitude)))


def floquet(system: RotorSystem, excitation: Excitation, control: FloquetControl = FloquetControl(),
            n_modes: int | None = None, speed: float | None = None, check_truncation: bool = True,
            mode: int | None = None) -> FloquetResult:
    """Floquet exponents, mode assignment, effective damping and stability at one point (module docstring).

    With ``n_modes`` (reduced basis) and ``check_truncation``, the result's ``truncation`` compares the decay
    rate of ``mode`` (default: the least-damped one) with a run on twice the modes (or the full state)."""
    result = floquet_path(system, excitation, (1.0,), control, n_modes, speed)[-1]
    if n_modes is not None and check_truncation:
        more = 2 * n_modes if 2 * n_modes < result.basis["modes_total"] else None
        wider = floquet_path(system, excitation, (1.0,), control, more, speed)[-1]
        kept, check = result.decay_rate_of(mode), wider.decay_rate_of(mode)
        object.__setattr__(result, "truncation", {
            "modes_kept": result.basis["modes_kept"], "states": result.basis["states"],
            "check_modes": wider.basis["modes_kept"], "check_states": wider.basis["states"], "mode": mode,
            "decay_rate_per_s": kept, "decay_rate_check_per_s": check,
            "relative_change": abs(kept - check) / max(abs(check), 1e-300)})
    return result


def floquet_convergence(system: RotorSystem, excitation: Excitation, control: FloquetControl = FloquetControl(),
                        n_modes: int | None = None) -> dict:
    """Rerun at twice the steps per period; the largest change of a resolved exponent, relative to its modulus."""
    coarse = floquet(system, excitation, control, n_modes, check_truncation=False)
    fine = floquet(system, excitation, control.refined(), n_modes, check_truncation=False)
    ok = coarse.resolved & fine.resolved
    change = np.abs(coarse.exponents - fine.exponents)[ok] / np.abs(fine.exponents)[ok]
    real_change = np.abs(coarse.exponents.real - fine.exponents.real)[ok]
    return {"steps_per_period": coarse.n_steps, "steps_per_period_fine": fine.n_steps,
            "max_relative_change": float(np.max(change, initial=0.0)),
            "max_real_part_change_per_s": float(np.max(real_change, initial=0.0)),
            "decay_rate_change_per_s": abs(coarse.decay_rate - fine.decay_rate)}


def floquet_growth(model, excitation: Excitation, speed: float, n_modes: int | None = None,
                   control: FloquetControl = FloquetControl()) -> tuple[float, float]:
    r"""(largest real part of the Floquet exponents, 1/s, > 0: unstable; the frequency of that exponent, rad/s)
    of ``model`` at ``speed`` (rad/s) under ``excitation``: the frozen-speed stability verdict of the
    time-periodic system, shared by the stability analysis, the design checks and the run-up's verdict.
    ``n_modes`` and ``control.basis``: the reduced basis (None: the full state).

    One monodromy matrix at the full depth, no continuation in ε: the real part is
    :math:`\ln|\mu_{max}|/T`, the same as :func:`floquet`'s, and the frequency :math:`|\arg\mu_{max}|/T` is
    known modulo Ω_ex only (in [0, Ω_ex/2]: the motion's frequency is it or Ω_ex minus it; Ω_ex/2 at a principal
    parametric resonance)."""
    system = model.system(speed)  # a model whose matrices do not depend on speed ignores the speed
    basis = check_basis_at(model, speed, system, n_modes, control.basis)
    if not excitation.omega_ex > 0:
        values = np.linalg.eigvals(basis.state_matrix(system))
        k = int(np.argmax(values.real))
        return float(values[k].real), float(abs(values[k].imag))
    period = 2 * math.pi / excitation.omega_ex
    plan = integration(system, excitation, control, basis)
    multipliers = np.linalg.eigvals(_monodromy_by(plan, system, excitation, basis, 1.0, None)[0])
    top = multipliers[int(np.argmax(np.abs(multipliers)))]
    return math.log(max(abs(top), 1e-300)) / period, abs(float(np.angle(top))) / period


def floquet_basis(model, n_modes: int) -> int | None:
    """The reduced basis of the Floquet check: ``n_modes`` Ritz modes, or the full state (None) when the model
    has no more than ``n_modes`` degrees of freedom."""
    return None if model.n_dof <= n_modes else n_modes


def growth_rate(model, excitation, speed: float, n_modes: int = 8) -> float:
    """Largest real part (1/s, > 0: unstable) at ``speed`` of the eigenvalues of ``model``, or, with the bearings
    modulated by ``excitation``, of its Floquet exponents (on :func:`floquet_basis`)."""
    if not excitation.active:
        return float(np.max(np.linalg.eigvals(model.system(speed).state_matrix()).real))
    return floquet_growth(model, excitation, speed, floquet_basis(model, n_modes), FloquetControl(basis="ritz"))[0]
