"""The floquet, design and map subcommands: JSON contract, exit codes, bad input."""

import json

import numpy as np
import pytest

from antiresonance.cli import main


def test_floquet_json_contract(capsys):
    code = main(["floquet", "examples/jeffcott.toml", "--speed", "critical1", "--set", "excitation.eps=0.8",
                 "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and data["stable"] is True
    assert len(data["exponents"]) == 8
    for row in data["exponents"]:
        assert {"real", "imag", "mode", "damping_ratio"} <= set(row)
    least = [r for r in data["exponents"] if r["mode"] == data["least_damped_mode"]]
    assert max(r["real"] for r in least) == pytest.approx(-data["decay_rate_per_s"])
    assert data["speed_rad_s"] == pytest.approx(232.94, abs=0.05)  # mean of the two close 1st modes


def test_floquet_unstable_exit_code(capsys, tmp_path):
    # principal parametric resonance of the lightly damped 1st mode: Ω_ex = 2 ω2 (ζ = 0.011)
    code = main(["floquet", "examples/jeffcott.toml", "--speed", "100", "--set", "excitation.eps=0.8",
                 "--set", "excitation.omega_ex=460", "--out", str(tmp_path / "f.nc")])
    out = capsys.readouterr().out
    assert code == 1 and "stable: False" in out
    assert (tmp_path / "f.nc").exists()


@pytest.mark.parametrize("speed", ["critical0", "critical9", "fast", "-5"])
def test_floquet_bad_speed(capsys, speed):
    assert main(["floquet", "examples/jeffcott.toml", "--speed", speed]) == 2
    assert "--speed" in capsys.readouterr().err


SHORT = ["--set", "runup.speed_start=170.0", "--set", "runup.speed_end=300.0", "--set", "runup.acceleration=20.0"]


def test_design_command(capsys, tmp_path):
    figure = tmp_path / "design.png"
    code = main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--grid", "13x2", "--json", "--figure", str(figure), *SHORT])
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and figure.stat().st_size > 10_000
    assert data["eps"] == pytest.approx(0.8) and 1250 < data["omega_ex_rad_s"] < 1400
    assert data["peak_reduction"] > 0.4 and data["floquet"]["stable"]
    assert data["anti_resonance"]["rule"]["rule"] == "(ω3 - ω2)/1"


def test_design_defaults_to_the_largest_peak_and_says_its_verdict_with_json(capsys):
    """Issue 21 item 8: without --output the design scores the orbit of the station whose steady response peaks
    highest near the design speed (the Jeffcott disc, not the first station in axial order), and ``--json``
    keeps the human summary on stderr."""
    code = main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--grid", "7x1", "--json", "--no-progress", *SHORT])
    captured = capsys.readouterr()
    assert code in (0, 1) and json.loads(captured.out)["omega_ex_rad_s"] > 0
    assert "output: disc_r, the largest steady response peak" in captured.err
    assert "design at speed" in captured.err and "run-up: 1st-critical peak" in captured.err


def test_design_stability_map(capsys, tmp_path):
    """--stability-map: the Floquet stability over (speed, Ω_ex) at the chosen ε as a figure and NetCDF; the
    Jeffcott rotor's matrices do not depend on speed, so every speed column is the same, and the row nearest
    the recommended Ω_ex is stable."""
    import xarray as xr

    figure = tmp_path / "stability.png"
    code = main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--grid", "13x2", "--json", "--no-progress", "--stability-map", str(figure),
                 "--stability-map-grid", "9x3", *SHORT])
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and figure.stat().st_size > 10_000
    chart = xr.open_dataset(figure.with_suffix(".nc"))
    assert chart["max_real"].shape == (9, 3) and chart.attrs["eps"] == pytest.approx(data["eps"])
    values = chart["max_real"].values
    assert np.allclose(values, values[:, :1])
    nearest = int(np.argmin(np.abs(chart["omega_ex"].values - data["omega_ex_rad_s"])))
    assert values[nearest, 0] < 0
    assert main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--stability-map", str(figure), "--stability-map-grid", "9"]) == 2
    assert "--stability-map-grid" in capsys.readouterr().err


def test_design_harmonic_balance_resolves_the_critical(capsys):
    """The paper's full Jeffcott run-up (0 → 2400 rad/s at 5 rad/s²): the harmonic balance of the design checks
    samples the critical's window finely, so the modulated run-up confirms its critical peak to 1 % (measured
    0.2 %; a 6 rad/s grid alone missed 14 % of that ζ = 0.011 peak); the unmodulated run-up is lower by its
    transient attenuation (measured 5.7 %, 0.2 % at 1 rad/s²)."""
    code = main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--grid", "13x2", "--json", "--no-progress", "--operating-max", "720"])
    data = json.loads(capsys.readouterr().out)
    agreement = data["runup_confirms_harmonic_balance"]
    assert code == 0 and data["constraints_met"]
    assert abs(agreement["critical_peak_relative_difference"]) < 0.01
    assert -0.08 < agreement["critical_peak_unmodulated_relative_difference"] < 0


