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
from antiresonance.solvers.step_rule import StepControl

EXAMPLE = Path(__file__).parents[2] / "examples" / "jeffcott_film.toml"


@pytest.fixture(scope="module")
def spec():
    return load_model(EXAMPLE)


@pytest.fixture(scope="module")
def table(spec):
    from antiresonance.io.bearing_cache import cached_film_table

    return cached_film_table(*spec.model.film.geometry())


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
    assert 0 < film["min_film_thickness_m"] < table.bearing.clearance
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

    c = table.bearing.clearance
    model = replace(spec.model, unbalance_eccentricity=0.0, film=replace(spec.model.film, pad_amplitude=0.05 * c))
    result = film_run_up(film_stepper(model, Excitation(0.0, 400.0), "nonlinear", table), RunUp(150.0, 200.0, 20.0))
    assert result.verdict == "stable"
    journal = result.curves()["journal_r"]
    assert 1e-7 < float(np.max(journal)) < c


def _held(stepper, model, runup):
    """``stepper`` with its linearised films' K, C held at the Jeffcott file's constant coefficients (the cached
    equilibria kept), so that its linear law is the assembled Jeffcott rotor's."""
    from dataclasses import replace

    lin = stepper.linearised(runup)
    held = replace(lin, k=np.broadcast_to(model.bearing.stiffness, lin.k.shape).copy(),
                   c=np.broadcast_to(model.bearing.damping, lin.c.shape).copy())
    stepper._cache[(runup.speed_start, runup.speed_end)] = held
    return stepper


def _top(result, dof):
    return float(np.max(result.curves()[dof]))


def test_sine_law_on_the_film_is_the_papers_law(spec, table):
    """ε = 0.4 at Ω_ex = 400 rad/s on the film's dynamic force, 150-300 rad/s.  The linear law with K, C held
    at the file's constant coefficients against the assembled Jeffcott RK4 run-up with the same
    ``Excitation`` (an independent kernel): largest disc and journal orbits within 0.7 % (measured 0.08 % and
    0.45 %: the film run starts at the static equilibrium, the assembled one at rest).  The linear pad-motion
    model given K(τ), C(τ) = (1 + 0.4 sin τ) K, C is the same run (at the same step) to rounding.  On the nonlinear film at a
    quarter of the file's unbalance (δ = 0.25 µm) the sine law gives the linear law's peaks within 1 %
    (measured disc 0.35 %, journal 0.67 %; at δ = 1 µm the journal's differ by 2.0 %: the film's nonlinearity,
    falling with the orbit), and the modulation is felt: the journal's peak rises by more than 10 % over the
    unmodulated run (measured 24 %)."""
    from dataclasses import replace

    from antiresonance.analysis.transient.runup import run_up
    from antiresonance.bearings.pad_motion import pad_motion
    from antiresonance.bearings.reynolds import FilmModel

    model, runup, sine = spec.model, RunUp(150.0, 300.0, 20.0), Excitation(0.4, 400.0)
    film = _held(film_stepper(model, sine, "linear", table), model, runup)
    assert film.parameters["film_modulation"].startswith("sine law")
    on_film = film_run_up(film, runup)
    assembled = run_up(model.system(), sine, runup)
    assert on_film.film["modulation"] == "sine law"
    for dof in ("disc_r", "journal_r"):
        assert _top(on_film, dof) == pytest.approx(_top(assembled, dof), rel=0.007), dof
    motion = pad_motion(FilmModel(*model.film.geometry()), 235.0, model.bearing_load(), 0.05, 400.0)
    wave = (1 + 0.4 * np.sin(motion.phase))[:, None, None]
    as_sine = replace(motion, stiffness=wave * model.bearing.stiffness, damping=wave * model.bearing.damping,
                      force=np.zeros_like(motion.force))
    pads = film.with_linear_pad_motion([as_sine])
    assert pads.omega_ex == 400.0
    by_pads = film_run_up(pads, runup, StepControl(step=on_film.step))  # the same step: their rules sample apart
    assert by_pads.film["modulation"] == "linear pad motion"
    for dof in ("disc_r", "journal_r"):
        assert _top(by_pads, dof) == pytest.approx(_top(on_film, dof), rel=1e-9), dof

    narrow, small = RunUp(120.0, 330.0, 20.0), replace(model, unbalance_eccentricity=0.25e-6)
    linear, nonlinear, plain = (film_run_up(film_stepper(small, e, law, table), narrow)
                                for e, law in ((sine, "linear"), (sine, "nonlinear"), (Excitation(), "nonlinear")))
    for dof in ("disc_r", "journal_r"):
        assert _top(nonlinear, dof) == pytest.approx(_top(linear, dof), rel=0.01), dof
    assert _top(nonlinear, "journal_r") > 1.1 * _top(plain, "journal_r")


