"""The packed waveforms: the kernels' compiled evaluation (:func:`antiresonance.solvers.waveform_kernels.evaluate`)
against the NumPy reference (:func:`antiresonance.solvers.waveform.waveform_values`), and the reference against the
closed forms of each kind."""

import math

import numpy as np
import pytest
from numba import njit

from antiresonance.solvers.waveform import pack_term, waveform_values
from antiresonance.solvers.waveform_kernels import evaluate

TERMS = [pack_term("sin", 0.8, 0.3), pack_term("square", 0.5, -1.1), pack_term("triangle", 1.0, 2.0),
         pack_term("fourier", 0.7, 0.4, (0.2, 0.0, -0.1), (1.0, 0.3))]


@njit(cache=True)
def _compiled(terms, theta, out):
    for j in range(terms.shape[0]):
        for i in range(theta.shape[0]):
            out[j, i] = evaluate(terms, j, math.cos(theta[i]), math.sin(theta[i]))


def test_kernel_equals_the_reference():
    theta = np.linspace(-7.0, 7.0, 1001)
    width = max(t.size for t in TERMS)
    terms = np.zeros((len(TERMS), width))
    for j, term in enumerate(TERMS):  # a sin/square/triangle row padded with zero harmonics evaluates alike
        h = (term.size - 4) // 2
        terms[j, :4] = term[:4]
        terms[j, 4:4 + h] = term[4:4 + h]
        terms[j, 4 + (width - 4) // 2:4 + (width - 4) // 2 + h] = term[4 + h:]
    out = np.empty((len(TERMS), theta.size))
    _compiled(terms, theta, out)
    for j, term in enumerate(TERMS):
        reference = waveform_values(term, theta)
        keep = np.abs(np.sin(theta + 1.1)) > 1e-9 if j == 1 else slice(None)  # the square's jumps
        np.testing.assert_allclose(out[j][keep], reference[keep], atol=1e-13)


def test_reference_closed_forms():
    theta = np.linspace(0.0, 2 * math.pi, 64)
    np.testing.assert_allclose(waveform_values(TERMS[0], theta), 0.8 * np.sin(theta + 0.3), atol=1e-14)
    np.testing.assert_allclose(waveform_values(TERMS[2], theta),
                               (2 / math.pi) * np.arcsin(np.sin(theta + 2.0)), atol=1e-14)
    expected = 0.7 * (0.2 * np.cos(theta + 0.4) - 0.1 * np.cos(3 * (theta + 0.4)) + np.sin(theta + 0.4)
                      + 0.3 * np.sin(2 * (theta + 0.4)))
    np.testing.assert_allclose(waveform_values(TERMS[3], theta), expected, atol=1e-14)
    assert waveform_values(TERMS[1], np.array([[0.0, 2.0]])).shape == (1, 2)
    assert waveform_values(pack_term("sin", 0.0, 0.0), theta) == pytest.approx(np.zeros(64))
