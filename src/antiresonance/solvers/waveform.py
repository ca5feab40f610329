r"""Periodic scalar waveforms: their packed form, shared by the compiled kernels and their Python callers (pure
NumPy: loading a model does not import Numba; the kernels' own evaluation is
:func:`antiresonance.solvers.waveform_kernels.evaluate`, checked against :func:`waveform_values`).

A *term* is a float row ``[kind, amplitude, cos φ, sin φ, a_1..a_H, b_1..b_H]`` and evaluates, at the angle
θ given by its cosine and sine, to

* kind 0 (``sin`` / ``fourier``): :math:`A\sum_h a_h\cos h(\theta+\phi) + b_h\sin h(\theta+\phi)`
  (``sin`` is :math:`b_1 = 1`);
* kind 1 (``square``): :math:`A\,\mathrm{sign}\sin(\theta+\phi)`;
* kind 2 (``triangle``): :math:`A\,\tfrac{2}{\pi}\arcsin\sin(\theta+\phi)`.

Taking θ as (cos θ, sin θ) lets a kernel advance θ by a rotation instead of calling sin and cos each step;
the harmonics come from the angle-addition recurrence.
"""

from __future__ import annotations

import math

import numpy as np

KIND_CODES = {"sin": 0, "square": 1, "triangle": 2, "fourier": 0}
HEADER = 4


def pack_term(kind: str, amplitude: float, phase: float, cos_coefficients=(), sin_coefficients=()) -> np.ndarray:
    """Pack a waveform term as the kernels expect it."""
    if kind == "sin":
        cos_coefficients, sin_coefficients = (0.0,), (1.0,)
    harmonics = max(1, len(cos_coefficients), len(sin_coefficients))
    row = np.zeros(HEADER + 2 * harmonics)
    row[:HEADER] = KIND_CODES[kind], amplitude, math.cos(phase), math.sin(phase)
    row[HEADER:HEADER + len(cos_coefficients)] = cos_coefficients
    row[HEADER + harmonics:HEADER + harmonics + len(sin_coefficients)] = sin_coefficients
    return row


def waveform_values(term: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """The packed ``term`` at the angles ``theta`` (rad, any shape), in NumPy: the reference of the kernels'
    :func:`~antiresonance.solvers.waveform_kernels.evaluate` (module docstring)."""
    term = np.asarray(term, dtype=float)
    theta = np.asarray(theta, dtype=float)
    kind, amplitude = int(term[0]), term[1]
    if amplitude == 0.0:
        return np.zeros_like(theta)
    angle = theta + math.atan2(term[3], term[2])
    if kind == 1:
        return np.where(np.sin(angle) >= 0.0, amplitude, -amplitude)
    if kind == 2:
        return amplitude * (2.0 / math.pi) * np.arcsin(np.clip(np.sin(angle), -1.0, 1.0))
    harmonics = (term.size - HEADER) // 2
    h = np.arange(1, harmonics + 1).reshape((-1,) + (1,) * theta.ndim)
    return amplitude * (term[HEADER:HEADER + harmonics].reshape(h.shape) * np.cos(h * angle)
                        + term[HEADER + harmonics:].reshape(h.shape) * np.sin(h * angle)).sum(axis=0)


def fourier_coefficients(term: np.ndarray, count: int) -> np.ndarray:
    r"""Complex Fourier coefficients :math:`c_h`, h = 1..``count``, of a packed term:
    :math:`g(\theta) = \sum_{h\ne0} c_h e^{ih\theta}`, :math:`c_{-h} = \bar c_h` (every kind has zero mean).

    * kind 0: :math:`c_h = \tfrac{A}{2}(a_h - i b_h)\,e^{ih\phi}`;
    * kind 1 (square): :math:`\mathrm{sign}\sin x = \sum_{h\,\mathrm{odd}} \tfrac{4}{\pi h}\sin hx`;
    * kind 2 (triangle): :math:`\tfrac{2}{\pi}\arcsin\sin x = \sum_{h\,\mathrm{odd}}
      \tfrac{8(-1)^{(h-1)/2}}{\pi^2 h^2}\sin hx`.
    """
    term = np.asarray(term, dtype=float)
    kind, amplitude, phase = int(term[0]), term[1], math.atan2(term[3], term[2])
    h = np.arange(1, count + 1)
    cos_part, sin_part = np.zeros(count), np.zeros(count)
    if kind == 0:
        harmonics = (term.size - HEADER) // 2
        used = min(count, harmonics)
        cos_part[:used] = term[HEADER:HEADER + used]
        sin_part[:used] = term[HEADER + harmonics:HEADER + harmonics + used]
    else:
        odd = h % 2 == 1
        sin_part[odd] = (4 / (math.pi * h[odd]) if kind == 1
                         else 8 * (-1.0) ** ((h[odd] - 1) // 2) / (math.pi**2 * h[odd] ** 2))
    return 0.5 * amplitude * (cos_part - 1j * sin_part) * np.exp(1j * h * phase)