def test_design_bad_constraints(capsys):
    assert main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "900",
                 "--eps-max", "0.8"]) == 2
    with pytest.raises(SystemExit) as exit_:  # refused by the option parser, in one line
        main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "900:1000",
              "--eps-max", "1.5"])
    assert exit_.value.code == 2
    assert "--eps-max" in capsys.readouterr().err


def test_map_command_and_resume(capsys, tmp_path):
    out, figure = tmp_path / "map.nc", tmp_path / "map.png"
    arguments = ["map", "examples/jeffcott.toml", "--omega-ex", "1000:1600:4", "--eps", "0.2:0.8:3",
                 "--workers", "2", "--out", str(out), "--no-progress", "--json"]
    assert main([*arguments, "--figure", str(figure)]) == 0
    first = json.loads(capsys.readouterr().out)
    assert first["computed_now"] == 12 and first["points"] == 12 and figure.exists()
    assert first["best"]["eps"] == pytest.approx(0.8) and first["best"]["omega_ex_rad_s"] == pytest.approx(1400)
    assert main(arguments) == 0
    assert json.loads(capsys.readouterr().out)["computed_now"] == 0


def test_map_needs_out(capsys):
    assert main(["map", "examples/jeffcott.toml", "--omega-ex", "1000:1600:4", "--eps", "0.2:0.8:3"]) == 2
    assert main(["map", "examples/jeffcott.toml", "--omega-ex", "1000:1600:4", "--eps", "0.2:1.2:3",
                 "--out", "x.nc"]) == 2
    assert "--eps" in capsys.readouterr().err


TURBINE_SHORT = ["--set", "runup.speed_start=250.0", "--set", "runup.speed_end=420.0",
                 "--set", "runup.acceleration=40.0", "--output", "midspan_y"]


def test_design_and_runup_map_on_the_turbine(capsys, tmp_path):
    """The turbine (488 states): --speed critical3 is its 1st bending critical (the steady-response peaks
    below it are the rigid-body modes on the soft low-speed bearings), design works on the default Ritz basis
    with its truncation check, --mode critical targets the mode nearest that speed, and both the design's
    verification and a run-up map integrate TTMM."""
    code = main(["design", "examples/turbine.toml", "--speed", "critical3", "--mode", "critical",
                 "--omega-ex-range", "900:1100", "--eps-max", "0.8", "--grid", "5x1", "--json", "--no-progress",
                 "--stability-speeds", "2", *TURBINE_SHORT])
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    assert code in (0, 1) and "Floquet on the lowest 8 modes" in captured.err
    assert data["speed_rad_s"] == pytest.approx(319.4, rel=0.02)  # 314 rad/s on its steady-response grid
    assert data["floquet"]["mode"] == 3  # the mode nearest 320 rad/s (314.7 rad/s at that speed)
    # Ritz basis: 8 undamped modes + 4 static shapes at the bearing dofs = 12 dof, 24 states, checked on 16 modes;
    # the critical mode's decay rate moves by well under 5 % (measured 0.5 % at 942 rad/s, ε = 0.8)
    truncation = data["floquet"]["truncation"]
    assert truncation["states"] == 24 and truncation["check_modes"] == 16 and truncation["mode"] == 3
    assert truncation["relative_change"] < 0.05
    assert data["runup"]["stable"] == 1.0 and data["runup_reference"]["peak_first_critical"] > 0
    code = main(["map", "examples/turbine.toml", "--kind", "runup", "--omega-ex", "900:1100:2", "--eps", "0.4:0.8:2",
                 "--speed", "critical3", "--workers", "2", "--out", str(tmp_path / "t.nc"), "--no-progress", "--json",
                 *TURBINE_SHORT])
    summary = json.loads(capsys.readouterr().out)
    assert code == 0 and summary["computed_now"] == 4
    assert 5 < summary["best"]["peak_first_critical"] * 1e6 < 30  # mid-span |y|, µm (22 µm steady, ε = 0)


