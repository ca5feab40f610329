"""Maps and designs over ε of a model whose bearings carry their own excitation (issue 11): ε scales every
bearing's law alike (they raised a TypeError in ``dataclasses.replace``), and a model of still bearings only
has no law to scale (exit 2, one line)."""

from __future__ import annotations

import json

from test_shaft_line_cli import MODEL, cli  # the two-bearing line of the shaft-line CLI contract


def model(tmp_path, left=0.3, right=0.1):
    """That line with its bearings moving at depths ``left``, ``right`` by their own [bearing.excitation]."""
    text = MODEL.replace('[[bearing]]\nstation = "right"', f'[bearing.excitation]\neps = {left}\n[[bearing]]\n'
                                                           'station = "right"')
    text = text.replace("[[unbalance]]", f"[bearing.excitation]\neps = {right}\n[[unbalance]]")
    path = tmp_path / "per_bearing.toml"
    path.write_text(text + "[excitation]\nomega_ex = 300.0\n")
    assert text.count("[bearing.excitation]") == 2
    return str(path)


def test_a_floquet_map_over_eps_of_per_bearing_laws(tmp_path):
    process = cli("map", model(tmp_path), "--omega-ex", "200:400:2", "--eps", "0:0.3:2", "--speed", "200",
                  "--modes", "4", "--out", str(tmp_path / "map.nc"), "--workers", "1", "--no-progress", "--json")
    assert process.returncode == 0, process.stderr
    summary = json.loads(process.stdout)
    assert summary["points"] == 4 and summary["best"] is not None


def test_a_design_over_eps_of_per_bearing_laws(tmp_path):
    process = cli("design", model(tmp_path), "--speed", "critical1", "--omega-ex-range", "100:400",
                  "--eps-max", "0.3", "--grid", "3x1", "--modes", "4", "--no-progress", "--json",
                  "--allow-operating-increase")  # every point of this small line raises the operating maximum
    assert process.returncode == 0, process.stderr
    design = json.loads(process.stdout)
    assert design["eps"] == 0.3 and 100.0 <= design["omega_ex_rad_s"] <= 400.0 and design["constraints_met"]


def test_per_bearing_laws_all_still_have_no_depth_to_scale(tmp_path):
    process = cli("map", model(tmp_path, 0.0, 0.0), "--omega-ex", "200:400:2", "--eps", "0:0.3:2", "--speed",
                  "200", "--modes", "4", "--out", str(tmp_path / "map.nc"), "--workers", "1", "--no-progress")
    assert process.returncode == 2, process.stderr
    lines = process.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("antiresonance: error: excitation.eps = 0.0") and "ε > 0" in lines[0]
