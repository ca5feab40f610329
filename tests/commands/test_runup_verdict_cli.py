"""``antiresonance runup`` verdicts at the command line: a too-large step and an amplitude limit exit 1 with one
message line (valid JSON with --json); a bad amplitude limit exits 2 naming the key."""

from __future__ import annotations

import json
import re
import subprocess
import sys

from conftest import EXAMPLE


def runup(*settings, json_output=True):
    args = [sys.executable, "-m", "antiresonance.cli", "runup", str(EXAMPLE), "--no-progress",
            "--set", "runup.speed_end=300"]
    for setting in settings:
        args += ["--set", setting]
    if json_output:
        args.append("--json")
    return subprocess.run(args, capture_output=True, text=True)


def test_too_large_step_is_reported_as_numerical():
    # The paper rotor's stable RK4 step is 2.785/max|λ| ≈ 2.2e-4 s (its overdamped journal root): 3e-4 s blows up.
    process = runup("solver.step=3e-4")
    assert process.returncode == 1, process.stderr
    data = json.loads(process.stdout)
    assert data["verdict"] == "numerical" and data["stable"] is False
    assert "not of the system" in data["message"] and re.search(r"stable step 2\.1\d\de-04 s", data["message"])
    text = runup("solver.step=3e-4", json_output=False)
    assert text.returncode == 1
    assert sum(line.startswith("numerical instability") for line in text.stdout.splitlines()) == 1


def test_amplitude_limit_exits_1_and_bad_limit_exits_2():
    process = runup("runup.amplitude_limit=5e-5")  # the disc orbit peaks at about 1e-4 m
    assert process.returncode == 1, process.stderr
    data = json.loads(process.stdout)
    assert data["verdict"] == "amplitude limit" and data["runup"]["amplitude_limit_m"] == 5e-5
    bad = runup("runup.amplitude_limit=-1.0")
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1 and "amplitude_limit = -1.0" in bad.stderr


def test_modulated_runs_agree_with_the_floquet_check():
    # Ω_ex = 460 rad/s, ε = 0.8: the paper rotor's principal parametric resonance (unstable at every speed,
    # tests/analysis/test_parametric_verdicts.py).  A run long enough for the motion to grow stops on it ...
    grows = runup("excitation.eps=0.8", "excitation.omega_ex=460")
    assert grows.returncode == 1, grows.stderr
    data = json.loads(grows.stdout)
    assert data["verdict"] == "unstable" and "parametric instability" in data["message"]
    # ... and one too short for it to grow (0.2 s) is not called stable either: the Floquet check over its range
    short = runup("excitation.eps=0.8", "excitation.omega_ex=460", "runup.speed_end=1.0")
    assert short.returncode == 1, short.stderr
    data = json.loads(short.stdout)
    assert data["verdict"] == "unstable" and data["parametric"]["stable"] is False
    assert data["message"].startswith("unstable: the orbit stayed within its limits over the run, but")
    # the paper's Ω_ex: stable, and the check says so
    fine = runup("excitation.eps=0.8")
    assert fine.returncode == 0, fine.stderr
    data = json.loads(fine.stdout)
    assert data["verdict"] == "stable" and data["parametric"]["stable"] is True
