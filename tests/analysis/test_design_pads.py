"""The design in pad motion (:mod:`antiresonance.analysis.design.pad_motion`) on the Table 2 turbine, variant a:
searched on the linear pad-motion model, verified on the nonlinear film."""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.design.pad_motion import VERIFY, PadDesignProblem, design_pad_motion, pattern_phases
from antiresonance.errors import InputError
from antiresonance.io.film_models import film_setup
from antiresonance.io.model_file import load_model

EXAMPLE = Path(__file__).parents[2] / "examples" / "turbine_paper_bearing.toml"
OMEGA0 = 319.4


def test_patterns():
    assert pattern_phases("together", 3) == (0.0, 0.0, 0.0)
    assert pattern_phases("opposed", 3) == (0.0, 180.0, 0.0)
    with pytest.raises(InputError, match="pattern"):
        pattern_phases("free", 2)
    with pytest.raises(InputError, match="pad_amplitude_max"):
        PadDesignProblem(OMEGA0, 600.0, 1600.0, "midspan_r", amplitude_max=0.7)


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