def test_linear_pad_motion_force_is_the_steady_forced_response(spec, table):
    """The linear law's induced force alone (no unbalance, no coefficient variation, K and C held at the file's
    constant coefficients), the pads at 0° and 90° moving by 0.01 c at 700 rad/s: over the last 0.2 s the motion
    of disc and journals is the steady response to the force's harmonics, Σ_h H(hΩ_ex) F_h: its half
    peak-to-peak within 1 % in every dof (measured ≤ 0.4 %; the mean differs by the journal's lag behind its
    equilibrium as that drifts with speed, 1-3e-8 m)."""
    from dataclasses import replace

    from antiresonance.bearings.pad_motion import pad_motion
    from antiresonance.bearings.reynolds import FilmModel

    model = replace(spec.model, unbalance_eccentricity=0.0)
    runup, omega_ex = RunUp(150.0, 200.0, 20.0), 700.0
    motion = pad_motion(FilmModel(*model.film.geometry()), 175.0, model.bearing_load(), 0.01, omega_ex,
                        pad_phases=np.radians([0.0, 90.0]))
    rest = np.zeros_like(motion.stiffness) + motion.stiffness.mean(axis=0)
    forcing = replace(motion, stiffness=rest, damping=np.zeros_like(motion.damping) + motion.damping.mean(axis=0))
    stepper = _held(film_stepper(model, Excitation(), "linear", table), model, runup).with_linear_pad_motion([forcing])
    run = film_run_up(stepper, runup, history_interval=1e-4)
    assert run.stable and run.film["modulation"] == "linear pad motion"
    mass, damping, stiffness = model.system().matrices()
    t = run.history_time[-2000:]
    x = np.zeros((4, t.size))
    a, b = motion.harmonics(motion.force, 4)
    for h in range(4):
        w = (h + 1) * omega_ex
        force = np.zeros(4, dtype=complex)
        force[2:] = 2 * (a[h] - 1j * b[h])  # the journal slot counts its two bearings
        x += (np.linalg.solve(stiffness - w ** 2 * mass + 1j * w * damping, force)[:, None] * np.exp(1j * w * t)).real
    recorded = run.history[-2000:].T
    np.testing.assert_allclose(np.ptp(recorded, axis=1), np.ptp(x, axis=1), rtol=0.01)


def test_refusals_name_the_field(spec, table):
    from dataclasses import replace

    with pytest.raises(InputError, match="excitation.waveform"):
        film_stepper(spec.model, Excitation(0.3, 1000.0, waveform="square"), "nonlinear", table)
    moving = replace(spec.model, film=replace(spec.model.film, pad_amplitude=1e-6))
    with pytest.raises(InputError, match="pad_amplitude"):
        film_stepper(moving, Excitation(0.3, 1000.0), "nonlinear", table)
    with pytest.raises(InputError, match="runup.film"):
        film_run_up(film_stepper(moving, Excitation(0.0, 1000.0), "linear", table), RunUp(150.0, 160.0, 20.0))
    with pytest.raises(InputError, match="speed_start"):
        film_run_up(film_stepper(spec.model, spec.excitation, "nonlinear", table), RunUp(0.0, 100.0, 20.0))
    from dataclasses import replace

    shaft = load_model(Path(__file__).parents[2] / "examples" / "turbine.toml")
    with pytest.raises(InputError, match="every bearing.s geometry"):
        film_stepper(replace(shaft.model, films=()), shaft.excitation, "nonlinear", table)
    with pytest.raises(InputError, match="one film table per film"):
        film_stepper(shaft.model, shaft.excitation, "nonlinear", table)
    assert math.isfinite(spec.model.bearing_load()[0])


