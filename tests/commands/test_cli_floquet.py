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
