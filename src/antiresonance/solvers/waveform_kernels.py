r"""The compiled evaluation of a packed waveform term (:mod:`antiresonance.solvers.waveform`), inlined by the
kernels; :func:`antiresonance.solvers.waveform.waveform_values` is its NumPy reference."""

from __future__ import annotations

import math

from numba import njit

from .waveform import HEADER


@njit(cache=True, inline="always")
def evaluate(terms, j, cos_theta, sin_theta):
    """Value of packed waveform term ``terms[j]`` at the angle θ with cosine and sine given."""
    amplitude = terms[j, 1]
    if amplitude == 0.0:
        return 0.0
    c1 = cos_theta * terms[j, 2] - sin_theta * terms[j, 3]
    s1 = sin_theta * terms[j, 2] + cos_theta * terms[j, 3]
    kind = int(terms[j, 0])
    if kind == 1:
        return amplitude if s1 >= 0.0 else -amplitude
    if kind == 2:
        return amplitude * (2.0 / math.pi) * math.asin(max(-1.0, min(1.0, s1)))
    harmonics = (terms.shape[1] - HEADER) // 2
    total = 0.0
    ch, sh = c1, s1
    for h in range(harmonics):
        total += terms[j, HEADER + h] * ch + terms[j, HEADER + harmonics + h] * sh
        ch, sh = ch * c1 - sh * s1, sh * c1 + ch * s1
    return amplitude * total
