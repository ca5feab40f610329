"""CLI of the workflow commands: JSON contracts, figures written, bad input exits 2 with one line."""

import json

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT

from antiresonance.cli import main


def run_json(capsys, argv):
    assert main(argv + ["--json"]) in (0, 1)
    return json.loads(capsys.readouterr().out)


def test_campbell_json_and_figure(capsys, tmp_path):
    figure = tmp_path / "campbell.png"
    data = run_json(capsys, ["campbell", str(EXAMPLE), "--speeds", "0:24000rpm:9", "--harmonics", "0.5,1",
                             "--modes", "3", "--figure", str(figure)])
    assert len(data["speeds_rad_s"]) == 9 and len(data["modes"]) == 3
    assert all(w in ("forward", "backward", "mixed") for m in data["modes"] for w in m["whirl"])
    assert {r["harmonic"] for r in data["critical_speeds"]} == {0.5, 1.0}
    assert figure.stat().st_size > 10_000


def test_stability_json(capsys, tmp_path):
    data = run_json(capsys, ["stability", str(EXAMPLE), "--speeds", "0:2400:5", "--operating-range", "400:1000",
                             "--figure", str(tmp_path / "s.png")])
    assert data["onset_speed_rad_s"] is None and data["whirl_frequency_ratio"] is None
    assert data["level1"]["verdict"] in ("pass", "marginal")
    # the five speeds asked for, and the operating range checked too (one of the five lies inside it)
    speeds = np.array(data["speeds_rad_s"])
    assert {0.0, 600.0, 1200.0, 1800.0, 2400.0} <= set(speeds.tolist()) and len(data["min_log_dec"]) == speeds.size
    assert np.count_nonzero((speeds >= 400.0) & (speeds <= 1000.0)) >= 9


def test_response_api684_and_verdict(capsys, tmp_path):
    data = run_json(capsys, ["response", str(EXAMPLE), "--speeds", "0:2400:801", "--operating-range",
                             "3000rpm:3600rpm", "--figure", str(tmp_path / "bode.png")])
    keys = {"dof", "speed_rad_s", "amplitude_m", "amplification_factor", "separation_margin_pct",
            "required_separation_margin_pct", "pass"}
    assert data["api684"] and all(keys <= set(row) for row in data["api684"])
    assert data["stable"] == (data["stability"]["level1"]["verdict"] != "unstable")
    assert (tmp_path / "bode.png").exists()


def test_modes_and_floquet_figures(capsys, tmp_path):
    assert main(["modes", str(EXAMPLE), "--figure", str(tmp_path / "m.png")]) == 0
    assert main(["modes", str(ROOT / "examples" / "ross_tutorial.toml"), "--figure", str(tmp_path / "r.png")]) == 0
    assert main(["floquet", str(EXAMPLE), "--speed", "232.9", "--set", "excitation.eps=0.3",
                 "--figure", str(tmp_path / "f.png")]) in (0, 1)
    assert all((tmp_path / name).stat().st_size > 10_000 for name in ("m.png", "r.png", "f.png"))


@pytest.mark.parametrize("argv, key", [
    (["campbell", "--harmonics", "1,x"], "--harmonics"),
    (["campbell", "--modes", "0"], "--modes"),
    (["stability", "--speeds", "0:100"], "--speeds"),
    (["response", "--operating-range", "500"], "--operating-range"),
    (["response", "--set", "operating.speed_min=-1.0", "--set", "operating.speed_max=5.0"], "operating.speed_min"),
    (["report"], "--out"),
])
def test_bad_input_exits_2_naming_the_key(capsys, argv, key):
    assert main([argv[0], str(EXAMPLE), *argv[1:]]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0]


def test_modes_count_limits_the_eigenvalues_listed(capsys):
    """Issue 21 item 8: ``modes --count N`` lists the lowest N (the turbine has 488)."""
    data = run_json(capsys, ["modes", str(ROOT / "examples" / "turbine.toml"), "--count", "6"])
    assert len(data["eigenvalues"]) == 6 and data["eigenvalues_total"] == 488
    frequencies = [row["frequency_rad_s"] for row in data["eigenvalues"]]
    assert frequencies == sorted(frequencies)


def test_modes_of_a_large_model_are_its_lowest_by_shift_invert(capsys):
    """Issue 22: ``modes`` on a model above 160 states lists its lowest 12 oscillatory modes (and conjugates) by
    shift-invert, as ROSS lists 12, instead of every eigenvalue of a dense solution; the same eigenvalues as the
    dense one to 1e-6 of their modulus (turbine: 488 states; measured 1e-8 to 1e-10, the dense solution's own
    rounding and ARPACK's random start vary in the 8th digit from run to run); ``--count all`` lists every
    eigenvalue."""
    turbine = str(ROOT / "examples" / "turbine.toml")
    default = run_json(capsys, ["modes", turbine])
    assert len(default["eigenvalues"]) == 24 and default["eigenvalues_method"] == "shift-invert"
    every = run_json(capsys, ["modes", turbine, "--count", "all"])
    assert len(every["eigenvalues"]) == 488 and every["eigenvalues_method"] == "dense"
    upper = sorted((complex(row["real"], row["imag"]) for row in every["eigenvalues"]
                    if row["imag"] > 1e-9 * abs(complex(row["real"], row["imag"]))), key=lambda lam: lam.imag)[:12]
    found = sorted((complex(row["real"], row["imag"]) for row in default["eigenvalues"] if row["imag"] > 0),
                   key=lambda lam: lam.imag)
    assert np.max(np.abs(np.array(found) - np.array(upper)) / np.abs(np.array(upper))) < 1e-6
    assert main(["modes", turbine, "--count", "some"]) == 2
    assert "--count" in capsys.readouterr().err
    from antiresonance.analysis.linear.eigen import DENSE_MAX_STATES
    from antiresonance.commands.modes import LARGE_MODEL

    assert LARGE_MODEL == DENSE_MAX_STATES  # the command's threshold is the eigensolver's
