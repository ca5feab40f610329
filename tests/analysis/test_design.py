"""Anti-resonance design: run-up reduction follows the Floquet damping; rule and averaging comparison;
stability chart; recommendation inside constraints."""

from dataclasses import replace

import numpy as np
import pytest
from builders import onset, two_dof, whirl_line

from antiresonance.analysis.design.maps import DesignProblem, floquet_map, runup_point
from antiresonance.analysis.design.recommendation import Constraints, anti_resonance, recommend
from antiresonance.analysis.design.rules import instability_bands, rule_frequencies
from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.periodic.averaging import averaged_decay_rate
from antiresonance.analysis.transient.runup import RunUp
from antiresonance.bearings.excitation import Excitation
from antiresonance.errors import InputError
from antiresonance.io.model_file import load_model

OMEGA0 = 240.0
SHORT_RUNUP = RunUp(170.0, 300.0, 20.0)  # through the 1st critical (233 rad/s) only


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model.system(), replace(spec.excitation, eps=0.8)


def test_runup_reduction_follows_floquet_damping(jeffcott):
    """Across Ω_ex = 3..8 Ω0 at ε = 0.8 the 1st-critical run-up peak is smallest where the least-damped
    decay rate is largest (same grid point), and the two are rank-anticorrelated."""
    system, excitation = jeffcott
    grid = np.arange(3.0, 8.01, 0.5) * OMEGA0
    decay = floquet_map(DesignProblem(system, excitation), grid, [0.8]).values["decay_rate"][:, 0]
    peaks = np.array([runup_point(system, replace(excitation, omega_ex=w), SHORT_RUNUP)["peak_first_critical"]
                      for w in grid])
    assert np.argmax(decay) == np.argmin(peaks)
    ranks = np.corrcoef(np.argsort(np.argsort(decay)), np.argsort(np.argsort(peaks)))[0, 1]
    assert ranks < -0.9


def test_anti_resonance_against_rule_and_averaging(jeffcott):
    system, excitation = jeffcott
    found = anti_resonance(DesignProblem(system, excitation), np.linspace(4.0, 8.0, 17) * OMEGA0)
    rule = found["rule"]
    assert rule["rule"] == "(ω3 - ω2)/1"  # the least-damped mode 2 with the well-damped 3rd mode
    # Floquet optimum 5.48 Ω0, 2 % below the rule's (λ3 − λ2) = 5.594 Ω0 (the paper uses 5.576 Ω0)
    assert found["omega_ex_rad_s"] == pytest.approx(rule["omega_ex_rad_s"], rel=0.04)
    assert found["decay_rate_per_s"] > 1.9 * found["decay_rate_eps0_per_s"]
    # first-order averaging sees the same resonance but, with σ3 − σ2 ≈ 390 1/s ≫ the coupling, it is an
    # O(ε²) effect like the non-resonant terms it neglects: its optimum 5.37 Ω0 lies within 4 % of the
    # Floquet one and on the same side of the rule (the complex coupling product shifts it); the gain in
    # decay rate is within a factor 4
    assert found["averaging"]["omega_ex_rad_s"] == pytest.approx(found["omega_ex_rad_s"], rel=0.04)
    assert found["averaging"]["omega_ex_rad_s"] < rule["omega_ex_rad_s"]
    assert found["omega_ex_rad_s"] < rule["omega_ex_rad_s"]
    gain, gain_avg = (found["decay_rate_per_s"] - found["decay_rate_eps0_per_s"],
                      found["averaging"]["decay_rate_per_s"] - found["decay_rate_eps0_per_s"])
    assert gain / 4 < gain_avg < gain


def test_stability_chart_finds_principal_resonance():
    """Principal parametric band of the 2-DOF system near 2ω1: Floquet map vs first-order averaging edges."""
    system = two_dof()
    lam = modes(system).eigenvalues
    omega1 = np.min(lam.imag[lam.imag > 0])
    grid = np.linspace(1.98, 2.02, 81) * omega1
    chart = floquet_map(DesignProblem(system, Excitation(eps=0.1, omega_ex=1.0)), grid, [0.02, 0.1])
    bands = instability_bands(chart, system)
    assert [b["eps"] for b in bands] == [0.1]  # ε = 0.02 is below the damping threshold
    band = bands[0]
    assert band["kind"] == "principal" and band["nearest_rule"] == "2ω1/1"
    assert band["omega_ex_from_rad_s"] <= 2 * omega1 <= band["omega_ex_to_rad_s"]
    excitation = Excitation(eps=0.1, omega_ex=1.0)
    averaged = averaged_decay_rate(system, excitation, grid)
    unstable = grid[averaged < 0]
    step = grid[1] - grid[0]
    assert abs(unstable[0] - band["omega_ex_from_rad_s"]) <= step + 1e-12
    assert abs(unstable[-1] - band["omega_ex_to_rad_s"]) <= step + 1e-12


