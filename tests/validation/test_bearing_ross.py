"""Cross-check against ROSS (ross-rotordynamics 2.3.0, ``BearingFluidFlow``) on the same plain bearing.

Recorded reference: ``benchmarks/ross_reference.py`` run with ROSS 2.3.0 on Python 3.11.7 (own venv,
plotly<6), 2026-12-13: R = 0.09 m, c = 180 µm, L = 0.12 m, μ = 0.03 Pa·s, Ω = 700 rad/s, W = 26 kN, grid
ntheta = 91, nz = 21, p_in = p_out = 0; ROSS's solve took 19.0 s.  ROSS's frame is x horizontal, y vertical with
x = −z of ours, so K_yy = kyy, K_zz = kxx, K_yz = −kyx, K_zy = −kxy (likewise C).

Measured differences (ours on the default 90 × 10 half grid): K_yy 2.7 %, K_zz 7.4 %, K_yz 1.1 %, K_zy 0.2 %,
C_yy 0.03 %, C_zz 1.3 %, C_zy 0.8 %, C_yz 12 % (ROSS's cross damping is not symmetric: −4.69e5 vs −5.38e5,
ours is symmetric to 1e-7, as the plain bearing's damping must be).
"""

import numpy as np
import pytest

from antiresonance.bearings import geometry
from antiresonance.bearings.equilibrium import bearing_coefficients
from antiresonance.bearings.frames import from_ross
from antiresonance.bearings.reynolds import FilmModel, Grid

ROSS_K = np.array([[301476793.94650954, 370441061.6686934], [-584790590.3049927, 220587592.04455566]])
ROSS_C = np.array([[1241887.9452905278, -468617.3684878982], [-537674.7277857065, 1587225.3664135933]])


def ours():
    b = geometry.plain(0.18, 0.12, 180e-6, 0.03)
    return bearing_coefficients(FilmModel(b, Grid(90, 10)), 700.0, [-26e3, 0.0])


def test_plain_bearing_against_recorded_ross():
    result = ours()
    k, c = from_ross(ROSS_K), from_ross(ROSS_C)
    np.testing.assert_allclose(result.stiffness, k, rtol=0.09)
    np.testing.assert_allclose(np.diag(result.damping), np.diag(c), rtol=0.02)
    assert result.damping[1, 0] == pytest.approx(c[1, 0], rel=0.02)
    assert result.damping[0, 1] == pytest.approx(c[0, 1], rel=0.15)


def test_plain_bearing_against_live_ross():
    pytest.importorskip("ross")
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from ross_reference import ross_plain_bearing

    _, values = ross_plain_bearing()
    np.testing.assert_allclose(values["K"], ROSS_K, rtol=1e-6)
    np.testing.assert_allclose(values["C"], ROSS_C, rtol=1e-6)
