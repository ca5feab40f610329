"""examples/jeffcott_table1_film.toml: the Jeffcott rotor on the adjustable-pad bearing that comes closest to the
paper's Table 1 (examples/search_table1_bearing.py, docs/table1_bearing.json).  Its stated K, C are the film's at
its equilibrium, and the film matches Table 1 — read with the film turning the other way (z → −z) — as closely
as the example's header states, and no closer."""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.bearings.equilibrium import bearing_coefficients
from antiresonance.bearings.reynolds import FilmModel
from antiresonance.io.bearing_file import load_bearing_file
from antiresonance.io.model_file import load_model

EXAMPLES = Path(__file__).parents[2] / "examples"
SPEED = 233.0  # rad/s, the example's stated speed (0.971 Ω0, the paper's λ1)
TABLE1_K = 2.88e8 * np.array([[1.5, -10.0], [-1.0, 7.0]])
TABLE1_C = 1e5 * np.array([[60.0, -19.0], [-15.0, 8.0]])
MIRROR = np.diag([1.0, -1.0])
# the header's per-entry ratios film / Table 1 (mirrored), [[yy, yz], [zy, zz]], and its objective
K_RATIO = [[3.55, 0.61], [2.71, 0.64]]
C_RATIO = [[1.02, 2.04], [2.59, 3.98]]
OBJECTIVE = 0.40


@pytest.fixture(scope="module")
def example():
    spec = load_model(EXAMPLES / "jeffcott_table1_film.toml")
    model = spec.model
    bearing, grid = model.film.geometry()
    return model, bearing, grid


@pytest.fixture(scope="module")
def film(example):
    model, bearing, grid = example
    return bearing_coefficients(FilmModel(bearing, grid), SPEED, model.bearing_load())


def test_bearing_file_is_the_films_geometry_and_load(example):
    model, bearing, grid = example
    spec = load_bearing_file(EXAMPLES / "bearing_jeffcott_table1.toml")
    assert spec.bearing == bearing and spec.grid == grid
    assert all(pad.movable for pad in bearing.pads) and len(bearing.pads) in (2, 3)  # pad_motion can move them
    np.testing.assert_allclose(spec.load, model.bearing_load(), rtol=1e-6)
    assert spec.speeds is not None and spec.speeds[0] == SPEED
    assert model.bearing_clearance == bearing.clearance


def test_stated_coefficients_are_the_films(example, film):
    """The file's K, C (3 significant figures) are the film's at its equilibrium at 233 rad/s and 29.42 kN."""
    model, _, _ = example
    np.testing.assert_allclose(model.bearing.stiffness, film.stiffness, rtol=5e-3)
    np.testing.assert_allclose(model.bearing.damping, film.damping, rtol=5e-3)


def test_closeness_to_table1_is_as_stated(film):
    """Per entry film / Table 1 (mirrored) within 0.01 of the header's ratios, and the objective (largest entry
    error over the matrix's largest Table 1 entry) within 0.005 of the stated one: a changed geometry fails."""
    k_ratio = MIRROR @ film.stiffness @ MIRROR / TABLE1_K
    c_ratio = MIRROR @ film.damping @ MIRROR / TABLE1_C
    np.testing.assert_allclose(k_ratio, K_RATIO, atol=0.01)
    np.testing.assert_allclose(c_ratio, C_RATIO, atol=0.01)
    objective = max(np.max(np.abs(MIRROR @ film.stiffness @ MIRROR - TABLE1_K)) / np.max(np.abs(TABLE1_K)),
                    np.max(np.abs(MIRROR @ film.damping @ MIRROR - TABLE1_C)) / np.max(np.abs(TABLE1_C)))
    assert objective == pytest.approx(OBJECTIVE, abs=0.005)
    # as printed (the film turning the package's, and the paper's unbalance's, way) the cross terms have the
    # opposite sign: K_yz > 0 where Table 1 has -10 K
    assert film.stiffness[0, 1] > 0 > TABLE1_K[0, 1]


def test_omega_ex_is_the_design_rule(example):
    """[excitation] omega_ex = λ2 − λ1 of the example's linear eigenvalues (to 0.01 rad/s): λ1 the less damped of
    the two 1st-critical modes (183.6 and 236.0 rad/s), λ2 the journal mode (619.1 rad/s)."""
    from antiresonance.analysis.linear.modes import modes

    model, _, _ = example
    upper = modes(model.system()).oscillatory()
    assert upper.size == 3
    first = upper[:2][np.argmax(upper[:2].real)]  # the less damped 1st mode
    lambda_1, lambda_2 = first.imag, upper[2].imag
    assert lambda_1 == pytest.approx(236.00, abs=0.01) and lambda_2 == pytest.approx(619.12, abs=0.01)
    assert load_model(EXAMPLES / "jeffcott_table1_film.toml").excitation.omega_ex == pytest.approx(
        lambda_2 - lambda_1, abs=0.01)
    assert np.all(upper.real < 0)


def test_packaged_copies_are_the_examples():
    """``reproduce film`` reads the package's copies (its Jeffcott rotor): they are the examples, byte for byte."""
    root = Path(__file__).resolve().parents[2]
    for name in ("jeffcott_table1_film.toml", "bearing_jeffcott_table1.toml"):
        assert (root / "src" / "antiresonance" / "data" / name).read_bytes() == (root / "examples" / name).read_bytes()
