r"""First-order averaging estimate of the Floquet exponents near a combination or parametric resonance.

Write the free motion in the complex modal coordinates of the unmodulated system, :math:`x = V z`,
:math:`V^{-1}A_0V = \Lambda = \mathrm{diag}(\lambda_k)`:

.. math::

    \dot z = \Lambda z + V^{-1}P(\theta)V z, \qquad
    P(\theta) = \sum_j g_j(\theta)A_j = \sum_h P_h e^{ih\theta}, \qquad \theta = \Omega_{ex}t,

with :math:`P_h = \sum_j c_{j,h} A_j` and :math:`c_{j,h}` the Fourier coefficients of the waveform terms
:math:`g_j` (:func:`antiresonance.analysis.periodic.floquet.first_order_terms`: :math:`g_K A_K + g_C A_C` for a
:class:`~antiresonance.bearings.excitation.Excitation`, one term per harmonic for a coefficient table).  Near a resonance a group G of modes satisfies
:math:`\mathrm{Im}\,\lambda_k - n_k\Omega_{ex} \approx \omega_*` for integers :math:`n_k`.  Substituting
:math:`z_k = e^{in_k\Omega_{ex}t}u_k` and keeping, to first order in ε, only the slowly varying terms
(:math:`h = n_k - n_l`):

.. math::

    \dot u = J u, \qquad
    J_{kl} = (\lambda_k - in_k\Omega_{ex})\,\delta_{kl} + \bigl(V^{-1}P_{n_k-n_l}V\bigr)_{kl}, \qquad k, l \in G .

The eigenvalues of J are the Floquet exponents of the group modulo :math:`i\Omega_{ex}`.  For two modes i, j with
:math:`n_i = 0, n_j = n` this is the classical result for the difference-type combination resonance
:math:`\Omega_{ex} \approx (\omega_j - \omega_i)/n` (and the sum type when j is the conjugate of a mode,
:math:`\Omega_{ex} \approx (\omega_i + \omega_l)/n`; the principal parametric resonance
:math:`\Omega_{ex} \approx 2\omega_k/n` when it is k's own conjugate):

.. math::

    \rho_\pm = \tfrac12(\lambda_i + \lambda_j - in\Omega_{ex}) \pm
    \sqrt{\tfrac14(\lambda_i - \lambda_j + in\Omega_{ex})^2 + (\tilde P_{-n})_{ij}(\tilde P_{n})_{ji}},
    \qquad \tilde P = V^{-1}PV .

When the product of the coupling coefficients is negative real (symmetric systems) the real parts approach
each other (damping flows from the well-damped to the lightly damped mode, the parametric anti-resonance);
when it is positive they separate (the difference-type combination resonance of non-conservative systems).
At first order the n-th combination needs the n-th harmonic of the waveform, so for a pure sine only n = 1
appears.  References: Tondl, *To the problem of quenching self-excited vibrations*, Acta Technica ČSAV 43
(1998); Dohnal, *General parametric stiffness excitation — anti-resonance frequency and symmetry*, Acta
Mechanica 196 (2008) 15-31; Dohnal & Verhulst, *Averaging in vibration suppression by parametric stabilization*,
Nonlinear Dynamics 54 (2008) 231-248; Ecker and Dohnal's work on rotors on active magnetic bearings (the
seed paper's ref. [32]).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...bearings.excitation import Excitation
from ...models.system import RotorSystem
from ...solvers.waveform import waveform_values
from .floquet import first_order_terms

FOURIER_SAMPLES = 256
PIECEWISE_HARMONICS = 9  # harmonics kept of the square and triangle waveforms (odd ones: 1/h and 1/h² decay)


@dataclass(frozen=True, eq=False)
class ModalForm:
    """Complex modal form of the modulated system: ``eigenvalues`` (m,), ``coupling[h]`` = V⁻¹P_hV (m, m) for
    harmonics h = −H..H (index h + H) at the modulation's depths."""

    eigenvalues: np.ndarray
    coupling: np.ndarray
    harmonics: int

    def coefficient(self, h: int) -> np.ndarray:
        if abs(h) > self.harmonics:
            return np.zeros_like(self.coupling[0])
        return self.coupling[h + self.harmonics]


def modal_form(system: RotorSystem, excitation) -> ModalForm:
    """:class:`ModalForm` of ``system`` under ``excitation`` (module docstring); any law with
    ``kernel_matrices`` (:func:`~antiresonance.analysis.periodic.floquet.first_order_terms`)."""
    a0, terms, waves = first_order_terms(system, excitation)
    values, vectors = np.linalg.eig(a0)
    inverse = np.linalg.inv(vectors)
    harmonics = (excitation.harmonics if excitation.waveform in ("sin", "fourier", "periodic") else PIECEWISE_HARMONICS)
    theta = 2 * np.pi * np.arange(FOURIER_SAMPLES) / FOURIER_SAMPLES
    spectra = np.array([np.fft.fft(waveform_values(row, theta)) / FOURIER_SAMPLES for row in waves])
    modal = np.array([inverse @ term @ vectors for term in terms])
    coupling = np.array([np.tensordot(spectra[:, h], modal, axes=1) for h in range(-harmonics, harmonics + 1)])
    return ModalForm(values, coupling, harmonics)


