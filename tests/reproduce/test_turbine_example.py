"""The Table 2 turbine (paper section 4) on its two bearing variants (examples/make_turbine.py, docs/turbine.md):
totals, calibration target, ζ1, stability, packaged copies."""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.linear.transfer_matrix import unbalance_response
from antiresonance.io.model_file import load_model
from antiresonance.reproduce.turbine_variants import oscillatory_modes

ROOT = Path(__file__).resolve().parents[2]
OMEGA0 = 319.4
PAPER_BEARING, LEMON_BORE = "turbine_paper_bearing.toml", "turbine.toml"  # variants a and b
ZETA1 = {PAPER_BEARING: (0.035, 0.045), LEMON_BORE: (0.095, 0.12)}  # docs/turbine.md: 0.040, 0.107


@pytest.fixture(scope="module", params=[PAPER_BEARING, LEMON_BORE])
def variant(request):
    return request.param, load_model(ROOT / "examples" / request.param)


def max_growth(line, speed):
    """Largest Re λ of the state matrix at ``speed`` (1/s) and |Im λ| of that eigenvalue (rad/s)."""
    lam = np.linalg.eigvals(line.system(speed).state_matrix(1.0, 1.0))
    k = int(np.argmax(lam.real))
    return lam[k].real, abs(lam[k].imag)


def test_table2_totals(variant):
    name, spec = variant
    line = spec.model
    assert line.total_mass == pytest.approx(5500.0, rel=1e-5)
    assert line.parameters()["polar_moment_kg_m2"] == pytest.approx(250.0, rel=1e-5)
    assert line.positions[line.index("bearing2")] - line.positions[line.index("bearing1")] == pytest.approx(3.5)
    assert len(line.segments) == 60 and line.n_stations == 61
    assert {s.outer_diameter for s in line.segments} == {0.404 if name == PAPER_BEARING else 0.426}
    assert (ROOT / "src" / "antiresonance" / "data" / name).read_text() == (ROOT / "examples" / name).read_text()


def test_first_vertical_critical_and_its_damping(variant):
    """Ω0 = 319.4 rad/s ± 2% from the steady mid-span |y| peak (as the paper reads its run-up), and ζ1 of the
    1st vertical mode from its eigenvalue at Ω0 in the documented range."""
    name, spec = variant
    speeds = np.arange(300.0, 340.0, 1.0)
    response = unbalance_response(spec.model, speeds, criticals=[])
    first = speeds[np.argmax(response.curves()["midspan_y"])]
    assert abs(first - OMEGA0) / OMEGA0 < 0.02
    rows = oscillatory_modes(spec.model, first)
    vertical = min((r for r in rows if r["direction"] == "vertical"), key=lambda r: abs(r["frequency_rad_s"] - first))
    assert abs(vertical["frequency_rad_s"] / first - 1) < 0.05
    low, high = ZETA1[name]
    assert low < vertical["damping_ratio"] < high


def test_paper_bearing_modes_below_omega0_are_well_damped():
    """Variant a: only the two horizontal rigid-body-like modes lie below Ω0, both with ζ > 0.15."""
    line = load_model(ROOT / "examples" / PAPER_BEARING).model
    below = [r for r in oscillatory_modes(line, OMEGA0) if r["frequency_rad_s"] < 0.95 * OMEGA0]
    assert [r["direction"] for r in below] == ["horizontal", "horizontal"]
    assert all(r["damping_ratio"] > 0.15 for r in below)


def test_paper_bearing_goes_unstable_near_2p9_omega0():
    """Variant a: stable at 2.8 Ω0, unstable above its threshold (924.8 rad/s = 2.90 Ω0) with a whirl near the
    1st vertical mode (≈ 310 rad/s, whirl ratio ≈ 1/3): the film's cross-coupling feeds the lightly damped mode."""
    line = load_model(ROOT / "examples" / PAPER_BEARING).model
    assert max_growth(line, 2.8 * OMEGA0)[0] < 1e-3  # 1/s: the stiff high modes sit at Re λ ≈ 0
    for ratio in (3.0, 4.0, 5.0):
        growth, whirl = max_growth(line, ratio * OMEGA0)
        assert growth > 1.0 and 280.0 < whirl < 360.0


def test_lemon_bore_is_stable_to_5_omega0():
    """Variant b: every eigenvalue in the left half-plane at 2, 3, 4 and 5 Ω0."""
    line = load_model(ROOT / "examples" / LEMON_BORE).model
    for ratio in (2.0, 3.0, 4.0, 5.0):
        assert max_growth(line, ratio * OMEGA0)[0] < 1e-3  # 1/s: the stiff high modes sit at Re λ ≈ 0


def test_runup_ends_inside_the_stable_range():
    assert load_model(ROOT / "examples" / PAPER_BEARING).runup.speed_end == pytest.approx(2.85 * OMEGA0)
    assert load_model(ROOT / "examples" / LEMON_BORE).runup.speed_end == pytest.approx(5 * OMEGA0)
