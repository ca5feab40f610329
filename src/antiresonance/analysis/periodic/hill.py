r"""Full-state Floquet exponents by Hill's method: no modal truncation and no time step.

A Floquet solution :math:`q = e^{\rho t}\sum_k q_k e^{ik\Omega_{ex}t}` of the periodic system
(:mod:`antiresonance.analysis.periodic.system`) makes ρ an eigenvalue of the first-order Hill problem on
:math:`x_k = [q_k, v_k]`, k = −H..H,

.. math::

    (\rho + ik\Omega_{ex})\,q_k = v_k, \qquad
    (\rho + ik\Omega_{ex})\,M v_k = -\sum_l \bigl(\hat K_{k-l}\,q_l + \hat C_{k-l}\,v_l\bigr),

i.e. :math:`\rho B x = \mathcal H x` with :math:`B = \mathrm{diag}(I, M)` per order.  Its spectrum repeats
every exponent at :math:`\rho + im\Omega_{ex}`; the exponent of a mode is the copy whose eigenvector is centred
on k = 0.  The size of the problem is set by the modulation (the number of harmonics H, which the waveform's
smoothness decides), not by the stiffest mode, which costs nothing here: the 488-state turbine at H = 4 is a
sparse problem of 4392 unknowns.

The exponents of the wanted modes are found by shift-invert Arnoldi on a sparse LU of
:math:`\mathcal H - \sigma B` (``scipy.sparse.linalg.eigs``), followed by continuation in the depth: σ starts at
the mode's eigenvalue at ε = 0 and, with ε raised in steps no larger than ``max_eps_step``, each step takes the
eigenvalue nearest the previous exponent (at the starting H).  At the full depth H is then doubled from
``harmonics``, each solve shifted to the last exponent, until the exponent changes by less than ``tolerance`` (relative to its modulus); the history is reported.  The Floquet exponents of the monodromy
matrix (:mod:`antiresonance.analysis.periodic.floquet`) are the same numbers modulo :math:`i\Omega_{ex}` (validated on the
Jeffcott rotor against the compiled RK4 monodromy matrix, tests/analysis/test_floquet_hill.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ...errors import require
from .floquet import FloquetControl, FloquetResult, floquet, mode_labels, scaled
from .system import PeriodicSystem, periodic_system


@dataclass(frozen=True)
class HillControl:
    """Harmonics (start of the doubling), the convergence ``tolerance`` on the exponent, the largest H, and the
    continuation step in ε."""

    harmonics: int = 2
    tolerance: float = 1e-6
    max_harmonics: int = 32
    max_eps_step: float = 0.1

    def __post_init__(self) -> None:
        require(isinstance(self.harmonics, int) and self.harmonics >= 1, "harmonics", self.harmonics,
                "must be an integer ≥ 1")
        require(math.isfinite(self.tolerance) and self.tolerance > 0, "tolerance", self.tolerance, "must be > 0")
        require(isinstance(self.max_harmonics, int) and self.max_harmonics >= self.harmonics, "max_harmonics",
                self.max_harmonics, f"must be an integer ≥ harmonics = {self.harmonics}")
        require(math.isfinite(self.max_eps_step) and 0 < self.max_eps_step <= 1, "max_eps_step",
                self.max_eps_step, "must be in (0, 1]")


def hill_matrices(periodic: PeriodicSystem, harmonics: int) -> tuple[sp.csc_matrix, sp.csc_matrix]:
    r"""(:math:`\mathcal H`, B) of the module docstring for k = −H..H, sparse, unknowns ordered k-major,
    [q_k, v_k] within each order."""
    n = periodic.n_dof
    size = 2 * harmonics + 1
    orders = np.arange(-harmonics, harmonics + 1)
    eye = sp.identity(n, format="csr")
    spin = sp.diags(1j * orders * periodic.omega_ex)
    parts = [sp.kron(sp.identity(size), sp.bmat([[None, eye], [-periodic.stiffness[0], -periodic.damping[0]]])),
             -sp.kron(spin, sp.block_diag([eye, periodic.mass]))]
    for h in range(1, min(periodic.wave_harmonics, 2 * harmonics) + 1):
        for sign in (1, -1):
            k_h = periodic.stiffness[h] if sign == 1 else periodic.stiffness[h].conj()
            c_h = periodic.damping[h] if sign == 1 else periodic.damping[h].conj()
            if k_h.nnz or c_h.nnz:
                parts.append(sp.kron(sp.eye(size, k=-sign * h), sp.bmat([[sp.csr_matrix((n, n)), None],
                                                                         [-k_h, -c_h]])))
    return (sp.csc_matrix(sum(parts[1:], parts[0])),
            sp.csc_matrix(sp.kron(sp.identity(size), sp.block_diag([eye, periodic.mass]))))


def nearest_exponent(periodic: PeriodicSystem, harmonics: int, sigma: complex) -> tuple[complex, float]:
    """The Hill eigenvalue nearest σ (shift-invert Arnoldi) and the share of its eigenvector's norm at k = 0."""
    hill, b = hill_matrices(periodic, harmonics)
    lu = spla.splu(sp.csc_matrix(hill - sigma * b))
    operator = spla.LinearOperator(hill.shape, matvec=lambda x: lu.solve(b @ x), dtype=complex)
    values, vectors = spla.eigs(operator, k=1, which="LM", tol=1e-13)
    block = 2 * periodic.n_dof
    vector = vectors[:, 0]
    centre = np.linalg.norm(vector[harmonics * block:(harmonics + 1) * block]) ** 2 / np.linalg.norm(vector) ** 2
    return complex(sigma + 1 / values[0]), float(centre)


