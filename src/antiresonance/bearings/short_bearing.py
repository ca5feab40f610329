r"""The short (Ocvirk) plain journal bearing in closed form: a model, and the reference for the Reynolds solver.

For L/D → 0 the circumferential pressure flow is negligible and, with the π-film (Gümbel) cavitation
condition, the film force of a plain bearing at eccentricity ratio ε is (Ocvirk 1952; Hamrock, *Fundamentals of
Fluid Film Lubrication*, ch. 11)

.. math::

    F_r = -\frac{\mu U L^3}{c^2}\frac{\varepsilon^2}{(1-\varepsilon^2)^2},\qquad
    F_t = \frac{\mu U L^3}{c^2}\frac{\pi\varepsilon}{4(1-\varepsilon^2)^{3/2}},\qquad U = \omega R,

so the load and attitude angle are

.. math::

    \frac{W c^2}{\mu\omega R L^3} = \frac{\varepsilon\sqrt{16\varepsilon^2+\pi^2(1-\varepsilon^2)}}
    {4(1-\varepsilon^2)^2} = \frac{(D/L)^2}{4\pi S}, \qquad
    \tan\phi = \frac{\pi\sqrt{1-\varepsilon^2}}{4\varepsilon}.

The linearised coefficients, with :math:`Q = \pi^2(1-\varepsilon^2) + 16\varepsilon^2` (Friswell, Penny,
Garvey & Lees, *Dynamics of Rotating Machines*, CUP 2010, section 5.5: there in a frame (u, v) with v along
the load and u = −y; here mapped to the load frame x along the load, y 90° ahead in rotation, so
:math:`\bar K_{xx} = \bar K_{vv}`, :math:`\bar K_{xy} = -\bar K_{vu}`, :math:`\bar K_{yx} = -\bar K_{uv}`,
:math:`\bar K_{yy} = \bar K_{uu}`, likewise for C):

.. math::

    \bar K = \frac{Kc}{W} = \frac{1}{Q^{3/2}}\begin{bmatrix}
    4\bigl[\pi^2(1+2\varepsilon^2)+\frac{32\varepsilon^2(1+\varepsilon^2)}{1-\varepsilon^2}\bigr] &
    \frac{\pi[\pi^2(1-\varepsilon^2)(1+2\varepsilon^2)+32\varepsilon^2(1+\varepsilon^2)]}
    {\varepsilon\sqrt{1-\varepsilon^2}}\\
    -\frac{\pi[\pi^2(1-\varepsilon^2)^2-16\varepsilon^4]}{\varepsilon\sqrt{1-\varepsilon^2}} &
    4[\pi^2(2-\varepsilon^2)+16\varepsilon^2]
    \end{bmatrix},

.. math::

    \bar C = \frac{Cc\omega}{W} = \frac{1}{Q^{3/2}}\begin{bmatrix}
    \frac{2\pi[\pi^2(1-\varepsilon^2)^2+48\varepsilon^2]}{\varepsilon\sqrt{1-\varepsilon^2}} &
    8[\pi^2(1+2\varepsilon^2)-16\varepsilon^2]\\
    8[\pi^2(1+2\varepsilon^2)-16\varepsilon^2] &
    \frac{2\pi\sqrt{1-\varepsilon^2}[\pi^2(1+2\varepsilon^2)-16\varepsilon^2]}{\varepsilon}
    \end{bmatrix}.

The Reynolds solver reproduces these as L/D → 0 (``tests/test_bearing_validation.py``), which also fixes the
frame mapping independently of the book's sign conventions.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import brentq

from ..errors import InputError, require
from .coefficients import BearingCoefficients
from .frames import from_load_frame, journal_position, load_vector
from .geometry import JournalBearing

if TYPE_CHECKING:  # the table module imports this one's neighbours: the name only, for the annotation
    from .speed_table import SpeedTable


def load_capacity(eccentricity: float) -> float:
    """W c²/(μ ω R L³) of the short bearing at eccentricity ratio ε."""
    e = eccentricity
    return e * math.sqrt(16 * e * e + math.pi ** 2 * (1 - e * e)) / (4 * (1 - e * e) ** 2)


def attitude_angle(eccentricity: float) -> float:
    """φ, rad: tan φ = π√(1−ε²)/(4ε)."""
    return math.atan2(math.pi * math.sqrt(1 - eccentricity ** 2), 4 * eccentricity)


def eccentricity_for_sommerfeld(sommerfeld: float, slenderness: float) -> float:
    """ε of the short bearing at Sommerfeld number S and L/D."""
    require(sommerfeld > 0 and math.isfinite(sommerfeld), "sommerfeld", sommerfeld, "must be finite and > 0")
    target = 1.0 / (slenderness ** 2 * 4 * math.pi * sommerfeld)
    return brentq(lambda e: load_capacity(e) - target, 1e-12, 1 - 1e-12, xtol=1e-15, rtol=1e-14)


def dimensionless_coefficients(eccentricity: float) -> tuple[np.ndarray, np.ndarray]:
    """(K̄, C̄) in the load frame at eccentricity ratio ε ∈ (0, 1) (see the module docstring)."""
    e = eccentricity
    require(0 < e < 1, "eccentricity", e, "must be in (0, 1)")
    pi2, e2, s = math.pi ** 2, e * e, math.sqrt(1 - e * e)
    q = (pi2 * (1 - e2) + 16 * e2) ** 1.5
    k = np.array([[4 * (pi2 * (1 + 2 * e2) + 32 * e2 * (1 + e2) / (1 - e2)),
                   math.pi * (pi2 * (1 - e2) * (1 + 2 * e2) + 32 * e2 * (1 + e2)) / (e * s)],
                  [-math.pi * (pi2 * (1 - e2) ** 2 - 16 * e2 * e2) / (e * s),
                   4 * (pi2 * (2 - e2) + 16 * e2)]]) / q
    cross = 8 * (pi2 * (1 + 2 * e2) - 16 * e2)
    c = np.array([[2 * math.pi * (pi2 * (1 - e2) ** 2 + 48 * e2) / (e * s), cross],
                  [cross, 2 * math.pi * s * (pi2 * (1 + 2 * e2) - 16 * e2) / e]]) / q
    return k, c


def short_bearing_coefficients(bearing: JournalBearing, load, speed: float) -> BearingCoefficients:
    """Equilibrium and coefficients of ``bearing`` treated as a short plain bearing (only D, L, c, μ are used)."""
    load = load_vector(load)
    require(math.isfinite(speed) and speed > 0, "speed", speed, "must be > 0 rad/s")
    if bearing.pads:
        raise InputError("bearing.geometry", bearing.kind, "the short-bearing solution is for the plain 360° bearing")
    w = math.hypot(*load)
    s = bearing.sommerfeld(w, speed)
    e = eccentricity_for_sommerfeld(s, bearing.length / bearing.diameter)
    k_bar, c_bar = dimensionless_coefficients(e)
    c = bearing.clearance
    return BearingCoefficients(speed, load, c * journal_position(e, attitude_angle(e), load),
                               from_load_frame(k_bar, load) * w / c, from_load_frame(c_bar, load) * w / (c * speed),
                               c, s, method="short_bearing")


def short_bearing_table(bearing: JournalBearing, load, speeds) -> "SpeedTable":
    """A :class:`~antiresonance.bearings.speed_table.SpeedTable` of the short-bearing model over ``speeds``."""
    from .speed_table import SpeedTable

    return SpeedTable.from_results([short_bearing_coefficients(bearing, load, float(w)) for w in speeds],
                                   name=bearing.name or "short bearing")