# A shaft line of 11 stations (44 dof, 88 states: above FULL_STATE_LIMIT = 64) small enough for its full-state
# monodromy (88² × 3606 steps × 5 periods: 2 s), on cross-coupled bearings, modulated at ε = 0.5.
LINE_88 = """
[model]
type = "shaft_line"
name = "11-station line"
[rotor]
start = "left"
gyroscopic = true
[[segment]]
length = 1.0
outer_diameter = 0.1
divisions = 5
end = "mid"
[[segment]]
length = 1.0
outer_diameter = 0.1
divisions = 5
end = "right"
[[added_mass]]
station = "mid"
mass = 50.0
[[bearing]]
station = "left"
coefficients = [[0.0, 5e7, 1e7, -1e7, 3e7, 2e4, 1e3, 1e3, 3e4]]
[[bearing]]
station = "right"
coefficients = [[0.0, 5e7, 1e7, -1e7, 3e7, 2e4, 1e3, 1e3, 3e4]]
[[unbalance]]
station = "mid"
magnitude = 1e-3
[excitation]
eps = 0.5
omega_ex = 1000.0
[runup]
speed_end = 500.0
acceleration = 100.0
"""


@pytest.fixture(scope="module")
def line_88(tmp_path_factory):
    path = tmp_path_factory.mktemp("line") / "line88.toml"
    path.write_text(LINE_88)
    return path


def test_basis_full_on_a_small_model_is_the_default_full_state(capsys):
    """``--basis full`` (issue 21 item 10) on the Jeffcott rotor (8 states, within FULL_STATE_LIMIT): the same
    full-state monodromy as the default, the same exponents, no Hill cross-check and no basis doubling."""
    arguments = ["floquet", "examples/jeffcott.toml", "--speed", "critical1", "--set", "excitation.eps=0.8", "--json"]
    assert main(arguments) == 0
    default = json.loads(capsys.readouterr().out)
    assert main([*arguments, "--basis", "full"]) == 0
    full = json.loads(capsys.readouterr().out)
    assert full["exponents"] == default["exponents"] and full["basis"] == default["basis"] == {
        "modes_kept": 3, "modes_total": 3, "states": 8}
    assert "hill" not in full and "basis_size" not in full


def test_basis_full_refusals(capsys):
    """``--basis full`` keeps every mode, so not with ``--modes``; ``map`` and ``design`` refuse it (each of their
    grid points would be a full-state monodromy); an unknown basis names the three values."""
    assert main(["floquet", "examples/jeffcott.toml", "--speed", "300", "--basis", "full", "--modes", "2"]) == 2
    assert "--modes = 2: cannot go with --basis full" in capsys.readouterr().err
    assert main(["design", "examples/jeffcott.toml", "--speed", "critical1", "--omega-ex-range", "960:1920",
                 "--eps-max", "0.8", "--basis", "full"]) == 2
    assert "--basis = 'full': is floquet's only: map and design take ritz or modal" in capsys.readouterr().err
    assert main(["map", "examples/jeffcott.toml", "--omega-ex", "1000:1600:4", "--eps", "0.2:0.8:3", "--out",
                 "unused.nc", "--basis", "full"]) == 2
    assert "--basis = 'full'" in capsys.readouterr().err
    assert main(["floquet", "examples/jeffcott.toml", "--speed", "300", "--basis", "eigen"]) == 2
    assert "must be one of ritz, modal, full" in capsys.readouterr().err


def test_automatic_basis_size_on_a_large_model(capsys, line_88):
    """Without ``--modes`` above 64 states the Ritz basis is doubled from 8 modes until the decay rate followed
    (here the least-damped exponent's) changes by < 1 %: the history in JSON ``basis_size`` and on stderr, the
    run on the chosen size, whose truncation check is that doubling's last step."""
    assert main(["floquet", str(line_88), "--speed", "200", "--json"]) == 0
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    size = data["basis_size"]
    assert size["kind"] == "ritz" and size["tolerance"] == 0.01 and size["history"][0]["modes"] == 8
    assert [row["modes"] for row in size["history"]] == [8 * 2 ** k for k in range(len(size["history"]))]
    last = size["history"][-1]["relative_change"]
    assert (size["converged"] and last < 0.01) or (not size["converged"] and size["history"][-1]["modes"] == 32)
    assert data["basis"]["modes_kept"] == size["modes"]
    assert data["truncation"]["relative_change"] == pytest.approx(last, rel=1e-9)
    assert f"basis: {size['modes']} ritz modes (doubling: 8: " in captured.err


