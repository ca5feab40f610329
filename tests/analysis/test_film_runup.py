"""The nonlinear-film run-up (:mod:`antiresonance.analysis.transient.film_stepper`): at small unbalance it is the
linear run-up of the same film (same integrator, the film linearised at each speed's equilibrium); a large
unbalance closes the film and stops the run in words."""

import math
from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.transient.film_stepper import film_run_up, film_stepper
from antiresonance.analysis.transient.stepper import RunUp
from antiresonance.bearings.excitation import Excitation
from antiresonance.errors import InputError
from antiresonance.io.model_file import load_model

EXAMPLE = Path(__file__).parents[2] / "examples" / "jeffcott_film.toml"


@pytest.fixture(scope="module")
def spec():
    return load_model(EXAMPLE)


@pytest.fixture(scope="module")
def table(spec):
    from antiresonance.io.bearing_cache import cached_film_table

    return cached_film_table(spec.model.film, spec.model.film_grid)


def _peaks(result):
    return {(p["dof"], p["near"]): p["amplitude_m"] for p in result.peaks}


def test_small_unbalance_nonlinear_equals_linear(spec, table):
    """Through both 1st-critical peaks (182 and 238 rad/s): the nonlinear film's peaks within 1 % of the linear
    run-up's (measured: disc 0.3 %, journal ≤ 0.7 %)."""
    runup = RunUp(120.0, 330.0, 20.0)
    linear = film_run_up(film_stepper(spec.model, spec.excitation, "linear", table), runup)
    nonlinear = film_run_up(film_stepper(spec.model, spec.excitation, "nonlinear", table), runup)
    assert linear.verdict == nonlinear.verdict == "stable"
    a, b = _peaks(linear), _peaks(nonlinear)
    shared = [key for key in a if key in b and key[0].endswith("_r")]
    assert len(shared) >= 2
    for key in shared:
        assert b[key] == pytest.approx(a[key], rel=0.01), key
    film = nonlinear.film["bearings"][0]
    assert film["station"] == "journal"
    assert 0 < film["min_film_thickness_m"] < spec.model.film.clearance
    assert 0.5 < film["max_eccentricity_ratio"] < 0.8  # the static journal at 120 rad/s


def test_large_unbalance_is_film_contact_in_words(spec, table):
    from dataclasses import replace

    model = replace(spec.model, unbalance_eccentricity=2e-4)
    result = film_run_up(film_stepper(model, spec.excitation, "nonlinear", table), RunUp(120.0, 330.0, 20.0))
    assert result.verdict == "film contact" and not result.stable
    assert "film contact: at journal" in result.message and "rad/s" in result.message
    contact = result.film["contact"]
    assert contact["station"] == "journal" and 120.0 < contact["speed_rad_s"] < 330.0
    assert np.all(np.isfinite(result.envelope))


def test_moving_pads_force_the_journal_at_the_pad_frequency(spec, table):
    """Pads moving by 5 % of c at 400 rad/s with no unbalance: the journal orbit is forced (a few µm), finite."""
    from dataclasses import replace

    model = replace(spec.model, unbalance_eccentricity=0.0, pad_amplitude=0.05 * spec.model.film.clearance)
    result = film_run_up(film_stepper(model, Excitation(0.0, 400.0), "nonlinear", table), RunUp(150.0, 200.0, 20.0))
    assert result.verdict == "stable"
    journal = result.curves()["journal_r"]
    assert 1e-7 < float(np.max(journal)) < model.film.clearance


def test_refusals_name_the_field(spec, table):
    with pytest.raises(InputError, match="excitation.eps"):
        film_stepper(spec.model, Excitation(0.3, 1000.0), "nonlinear", table)
    with pytest.raises(InputError, match="speed_start"):
        film_run_up(film_stepper(spec.model, spec.excitation, "nonlinear", table), RunUp(0.0, 100.0, 20.0))
    shaft = load_model(Path(__file__).parents[2] / "examples" / "turbine.toml")
    with pytest.raises(InputError, match="jeffcott"):
        film_stepper(shaft.model, shaft.excitation, "nonlinear", table)
    assert math.isfinite(spec.model.bearing_load()[0])
