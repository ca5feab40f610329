"""The film-force table against direct Reynolds solves, and the two exact properties it rests on
(:mod:`antiresonance.bearings.film_table`)."""

import math

import numpy as np
import pytest

from antiresonance.bearings import film_table, geometry
from antiresonance.bearings.reynolds import FilmContact, FilmModel, Grid

GRID = Grid(72, 8)


@pytest.fixture(scope="module")
def three_arc():
    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, 3, 100.0)
    return film_table.build(bearing, GRID)


def test_pad_displacement_is_journal_motion_for_that_pad():
    """Property 1: a pad displaced by d along θ_p gives the force of the journal moved by d n_p (one pad)."""
    bearing = geometry.partial_arc(0.1, 0.05, 100e-6, 0.02, 120.0)
    bearing = bearing.with_displacements([0.0])
    film = FilmModel(bearing, GRID)
    d, rate = 0.07, -0.03
    n = np.array([math.cos(bearing.pads[0].centre_line), math.sin(bearing.pads[0].centre_line)])
    moved_pad = film.dimensionless_force((0.3, 0.2), (0.05, -0.1), np.array([d]), np.array([rate]))
    film.pressure[:] = 0.0
    moved_journal = film.dimensionless_force(np.array([0.3, 0.2]) + d * n, np.array([0.05, -0.1]) + rate * n)
    np.testing.assert_allclose(moved_pad, moved_journal, rtol=1e-8)


def test_force_scales_with_the_right_hand_side():
    """Property 2: at a fixed film, doubling the speed (ω and the velocities in cω alike) doubles the force
    (positive homogeneity of the cavitation problem)."""
    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, 2, 150.0)
    film = FilmModel(bearing, GRID)
    low = film.force(300.0, (-60e-6, 40e-6), (0.01, -0.02))
    film.pressure[:] = 0.0
    high = film.force(600.0, (-60e-6, 40e-6), (0.02, -0.04))
    np.testing.assert_allclose(high, 2 * low, rtol=1e-7)


def test_three_arc_table_against_direct_solves(three_arc):
    """200 random states (|e| ≤ 0.95 c, |ė| ≤ 0.5 cω, pads ±0.1 c at rates ±0.1 cω), error measured in units of
    max(1 % W, 2 % |F|): every state within 1 unit, median relative error < 3e-4 (the other geometries, measured
    at the default resolution, are in the next test's docstring)."""
    report = film_table.accuracy(three_arc, 26000.0, 700.0, count=200, seed=3)
    assert report["states"] == 200
    assert report["passed"] == 200
    assert report["median_relative_error"] < 3e-4


def test_two_arc_table_near_contact():
    """The 2-arc 150° bearing of Table 2 #1 (``examples/bearing_table2_1.toml``), 400 states of seed 11, where
    the interpolation that was cubic in α (128 uniform nodes) left one state at 2.9 units and another at 2.4
    (ε 0.88-0.90, both where a pad's pressure starts): with the exact-on-cones α interpolation on 192 nodes,
    60 % of them on the first 40 % of the sector (:mod:`antiresonance.solvers.film_table_kernels`), every state
    within 1 unit (measured 400/400 for seeds 3, 7 and 11, the worst 0.26 / 0.43 / 0.22 units, median relative
    error 5-6e-5)."""
    from pathlib import Path

    from antiresonance.io.bearing_cache import cached_film_table
    from antiresonance.io.bearing_file import load_bearing_file

    spec = load_bearing_file(Path(__file__).parents[2] / "examples" / "bearing_table2_1.toml")
    report = film_table.accuracy(cached_film_table(spec.bearing, spec.grid), 26000.0, 700.0, count=400, seed=11)
    assert report["passed"] == 400
    assert report["median_relative_error"] < 2e-4


def test_plain_bearing_uses_its_symmetry():
    """The 360° bearing's one φ column: the grid turned with the journal.  The direct solve on a fixed grid
    is not exactly rotation-invariant near contact (the thinnest film between two nodes): of 2800 states (seeds
    2-7, 11) one is outside, 1.28 units at ε 0.944 (seed 4), and at the worst such states (measured with the
    interpolation linear in α: 1.10-1.36 units) the table lies nearer the 4×-refined solve (288 × 16) than the fixed 72 × 8 grid does (F_y of the worst: the
    table 1.0 %, the fixed grid 2.4 % from it), and no table resolution (n_t 32-128, n_alpha 192-768) changes
    those errors: they are the direct grid's own."""
    bearing = geometry.plain(0.1, 0.05, 100e-6, 0.02)
    table = film_table.build(bearing, GRID)
    assert table.values.shape[2] == 1  # one φ column
    report = film_table.accuracy(table, 5000.0, 1000.0, count=200, seed=4)
    assert report["passed"] == 200


def test_equilibrium_force_matches_direct_solve(three_arc):
    from antiresonance.bearings.equilibrium import bearing_coefficients

    load = np.array([-26000.0, 0.0])
    static = bearing_coefficients(FilmModel(three_arc.bearing, GRID), 700.0, load)
    np.testing.assert_allclose(three_arc.force(700.0, static.position), -load, rtol=2e-3, atol=26.0)


def test_beyond_the_table_is_contact_in_words(three_arc):
    with pytest.raises(FilmContact, match="beyond the film table"):
        three_arc.force(700.0, (0.0, 0.995 * 180e-6))
