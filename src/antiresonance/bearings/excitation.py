r"""Excitation laws for adjustable bearings (paper eqs. 3-4, generalised).

The pads of the adjustable bearing move periodically at the excitation frequency :math:`\Omega_{ex}`, so its
coefficients vary as

.. math::

    K_b(t) = \bigl(1 + \varepsilon_K\, w(\Omega_{ex} t)\bigr) K_b, \qquad
    C_b(t) = \bigl(1 + \varepsilon_C\, w(\Omega_{ex} t + \varphi_C)\bigr) C_b

with a 2π-periodic unit waveform :math:`w` whose peak :math:`\max|w|` is 1, so that ε is the modulation depth.
Waveforms: ``sin`` (the paper's), ``square`` (sign of sin), ``triangle`` (:math:`\tfrac{2}{\pi}\arcsin\sin\theta`)
and ``fourier``, :math:`w = s\sum_h a_h\cos h\theta + b_h\sin h\theta` with the scale :math:`s` chosen so that
:math:`\max|w| = 1`.

The compiled integrators take a modulation as *terms*: matrices :math:`K_j, C_j` each multiplied by a scalar
:math:`g_j(\theta)`, packed in a float array row ``[kind, amplitude, cos φ, sin φ, a_1..a_H, b_1..b_H]``
(see :func:`antiresonance.solvers.waveform.evaluate`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import NamedTuple

import numpy as np

from ..errors import InputError, require
from ..solvers.waveform import HEADER, KIND_CODES, pack_term, waveform_values

WAVEFORMS = tuple(KIND_CODES)
SAME = np.repeat(np.arange(8)[:, None], 2, axis=1)  # each coefficient scales its own waveform: (1 + ε w) laws
DIAGONAL = np.array([[4 * (c // 4) + 3 * i, 4 * (c // 4) + 3 * j]  # c's row and column diagonals (kyy = 0, kzz = 3)
                     for c in range(8) for i, j in [divmod(c % 4, 2)]])


class CoefficientWaves(NamedTuple):
    r"""How a shaft line's bearing coefficients vary with the pad phase θ, per bearing b and coefficient c of
    [kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]: :math:`k_c(\Omega) + r\,g_{row[b, c]}(\theta)` with ``waves`` the
    packed waveform rows :math:`g` and r the coefficient ``scale[b, c, 0]`` when both ``scale[b, c]`` are the
    same, else the geometric mean of the two (see :mod:`antiresonance.solvers.ttmm`); ``force`` (nb, 2) the rows
    of the force the moving pads induce in y and z, :math:`k_{yy}(\Omega)\,g`, :math:`k_{zz}(\Omega)\,g` N
    (−1: none)."""

    waves: np.ndarray
    row: np.ndarray
    scale: np.ndarray
    force: np.ndarray

    @classmethod
    def per_bearing(cls, stiffness_rows: np.ndarray, damping_rows: np.ndarray, n_bearings: int):
        """Bearing b's K × (1 + g_K), C × (1 + g_C) with row b of each (row 0 for all when there is one)."""
        own = np.arange(n_bearings) if stiffness_rows.shape[0] > 1 else np.zeros(n_bearings, dtype=np.int64)
        row = np.empty((n_bearings, 8), dtype=np.int64)
        row[:, :4] = own[:, None]
        row[:, 4:] = stiffness_rows.shape[0] + own[:, None]
        return cls(np.vstack([stiffness_rows, damping_rows]), row, np.tile(SAME, (n_bearings, 1, 1)),
                   -np.ones((n_bearings, 2), dtype=np.int64))