def resonant_group(form: ModalForm, omega_ex: float, anchor: int, window: float = 0.25) -> list[tuple[int, int]]:
    """Members (mode index, shift n_k) in resonance with mode ``anchor``:
    |Im λ_k − n_k Ω_ex − Im λ_anchor| ≤ window·Ω_ex for some |n_k| ≤ H (n_anchor = 0)."""
    lam = form.eigenvalues
    members = []
    for k in range(lam.size):
        shift = int(np.round((lam[k].imag - lam[anchor].imag) / omega_ex))
        if abs(shift) <= form.harmonics and abs(lam[k].imag - shift * omega_ex - lam[anchor].imag) <= window * omega_ex:
            members.append((k, shift))
    return members


def averaged_exponents(form: ModalForm, omega_ex: float, members: list[tuple[int, int]]) -> np.ndarray:
    """Eigenvalues of the averaged matrix J of the module docstring (exponents modulo iΩ_ex, 1/s)."""
    return np.linalg.eigvals(averaged_matrix(form, omega_ex, members))


def averaged_matrix(form: ModalForm, omega_ex: float, members: list[tuple[int, int]]) -> np.ndarray:
    """The averaged matrix J of the module docstring on the group ``members``."""
    size = len(members)
    matrix = np.zeros((size, size), dtype=complex)
    for a, (k, n_k) in enumerate(members):
        for b, (l, n_l) in enumerate(members):
            matrix[a, b] = form.coefficient(n_k - n_l)[k, l]
        matrix[a, a] += form.eigenvalues[k] - 1j * n_k * omega_ex
    return matrix


def least_damped_index(lam: np.ndarray) -> int:
    """Index of the least-damped (smallest damping ratio) oscillatory eigenvalue with Im λ > 0 in ``lam``."""
    upper = np.flatnonzero(lam.imag > 1e-9 * np.abs(lam))
    return int(upper[np.argmin(-lam.real[upper] / np.abs(lam[upper]))])


def combination_group(form: ModalForm, frequency_i: float, frequency_j: float, n: int, kind: str,
                      cluster: float = 0.05) -> list[tuple[int, int]]:
    """Members of the combination (ω_j ∓ ω_i)/n: the modes within ``cluster`` (relative) of ω_i with shift 0,
    and those near ω_j with shift n (difference) or the conjugates of those near ω_j with shift −n (sum)."""
    lam = form.eigenvalues
    upper = np.flatnonzero(lam.imag > 1e-9 * np.abs(lam))
    members = [(int(k), 0) for k in upper if abs(lam[k].imag - frequency_i) <= cluster * frequency_i]
    partners = [int(k) for k in upper if abs(lam[k].imag - frequency_j) <= cluster * frequency_j]
    if kind == "difference":
        members += [(k, n) for k in partners if (k, 0) not in members]
    else:
        conjugates = [int(np.argmin(np.abs(lam - np.conj(lam[k])))) for k in partners]
        members += [(k, -n) for k in conjugates]
    return members


def averaged_decay_rate(system: RotorSystem, excitation: Excitation, omega_ex_values,
                        members: list[tuple[int, int]] | None = None, window: float = 0.25,
                        form: "ModalForm | None" = None, target: int | None = None) -> np.ndarray:
    """Averaging estimate of σ = −max Re ρ over a resonant group at each Ω_ex (1/s), or, with ``target`` (an
    index into the eigenvalues of ``form``), −Re ρ of the exponent whose eigenvector of J lies most on that
    mode: the target mode's decay rate rather than the group's least-damped one.

    ``members`` fixes the group (e.g. :func:`combination_group`); by default it is
    :func:`resonant_group` of the least-damped mode at each Ω_ex, which changes, and makes σ jump, where a
    mode enters or leaves the window.  Outside any resonance the group is the mode alone and σ is its
    unmodulated decay rate (first order).  ``form``: the :func:`modal_form` of ``system`` and ``excitation``,
    if already at hand (it does not depend on Ω_ex)."""
    form = form if form is not None else modal_form(system, excitation.at_frequency(1.0))
    anchor = least_damped_index(form.eigenvalues) if target is None else target
    rates = []
    for omega_ex in np.atleast_1d(omega_ex_values):
        group = members if members is not None else resonant_group(form, float(omega_ex), anchor, window)
        if target is not None and (target, 0) in group:
            values, vectors = np.linalg.eig(averaged_matrix(form, float(omega_ex), group))
            rates.append(-float(values[np.argmax(np.abs(vectors[group.index((target, 0))]))].real))
        else:
            rates.append(-float(np.max(averaged_exponents(form, float(omega_ex), group).real)))
    return np.array(rates)
