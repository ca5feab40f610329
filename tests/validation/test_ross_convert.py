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

import json
from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.linear.eigen import damped_modes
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
    """(ω_d, log dec) of the ``count`` lowest oscillatory modes; shift-invert on a large model (the compressor's
    1768 states: 0.15 s a speed, equal to the dense eigenvalues to 1e-9)."""
    system = line.system(speed)
    lam = damped_modes(system, count + 2).eigenvalues if system.n_dof > 200 else modes(system).eigenvalues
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


# ---- ROSS 3.1's back-to-back compressor (issue 23) ---------------------------------------------------------------
# ross.compressor_example() saved by ROSS 3.1.0 (ross31_compressor.toml) and ROSS's numbers of it
# (ross31_compressor_reference.json), both written by benchmarks/ross_compressor.py (its docstring and the JSON's
# "source" give the command).  Converted at the default 4 divisions (1768 states), 91 shaft elements with 36 sleeves,
# 2 bearings and 12 seals with PCHIP speed tables.

COMPRESSOR = DATA / "ross31_compressor.toml"
REFERENCE = json.loads((DATA / "ross31_compressor_reference.json").read_text())
MODES = 10  # lateral modes compared per speed (up to ~9000 rad/s)


@pytest.fixture(scope="module")
def compressor():
    return build(shaft_line_data(read_ross_file(COMPRESSOR))).model


@pytest.mark.slow  # 1768 states
@pytest.mark.parametrize("speed", sorted(REFERENCE["speeds_rad_s"], key=float))
def test_converted_compressor_modes_match_ross31(compressor, speed):
    """The 10 lowest lateral modes at 500, 800 and 1100 rad/s: wd within 0.2 % (measured ≤ 0.15 %), log dec
    within 2 % (measured ≤ 1.3 %, the largest on the 511 rad/s mode at 500 rad/s, whose log dec is 23), and the
    stability margin, the least log dec, within 0.2 % (measured ≤ 0.05 %: 0.6620 / 0.6681 / 0.5989 against
    ROSS's 0.6618 / 0.6679 / 0.5990)."""
    ross = REFERENCE["speeds_rad_s"][speed]
    wd_ross, log_dec_ross = np.array(ross["wd_rad_s"][:MODES]), np.array(ross["log_dec"][:MODES])
    wd, log_dec = lateral_modes(compressor, float(speed), MODES)
    assert np.max(np.abs(wd / wd_ross - 1)) < 2e-3
    assert np.max(np.abs(log_dec / log_dec_ross - 1)) < 2e-2
    assert np.min(log_dec) == pytest.approx(np.min(log_dec_ross), rel=2e-3)
    assert np.all(log_dec > 0)  # stable at each speed, as in ROSS


@pytest.mark.slow  # ~30 eigenvalue problems of 1768 states
def test_converted_compressor_critical_speeds_match_ross31(compressor):
    """1× critical speeds as ROSS's run_critical_speed defines them: the speed Ω where the k-th mode's wd equals Ω
    (ROSS's undamped axial and torsional modes, log dec 0, left out), found here by fixed-point iteration from
    ROSS's value; the first 6 (1010-2258 rad/s) within 0.2 % (measured ≤ 0.05 %) and their log decs within 2 %.
    The 5th and 6th lie above every table's last speed (2094.4 rad/s): they agree since the converted tables
    extrapolate linearly as ROSS's do (holding the end values, as converted files did before, put the 5th 0.76 %
    low)."""
    ross = REFERENCE["critical_speeds"]
    lateral = [(wd, ld) for wd, ld in zip(ross["wd_rad_s"], ross["log_dec"]) if ld != 0.0][:6]
    for k, (critical, log_dec_ross) in enumerate(lateral):
        speed = critical
        for _ in range(5):
            wd, log_dec = lateral_modes(compressor, speed, k + 1)
            speed, previous = wd[k], speed
            if abs(speed - previous) < 1e-6 * speed:
                break
        assert speed / critical - 1 == pytest.approx(0.0, abs=2e-3), k
        assert log_dec[k] == pytest.approx(log_dec_ross, rel=2e-2), k


CONVERGED = 5e-4  # modes 1-10 move by less than this (relative) when the divisions double: the default's criterion


def test_the_default_divisions_are_the_fewest_at_which_the_compressor_modes_converge():
    """``convert --divisions``: the 10 lowest lateral modes at 800 rad/s at N = 2, 4, 8 segments per ROSS element.
    Doubling the default (4) moves each by less than 0.05 % (measured ≤ 0.017 %, mode 9), halving it by more
    (measured 0.070 %); the change shrinks 4× per doubling (the lumped model's order 2).  Measured (%, modes
    1-10, N → 2N): N = 1: ≤ 0.28, N = 2: ≤ 0.070, N = 4: ≤ 0.017, N = 8: ≤ 0.0043; at N = 4 every mode is within
    0.07 % of ROSS's own (consistent-element) mesh."""
    from antiresonance.io.ross_file import DEFAULT_DIVISIONS

    data = read_ross_file(COMPRESSOR)
    wd = {n: lateral_modes(build(shaft_line_data(data, n)).model, 800.0, MODES)[0]
          for n in (DEFAULT_DIVISIONS // 2, DEFAULT_DIVISIONS, 2 * DEFAULT_DIVISIONS)}
    coarse = np.abs(wd[DEFAULT_DIVISIONS // 2] / wd[DEFAULT_DIVISIONS] - 1)
    fine = np.abs(wd[DEFAULT_DIVISIONS] / wd[2 * DEFAULT_DIVISIONS] - 1)
    assert np.max(fine) < CONVERGED < np.max(coarse)
    assert 3.0 < np.max(coarse) / np.max(fine) < 5.0  # order 2
    ross = np.array(REFERENCE["speeds_rad_s"]["800"]["wd_rad_s"][:MODES])
    assert np.max(np.abs(wd[DEFAULT_DIVISIONS] / ross - 1)) < 1e-3


def test_shipped_compressor_example_is_the_converted_fixture():
    """examples/ross_compressor.toml is ``antiresonance convert`` of the fixture at its defaults (no drift)."""
    import tomllib

    shipped = tomllib.loads((Path(__file__).parents[2] / "examples" / "ross_compressor.toml").read_text())
    assert shipped == shaft_line_data(read_ross_file(COMPRESSOR))


def test_compressor_against_live_ross31():
    """Where ROSS ≥ 3.1 is installed: its compressor_example() against the converted file, 8 lateral modes at
    800 rad/s within 0.2 % (the stored table above holds the same numbers for CI, which has no ROSS)."""
    ross = pytest.importorskip("ross", minversion="3.1", reason="needs ROSS 3.1 (Python 3.13); the stored "
                                                                "reference table is checked instead")
    rotor = ross.compressor_example()
    modal = rotor.run_modal(800.0, num_modes=64)
    wd_ross = np.asarray(modal.wd)
    ours, _ = lateral_modes(build(shaft_line_data(read_ross_file(COMPRESSOR))).model, 800.0, 8)
    assert np.all(np.min(np.abs(wd_ross[:, None] / ours[None, :] - 1), axis=0) < 2e-3)
