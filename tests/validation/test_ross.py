"""Cross-check against ROSS (ross-rotordynamics 2.3.0): the rotor of benchmarks/ross_crosscheck.py.

ROSS uses consistent-mass finite elements (here Euler-Bernoulli: shear_effects=False, rotary inertia and
gyroscopics on); the lumped model converges to the same continuum as 1/N² (N segments), so at 64 segments
the first six damped frequencies agree within 2e-4 (measured 1.2e-4) and the 7th/8th within 2e-3; at 256 segments all eight
agree within 1.1e-4 (measured).  The forward/backward split at 300 rad/s agrees too, which checks the sign of
the gyroscopic matrix independently.  With shear (Timoshenko, Cowper) ROSS's frequencies are 0.2% (mode 1)
to 0.8% (mode 5) lower; shear is checked on a stubby rotor in test_shear_ross.py.
"""

import numpy as np
import pytest

from antiresonance.analysis.linear.modes import modes
from antiresonance.models.shaft_line import AddedMass, Segment, ShaftLine, StationBearing, discretise

# ROSS 2.3.0, benchmarks/ross_crosscheck.py (16 elements, shear_effects=False), run 2026-12-13: Rotor.run_modal wd
ROSS_WD = {
    0.0: [227.3829, 227.3829, 1006.7552, 1006.7552, 1746.51, 1746.51, 2548.5638, 2548.5638],
    300.0: [227.1667, 227.5993, 971.1333, 1040.7659, 1745.6226, 1747.3984, 2487.0306, 2607.5532],
}


def rotor(segments):
    pieces, names = discretise([Segment(1.0, 0.1)] * 2, ["left", "mid", "right"], [segments // 2] * 2)
    support = [[0.0, 5e7, 0, 0, 5e7, 2e4, 0, 0, 2e4]]
    return ShaftLine(pieces, names, (AddedMass("mid", 50.0, 2.0, 1.0),),
                     (StationBearing.from_rows("left", support), StationBearing.from_rows("right", support)))


def damped_frequencies(line, speed, count=8):
    lam = modes(line.system(speed)).eigenvalues
    return np.sort(lam.imag[lam.imag > 1.0])[:count]


@pytest.mark.parametrize("speed", [0.0, 300.0])
def test_lumped_model_against_recorded_ross_frequencies(speed):
    ours = damped_frequencies(rotor(64), speed)
    error = np.abs(ours - ROSS_WD[speed]) / ROSS_WD[speed]
    assert np.all(error[:6] < 2e-4) and np.all(error[6:] < 2e-3)


def test_against_ross_when_installed():
    rs = pytest.importorskip("ross")
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "ross_crosscheck", Path(__file__).resolve().parents[2] / "benchmarks" / "ross_crosscheck.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert rs.__version__ == "2.3.0"
    wd = module.rotor().run_modal(300.0, num_modes=16).wd[:8]
    np.testing.assert_allclose(wd, ROSS_WD[300.0], rtol=1e-5)
