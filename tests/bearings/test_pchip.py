"""The native PCHIP (:mod:`antiresonance.bearings.pchip`) against SciPy's ``PchipInterpolator`` (the reference
ROSS 3.x interpolates its bearing tables with): values and end derivatives to rounding, on monotone, turning
and flat data, non-uniform nodes, two nodes."""

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from antiresonance.bearings.pchip import Pchip


@pytest.mark.parametrize("seed", range(6))
def test_equals_scipy(seed):
    rng = np.random.default_rng(seed)
    n = [2, 3, 5, 9, 17, 40][seed]
    x = np.cumsum(rng.uniform(0.1, 3.0, n))
    y = np.column_stack([np.cumsum(rng.normal(size=n)), np.sin(x), np.exp(-x), np.zeros(n),
                         np.where(x > x.mean(), 1.0, 0.0), rng.normal(size=n), x ** 2, -x])
    xq = np.concatenate([x, np.linspace(x[0], x[-1], 501)])
    ours, theirs = Pchip(x, y), PchipInterpolator(x, y, axis=0)
    scale = np.abs(y).max(axis=0) + 1e-300
    np.testing.assert_allclose(ours(xq) / scale, theirs(xq) / scale, atol=1e-13)
    slope = theirs.derivative()
    np.testing.assert_allclose(ours.slopes[[0, -1]], slope(x[[0, -1]]), rtol=1e-12, atol=1e-12)
