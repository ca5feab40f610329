"""Bearing geometries, equilibrium, pad motion and time-periodic coefficients in the run-up."""

import math

import numpy as np
import pytest

from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.bearings import geometry
from antiresonance.bearings.coefficients import film_coefficients
from antiresonance.bearings.equilibrium import (
    bearing_coefficients,
    bracketed_eccentricity,
    coefficient_table,
    equilibrium,
)
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.pad_motion import pad_motion
from antiresonance.bearings.periodic import PeriodicCoefficients
from antiresonance.bearings.reynolds import FilmModel, Grid
from antiresonance.errors import InputError

GRID = Grid(72, 8)
LOAD = np.array([-26e3, 0.0])


def table2_bearing(**kw):
    return geometry.adjustable(0.18, 0.12, 180e-6, 0.03, arcs=2, arc_deg=150.0, **kw)


def test_equilibrium_balances_the_load_and_the_fallback_agrees():
    film = FilmModel(table2_bearing(), GRID)
    found = equilibrium(film, 300.0, LOAD)
    assert found.method == "newton"
    np.testing.assert_allclose(found.force, -LOAD, atol=1e-8 * 26e3)
    bracketed = bracketed_eccentricity(film, 300.0, LOAD, 1e-12) * film.bearing.clearance
    np.testing.assert_allclose(bracketed, found.position, rtol=1e-6, atol=1e-6 * 180e-6)


def test_no_equilibrium_is_a_clear_error():
    film = FilmModel(geometry.plain(0.1, 0.05, 100e-6, 0.02), GRID)
    with pytest.raises(InputError, match="no equilibrium with the film open"):
        equilibrium(film, 1.0, [-1e6, 0.0])


def test_lobe_and_partial_arc_films():
    lemon = geometry.lobed(0.1, 0.05, 100e-6, 0.02, lobes=2, preload=0.5)
    film = FilmModel(lemon, GRID)
    film.dimensionless_force((0.0, 0.0))
    # centred journal: the film is c at each lobe centre θ_p and c_p − (c_p − c) cos 80° at the lobe edges ±80°
    for s, n in zip(film.start, film.nt):
        h = film._hn[s:s + n]
        assert np.min(h) == pytest.approx(1.0, abs=2e-3)
        assert h[0] == pytest.approx(2.0 - math.cos(math.radians(80.0)), rel=1e-12)
    # a centred lemon bore carries no net force; a preloaded bore is stiff even when centred
    np.testing.assert_allclose(film.dimensionless_force((0.0, 0.0)), 0.0, atol=1e-9)
    _, k, _ = film_coefficients(film, 300.0, np.zeros(2))
    assert k[0, 0] > 0 and k[1, 1] > 0
    arc = FilmModel(geometry.partial_arc(0.1, 0.05, 100e-6, 0.02, arc_deg=120.0), GRID)
    r = bearing_coefficients(arc, 300.0, [-2000.0, 0.0])
    assert 0 < r.eccentricity < 1 and r.stiffness[0, 0] > 0


def test_pad_motion_is_journal_motion_for_a_single_pad():
    # h depends on (e, d) only through e·n + d cos(θ-θ_p): displacing and moving the only pad by (d, ḋ) must give
    # exactly the film of the journal displaced by d and moving at ḋ along the pad centre line (cos θ_p, sin θ_p).
    b = geometry.JournalBearing(0.1, 0.05, 100e-6, 0.02, (geometry.Pad(math.radians(120), math.radians(120),
                                                                      movable=True),), "partial_arc")
    film = FilmModel(b, GRID)
    q = np.array([-0.3, 0.1])
    u = np.array([math.cos(math.radians(180)), math.sin(math.radians(180))])
    with_pad = film.dimensionless_force(q, (0.0, 0.0), np.array([0.05]), np.array([0.02]))
    film.pressure[:] = 0.0
    with_journal = film.dimensionless_force(q + 0.05 * u, 0.02 * u, np.array([0.0]), np.array([0.0]))
    np.testing.assert_allclose(with_pad, with_journal, rtol=1e-8)