@pytest.fixture(scope="module")
def turbine():
    from antiresonance.analysis.transient.film_stepper import film_geometries
    from antiresonance.io.bearing_cache import cached_film_table

    spec = load_model(Path(__file__).parents[2] / "examples" / "turbine_paper_bearing.toml")
    return spec, [cached_film_table(g, grid) for g, grid in film_geometries(spec.model)]


def test_shaft_line_reduction_keeps_the_steady_response(turbine):
    """The Craig-Bampton model of the Table 2 turbine (4 journal dofs + the interior modes below 4800 rad/s)
    against the full 244-dof shaft line with the same film coefficients, 30-1600 rad/s: every station's steady
    orbit within 2.5 % of its peak at every speed, the peaks within 1 % (measured: 2.1 % / 0.9 %)."""
    spec, tables = turbine
    runup = RunUp(30.0, 1600.0, 10.0)
    stepper = film_stepper(spec.model, spec.excitation, "linear", tables, runup)
    lin = stepper.linearised(runup)
    reduced = stepper.steady(spec.excitation, runup).radius
    line, system = spec.model, spec.model.system(0.0)
    full = np.zeros_like(reduced)
    for i, speed in enumerate(lin.speeds):
        stiffness = system.stiffness + system.place_bearings(lin.k[:, i])
        damping = speed * line.gyroscopic_matrix + system.place_bearings(lin.c[:, i])
        x = np.linalg.solve(stiffness - speed ** 2 * system.mass + 1j * speed * damping,
                            speed ** 2 * system.unbalance)
        for k, station in enumerate(system.stations):
            y, z = x[station.iy], x[station.iz]
            full[i, k] = math.sqrt(0.5 * (abs(y) ** 2 + abs(z) ** 2 + abs(y * y + z * z)))
    assert np.max(np.abs(reduced - full) / full.max(axis=0)) < 0.025
    np.testing.assert_allclose(reduced.max(axis=0), full.max(axis=0), rtol=0.01)
    assert [f.load[0] for f in stepper.films] == pytest.approx([-26968.3, -26968.3], rel=1e-4)  # static reactions


def test_films_are_read_only_when_a_nonlinear_run_asks(tmp_path):
    """A model file copied without its bearing files loads, and its linear analyses run; the nonlinear run names
    the missing file."""
    from antiresonance.analysis.transient.film_stepper import film_geometries

    source = Path(__file__).parents[2] / "examples" / "turbine_paper_bearing.toml"
    (tmp_path / "turbine.toml").write_text(source.read_text())
    spec = load_model(tmp_path / "turbine.toml")
    assert spec.model.system(300.0).n_dof == 244
    with pytest.raises(InputError, match=r"bearing\[0\]\.film"):
        film_geometries(spec.model)


def test_shaft_line_needs_every_film(turbine):
    spec, tables = turbine
    from dataclasses import replace

    model = replace(spec.model, films=(spec.model.films[0], None))
    with pytest.raises(InputError, match="bearing #2"):
        film_stepper(model, spec.excitation, "nonlinear", tables[:1], RunUp(100.0, 200.0, 10.0))


def test_turbine_small_unbalance_nonlinear_equals_linear(turbine):
    """The Table 2 turbine at 5 % of its unbalance through the 1st critical (250-380 rad/s, static ε ≈ 0.9): the
    nonlinear film's peaks within 1 % of the linearised film's (measured: ≤ 0.2 %).  At the full unbalance they
    differ by 1-8 % (the journal orbit is 0.1 c where the film is 0.1 c thick): the film's nonlinearity."""
    from dataclasses import replace

    spec, tables = turbine
    model = replace(spec.model, unbalances=tuple(replace(u, magnitude=0.05 * u.magnitude)
                                                 for u in spec.model.unbalances))
    runup = RunUp(250.0, 380.0, 10.0)
    results = [film_run_up(film_stepper(model, spec.excitation, law, tables, runup), runup)
               for law in ("linear", "nonlinear")]
    assert [r.verdict for r in results] == ["stable", "stable"]
    linear, nonlinear = (_peaks(r) for r in results)
    shared = [key for key in linear if key in nonlinear and key[0].endswith("_r")]
    assert len(shared) == 5
    for key in shared:
        assert nonlinear[key] == pytest.approx(linear[key], rel=0.01), key
