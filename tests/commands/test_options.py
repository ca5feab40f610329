"""Options shared by floquet, map and design (commands/options.py), no abbreviations, ``--speed criticalK``
for every bearing kind, and provenance from the result."""

import argparse
import json

import numpy as np
import pytest
import scipy.linalg
import xarray as xr

from antiresonance.cli import main, parser
from antiresonance.io.model_file import load_model

LINE = """
[model]
type = "shaft_line"
[rotor]
start = "left"
gyroscopic = false
[[segment]]
length = 0.5
outer_diameter = 0.1
end = "a"
[[segment]]
length = 0.5
outer_diameter = 0.1
end = "mid"
[[segment]]
length = 0.5
outer_diameter = 0.1
end = "b"
[[segment]]
length = 0.5
outer_diameter = 0.1
end = "right"
[[added_mass]]
station = "mid"
mass = 50.0
[[bearing]]
station = "left"
coefficients = [[0.0, 5e7, 0.0, 0.0, 3e7, 2e4, 0.0, 0.0, 3e4]]
[[bearing]]
station = "right"
coefficients = [[0.0, 5e7, 0.0, 0.0, 3e7, 2e4, 0.0, 0.0, 3e4]]
[[unbalance]]
station = "mid"
magnitude = 1e-3
[excitation]                # a Floquet analysis needs a period (eps = 0: the unmodulated exponents)
omega_ex = 1000.0
[runup]
speed_end = 500.0
acceleration = 100.0
"""


def subcommands() -> dict[str, argparse.ArgumentParser]:
    root = parser()
    action = next(a for a in root._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def test_no_parser_abbreviates(capsys):
    """argparse's abbreviation turned ``--mode`` into ``--modes`` (issue 10): every parser refuses a prefix."""
    assert not parser().allow_abbrev
    assert all(not command.allow_abbrev for command in subcommands().values())
    with pytest.raises(SystemExit) as stop:
        main(["floquet", "examples/jeffcott.toml", "--speed", "critical1", "--mod", "2"])
    assert stop.value.code == 2 and "--mod" in capsys.readouterr().err


def test_point_options_are_one_set():
    """floquet, map and design carry the same --modes, --mode and --basis (one definition) and --speed."""
    def options(command):
        return {a.dest: (tuple(a.option_strings), a.help, a.default) for a in subcommands()[command]._actions
                if a.dest in ("modes", "mode", "basis")}

    assert options("floquet") == options("map") == options("design")
    assert set(options("floquet")) == {"modes", "mode", "basis"}
    speeds = {c: next(a for a in subcommands()[c]._actions if a.dest == "speed") for c in ("floquet", "map", "design")}
    assert speeds["floquet"].required and speeds["design"].required and speeds["map"].default == "critical1"


def test_floquet_target_mode(capsys):
    """``floquet --mode K`` reports that mode's decay rate: −max Re ρ over its own exponents."""
    code = main(["floquet", "examples/jeffcott.toml", "--speed", "critical1", "--mode", "3", "--set",
                 "excitation.eps=0.8", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and data["target_mode"]["mode"] == 3
    own = [row["real"] for row in data["exponents"] if row["mode"] == 3]
    assert data["target_mode"]["decay_rate_per_s"] == pytest.approx(-max(own), rel=1e-12)
    assert data["target_mode"]["decay_rate_per_s"] > data["decay_rate_per_s"]  # mode 3 is not the least damped


def test_critical_speed_of_constant_bearings(capsys, tmp_path):
    """``--speed critical1`` on a shaft line whose bearings are one-row speed tables (it failed: "the model has
    0 critical speeds").  Non-gyroscopic, uncoupled bearings: the 1st critical is the vertical mode, the 2nd
    undamped natural frequency √eig(K + K_b, M), within the bearing-damping shift (< 0.5 %).  The horizontal mode
    2.4 % below it (softer, more damped bearings) peaks at 32 % of its orbit on its flank: a minor critical
    speed, not the one a design is for (issue 21 item 8).  The NetCDF provenance is the result's (the system at
    that speed), not the nominal one's."""
    model = tmp_path / "line.toml"
    model.write_text(LINE)
    out = tmp_path / "f.nc"
    code = main(["floquet", str(model), "--speed", "critical1", "--json", "--out", str(out)])
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    assert code == 0 and "critical speeds (steady unbalance response peaks" in captured.err
    system = load_model(model).model.system(0.0)
    reference = np.sqrt(scipy.linalg.eigh(system.stiffness + system.bearing_stiffness, system.mass,
                                          eigvals_only=True)[1])
    assert data["speed_rad_s"] == pytest.approx(reference, rel=5e-3)
    with xr.open_dataset(out) as stored:
        assert stored.attrs["param_speed_rad_s"] == pytest.approx(data["speed_rad_s"], rel=1e-12)
    assert main(["floquet", str(model), "--speed", "critical9"]) == 2
    assert "critical speeds" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["floquet", "map", "design"])
def test_point_options_help_renders(capsys, command):
    """argparse expands ``%`` in help texts: the --modes help's '< 1 %' must be written '%%' (it raised)."""
    with pytest.raises(SystemExit) as stop:
        main([command, "--help"])
    out = capsys.readouterr().out
    assert stop.value.code == 0 and "ritz|modal|full" in out and "changes by < 1 %" in out