@dataclass(frozen=True)
class Excitation:
    """Periodic modulation of the bearing coefficients (paper eqs. 3-4).

    Parameters
    ----------
    eps : float
        Stiffness modulation depth ε_K, in [0, 1).
    omega_ex : float
        Excitation (pad motion) frequency Ω_ex, rad/s, ≥ 0.
    eps_c : float or None
        Damping modulation depth ε_C in [0, 1); ``None`` means equal to ``eps``.
    phase_c : float
        Phase lead φ_C of the damping modulation, rad.
    waveform : {"sin", "square", "triangle", "fourier"}
    fourier_cos, fourier_sin : tuple of float
        Coefficients a_1.., b_1.. of the ``fourier`` waveform (harmonic 1 first).
    """

    eps: float = 0.0
    omega_ex: float = 0.0
    eps_c: float | None = None
    phase_c: float = 0.0
    waveform: str = "sin"
    fourier_cos: tuple[float, ...] = ()
    fourier_sin: tuple[float, ...] = ()
    _scale: float = field(default=1.0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for key in ("eps", "eps_c"):
            value = getattr(self, key)
            if value is None:
                continue
            require(math.isfinite(value) and 0.0 <= value < 1.0, key, value, "must be in [0, 1)")
        require(math.isfinite(self.omega_ex) and self.omega_ex >= 0.0, "omega_ex", self.omega_ex,
                "must be a finite frequency ≥ 0 rad/s")
        require(math.isfinite(self.phase_c), "phase_c", self.phase_c, "must be a finite angle in rad")
        require(self.waveform in KIND_CODES, "waveform", self.waveform, f"must be one of {', '.join(WAVEFORMS)}")
        object.__setattr__(self, "fourier_cos", tuple(float(a) for a in self.fourier_cos))
        object.__setattr__(self, "fourier_sin", tuple(float(b) for b in self.fourier_sin))
        if self.waveform == "fourier":
            coefficients = np.array(self.fourier_cos + self.fourier_sin)
            require(coefficients.size > 0 and np.all(np.isfinite(coefficients)) and np.any(coefficients != 0.0),
                    "fourier_cos", self.fourier_cos,
                    "the fourier waveform needs finite coefficients, at least one non-zero")
            theta = np.linspace(0.0, 2.0 * np.pi, 4096, endpoint=False)
            peak = np.max(np.abs(waveform_values(pack_term("fourier", 1.0, 0.0, self.fourier_cos,
                                                           self.fourier_sin), theta)))
            object.__setattr__(self, "_scale", 1.0 / peak)
        elif self.fourier_cos or self.fourier_sin:
            raise InputError("fourier_cos", self.fourier_cos, "fourier coefficients need waveform = 'fourier'")

    def scaled(self, factor: float) -> "Excitation":
        """This law with both depths ε_K and ε_C multiplied by ``factor``."""
        return replace(self, eps=factor * self.eps, eps_c=None if self.eps_c is None else factor * self.eps_c)

    def at_depth(self, eps: float) -> "Excitation":
        """This law at ε_K = ``eps``, ε_C kept in its ratio ε_C/ε_K (equal when ``eps_c`` is unset or ε_K = 0)."""
        eps_c = None
        if self.eps_c is not None:
            ratio = self.eps_c / self.eps if self.eps > 0 else 1.0
            eps_c = min(ratio * eps, 0.999)
        return replace(self, eps=float(eps), eps_c=eps_c)

    def at_frequency(self, omega_ex: float) -> "Excitation":
        """This law at Ω_ex = ``omega_ex`` (rad/s)."""
        return replace(self, omega_ex=float(omega_ex))

    @property
    def eps_damping(self) -> float:
        """ε_C, the damping modulation depth (``eps`` unless set on its own)."""
        return self.eps if self.eps_c is None else self.eps_c

    @property
    def active(self) -> bool:
        """True when the coefficients actually vary in time."""
        return self.omega_ex > 0.0 and (self.eps > 0.0 or self.eps_damping > 0.0)

    @property
    def harmonics(self) -> int:
        """H, the highest harmonic of the waveform that the step rule resolves (the fourier coefficients'
        count; 1 for sin, and for square and triangle, whose higher harmonics are small)."""
        return max(1, len(self.fourier_cos), len(self.fourier_sin))

    @property
    def period(self) -> float:
        """Excitation period 2π/Ω_ex, s (inf when Ω_ex = 0)."""
        return 2.0 * math.pi / self.omega_ex if self.omega_ex > 0 else math.inf

    def w(self, theta: np.ndarray | float) -> np.ndarray:
        """The unit waveform w(θ), peak 1."""
        return waveform_values(self._term(1.0, 0.0), np.asarray(theta, dtype=float))

    def stiffness_factor(self, t: np.ndarray | float) -> np.ndarray:
        """1 + ε_K w(Ω_ex t)."""
        return 1.0 + waveform_values(self._term(self.eps, 0.0), self.omega_ex * np.asarray(t, dtype=float))

    def damping_factor(self, t: np.ndarray | float) -> np.ndarray:
        """1 + ε_C w(Ω_ex t + φ_C)."""
        return 1.0 + waveform_values(self._term(self.eps_damping, self.phase_c),
                                     self.omega_ex * np.asarray(t, dtype=float))

    def _term(self, amplitude: float, phase: float) -> np.ndarray:
        return pack_term(self.waveform, amplitude * self._scale, phase, self.fourier_cos, self.fourier_sin)

    def kernel_terms(self) -> tuple[np.ndarray, np.ndarray]:
        """Packed waveform rows ``(stiffness_term, damping_term)``, each shape (1, 4 + 2H).

        The bearing stiffness is multiplied by ``1 + g_K(θ)`` and the damping by ``1 + g_C(θ)``, θ = Ω_ex t.
        """
        width = HEADER + 2 * self.harmonics
        rows = []
        for amplitude, phase in ((self.eps, 0.0), (self.eps_damping, self.phase_c)):
            term = self._term(amplitude if self.omega_ex > 0 else 0.0, phase)
            padded = np.zeros(width)
            padded[: term.size] = term
            rows.append(padded[None, :])
        return rows[0], rows[1]

    induces_force = False  # the (1 + ε w) law has no force of the pads' own

    def coefficient_waves(self, n_bearings: int) -> CoefficientWaves:
        """The same law on each of a shaft line's ``n_bearings`` bearings (the TTMM kernel's form)."""
        return CoefficientWaves.per_bearing(*self.kernel_terms(), n_bearings)

    def kernel_matrices(self, system) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(K terms, waveform rows, C terms, waveform rows) for the run-up kernel: the system's bearing
        matrices, each with its :meth:`kernel_terms` row."""
        wave_k, wave_c = self.kernel_terms()
        return system.bearing_stiffness[None], wave_k, system.bearing_damping[None], wave_c


def excitation_attrs(excitation) -> dict:
    """The modulation law as the attributes every result writes (``eps``, ``eps_c``, ``omega_ex_rad_s``,
    ``phase_c_rad``, ``waveform``)."""
    return {"eps": excitation.eps, "eps_c": excitation.eps_damping, "omega_ex_rad_s": excitation.omega_ex,
            "phase_c_rad": excitation.phase_c, "waveform": excitation.waveform}