def test_basis_full_on_a_large_model_with_its_hill_cross_check(capsys, line_88):
    """``--basis full`` on 88 states: the cost on stderr, the full-state monodromy (every mode: 44), and Hill's
    exponent of the target mode beside it.  Hill's method has no time step and the RK4 monodromy at 3606 steps
    per period an error of order (hλ)⁴: the two decay rates of mode 3 agree to 1e-8 of |ρ| (measured 2e-13).
    The reduced default (8 Ritz modes) is within 1 % of the full state, the automatic size's tolerance
    (measured 2e-4 on mode 3)."""
    assert main(["floquet", str(line_88), "--speed", "200", "--mode", "3", "--basis", "full", "--json"]) == 0
    captured = capsys.readouterr()
    full = json.loads(captured.out)
    assert "88 states, --basis full: the full-state monodromy integrates 88 columns" in captured.err
    assert full["basis"] == {"modes_kept": 44, "modes_total": 44, "states": 88} and "basis_size" not in full
    hill = full["hill"]
    assert hill["monodromy"] is True and hill["modes"] == [3] and hill["exponents"][0]["converged"]
    assert hill["relative_difference"] < 1e-8
    assert hill["exponents"][0]["decay_rate_per_s"] == pytest.approx(full["target_mode"]["decay_rate_per_s"],
                                                                     rel=1e-8)
    assert main(["floquet", str(line_88), "--speed", "200", "--mode", "3", "--json"]) == 0
    reduced = json.loads(capsys.readouterr().out)
    assert reduced["basis"]["states"] < 88
    assert reduced["target_mode"]["decay_rate_per_s"] == pytest.approx(full["target_mode"]["decay_rate_per_s"],
                                                                       rel=0.01)


@pytest.mark.slow  # 10 s: Hill's method for 8 modes and the full-state monodromy
def test_basis_full_by_hill_equals_the_full_state_monodromy(capsys, line_88, monkeypatch):
    """Above the monodromy's work limit ``--basis full`` takes Hill's method alone (forced here by a zero limit):
    the exponents of modes 1-8 (the least-damped candidates), each equal in real part to the full-state
    monodromy's exponent of its mode to 1e-8 of |ρ| (measured ≤ 1e-9; the imaginary parts are equal modulo
    Ω_ex and sign), the verdict over those modes; ``--check-convergence`` has no time step to refine there."""
    from antiresonance.analysis.periodic.floquet import floquet
    from antiresonance.commands import options
    from antiresonance.io.model_file import load_model

    monkeypatch.setattr(options, "MONODROMY_WORK_LIMIT", 0.0)
    assert main(["floquet", str(line_88), "--speed", "200", "--basis", "full", "--check-convergence"]) == 2
    assert "--check-convergence" in capsys.readouterr().err
    assert main(["floquet", str(line_88), "--speed", "200", "--basis", "full", "--json"]) == 0
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    assert "Hill's method instead, no time step: modes 1, 2, 3, 4, 5, 6, 7, 8" in captured.err
    assert data["hill"]["monodromy"] is False and data["hill"]["modes"] == list(range(1, 9))
    assert data["steps_per_period"] == 0 and data["hill"]["monodromy_steps_per_period"] > 0
    assert sorted({row["mode"] for row in data["exponents"]}) == list(range(1, 9))
    spec = load_model(line_88)
    monodromy = floquet(spec.model.system(200.0), spec.excitation, speed=200.0)
    for row in data["hill"]["exponents"]:
        exponent = monodromy.exponents[monodromy.mode_index(row["mode"])]
        assert abs(row["exponent"][0] - exponent.real) <= 1e-8 * abs(exponent)
    assert data["least_damped_mode"] == 2 and data["decay_rate_per_s"] == pytest.approx(
        monodromy.decay_rate_of(2), rel=1e-8)
    assert data["stable"] is True


@pytest.mark.slow
def test_basis_full_on_the_turbine_is_hill(capsys):
    """The turbine (488 states): its full-state monodromy (8 × 40204 RK4 steps on 488 columns, about 7 min) is
    above the work limit, so ``--basis full`` gives Hill's exponents; mode 3 (the critical) is within 1 % of the
    default reduced basis, whose automatic size converges at 8 Ritz modes (8 → 16: 0.06 %; Hill against 8 Ritz
    modes measured 0.05 %, and tests/analysis/test_floquet_hill.py holds 8 Ritz modes within 1 % of Hill at
    310 rad/s)."""
    arguments = ["floquet", "examples/turbine.toml", "--speed", "314", "--mode", "3", "--set", "excitation.eps=0.8",
                 "--json"]
    assert main([*arguments, "--basis", "full"]) == 0
    captured = capsys.readouterr()
    full = json.loads(captured.out)
    assert "488 states, --basis full" in captured.err and "Hill's method instead" in captured.err
    hill = {row["mode"]: row for row in full["hill"]["exponents"]}
    assert full["hill"]["monodromy"] is False and hill[3]["converged"]
    assert full["target_mode"]["decay_rate_per_s"] == pytest.approx(hill[3]["decay_rate_per_s"], rel=1e-12)
    assert main(arguments) == 0
    reduced = json.loads(capsys.readouterr().out)
    size = reduced["basis_size"]
    assert size["converged"] and size["history"][-1]["relative_change"] < 0.01
    assert reduced["target_mode"]["decay_rate_per_s"] == pytest.approx(hill[3]["decay_rate_per_s"], rel=0.01)
