r"""The rotor-bearing system with time-periodic bearing coefficients, in the frequency domain (Hill's form).

With the excitation law of :mod:`antiresonance.bearings.excitation` (or a table law such as
:class:`~antiresonance.bearings.periodic.PeriodicCoefficients`) the equations of motion at a fixed speed are

.. math::

    M\ddot q + C(\theta)\,\dot q + K(\theta)\,q = f(t), \qquad
    K(\theta) = \sum_{h=-H_w}^{H_w}\hat K_h e^{ih\theta}, \quad C(\theta) = \sum_h \hat C_h e^{ih\theta},
    \quad \theta = \Omega_{ex} t,

:math:`\hat K_0 = K_r + K_b` (the waveforms have zero mean), :math:`\hat K_h = \sum_j c_h(g_j) K_j` for the
modulated matrices :math:`K_j` of ``kernel_matrices(system)`` and the Fourier coefficients :math:`c_h` of their
waveforms (:func:`antiresonance.solvers.waveform.fourier_coefficients`), :math:`\hat K_{-h} = \bar{\hat K}_h`.

A solution :math:`q = e^{st}\sum_{k=-H}^{H} q_k e^{ik\Omega_{ex}t}` turns the equations into the block
system (Hill 1886; e.g. Nayfeh & Mook, *Nonlinear Oscillations*, 1979, §5.3)

.. math::

    \sum_{l} \Bigl[\delta_{kl}\bigl(s_k^2 M + s_k \hat C_0 + \hat K_0\bigr)
    + (1 - \delta_{kl})\bigl(\hat K_{k-l} + s_l \hat C_{k-l}\bigr)\Bigr] q_l = f_k,
    \qquad s_k = s + ik\Omega_{ex},

block-banded with half-bandwidth :math:`\min(H_w, 2H)` blocks, each block as sparse as M, C and K.  With
:math:`s = i\Omega` and :math:`f_0 = u\Omega^2` it is the harmonic-balance (steady unbalance) response of
:mod:`antiresonance.analysis.periodic.harmonic_balance`; with f = 0 its eigenvalues s are the Floquet exponents
(:mod:`antiresonance.analysis.periodic.hill`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ...models.system import RotorSystem
from ...solvers.waveform import fourier_coefficients


@dataclass(frozen=True, eq=False)
class PeriodicSystem:
    """Fourier coefficients of one speed's periodic system (module docstring), sparse.

    ``stiffness[h]``, ``damping[h]`` are :math:`\\hat K_h, \\hat C_h` for h = 0..H_w (N/m, N·s/m, complex
    for h ≥ 1); ``mass`` M (kg); ``unbalance`` u (kg·m); ``omega_ex`` Ω_ex (rad/s)."""

    mass: sp.csr_matrix
    stiffness: tuple
    damping: tuple
    unbalance: np.ndarray
    omega_ex: float

    @property
    def n_dof(self) -> int:
        return self.mass.shape[0]

    @property
    def wave_harmonics(self) -> int:
        """H_w, the highest harmonic of the coefficients that is kept."""
        return len(self.stiffness) - 1

    def block_matrix(self, s: complex, harmonics: int) -> sp.csc_matrix:
        """The Hill matrix of the module docstring at exponent ``s`` for k = −H..H (H = ``harmonics``)."""
        orders = np.arange(-harmonics, harmonics + 1)
        s_k = s + 1j * orders * self.omega_ex
        size = orders.size
        parts = [sp.kron(sp.diags(s_k**2), self.mass), sp.kron(sp.diags(s_k), self.damping[0]),
                 sp.kron(sp.identity(size), self.stiffness[0])]
        for h in range(1, min(self.wave_harmonics, 2 * harmonics) + 1):
            for sign in (1, -1):
                k_h = self.stiffness[h] if sign == 1 else self.stiffness[h].conj()
                c_h = self.damping[h] if sign == 1 else self.damping[h].conj()
                shift = sp.eye(size, k=-sign * h)  # row k, column l = k − sign·h
                if k_h.nnz:
                    parts.append(sp.kron(shift, k_h))
                if c_h.nnz:
                    parts.append(sp.kron(shift @ sp.diags(s_k), c_h))
        return sp.csc_matrix(sum(parts[1:], parts[0]))


def periodic_system(system: RotorSystem, excitation, wave_harmonics: int) -> PeriodicSystem:
    """:class:`PeriodicSystem` of ``system`` under ``excitation`` (any law with ``kernel_matrices``), keeping the
    waveform harmonics 1..``wave_harmonics`` (a sine law has only the first; a square wave has all odd ones)."""
    mass, damping, stiffness = system.matrices()
    k_terms, wave_k, c_terms, wave_c = excitation.kernel_matrices(system)
    stiffness_h, damping_h = [sp.csr_matrix(stiffness)], [sp.csr_matrix(damping)]
    coefficients_k = [fourier_coefficients(row, wave_harmonics) for row in wave_k]
    coefficients_c = [fourier_coefficients(row, wave_harmonics) for row in wave_c]
    for h in range(wave_harmonics):
        stiffness_h.append(sp.csr_matrix(sum((c[h] * m for c, m in zip(coefficients_k, k_terms)),
                                             np.zeros(mass.shape, complex))))
        damping_h.append(sp.csr_matrix(sum((c[h] * m for c, m in zip(coefficients_c, c_terms)),
                                           np.zeros(mass.shape, complex))))
    return PeriodicSystem(sp.csr_matrix(mass), tuple(stiffness_h), tuple(damping_h), system.unbalance,
                          float(excitation.omega_ex))
