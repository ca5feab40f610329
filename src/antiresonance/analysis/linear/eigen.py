r"""Damped modes of an assembled system: the lowest oscillatory eigenpairs, their whirl and their shape match.

The eigenvalues of :math:`\dot x = A x`, :math:`x = [q, \dot q]` (:meth:`RotorSystem.state_matrix`) are
:math:`\lambda = -\zeta\omega_n + i\omega_d`; one of each conjugate pair is kept (Im λ > 0, oscillatory roots
only), the lowest ``count`` by :math:`\omega_d`.  Small systems (≤ :data:`DENSE_MAX_STATES` states) are solved
densely (LAPACK ``geev``); larger ones by ARPACK in shift-invert mode about σ (the eigenvalues nearest σ, i.e.
the lowest for σ ≈ 0) on the sparse pencil :math:`A x = \lambda B x` (:func:`sparse_pencil`), whose blocks K, C,
M keep the band of the shaft line.

Logarithmic decrement :math:`\delta = -2\pi\,\mathrm{Re}\,\lambda/\mathrm{Im}\,\lambda = 2\pi\zeta/\sqrt{1-\zeta^2}`
(API 684 §1.7; ROSS's ``log_dec``).

Whirl.  At a station with complex mode amplitudes :math:`\hat y, \hat z` the orbit
:math:`(y, z) = \mathrm{Re}[(\hat y, \hat z)e^{i\omega t}]` is swept with the mean angular rate
:math:`\overline{y\dot z - z\dot y} = \omega\,\mathrm{Im}(\hat y\bar{\hat z})`.  The rotor turns from +z towards
−y (:mod:`antiresonance.models.system`: the unbalance orbit is :math:`\hat y = i\hat z`), so a station whirls
forward when :math:`\kappa = 2\,\mathrm{Im}(\hat y\bar{\hat z})/(|\hat y|^2 + |\hat z|^2) > 0` (κ = ±1 circular,
0 a straight line).  A mode is *forward* when no station with more than :data:`WHIRL_FLOOR` of the largest
amplitude has κ < −:data:`WHIRL_TOLERANCE`, *backward* when none has κ > :data:`WHIRL_TOLERANCE`, *mixed*
otherwise; a planar mode (every |κ| within the tolerance) takes the sign of the amplitude-weighted mean κ.

Shape match.  The modal assurance criterion of two complex shapes,
:math:`\mathrm{MAC}(a, b) = |a^H b|^2 / (a^H a\; b^H b)` (Allemang & Brown 1982), is 1 for the same shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...models.system import RotorSystem
from .modes import OSCILLATORY, ModesResult, modes_result

DENSE_MAX_STATES = 160
SEED = 20261219  # of the Arnoldi start vector when no neighbouring speed gives one
WHIRL_FLOOR = 0.05
WHIRL_TOLERANCE = 0.05
WHIRLS = ("forward", "backward", "mixed")


class ModalQuantities:
    """Damped frequency (rad/s), log decrement and damping ratio of ``self.eigenvalues`` (1/s, complex)."""

    @property
    def frequencies(self) -> np.ndarray:
        return self.eigenvalues.imag

    @property
    def log_decs(self) -> np.ndarray:
        return log_dec(self.eigenvalues)

    @property
    def damping_ratios(self) -> np.ndarray:
        return -self.eigenvalues.real / np.abs(self.eigenvalues)


@dataclass(frozen=True, eq=False)
class DampedModes(ModalQuantities):
    """The lowest oscillatory modes at one speed: ``eigenvalues`` (m,) complex 1/s (Im > 0, ascending),
    ``shapes`` (n_dof, m) complex displacement parts (unit norm), ``whirl`` (m,) and ``kappa`` (n_stations, m)."""

    eigenvalues: np.ndarray
    shapes: np.ndarray
    whirl: tuple[str, ...]
    kappa: np.ndarray
    basis: np.ndarray | None = None



def log_dec(eigenvalues: np.ndarray) -> np.ndarray:
    r"""Logarithmic decrement :math:`-2\pi\,\mathrm{Re}\,\lambda/\mathrm{Im}\,\lambda` (-)."""
    eigenvalues = np.asarray(eigenvalues)
    return -2.0 * np.pi * eigenvalues.real / eigenvalues.imag


def _upper(values: np.ndarray, vectors: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
    keep = np.flatnonzero(values.imag > OSCILLATORY * np.abs(values))
    keep = keep[np.argsort(values.imag[keep])][:count]
    return values[keep], vectors[:, keep]


def sparse_pencil(system: RotorSystem):
    r"""The pencil (A, B) of :math:`A x = \lambda B x`, :math:`A = [[0, I], [-K, -C]]`, :math:`B = [[I, 0], [0, M]]`,
    as sparse CSC matrices: the same eigenpairs as the state matrix, without forming :math:`M^{-1}K` (a dense
    solve of every column, then a scan for its nonzeros: 68 ms of each 0.16 s solve on ROSS's 1768-state
    compressor)."""
    import scipy.sparse as sp

    mass, damping, stiffness = system.matrices()
    eye = sp.identity(system.n_dof, format="csc")
    a = sp.bmat([[None, eye], [-sp.csc_matrix(stiffness), -sp.csc_matrix(damping)]], format="csc")
    return a, sp.block_diag([eye, sp.csc_matrix(mass)], format="csc")


def _shift_invert_pairs(system: RotorSystem, count: int, sigma: float, start: np.ndarray | None):
    r"""The lowest ``count`` oscillatory eigenpairs by ARPACK (implicitly restarted Arnoldi, Lehoucq, Sorensen &
    Yang 1998) in shift-invert mode about σ, :math:`(A - \sigma B)^{-1} B` on :func:`sparse_pencil`; ``start``
    seeds the Arnoldi vector (a neighbouring speed's modes), else a fixed pseudo-random vector (:data:`SEED`:
    the same answer on every run, where ARPACK's own random start moved results in the 8th digit).  Returns
    (values, vectors, start vector for the next call)."""
    from scipy.sparse.linalg import LinearOperator, eigs, splu

    a, b = sparse_pencil(system)
    size = a.shape[0]
    wanted = min(2 * count + 6, size - 2)
    seed = np.random.default_rng(SEED).standard_normal(size) if start is None or start.shape != (size,) else start
    shifted = splu((a - sigma * b).tocsc())
    operator = LinearOperator((size, size), matvec=lambda v: shifted.solve(b @ v), dtype=float)
    values, vectors = eigs(operator, k=wanted, which="LM", v0=seed)
    values = sigma + 1.0 / values  # ν = 1/(λ - σ)
    values, vectors = _upper(values, vectors, count)
    values, vectors = polished(a, b, values, vectors)
    return values, vectors, np.real(vectors.sum(axis=1))


def polished(a, b, values: np.ndarray, vectors: np.ndarray, sweeps: int = 1) -> tuple[np.ndarray, np.ndarray]:
    r"""Eigenpairs of :math:`A x = \lambda B x` refined by inverse iteration with the eigenvalue as shift:
    :math:`x = (A - \mu B)^{-1} B v`, :math:`\mu \leftarrow \mu + v^H v / v^H x`, :math:`v \leftarrow x/\|x\|`
    (ARPACK's pairs are accurate to about 1e-7 on a stiff shaft line, whose :math:`\|A\|` is large; one sweep,
    converging quadratically, brings them to about 1e-12)."""
    from scipy.sparse.linalg import splu

    values, vectors = values.copy(), vectors.copy()
    for m in range(values.size):
        mu, v = values[m], vectors[:, m] / np.linalg.norm(vectors[:, m])
        for _ in range(sweeps):
            try:
                x = splu((a - mu * b).tocsc()).solve(b @ v)
            except RuntimeError:  # μ is an eigenvalue to rounding
                break
            mu = mu + np.vdot(v, v) / np.vdot(v, x)
            v = x / np.linalg.norm(x)
        values[m], vectors[:, m] = mu, v
    return values, vectors


def damped_modes(system: RotorSystem, count: int, sigma: float = -1.0, start: np.ndarray | None = None
                 ) -> DampedModes:
    """The lowest ``count`` oscillatory modes of ``system`` (module docstring); dense or shift-invert.

    ``start``: the ``basis`` of a neighbouring speed's result, a warm start for the subspace iteration."""
    n = system.n_dof
    basis = None
    if 2 * n <= DENSE_MAX_STATES:
        values, vectors = np.linalg.eig(system.state_matrix())
        values, vectors = _upper(values, vectors, count)
    else:
        values, vectors, basis = _shift_invert_pairs(system, count, sigma, start)
    shapes = vectors[:n]
    shapes = shapes / np.linalg.norm(shapes, axis=0, keepdims=True)
    whirl, kappa = whirl_of(system, shapes)
    return DampedModes(values, shapes, whirl, kappa, basis)


def lowest_modes(system: RotorSystem, count: int) -> ModesResult:
    """The :class:`~antiresonance.analysis.linear.modes.ModesResult` of the lowest ``count`` oscillatory modes,
    each eigenvalue with its conjugate: what :func:`~antiresonance.analysis.linear.modes.modes` gives for them,
    by :func:`damped_modes` (shift-invert above :data:`DENSE_MAX_STATES` states) instead of the dense
    eigensolution of every state; the overdamped roots are not in it."""
    found = damped_modes(system, count)
    values = np.concatenate([found.eigenvalues, found.eigenvalues.conj()])
    return modes_result(system, values, np.concatenate([found.shapes, found.shapes.conj()], axis=1))


def whirl_of(system: RotorSystem, shapes: np.ndarray) -> tuple[tuple[str, ...], np.ndarray]:
    """Whirl direction of each mode shape (columns of ``shapes``) from κ at the output stations."""
    y = shapes[[s.iy for s in system.stations]]
    z = shapes[[s.iz for s in system.stations]]
    size = np.abs(y) ** 2 + np.abs(z) ** 2
    kappa = 2.0 * np.imag(y * np.conj(z)) / np.where(size > 0, size, 1.0)
    significant = size >= WHIRL_FLOOR**2 * size.max(axis=0, keepdims=True)
    labels = []
    for m in range(shapes.shape[1]):
        k = kappa[significant[:, m], m]
        forward, backward = bool(np.all(k >= -WHIRL_TOLERANCE)), bool(np.all(k <= WHIRL_TOLERANCE))
        if forward and backward:
            weighted = np.sum(kappa[:, m] * size[:, m])
            labels.append("forward" if weighted >= 0 else "backward")
        else:
            labels.append("forward" if forward else "backward" if backward else "mixed")
    return tuple(labels), kappa


def mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """MAC matrix (a.shape[1], b.shape[1]) of the columns of two complex shape arrays (module docstring)."""
    cross = np.abs(np.conj(a).T @ b) ** 2
    norms = np.real(np.sum(np.conj(a) * a, axis=0))[:, None] * np.real(np.sum(np.conj(b) * b, axis=0))[None, :]
    return cross / np.where(norms > 0, norms, 1.0)
