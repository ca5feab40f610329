"""``antiresonance convert`` against ROSS: rotor files saved by ROSS 2.3.0 and 3.1.0 (``Rotor.save``).

Fixtures in tests/validation/data, written by ``benchmarks/ross_fixtures.py`` (run 2026-12-14 with ROSS 2.3.0 on
Python 3.11 and ROSS 3.1.0 on Python 3.13; both versions printed the same numbers):

* ``ross*_tapered.toml``: 1.2 m steel shaft in 12 Euler-Bernoulli elements, two tapered (Ø50 → 70 mm), two
  disks from geometry, two bearings with speed-dependent cross-coupled coefficients (kxy = 2e6, kyx = −1e6 at
  0 rad/s).  At 500 rad/s the cross-coupling destabilises two forward modes (log dec −0.035, −0.061): the log
  decrements check the frame mapping x_ROSS = −z of the cross-coupled terms, not only the frequencies.
* ``ross*_stubby.toml``: the L/D = 3 rotor of ``ross_crosscheck.stubby_rotor`` in 32 Timoshenko elements.

Converted at 8 (tapered) and 4 (stubby) segments per element, every frequency agrees within 4.5e-4 (tapered)
and 7.6e-4 (stubby, where ROSS's 32 elements are the less converged side: at 64 elements ROSS moves to within
2e-4, test_shear_ross.py), and every log decrement within 2 % or 2e-4.
"""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.linear.modes import modes
from antiresonance.io.model_file import build
from antiresonance.io.ross_file import read_ross_file, shaft_line_data

DATA = Path(__file__).parent / "data"
# ROSS Rotor.run_modal(speed, num_modes=24): wd (rad/s) and log_dec of the lateral modes (ROSS's axial and
# torsional frequencies, 1424.68 rad/s on the tapered rotor and 16826 rad/s on the stubby one, left out)
ROSS = {
    ("tapered", 0.0): ([205.2828, 211.7865, 651.8669, 683.2617, 1959.1329, 2042.0563, 3044.4025, 3332.8065],
                       [0.00991, 0.00929, 0.04691, 0.04534, 0.12085, 0.11344, 0.35615, 0.43638]),
    ("tapered", 500.0): ([211.5245, 216.665, 643.7296, 743.7277, 1774.3959, 2396.7016, 3300.9187, 3561.4401],
                         [0.04422, -0.03542, 0.13624, -0.061, 0.12697, 0.00473, 0.34946, 0.17915]),
    ("stubby", 0.0): ([5094.5843, 5094.5843, 14764.6171, 14764.6171, 22768.8889, 22768.8889],
                      [0.00301, 0.00301, 0.02431, 0.02431, 0.03929, 0.03929]),
    ("stubby", 500.0): ([5082.4842, 5106.6585, 14719.1097, 14809.7344, 22720.0647, 22817.3369],
                        [0.00298, 0.00304, 0.02427, 0.02435, 0.03944, 0.03915]),
}
DIVISIONS = {"tapered": 8, "stubby": 4}


def lateral_modes(line, speed, count):
    lam = modes(line.system(speed)).eigenvalues
    lam = lam[lam.imag > 1.0]
    lam = lam[np.argsort(lam.imag)][:count]
    return lam.imag, -2 * np.pi * lam.real / lam.imag


@pytest.mark.parametrize("version", ["23", "31"])
@pytest.mark.parametrize("rotor,speed", list(ROSS))
def test_converted_rotor_matches_ross(version, rotor, speed):
    data = shaft_line_data(read_ross_file(DATA / f"ross{version}_{rotor}.toml"), DIVISIONS[rotor])
    wd_ross, log_dec_ross = (np.array(v) for v in ROSS[rotor, speed])
    wd, log_dec = lateral_modes(build(data).model, speed, wd_ross.size)
    assert np.all(np.abs(wd / wd_ross - 1) < (5e-4 if rotor == "tapered" else 8e-4))
    assert np.all(np.abs(log_dec - log_dec_ross) < np.maximum(0.02 * np.abs(log_dec_ross), 2e-4))


def test_round_trip_through_live_ross():
    """to_ross(convert(file)) rebuilds the rotor in ROSS (one consistent-mass element per segment): the same
    total mass, and ROSS's frequencies of it within 5e-4 of ours (6 lateral modes at 500 rad/s)."""
    pytest.importorskip("ross")
    from antiresonance.io.ross_file import to_ross

    line = build(shaft_line_data(read_ross_file(DATA / "ross23_tapered.toml"), 4)).model
    rebuilt = to_ross(line)
    assert rebuilt.m == pytest.approx(line.total_mass, rel=1e-12)
    wd = np.array(rebuilt.run_modal(500.0, num_modes=40).wd)
    ours, _ = lateral_modes(line, 500.0, 6)
    assert np.all(np.min(np.abs(wd[:, None] / ours[None, :] - 1), axis=0) < 5e-4)
