r"""The shape-preserving piecewise-cubic Hermite interpolant (PCHIP) of tabulated rows over one variable.

Fritsch & Carlson, *Monotone piecewise cubic interpolation*, SIAM J. Numer. Anal. 17 (1980) 238-246, with the
derivatives of Fritsch & Butland (1984) as SciPy's ``PchipInterpolator`` takes them (what ROSS 3.x interpolates
its bearing tables with; the test checks the two agree): with :math:`h_k = x_{k+1} - x_k` and the secants
:math:`\delta_k = (y_{k+1} - y_k)/h_k`, the derivative at an interior node is 0 where the secants on its two
sides differ in sign (or one is 0), else the weighted harmonic mean

.. math::

    \frac{w_1 + w_2}{d_k} = \frac{w_1}{\delta_{k-1}} + \frac{w_2}{\delta_k}, \qquad
    w_1 = 2h_k + h_{k-1}, \quad w_2 = h_k + 2h_{k-1};

at an end the three-point one-sided estimate :math:`((2h_0 + h_1)\delta_0 - h_0\delta_1)/(h_0 + h_1)`, set to 0
where its sign is not the end secant's and limited to :math:`3\delta_0` where the secants change sign.  Between
nodes the cubic Hermite polynomial of the values and derivatives: C¹, through every node, monotone on every
interval where the data are.  Two nodes: the straight line.  NumPy only (SciPy's interpolate module costs half
a second to import, paid by every command that reads such a table).
"""

from __future__ import annotations

import numpy as np


def _derivatives(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    h = np.diff(x)[:, None]
    delta = np.diff(y, axis=0) / h
    d = np.zeros_like(y)
    if x.size == 2:
        d[:] = delta[0]
        return d
    w1, w2 = 2 * h[1:] + h[:-1], h[1:] + 2 * h[:-1]
    left, right = delta[:-1], delta[1:]
    same = (np.sign(left) * np.sign(right)) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = (w1 + w2) / (w1 / left + w2 / right)
    d[1:-1] = np.where(same, mean, 0.0)
    d[0] = _edge(h[0], h[1], delta[0], delta[1])
    d[-1] = _edge(h[-1], h[-2], delta[-1], delta[-2])
    return d


def _edge(h0, h1, m0, m1) -> np.ndarray:
    d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    d = np.where(np.sign(d) != np.sign(m0), 0.0, d)
    return np.where((np.sign(m0) != np.sign(m1)) & (np.abs(d) > 3 * np.abs(m0)), 3 * m0, d)


class Pchip:
    """PCHIP of rows ``y`` (n, k) at increasing ``x`` (n,), n ≥ 2 (module docstring)."""

    def __init__(self, x, y):
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.slopes = _derivatives(self.x, self.y)

    def __call__(self, xq) -> np.ndarray:
        """(m, k) rows at ``xq`` (m,) within [x_0, x_{n-1}]."""
        xq = np.asarray(xq, dtype=float)
        i = np.clip(np.searchsorted(self.x, xq, side="right") - 1, 0, self.x.size - 2)
        h = (self.x[i + 1] - self.x[i])[:, None]
        t = ((xq - self.x[i]) / h[:, 0])[:, None]
        y0, y1, d0, d1 = self.y[i], self.y[i + 1], self.slopes[i], self.slopes[i + 1]
        return ((2 * t ** 3 - 3 * t ** 2 + 1) * y0 + (t ** 3 - 2 * t ** 2 + t) * h * d0
                + (-2 * t ** 3 + 3 * t ** 2) * y1 + (t ** 3 - t ** 2) * h * d1)
