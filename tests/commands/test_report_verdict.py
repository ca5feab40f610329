"""The report's verdict block (issue 21 item 7): each check's rule on hand-made results, and a saved design
assessed by ``report --design``."""

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import EXAMPLE

from antiresonance.cli import main
from antiresonance.commands import report_verdict as verdicts
from antiresonance.models.system import Station


def test_a_critical_inside_the_operating_range_fails():
    diagram = SimpleNamespace(critical_speeds=[{"speed_rad_s": 250.0}, {"speed_rad_s": 480.0}])
    row = verdicts.separation_row(diagram, (400.0, 600.0), ("rad/s", 1.0), "Campbell")
    assert row["verdict"] == "fail" and "480" in row["detail"] and row["section"] == "Campbell"
    row = verdicts.separation_row(diagram, (300.0, 450.0), ("rad/s", 1.0), "Campbell")
    assert row["verdict"] == "pass" and "nearest 480 rad/s, 6.7 % away" in row["detail"]
    assert verdicts.separation_row(diagram, None, ("rad/s", 1.0), "Campbell")["verdict"] == "not assessed"


def test_one_failing_api_row_fails_the_check_and_is_named():
    rows = [{"dof": "disc_r", "speed_rad_s": 230.0, "amplification_factor": 45.0, "separation_margin_pct": 20.0,
             "required_separation_margin_pct": 16.0, "pass": True},
            {"dof": "disc_z", "speed_rad_s": 380.0, "amplification_factor": None, "separation_margin_pct": 5.0,
             "required_separation_margin_pct": 16.0, "pass": False}]
    row = verdicts.api_row(rows, (400.0, 600.0), "API")
    assert row["verdict"] == "fail"
    assert row["detail"].startswith("1 of 2 rows fail; worst disc_z at 380.0 rad/s: AF not determined")
    assert verdicts.api_row(rows[:1], (400.0, 600.0), "API")["verdict"] == "pass"


def test_clearance_rule_is_three_quarters_of_the_radial_clearance():
    stations = (Station("disc", 0, 1), Station("journal", 2, 3, 100e-6))
    amplitude = np.zeros((3, 2, 3))
    response = SimpleNamespace(station_names=("disc", "journal"), speeds=np.array([100.0, 200.0, 300.0]),
                               amplitude=amplitude)
    amplitude[1, 1, 2] = 74e-6
    assert verdicts.clearance_row(stations, response, None, "R")["verdict"] == "pass"
    amplitude[2, 1, 2] = 76e-6
    row = verdicts.clearance_row(stations, response, None, "R")
    assert row["verdict"] == "fail" and "76.0 % of the radial clearance at journal (300.0 rad/s" in row["detail"]
    stopped = SimpleNamespace(verdict="amplitude limit", message="stopped at the clearance")
    amplitude[:] = 0.0
    assert verdicts.clearance_row(stations, response, stopped, "R")["verdict"] == "fail"
    growing = SimpleNamespace(verdict="unstable", message="grew")  # the stability check's, not the clearance's
    assert verdicts.clearance_row(stations, response, growing, "R")["verdict"] == "pass"
    assert verdicts.clearance_row(stations[:1], response, None, "R")["verdict"] == "not assessed"
    assert math.isinf(stations[0].clearance)


def test_marginal_is_not_a_pass():
    rows = [{"verdict": "pass"}, {"verdict": "not assessed"}]
    assert verdicts.overall(rows) == "pass"
    assert verdicts.overall(rows + [{"verdict": "marginal"}]) == "marginal"
    assert verdicts.overall(rows + [{"verdict": "marginal"}, {"verdict": "fail"}]) == "fail"


def test_report_assesses_a_saved_design(tmp_path, capsys):
    saved = tmp_path / "design.json"
    saved.write_text(json.dumps({"omega_ex_rad_s": 1400.0, "eps": 0.5, "eps_c": 0.4}))
    out = tmp_path / "report"
    main(["report", str(EXAMPLE), "--out", str(out), "--no-runup", "--no-progress", "--design", str(saved)])
    design = json.loads((out / "report.json").read_text())["design"]
    assert (design["omega_ex_rad_s"], design["eps"], design["eps_c"]) == (1400.0, 0.5, 0.4)
    assert str(saved) in design["origin"] and design["runups"] is None
    assert design["floquet"]["excitation"]["omega_ex_rad_s"] == pytest.approx(1400.0)
    for text in ("{}", "[1]", '{"omega_ex_rad_s": 1400, "eps": 1.5}', "not json"):
        saved.write_text(text)
        capsys.readouterr()
        assert main(["report", str(EXAMPLE), "--out", str(out), "--no-runup", "--no-progress", "--design",
                     str(saved)]) == 2
        assert capsys.readouterr().err.startswith("antiresonance: error: --design")
