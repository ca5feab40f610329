"""The ROSS tutorial rotor (examples/ross_tutorial.toml, tests/builders.ross_tutorial) against ROSS 2.3.0.

Reference: benchmarks/ross_tutorial.py run in ROSS's environment (2026-12-14), each 0.25 m element split in 16
Euler-Bernoulli elements (shear_effects=False, rotary_inertia=True, gyroscopic=True), bearings 300 N·s/m: the
lowest lateral modes' damped frequencies wd (rad/s) and log decrements at four speeds.  ROSS's 650.407 rad/s
mode (log dec 0 at every speed, no gyroscopic split) is not a lateral mode of this model and is left out.
The lumped model (16 segments per element, Myklestad-Prohl: shear neglected, rotary inertia lumped) converges to
the same continuum as 1/N²; measured agreement: the first four modes within 1e-5, the next three within 6e-4
(frequency, relative), log dec within 2e-3 relative.  examples/ross_tutorial.toml (4 segments per element)
agrees within 1.5e-4 on the first four modes (measured 1.2e-4).
"""

import numpy as np
import pytest
from builders import ross_tutorial

from antiresonance.analysis.linear.eigen import damped_modes

ROSS = {
    0.0: ([82.70944, 86.72001, 254.9713, 274.87291, 679.44268, 716.96124, 1036.58479],
          [0.044104, 0.03243, 0.210464, 0.167229, 0.37107, 0.334944, 0.324073]),
    400.0: ([82.40937, 86.90861, 240.96929, 287.13723, 588.72378, 802.21672, 1024.98518],
            [0.042411, 0.033947, 0.199971, 0.174284, 0.297318, 0.399255, 0.299602]),
    800.0: ([81.61661, 87.36355, 219.3662, 304.04278, 496.47824, 881.97723, 1000.75581],
            [0.038919, 0.036921, 0.193228, 0.170876, 0.24605, 0.428416, 0.262229]),
    1200.0: ([80.48369, 87.92223, 197.40587, 319.65439, 426.07844, 939.17802, 971.02698],
             [0.035214, 0.039793, 0.183985, 0.164395, 0.2126, 0.435608, 0.225035]),
}


@pytest.fixture(scope="module")
def fine():
    return ross_tutorial(divisions=16)


@pytest.mark.parametrize("speed", sorted(ROSS))
def test_lowest_modes_against_recorded_ross(fine, speed):
    modes = damped_modes(fine.system(speed), 7)
    wd, log_dec = (np.array(v) for v in ROSS[speed])
    error = np.abs(modes.frequencies - wd) / wd
    assert np.all(error[:4] < 1e-5) and np.all(error[4:] < 6e-4)
    np.testing.assert_allclose(modes.log_decs, log_dec, rtol=2e-3)


def test_example_file_is_the_tutorial_rotor(fine):
    from conftest import ROOT

    from antiresonance.io.model_file import load_model

    example = load_model(ROOT / "examples" / "ross_tutorial.toml").model
    ours = damped_modes(example.system(400.0), 4).frequencies
    assert np.all(np.abs(ours - ROSS[400.0][0][:4]) / ROSS[400.0][0][:4] < 1.5e-4)
    assert example.total_mass == pytest.approx(fine.total_mass, rel=1e-12)


def test_against_ross_when_installed(fine):
    rs = pytest.importorskip("ross")
    import importlib.util

    from conftest import ROOT

    spec = importlib.util.spec_from_file_location("ross_tutorial_bench", ROOT / "benchmarks" / "ross_tutorial.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert rs.__version__ == "2.3.0"
    modal = module.rotor(16).run_modal(400.0, num_modes=24)
    wd = [w for w in modal.wd[:8] if abs(w - 650.407) > 0.01][:7]
    np.testing.assert_allclose(wd, ROSS[400.0][0], rtol=1e-6)
