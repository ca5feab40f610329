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

import json
from pathlib import Path

import numpy as np
import pytest
from builders import ross_tutorial

from antiresonance.analysis.linear.eigen import damped_modes

REFERENCE = Path(__file__).parent / "data" / "ross23_tutorial_modes.json"  # also quoted by docs/numbers.py
ROSS = {float(speed): (row["wd_rad_s"], row["log_dec"])
        for speed, row in json.loads(REFERENCE.read_text())["speeds_rad_s"].items()}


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
