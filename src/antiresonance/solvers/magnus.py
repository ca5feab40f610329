r"""Monodromy matrix by exponential integrators: exact exponentials of the frozen system over sub-intervals.

For :math:`\dot X = A(t) X`, :math:`A(t) = A_0 + \sum_j g_j(\Omega_{ex}t) A_j`, one sub-interval
:math:`[t_n, t_n + h]` is advanced by a product of matrix exponentials of combinations of :math:`A` at fixed
nodes of the sub-interval (:data:`SCHEMES`):

* order 2, the exponential midpoint rule, :math:`X_{n+1} = \exp\bigl(hA(t_n + h/2)\bigr) X_n`;
* order 4, the commutator-free Magnus method of two exponentials (Blanes & Moan, *Fourth- and sixth-order
  commutator-free Magnus integrators for linear and non-linear dynamical systems*, Appl. Numer. Math. 56
  (2006) 1519-1537; Alvermann & Fehske, J. Comput. Phys. 230 (2011) 5930-5956),

  .. math::

      X_{n+1} = \exp\bigl(h(\alpha_2 A_1 + \alpha_1 A_2)\bigr)\,\exp\bigl(h(\alpha_1 A_1 + \alpha_2 A_2)\bigr) X_n,
      \qquad \alpha_{1,2} = \tfrac14 \pm \tfrac{\sqrt3}{6}, \quad
      A_{1,2} = A\bigl(t_n + (\tfrac12 \mp \tfrac{\sqrt3}{6})h\bigr)

  (the factor weighted to the earlier Gauss node acts first).  It replaces the classical two-point Magnus
  step :math:`\exp(\tfrac h2(A_1 + A_2) - \tfrac{\sqrt3}{12}h^2[A_1, A_2])`, whose commutator term is not small
  where :math:`h\max|\lambda| \gg 1` (on a plain-bearing rotor's stiff overdamped roots it needed twice the
  sub-intervals of the midpoint rule for the same accuracy): every factor here is the exponential of an
  average of physical system matrices, dissipative where they are.

The exponentials take the stiff modes exactly (a constant :math:`A` is integrated exactly by any number of
sub-intervals), so the number of sub-intervals is set by how fast the coefficients vary, not by the stiffest
mode as for RK4 (:mod:`antiresonance.solvers.monodromy`); the order is that of smooth coefficients (a square
wave's jumps reduce it to 1 unless they fall on sub-interval ends) and the stiff modes can delay the
asymptotic order (measured on the 180-dof plain-bearing rotor: error ratios 5 to 9 per halving for order 4).

Contract.  :func:`prepare` balances the matrices once (:func:`scipy.linalg.matrix_balance` of :math:`A_0`,
no permutation: a diagonal similarity :math:`D^{-1}AD`, which the exponential commutes with), so that the
scaling and squaring is not set by the disparity of q and q̇ units; :func:`monodromy_exponential` runs the
compiled kernel :func:`propagate_exponential` (Numba, ``nogil``, nothing allocated inside the step loop) from
the identity over one period :math:`T = 2\pi/\Omega_{ex}` in ``sub_intervals`` equal sub-intervals and returns
the unbalanced :math:`\Phi = X(T)`; :func:`magnus_monodromy_reference` is the same scheme in plain NumPy with
:func:`scipy.linalg.expm`, what the kernel is tested against.  The kernel's exponential :func:`expm_into` is the
scaling and squaring method with Padé approximants of degree 3, 5, 7, 9 or 13 chosen by the 1-norm (Higham,
*The scaling and squaring method for the matrix exponential revisited*, SIAM J. Matrix Anal. Appl. 26 (2005)
1179-1193, Algorithm 2.3), its linear solve an in-place LU with partial pivoting.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import scipy.linalg
from numba import njit

from ..errors import require
from .waveform_kernels import evaluate

_S3 = math.sqrt(3.0)
GAUSS = (0.5 - _S3 / 6, 0.5 + _S3 / 6)
# order: (nodes c_q in [0, 1], weights (exponentials, nodes)): factor e = exp(h Σ_q W[e, q] A(t_n + c_q h)),
# applied in the order of e
SCHEMES = {
    2: (np.array([0.5]), np.array([[1.0]])),
    4: (np.array(GAUSS), np.array([[0.25 + _S3 / 6, 0.25 - _S3 / 6], [0.25 - _S3 / 6, 0.25 + _S3 / 6]])),
}

# Higham (2005), Table 2.3 (θ_m, double precision) and the Padé coefficients b_k of r_m, k = 0..m
_THETA = np.array([1.495585217958292e-2, 2.539398330063230e-1, 9.504178996162932e-1, 2.097847961257068e0,
                   5.371920351148152e0])
_PADE = np.zeros((5, 14))
_PADE[0, :4] = [120.0, 60.0, 12.0, 1.0]
_PADE[1, :6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0]
_PADE[2, :8] = [17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0]
_PADE[3, :10] = [17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0, 2162160.0, 110880.0,
                 3960.0, 90.0, 1.0]
_PADE[4, :] = [64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
               129060195264000.0, 10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0,
               960960.0, 16380.0, 182.0, 1.0]
WORK = 7  # (m, m) work matrices of expm_into


@njit(cache=True, nogil=True, inline="always")
def _matmul(a, b, out, row):
    """out = a @ b, accumulated row by row in ``row`` (at least b's columns long; out may not be b)."""
    m, k = a.shape
    n = b.shape[1]
    for i in range(m):
        for j in range(n):
            row[j] = 0.0
        for p in range(k):
            v = a[i, p]
            for j in range(n):
                row[j] += v * b[p, j]
        for j in range(n):
            out[i, j] = row[j]


@njit(cache=True, nogil=True)
def _solve_in_place(a, b, pivot):
    """b ← a⁻¹ b by LU with partial pivoting; a is overwritten by its factors."""
    m = a.shape[0]
    n = b.shape[1]
    for k in range(m):
        best, row = abs(a[k, k]), k
        for i in range(k + 1, m):
            if abs(a[i, k]) > best:
                best, row = abs(a[i, k]), i
        pivot[k] = row
        if row != k:
            for j in range(m):
                a[k, j], a[row, j] = a[row, j], a[k, j]
            for j in range(n):
                b[k, j], b[row, j] = b[row, j], b[k, j]
        inverse = 1.0 / a[k, k]
        for i in range(k + 1, m):
            factor = a[i, k] * inverse
            a[i, k] = factor
            if factor != 0.0:
                for j in range(k + 1, m):
                    a[i, j] -= factor * a[k, j]
                for j in range(n):
                    b[i, j] -= factor * b[k, j]
    for k in range(m - 1, -1, -1):
        for p in range(k + 1, m):
            factor = a[k, p]
            for j in range(n):
                b[k, j] -= factor * b[p, j]
        inverse = 1.0 / a[k, k]
        for j in range(n):
            b[k, j] *= inverse


@njit(cache=True, nogil=True)
def expm_into(matrix, out, work, pivot, row):
    """out = exp(matrix) by scaling and squaring with a Padé approximant (module docstring; Higham 2005,
    Algorithm 2.3).  ``matrix`` is left as it is; ``work`` (WORK, m, m), ``pivot`` (m,) int64 and ``row`` (m,) are scratch."""
    m = matrix.shape[0]
    norm = 0.0
    for j in range(m):
        column = 0.0
        for i in range(m):
            column += abs(matrix[i, j])
        norm = max(norm, column)
    degree, squarings = 4, 0
    for d in range(4):
        if norm <= _THETA[d]:
            degree = d
            break
    if degree == 4 and norm > _THETA[4]:
        squarings = int(math.ceil(math.log2(norm / _THETA[4])))
    a, a2, a4, a6, u, v, t = work[0], work[1], work[2], work[3], work[4], work[5], work[6]
    factor = 0.5 ** squarings
    for i in range(m):
        for j in range(m):
            a[i, j] = factor * matrix[i, j]
    b = _PADE[degree]
    _matmul(a, a, a2, row)
    if degree >= 1:
        _matmul(a2, a2, a4, row)
    if degree >= 2:
        _matmul(a4, a2, a6, row)
    if degree == 4:
        for i in range(m):
            for j in range(m):
                u[i, j] = b[13] * a6[i, j] + b[11] * a4[i, j] + b[9] * a2[i, j]
                v[i, j] = b[12] * a6[i, j] + b[10] * a4[i, j] + b[8] * a2[i, j]
        _matmul(a6, u, t, row)
        for i in range(m):
            for j in range(m):
                t[i, j] += b[7] * a6[i, j] + b[5] * a4[i, j] + b[3] * a2[i, j]
            t[i, i] += b[1]
        _matmul(a, t, u, row)
        _matmul(a6, v, t, row)
        for i in range(m):
            for j in range(m):
                v[i, j] = t[i, j] + b[6] * a6[i, j] + b[4] * a4[i, j] + b[2] * a2[i, j]
            v[i, i] += b[0]
    else:
        if degree == 3:
            _matmul(a4, a4, t, row)  # A⁸
        for i in range(m):
            for j in range(m):
                odd = b[3] * a2[i, j]
                even = b[2] * a2[i, j]
                if degree >= 1:
                    odd += b[5] * a4[i, j]
                    even += b[4] * a4[i, j]
                if degree >= 2:
                    odd += b[7] * a6[i, j]
                    even += b[6] * a6[i, j]
                if degree == 3:
                    odd += b[9] * t[i, j]
                    even += b[8] * t[i, j]
                t[i, j] = odd
                v[i, j] = even
            t[i, i] += b[1]
            v[i, i] += b[0]
        _matmul(a, t, u, row)
    for i in range(m):
        for j in range(m):
            t[i, j] = v[i, j] - u[i, j]
            out[i, j] = v[i, j] + u[i, j]
    _solve_in_place(t, out, pivot)
    for _ in range(squarings):
        _matmul(out, out, t, row)
        for i in range(m):
            for j in range(m):
                out[i, j] = t[i, j]


@njit(cache=True, nogil=True)
def propagate_exponential(base, terms, waves, omega_ex, h, nodes, weights, step_begin, step_end, x):
    r"""Exponential-integrator sub-intervals ``[step_begin, step_end)`` of :math:`\dot X = A(\Omega_{ex}t) X`,
    X (m, p) updated in place (state-in/state-out, as :func:`antiresonance.solvers.monodromy.propagate`).

    ``base`` (m, m) A_0 and ``terms`` (n_terms, m, m) A_j, dense, 1/s; ``waves`` (n_terms, width) packed waveform
    terms g_j; ``h`` the sub-interval, s; ``nodes`` (q,) and ``weights`` (e, q) the scheme (:data:`SCHEMES`)."""
    m, p = x.shape
    n_terms = terms.shape[0]
    n_exp, n_nodes = weights.shape
    exponent = np.empty((m, m))
    factor = np.empty((m, m))
    work = np.empty((WORK, m, m))
    pivot = np.empty(m, dtype=np.int64)
    row = np.empty(max(m, p))
    y = np.empty((m, p))
    values = np.empty((n_nodes, n_terms))
    coefficients = np.empty(n_terms)
    for step in range(step_begin, step_end):
        for q in range(n_nodes):
            theta = omega_ex * (step + nodes[q]) * h
            c, s = math.cos(theta), math.sin(theta)
            for j in range(n_terms):
                values[q, j] = evaluate(waves, j, c, s)
        for e in range(n_exp):
            total = 0.0
            for q in range(n_nodes):
                total += weights[e, q]
            for j in range(n_terms):
                coefficients[j] = 0.0
                for q in range(n_nodes):
                    coefficients[j] += weights[e, q] * values[q, j]
            for i in range(m):
                for k in range(m):
                    exponent[i, k] = h * total * base[i, k]
            for j in range(n_terms):
                g = h * coefficients[j]
                if g != 0.0:
                    for i in range(m):
                        for k in range(m):
                            exponent[i, k] += g * terms[j, i, k]
            expm_into(exponent, factor, work, pivot, row)
            _matmul(factor, x, y, row)
            for i in range(m):
                for c in range(p):
                    x[i, c] = y[i, c]


class Balanced(NamedTuple):
    """The matrices of :func:`prepare`: ``base`` D⁻¹A_0D, ``terms`` D⁻¹A_jD (dense, contiguous) and ``scale``
    the diagonal of D."""

    base: np.ndarray
    terms: np.ndarray
    scale: np.ndarray


def prepare(base: np.ndarray, terms: np.ndarray) -> Balanced:
    """The one-off diagonal balancing of the module docstring."""
    _, (scale, _) = scipy.linalg.matrix_balance(base, permute=False, separate=True)
    return Balanced(np.ascontiguousarray(base * scale[None, :] / scale[:, None]),
                    np.ascontiguousarray(terms * scale[None, None, :] / scale[None, :, None]), scale)


def _scheme(order: int):
    require(order in SCHEMES, "order", order, f"must be one of {', '.join(map(str, SCHEMES))}")
    return SCHEMES[order]


def monodromy_exponential(balanced: Balanced, waves: np.ndarray, omega_ex: float, sub_intervals: int,
                          order: int = 4) -> np.ndarray:
    """Φ = X(T), X(0) = I, over ``sub_intervals`` equal steps of the scheme of ``order`` (module docstring), by
    the compiled kernel; ``balanced`` from :func:`prepare`."""
    nodes, weights = _scheme(order)
    require(sub_intervals >= 1, "sub_intervals", sub_intervals, "must be ≥ 1")
    x = np.eye(balanced.base.shape[0])
    propagate_exponential(balanced.base, balanced.terms, np.ascontiguousarray(waves, dtype=float), omega_ex,
                          2 * math.pi / omega_ex / sub_intervals, nodes, weights, 0, sub_intervals, x)
    scale = balanced.scale
    return x * scale[:, None] / scale[None, :]


def magnus_monodromy(base: np.ndarray, terms: np.ndarray, waves: np.ndarray, omega_ex: float,
                     sub_intervals: int, order: int = 4) -> np.ndarray:
    """:func:`monodromy_exponential` of ``base`` (m, m) A_0, ``terms`` (p, m, m) A_j and ``waves`` (p, width)."""
    return monodromy_exponential(prepare(base, terms), waves, omega_ex, sub_intervals, order)


def magnus_monodromy_reference(base: np.ndarray, terms: np.ndarray, waves: np.ndarray, omega_ex: float,
                               sub_intervals: int, order: int = 4) -> np.ndarray:
    """The same scheme in plain NumPy with :func:`scipy.linalg.expm`: what the kernel is tested against."""
    from .waveform import waveform_values

    nodes, weights = _scheme(order)
    balanced = prepare(base, terms)
    h = 2 * math.pi / omega_ex / sub_intervals
    x = np.eye(base.shape[0])
    for n in range(sub_intervals):
        at_nodes = [balanced.base + np.tensordot(
            np.array([float(waveform_values(row, np.array([omega_ex * (n + c) * h]))[0]) for row in waves]),
            balanced.terms, axes=1) for c in nodes]
        for row in weights:
            x = scipy.linalg.expm(h * sum(w * a for w, a in zip(row, at_nodes))) @ x
    scale = balanced.scale
    return x * scale[:, None] / scale[None, :]
