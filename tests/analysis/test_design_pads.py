"""The design in pad motion (:mod:`antiresonance.analysis.design.pad_motion`) on the Table 2 turbine, variant a,
and on the Jeffcott rotor of examples/jeffcott_film.toml (each pad's phase free there): searched on the linear
pad-motion model, verified on the nonlinear film."""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.design.pad_motion import (
    PATTERNS,
    VERIFY,
    LinearPadModel,
    PadDesignProblem,
    design_pad_motion,
    free_search,
    pattern_phases,
)
from antiresonance.errors import InputError
from antiresonance.io.film_models import film_setup
from antiresonance.io.model_file import load_model

EXAMPLE = Path(__file__).parents[2] / "examples" / "turbine_paper_bearing.toml"
JEFFCOTT = Path(__file__).parents[2] / "examples" / "jeffcott_film.toml"
OMEGA0 = 319.4
CRITICAL = 173.2  # rad/s: the Jeffcott example's critical1 (its linear coefficients' mode 1)


def test_patterns():
    assert pattern_phases("together", 3) == (0.0, 0.0, 0.0)
    assert pattern_phases("opposed", 3) == (0.0, 180.0, 0.0)
    with pytest.raises(InputError, match="pattern"):
        pattern_phases("free", 2)
    with pytest.raises(InputError, match="pad_amplitude_max"):
        PadDesignProblem(OMEGA0, 600.0, 1600.0, "midspan_r", amplitude_max=0.7)
    with pytest.raises(InputError, match="pad_patterns"):
        PadDesignProblem(OMEGA0, 600.0, 1600.0, "midspan_r", patterns=("spiral",))
    alone = PadDesignProblem(OMEGA0, 600.0, 1600.0, "midspan_r", patterns=("free",))
    assert alone.free and alone.grid_patterns == PATTERNS  # free alone starts from both symmetric patterns
    assert PadDesignProblem(OMEGA0, 600.0, 1600.0, "midspan_r", patterns=("opposed", "free")).grid_patterns == (
        "opposed",)


def test_search_and_nonlinear_verification():
    spec = load_model(EXAMPLE)
    setup = film_setup(spec.model, VERIFY[0] * OMEGA0, VERIFY[1] * OMEGA0)
    problem = PadDesignProblem(OMEGA0, 900.0, 1400.0, "midspan_r", 0.1, 2, 1, ("together",), verify=1)
    result = design_pad_motion(spec.model, setup, problem, spec.runup.acceleration, spec.control)
    pad, check = result["pad_motion"], result["verified"]
    assert len(result["candidates"]) == 2
    assert pad["amplitude_over_clearance"] == pytest.approx(0.1)
    assert pad["amplitude_m"] == pytest.approx(0.1 * 90e-6)
    assert pad["phases_deg"] == [[0.0, 0.0], [0.0, 0.0]]
    assert set(check) >= {"film", "critical_peak_m", "critical_peak_unmodulated_m", "largest_sideband_m",
                          "min_film_thickness_m"}
    assert check["film"] == "nonlinear" and check["stable"]
    # the unmodulated peak agrees between the linear TTMM search and the nonlinear verification within 2 %
    assert check["critical_peak_unmodulated_m"] == pytest.approx(pad["linear_critical_peak_unmodulated_m"], rel=0.02)
    assert 0 < check["min_film_thickness_m"] < 90e-6
    assert result["recommended"] == (check["critical_peak_m"] < check["critical_peak_unmodulated_m"])
    assert np.isfinite(check["critical_peak_m"])


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model(JEFFCOTT)
    return spec, film_setup(spec.model, VERIFY[0] * CRITICAL, VERIFY[1] * CRITICAL)


def test_free_phases_on_the_jeffcott_rotor(jeffcott):
    """Each pad's phase free on the Jeffcott example, from the best point of a small grid in a small budget: the
    free point never ends above its symmetric start, and re-running its phases gives its reported linear peak (the
    whole design, nonlinear verification included, runs in tests/commands/test_design_pads_cli.py)."""
    spec, setup = jeffcott
    problem = PadDesignProblem(CRITICAL, 400.0, 700.0, "disc_r", 0.02, 2, 1, ("together", "free"), free_budget=6)
    linear = LinearPadModel(spec.model, setup, CRITICAL, "disc_r", spec.runup.acceleration, spec.control)
    grid = [linear.evaluate("together", [[0.0, 0.0]], omega_ex, 0.02) for omega_ex in (400.0, 700.0)]
    start = min(grid, key=lambda row: row["critical_peak_m"])
    free, info = free_search(linear, start, problem)
    assert free["pattern"] == "free" and free["start_pattern"] == "together"
    assert 1 <= info["evaluations"] <= 6 and linear.evaluations == 2 + info["evaluations"]
    assert free["critical_peak_m"] <= start["critical_peak_m"] and free["stable"]
    assert info["start"]["critical_peak_m"] == start["critical_peak_m"] == free["start_critical_peak_m"]
    phases = free["phases_deg"]
    assert len(phases) == 1 and len(phases[0]) == 2 and phases[0][0] == 0.0 and 0 <= phases[0][1] < 360
    assert 400.0 <= free["omega_ex_rad_s"] <= 700.0 and 0.002 <= free["amplitude_over_clearance"] <= 0.02
    again = linear.evaluate("free", phases, free["omega_ex_rad_s"], free["amplitude_over_clearance"])
    assert again["critical_peak_m"] == pytest.approx(free["critical_peak_m"], rel=1e-9)
    assert again["change_percent"] == pytest.approx(free["change_percent"], rel=1e-9)