def test_rule_frequencies_of_jeffcott(jeffcott):
    system, _ = jeffcott
    rules = {r["rule"]: r["omega_ex_rad_s"] / OMEGA0 for r in rule_frequencies(system)}
    assert rules["(ω3 - ω1)/1"] == pytest.approx(6.566 - 0.9688, abs=2e-3)
    assert rules["2ω2/1"] == pytest.approx(2 * 0.97235, abs=1e-4)


def test_no_difference_rule_between_the_two_halves_of_a_split_pair(jeffcott):
    """Issue 21 item 4: modes 1 and 2 of the Jeffcott rotor (vertical and horizontal, 0.84 rad/s apart, less
    than their decay rates 20.5 + 2.6 1/s) are one resonance: (ω2 − ω1)/n is no Ω_ex candidate (a pad
    moving at 0.3-0.8 rad/s), while every pair of distinct modes keeps its difference and sum."""
    system, _ = jeffcott
    rules = {r["rule"] for r in rule_frequencies(system)}
    assert not any(rule.startswith("(ω2 - ω1)") for rule in rules)
    assert {"(ω2 + ω1)/1", "(ω3 - ω2)/1", "(ω3 - ω1)/1", "(ω3 + ω2)/1"} <= rules
    assert not [c for c in modes(system).candidates() if c["kind"] == "difference" and c["mode_j"] == 2]


def test_a_band_unstable_without_the_modulation_is_not_named_by_a_rule():
    """Issue 21 item 4: past its eigenvalue onset the whirl line is unstable at every Ω_ex and ε: the bands of
    its Floquet map are that instability, named so, not the nearest combination resonance."""
    line = whirl_line()
    speed = 1.4 * onset(line)
    system = line.system(speed)
    chart = floquet_map(DesignProblem(system, Excitation(eps=0.1, omega_ex=100.0)), np.linspace(200.0, 400.0, 5),
                        [0.05, 0.1])
    bands = instability_bands(chart, system)
    assert bands and all(b["kind"] == "unmodulated" and b["rule_omega_ex_rad_s"] is None for b in bands)
    assert all(b["nearest_rule"].startswith("unstable without the modulation") for b in bands)
    assert all(b["unmodulated_max_real_per_s"] > 0 for b in bands)


def test_recommend_inside_constraints(jeffcott):
    system, excitation = jeffcott
    constraints = Constraints(4.0 * OMEGA0, 8.0 * OMEGA0, 0.8)
    design = recommend(DesignProblem(system, excitation, runup=SHORT_RUNUP), constraints, n_omega_ex=17, n_eps=4)
    assert design["eps"] == pytest.approx(0.8)
    assert 5.2 * OMEGA0 < design["omega_ex_rad_s"] < 5.8 * OMEGA0
    assert design["floquet"]["stable"]
    assert design["peak_reduction"] > 0.4  # run-up verification: 1st-critical peak halved
    with pytest.raises(InputError, match="eps_max"):
        Constraints(100.0, 200.0, 1.2)


def test_at_depth_keeps_the_damping_ratio(jeffcott):
    from antiresonance.analysis.design.maps import at_depth, floquet_line
    from antiresonance.analysis.periodic.floquet import floquet

    template = Excitation(eps=0.4, eps_c=0.2, omega_ex=1300.0, phase_c=0.5)
    point = at_depth(template, 0.8, 1400.0)
    assert (point.eps, point.eps_c, point.omega_ex, point.phase_c) == (0.8, 0.4, 1400.0, 0.5)
    assert at_depth(Excitation(eps=0.5), 0.3).eps_c is None
    system, _ = jeffcott
    line = floquet_line(system, template, 1400.0, [0.4, 0.8])
    assert line["decay_rate"][1] == pytest.approx(floquet(system, point).decay_rate, rel=1e-9)


def test_runup_point_of_a_shaft_line_runs_ttmm():
    """A shaft line's run-up (map point, design verification) is the TTMM run-up with the bearing tables
    followed along the speed, not RK4 on the system frozen at one speed: its numbers are those of
    ``ttmm_run_up``, and differ from the frozen system's (the tables stiffen by 60 % up to 1000 rad/s;
    measured operating-range maximum 0.488 mm against 0.296 mm frozen at 100 rad/s)."""
    from builders import make_rotor

    from antiresonance.analysis.transient.runup import first_critical_peak
    from antiresonance.analysis.transient.ttmm import ttmm_run_up
    from antiresonance.commands.options import resolve_speed

    line = make_rotor()
    runup, excitation = RunUp(100.0, 500.0, 200.0), Excitation(eps=0.3, omega_ex=700.0)
    point = runup_point(line, excitation, runup, output="mid_y")
    result = ttmm_run_up(line, excitation, runup)
    peak = first_critical_peak(result, "mid_y")
    assert point["peak_first_critical"] == peak["amplitude_m"]
    assert point["max_operating"] == np.max(result.curves()["mid_y"])
    frozen = runup_point(line.system(100.0), excitation, runup, output="mid_y")
    assert frozen["max_operating"] < 0.8 * point["max_operating"]
    # --speed critical1 of a shaft line: the first peak of its steady unbalance response (bearings at speed),
    # sampled on 0-1000 rad/s here and on the run-up range by ttmm_run_up
    assert resolve_speed("critical1", line) == pytest.approx(peak["near_speed_rad_s"], rel=5e-3)  # two grids