def _continued(system, excitation, start: complex, harmonics: int, control: HillControl) -> complex:
    """Exponent continued from ``start`` (the ε = 0 eigenvalue) to the full depth at H = ``harmonics``."""
    depth = max(excitation.eps, excitation.eps_damping)
    steps = max(1, math.ceil(depth / control.max_eps_step - 1e-9))
    exponent = start
    for fraction in np.linspace(0, 1, steps + 1)[1:]:
        exponent = nearest_exponent(periodic_system(system, scaled(excitation, float(fraction)), 2 * harmonics),
                                    harmonics, exponent)[0]
    return exponent


@dataclass(frozen=True, eq=False)
class HillExponent:
    """Full-state Floquet exponent of one mode: ``exponent`` (1/s + i rad/s), the mode's ε = 0 ``eigenvalue``,
    its number ``mode``, the k = 0 share of its eigenvector ``centre_weight``, and the harmonic ``convergence``."""

    mode: int
    exponent: complex
    eigenvalue: complex
    centre_weight: float
    harmonics: int
    convergence: list
    converged: bool

    @property
    def decay_rate(self) -> float:
        """σ = −Re ρ, 1/s."""
        return float(-self.exponent.real)

    def to_dict(self) -> dict:
        return {"mode": self.mode, "exponent": [self.exponent.real, self.exponent.imag],
                "decay_rate_per_s": self.decay_rate, "eigenvalue_eps0": [self.eigenvalue.real, self.eigenvalue.imag],
                "centre_weight": self.centre_weight, "harmonics": self.harmonics, "converged": self.converged,
                "convergence": self.convergence}


def hill_exponent(system, excitation, mode: int, control: HillControl = HillControl()) -> HillExponent:
    """Full-state Floquet exponent of ``mode`` (its number at ε = 0, as :func:`~antiresonance.analysis.periodic.floquet.
    mode_labels` counts them) by Hill's method, H doubled until converged (module docstring)."""
    values = np.linalg.eigvals(system.state_matrix())
    labels = mode_labels(values)
    chosen = np.flatnonzero((labels == mode) & (values.imag > 0))
    require(chosen.size == 1, "mode", mode, f"must be an oscillatory mode, 1 to {int(labels.max(initial=0))}")
    start = complex(values[chosen[0]])
    if not excitation.active:
        return HillExponent(mode, start, start, 1.0, 0, [], True)
    harmonics, previous, history = control.harmonics, None, []
    exponent = _continued(system, excitation, start, harmonics, control)
    while True:
        exponent, weight = nearest_exponent(periodic_system(system, excitation, 2 * harmonics), harmonics, exponent)
        change = None if previous is None else abs(exponent - previous) / abs(exponent)
        history.append({"harmonics": harmonics, "exponent": [exponent.real, exponent.imag],
                        "relative_change": change})
        converged = change is not None and change < control.tolerance
        if converged or 2 * harmonics > control.max_harmonics:
            return HillExponent(mode, exponent, start, weight, harmonics, history, converged)
        previous, harmonics = exponent, 2 * harmonics