def test_pad_motion_quasi_static_limits():
    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, arcs=3, arc_deg=100.0)
    film = FilmModel(bearing, GRID)
    speed = bearing.speed_for_sommerfeld(1.0, 26e3)
    static = bearing_coefficients(film, speed, LOAD)
    still = pad_motion(film, speed, LOAD, 0.0, 1000.0, 16, static)
    np.testing.assert_allclose(still.stiffness, np.broadcast_to(static.stiffness, still.stiffness.shape),
                               rtol=1e-6)
    np.testing.assert_allclose(still.force, 0.0, atol=1e-6 * 26e3)
    slow = pad_motion(film, speed, LOAD, 0.05, 0.0, 16, static)
    # Ω_ex = 0: the coefficients follow d = d0 sin τ, so they are symmetric about τ = π/2
    np.testing.assert_allclose(slow.stiffness[1:8], slow.stiffness[7:0:-1], rtol=1e-6)
    np.testing.assert_allclose(slow.stiffness[9:16], slow.stiffness[15:8:-1], rtol=1e-6)
    fast = pad_motion(film, speed, LOAD, 0.05, 3000.0, 16, static)
    assert fast.depth()[0][0, 0] > slow.depth()[0][0, 0]  # paper: faster pad motion → deeper modulation
    a, b = slow.harmonics(slow.stiffness, 4)
    reconstructed = slow.mean_stiffness + sum(a[h] * np.cos((h + 1) * slow.phase)[:, None, None]
                                              + b[h] * np.sin((h + 1) * slow.phase)[:, None, None]
                                              for h in range(4))
    assert np.max(np.abs(reconstructed - slow.stiffness)) < 0.05 * np.max(np.abs(slow.stiffness))


def test_periodic_coefficients_equal_to_the_sine_law_reproduce_its_runup(paper_system):
    eps, omega_ex = 0.6, 1338.24
    k_b = paper_system.bearing_stiffness[2:4, 2:4] / 2
    c_b = paper_system.bearing_damping[2:4, 2:4] / 2
    zeros = np.zeros((1, 1, 2, 2))
    table = PeriodicCoefficients(omega_ex, zeros, eps * k_b[None, None], zeros, eps * c_b[None, None],
                                 k_b[None], c_b[None])
    runup = RunUp(150.0, 320.0, 50.0)
    law = run_up(paper_system, Excitation(eps, omega_ex), runup)
    periodic = run_up(paper_system, table, runup)
    assert law.step == periodic.step and law.n_steps == periodic.n_steps
    np.testing.assert_allclose(periodic.envelope, law.envelope, rtol=1e-12, atol=1e-18)


def test_a_table_keeps_its_relative_modulation_on_a_system_at_another_speed(paper_system):
    # A table taken where the film was half as stiff and twice as damping (its means): on the paper system
    # each entry's variation is scaled by sqrt(d_i d_j / (d̄_i d̄_j)) of the diagonals, as the TTMM kernel does
    # (coefficient_waves), so K's terms double and C's halve; with the system's own means nothing changes.
    k_b = paper_system.bearing_stiffness[2:4, 2:4] / 2
    c_b = paper_system.bearing_damping[2:4, 2:4] / 2
    zeros = np.zeros((1, 1, 2, 2))
    amplitude_k, amplitude_c = 0.3 * k_b[None, None], 0.2 * c_b[None, None]
    own = PeriodicCoefficients(900.0, zeros, amplitude_k, zeros, amplitude_c, k_b[None], c_b[None])
    other = PeriodicCoefficients(900.0, zeros, amplitude_k, zeros, amplitude_c, 0.5 * k_b[None], 2.0 * c_b[None])
    k_own, _, c_own, _ = own.kernel_matrices(paper_system)
    k_other, _, c_other, _ = other.kernel_matrices(paper_system)
    np.testing.assert_array_equal(k_own[1][2:4, 2:4], 2 * amplitude_k[0, 0])  # sin term of harmonic 1, 2 journals
    np.testing.assert_allclose(k_other[1], 2 * k_own[1], rtol=1e-15)
    np.testing.assert_allclose(c_other[1], 0.5 * c_own[1], rtol=1e-15)