def test_target_mode_objective(jeffcott):
    """``mode`` makes the map record that mode's decay rate: equal to the default wherever the default's
    least-damped exponent is that mode, never below the least-damped one's, and labelled with it."""
    system, excitation = jeffcott
    grid = np.arange(3.0, 8.01, 1.0) * OMEGA0
    default = floquet_map(DesignProblem(system, excitation), grid, [0.4, 0.8])
    assert np.any(default.values["least_damped_mode"] == 2)
    for mode in (1, 2, 3):
        target = floquet_map(DesignProblem(system, excitation, mode=mode), grid, [0.4, 0.8])
        same = default.values["least_damped_mode"] == mode
        np.testing.assert_array_equal(target.values["decay_rate"][same], default.values["decay_rate"][same])
        assert np.all(target.values["least_damped_mode"] == mode)
        assert np.all(target.values["decay_rate"] >= default.values["decay_rate"])
    with pytest.raises(InputError, match="mode"):
        floquet_map(DesignProblem(system, excitation, mode=9), grid[:1], [0.4])


def test_ranked_points_best_first_without_unstable_neighbours():
    """The Floquet map's ranking: decay rate descending over stable points whose Ω_ex neighbours are stable;
    ``best`` is its first."""
    from antiresonance.analysis.design.maps import FLOQUET_MAP, DesignMap

    decay = np.array([[1.0, 5.0], [4.0, 2.0], [9.0, 3.0], [6.0, 7.0]])
    max_real = -np.ones_like(decay)
    max_real[3, 0] = 0.5  # (3, 0) unstable: it and (2, 0) drop out
    design_map = DesignMap(FLOQUET_MAP, np.arange(4.0), np.array([0.4, 0.8]),
                           {"decay_rate": decay, "max_real": max_real}, 100.0, {})
    assert design_map.ranked() == [(3, 1), (0, 1), (1, 0), (2, 1), (1, 1), (0, 0)]
    assert design_map.best() == (3, 1)


@pytest.mark.parametrize("objective", ["decay", "operating-max"])
def test_recommend_checks_the_whole_range(jeffcott, objective):
    """With the whole-range checks the chosen point passes them (Floquet-stable, harmonic-balance operating
    maximum not above the unmodulated one); ``decay`` stops at the first passing candidate, ``operating-max``
    tries all and takes the smallest operating maximum of those that pass."""
    from antiresonance.analysis.design.recommendation import WholeRange

    system, excitation = jeffcott
    whole = WholeRange(np.linspace(SHORT_RUNUP.speed_start, SHORT_RUNUP.speed_end, 131), "disc_r", candidates=3,
                       objective=objective)
    problem = DesignProblem(system, excitation, speed=233.4, runup=SHORT_RUNUP)  # the 1st critical
    design = recommend(problem, Constraints(4.0 * OMEGA0, 8.0 * OMEGA0, 0.8), n_omega_ex=17, n_eps=4,
                       whole_range=whole)
    tried = design["candidates"]
    assert design["constraints_met"] and design["stable_all_speeds"]
    assert design["operating_max_m"] <= design["operating_max_unmodulated_m"]
    accepted = [row for row in tried if row["accepted"]]
    if objective == "decay":
        assert len(tried) == 1 and tried[0]["decay_rate_per_s"] == max(r["decay_rate_per_s"] for r in tried)
    else:
        assert len(tried) == 3
        best = min(accepted, key=lambda row: row["operating_max_m"])
        assert design["eps"] == best["eps"]
        assert abs(design["omega_ex_rad_s"] - best["omega_ex_rad_s"]) <= 4.0 * OMEGA0 / 16  # refined within a step


def test_a_stop_during_the_verification_ends_both_run_ups(jeffcott):
    """The unmodulated and the design run-up run side by side (the second in a thread): Ctrl-C in one ends the
    other at its next chunk, instead of after its whole run, and no thread is left behind."""
    import threading

    system, excitation = jeffcott
    problem = DesignProblem(system, excitation, runup=SHORT_RUNUP)
    calls, stage = [], []

    def progress(fraction):
        calls.append(fraction)
        main = threading.current_thread() is threading.main_thread()  # where a signal arrives
        if main and stage and stage[-1].startswith("verifying") and fraction > 0.05:
            raise KeyboardInterrupt

    before = threading.active_count()
    with pytest.raises(KeyboardInterrupt):
        recommend(problem, Constraints(4.0 * OMEGA0, 8.0 * OMEGA0, 0.8), n_omega_ex=9, n_eps=2, progress=progress,
                  stage=stage.append)
    assert stage[-1].startswith("verifying by run-up")
    assert threading.active_count() == before
    assert calls[-1] < 0.5  # neither run-up ran on to its end
