r"""Row-compressed matrices sharing one sparsity pattern, :math:`A(\theta) = A_0 + \sum_j g_j(\theta) A_j`.

Rotor matrices are mostly zeros, and the modulated parts (bearing matrices) sit inside the pattern of the
constant part, so the run-up kernel (:mod:`antiresonance.solvers.rk4`) and the monodromy propagator
(:mod:`antiresonance.solvers.monodromy`) hold :math:`A_0` and the :math:`A_j` on one pattern and assemble
:math:`A(\theta)` entry by entry with :func:`assemble`, :math:`g_j` being packed waveform terms
(:mod:`antiresonance.solvers.waveform`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .waveform_kernels import evaluate


class SparseRows(NamedTuple):
    """Row-compressed matrices sharing one sparsity pattern: ``base + Σ_j g_j terms[j]``.

    ``pointer`` (n+1,), ``columns`` (nnz,), ``base`` (nnz,), ``terms`` (m, nnz)."""

    pointer: np.ndarray
    columns: np.ndarray
    base: np.ndarray
    terms: np.ndarray


def sparse_rows(base: np.ndarray, terms: np.ndarray) -> SparseRows:
    """Pack dense ``base`` (n, n) and ``terms`` (m, n, n) on the union of their non-zero patterns."""
    mask = (base != 0) | np.any(terms != 0, axis=0)
    rows, cols = np.nonzero(mask)
    pointer = np.searchsorted(rows, np.arange(base.shape[0] + 1)).astype(np.int64)
    return SparseRows(pointer, cols.astype(np.int64), np.ascontiguousarray(base[rows, cols]),
                      np.ascontiguousarray(terms[:, rows, cols]))


@njit(cache=True, inline="always")
def assemble(base, terms, waves, cos_theta, sin_theta, out):
    """out (nnz,) = base + Σ_j g_j(θ) terms[j] on the shared pattern, θ given by its cosine and sine."""
    for e in range(base.shape[0]):
        out[e] = base[e]
    for j in range(waves.shape[0]):
        g = evaluate(waves, j, cos_theta, sin_theta)
        if g != 0.0:
            for e in range(base.shape[0]):
                out[e] += g * terms[j, e]