def test_reynolds_speed_table_is_smooth_and_monotone():
    film = FilmModel(table2_bearing(), GRID)
    table = coefficient_table(film, LOAD, np.linspace(100.0, 1500.0, 8))
    assert np.all(np.diff(table.eccentricity) < 0)  # faster → thicker film
    assert np.all(np.diff(table.sommerfeld) > 0)
    k, _ = table.coefficients(700.0)
    assert np.all(np.isfinite(k))


@pytest.mark.parametrize("kwargs, key", [
    ({"clearance": 0.0}, "clearance"), ({"length": -1.0}, "length"), ({"viscosity": 0.0}, "viscosity")])
def test_bad_geometry_names_the_field(kwargs, key):
    values = {"diameter": 0.1, "length": 0.05, "clearance": 1e-4, "viscosity": 0.02} | kwargs
    with pytest.raises(InputError) as error:
        geometry.plain(**values)
    assert error.value.key == key


def test_overlapping_and_empty_arcs_and_coarse_grids_are_rejected():
    pads = (geometry.Pad(0.0, math.radians(200)), geometry.Pad(math.radians(150), math.radians(100)))
    with pytest.raises(InputError, match="overlaps"):
        geometry.JournalBearing(0.1, 0.05, 1e-4, 0.02, pads)
    with pytest.raises(InputError) as error:
        geometry.Pad(0.0, 0.0)
    assert error.value.key == "extent"
    with pytest.raises(InputError, match="grid too coarse"):
        Grid(12, 8)


def test_runup_on_reynolds_pad_motion_coefficients():
    from antiresonance.bearings.linear import LinearBearing
    from antiresonance.models.jeffcott import JeffcottRotor

    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, arcs=3, arc_deg=100.0)
    film = FilmModel(bearing, GRID)
    speed = bearing.speed_for_sommerfeld(1.0, 26e3)
    motion = pad_motion(film, speed, LOAD, 0.05, 942.3, 16)
    table = PeriodicCoefficients.from_pad_motion([motion], harmonics=3)
    assert table.stiffness_cos.shape == (1, 3, 2, 2) and 0 < table.eps < 1
    # With the film's full mean K this rotor whirls (oil whip: an eigenvalue with Re λ = +25.6 1/s, from the
    # cross-coupled K_yz), so this pipeline check mounts it on the direct terms of the mean only.
    mean_k, mean_c = np.diag(np.diag(motion.mean_stiffness)), motion.mean_damping
    rotor = JeffcottRotor(5500.0, 500.0, 5500.0 * 319.4 ** 2, LinearBearing(mean_k, mean_c), 1e-5)
    system = rotor.system()
    runup = RunUp(250.0, 330.0, 80.0)
    steady = run_up(system, Excitation(), runup)
    modulated = run_up(system, table, runup)
    assert modulated.stable and np.all(np.isfinite(modulated.envelope))
    assert not np.allclose(modulated.envelope, steady.envelope, rtol=1e-3)
    wrong = PeriodicCoefficients(942.3, *(np.zeros((2, 1, 2, 2)),) * 4, np.zeros((2, 2, 2)), np.zeros((2, 2, 2)))
    with pytest.raises(InputError, match="bearing slots"):
        run_up(system, wrong, runup)


def test_stopping_criterion_bounds_the_error_and_non_convergence_is_an_error():
    from antiresonance.bearings.reynolds import FilmNotConverged

    b = geometry.plain(0.1, 0.05, 100e-6, 0.02)
    reference = FilmModel(b, Grid(72, 8, tol=1e-15, max_sweeps=100000))
    exact = reference.dimensionless_force((-0.9, 0.0))
    for tol in (1e-6, 1e-9):  # measured: force error 0.6 tol and 0.2 tol
        film = FilmModel(b, Grid(72, 8, tol=tol))
        assert np.max(np.abs(film.dimensionless_force((-0.9, 0.0)) - exact)) < 5 * tol * np.max(np.abs(exact))
    film = FilmModel(b, Grid(72, 8, tol=1e-15, max_sweeps=100))
    with pytest.raises(FilmNotConverged, match="did not converge"):
        film.dimensionless_force((-0.9, 0.0))
