"""Timoshenko shear against ROSS (ross-rotordynamics 2.3.0) on a stubby rotor, L/D = 3.

The rotor of ``benchmarks/ross_crosscheck.py::stubby_rotor``: a 0.6 m × Ø0.2 m steel shaft (E = 2.1e11 Pa,
G = 8.1e10 Pa, so ν = E/2G − 1), a 20 kg disc at mid-span (I_p = 0.2, I_d = 0.1 kg·m²), two
isotropic bearings of 1e10 N/m and 1e4 N·s/m.  ROSS: 64 consistent-mass elements, rotary inertia and
gyroscopics on, ``shear_effects`` True/False (ROSS's shear coefficient is Cowper's, as here).  Ours: 128
lumped segments.  Both converge to the same continuum (ROSS from above, ours from below): shear lowers the
1st mode by 6.6 % in both, and the first three bending pairs agree within 2.2e-4 with shear (7e-6 for
mode 1) and 1e-4 without.  The frequencies ROSS adds at 16 821 and 27 084 rad/s are not lateral bending
(they do not move with speed or shear) and are left out.
"""

from functools import lru_cache

import numpy as np
import pytest

from antiresonance.analysis.linear.modes import modes
from antiresonance.models.shaft_line import AddedMass, Segment, ShaftLine, StationBearing, discretise

NU = 2.1e11 / (2 * 8.1e10) - 1
# ROSS 2.3.0, stubby_rotor(elements=64, shear), Rotor.run_modal wd (rad/s), run 2026-12-14; lateral pairs only
ROSS_WD = {
    (False, 0.0): [5455.1833, 5455.1833, 16229.5435, 16229.5435, 25082.7576, 25082.7576],
    (False, 300.0): [5445.6443, 5464.7197, 16193.6529, 16265.4278, 25031.2531, 25134.4262],
    (True, 0.0): [5094.4588, 5094.4588, 14761.0318, 14761.0318, 22756.6853, 22756.6853],
    (True, 300.0): [5087.2022, 5101.7061, 14733.7971, 14788.126, 22727.4707, 22785.7639],
}


def stubby(segments: int, shear: bool) -> ShaftLine:
    pieces, names = discretise([Segment(0.3, 0.2, poisson_ratio=NU)] * 2, ["left", "mid", "right"],
                               [segments // 2] * 2)
    support = [[0.0, 1e10, 0, 0, 1e10, 1e4, 0, 0, 1e4]]
    return ShaftLine(pieces, names, (AddedMass("mid", 20.0, 0.2, 0.1),),
                     tuple(StationBearing.from_rows(s, support) for s in ("left", "right")), shear=shear)


@lru_cache(maxsize=None)
def damped_frequencies(segments: int, shear: bool, speed: float) -> np.ndarray:
    lam = modes(stubby(segments, shear).system(speed)).eigenvalues
    return np.sort(lam.imag[lam.imag > 1.0])[:6]


@pytest.mark.parametrize("shear,speed", list(ROSS_WD))
def test_stubby_rotor_against_recorded_ross(shear, speed):
    error = damped_frequencies(128, shear, speed) / ROSS_WD[shear, speed] - 1
    assert np.all(np.abs(error[:2]) < 5e-5)
    assert np.all(np.abs(error) < (4e-4 if shear else 2e-4))


def test_shear_lowers_the_first_mode_as_in_ross():
    ours = damped_frequencies(128, True, 0.0)[0] / damped_frequencies(128, False, 0.0)[0] - 1
    ross = ROSS_WD[True, 0.0][0] / ROSS_WD[False, 0.0][0] - 1
    assert ross == pytest.approx(-0.0661, abs=1e-4)
    assert ours == pytest.approx(ross, abs=5e-5)


def test_against_ross_when_installed():
    pytest.importorskip("ross")
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "ross_crosscheck", Path(__file__).resolve().parents[2] / "benchmarks" / "ross_crosscheck.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    wd = np.array(module.stubby_rotor(elements=64, shear=True).run_modal(300.0, num_modes=20).wd)
    lateral = wd[np.min(np.abs(wd[:, None] - np.array(ROSS_WD[True, 300.0])[None, :]), axis=1) < 1.0]
    np.testing.assert_allclose(lateral[:6], ROSS_WD[True, 300.0], rtol=1e-6)