def hill_floquet(system, excitation, modes, speed: float | None = None,
                 control: HillControl = HillControl()) -> tuple[FloquetResult, list[HillExponent]]:
    r"""Full-state Floquet exponents of ``modes`` (numbers at ε = 0) by :func:`hill_exponent`, as a
    :class:`~antiresonance.analysis.periodic.floquet.FloquetResult` of those modes only: each mode's exponent
    and its conjugate (the system is real), multipliers :math:`e^{\rho T}`, every exponent resolved (Hill's method
    has no double-precision floor on :math:`|\mu|`) and no time step (``n_steps`` 0).  Its ``stable``,
    ``decay_rate`` and least-damped mode are over ``modes``, not over every mode of the model.  Needs Ω_ex > 0."""
    require(excitation.omega_ex > 0, "omega_ex", excitation.omega_ex, "must be > 0 for a Floquet analysis")
    found = [hill_exponent(system, excitation, int(mode), control) for mode in modes]
    total = int(np.max(mode_labels(np.linalg.eigvals(system.state_matrix())), initial=0))
    exponents = np.array([value for h in found for value in (h.exponent, np.conj(h.exponent))])
    eigenvalues = np.array([value for h in found for value in (h.eigenvalue, np.conj(h.eigenvalue))])
    labels = np.array([h.mode for h in found for _ in range(2)], dtype=np.int64)
    period = 2 * math.pi / excitation.omega_ex
    result = FloquetResult(exponents, np.exp(exponents * period), labels, eigenvalues,
                           np.ones(exponents.size, bool), period, 0.0, 0, excitation, speed,
                           {"modes_kept": total, "modes_total": total, "states": 2 * system.n_dof},
                           dict(system.parameters))
    return result, found


def basis_study(system, excitation, mode: int, sizes=(8, 16, 32, 64), kinds=("modal", "ritz"),
                control: FloquetControl = FloquetControl(), reference: HillExponent | None = None) -> dict:
    """Decay rate of ``mode`` on each reduced basis (kind, size) against the full-state Hill exponent:
    ``{"full_state": HillExponent.to_dict(), "rows": [{"basis", "modes", "states", "decay_rate_per_s",
    "relative_error"}]}``."""
    reference = reference or hill_exponent(system, excitation, mode)
    rows = []
    for kind in kinds:
        for size in sizes:
            result = floquet(system, excitation, replace(control, basis=kind), size,
                             check_truncation=False)
            rate = result.decay_rate_of(mode)
            rows.append({"basis": kind, "modes": result.basis["modes_kept"], "states": result.basis["states"],
                         "decay_rate_per_s": rate,
                         "relative_error": abs(rate - reference.decay_rate) / abs(reference.decay_rate)})
    return {"full_state": reference.to_dict(), "rows": rows}


def choose_basis_size(system, excitation, mode: int | None, kind: str = "ritz", start: int = 8,
                      tolerance: float = 0.01, control: FloquetControl = FloquetControl(),
                      reference: HillExponent | None = None, largest: int | None = None) -> dict:
    """Smallest basis of ``kind`` (doubling from ``start`` modes) whose decay rate of ``mode`` (None: of the
    least-damped exponent, whichever mode it is) changes by less than ``tolerance`` (relative) on the next
    doubling and, given the full-state ``reference``, is also within ``tolerance`` of it (the doubling alone can
    stop early: on the 12-mass chain of the tests the modal basis changes by 0.9 % from 4 to 8 modes while 4 modes
    are 6 % off the full state).

    Returns ``{"kind", "modes", "converged", "relative_error_full_state", "history": [{"modes",
    "decay_rate_per_s", "relative_change", "relative_error_full_state"}]}``; the full modal count, or ``largest``
    modes (the doubling tries no basis beyond it), ends the doubling, unconverged unless the last change is
    below ``tolerance``."""
    control = replace(control, basis=kind)
    size, previous, history = start, None, []

    def error(rate):
        return None if reference is None else abs(rate - reference.decay_rate) / abs(reference.decay_rate)

    while True:
        result = floquet(system, excitation, control, size, check_truncation=False)
        rate = result.decay_rate_of(mode)
        kept, total = result.basis["modes_kept"], result.basis["modes_total"]
        change = None if previous is None else abs(rate - previous[1]) / max(abs(rate), 1e-300)
        history.append({"modes": kept, "decay_rate_per_s": rate, "relative_change": change,
                        "relative_error_full_state": error(rate)})
        if change is not None and change < tolerance and (reference is None or error(previous[1]) < tolerance):
            return {"kind": kind, "modes": previous[0], "converged": True,
                    "relative_error_full_state": error(previous[1]), "history": history}
        if kept >= total or (largest is not None and 2 * size > largest):
            return {"kind": kind, "modes": kept, "converged": change is not None and change < tolerance,
                    "relative_error_full_state": error(rate), "history": history}
        previous, size = (kept, rate), 2 * size
