"""A small map killed at random moments (SIGKILL, SIGTERM, Ctrl-C) and resumed until done: no finished point
is lost or recomputed, the store stays readable, Ctrl-C and SIGTERM end within 120 s with exit 130 and one
line that counts the points kept, nothing is left half-written.

``python tests/sweeps/test_kill_resume.py --rounds 20`` repeats the trial and prints the figures.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

ROOT = Path(__file__).resolve().parents[2]
GRID = (60, 5)  # the map's Ω_ex × ε points: several seconds of work, so that every kill lands inside a run
MAP = ["map", str(ROOT / "examples" / "jeffcott.toml"), "--omega-ex", f"1000:1600:{GRID[0]}",
       "--eps", f"0.2:0.8:{GRID[1]}",
       "--workers", "1", "--no-progress", "--json"]
SIGNALS = (signal.SIGKILL, signal.SIGTERM, signal.SIGINT)


def _state(path: Path):
    if not path.exists():
        return np.zeros(GRID, bool), np.full(GRID, np.nan)
    with xr.open_dataset(path, engine="netcdf4") as data:
        return data["done"].values.astype(bool), data["computed_at"].values.copy()


NOTES = ("critical speeds ",)  # what the map says on stderr once it has run, signalled or not


def _quiet_stop(code: int, stdout: str, stderr: str, signum: int, path: Path, done: int) -> bool:
    """Whether a signalled run ended as documented: exit 130 and one line besides the map's notes, naming the
    signal and, once the map ran, the points its store holds (those on disk) and the command to resume; or,
    for a signal that came as the finished run was exiting, its status 0 and summary, the map complete."""
    lines = [line for line in stderr.splitlines() if line.strip() and not line.startswith(NOTES)]
    if code == 0:
        return not lines and done == GRID[0] * GRID[1] and json.loads(stdout)["points"] == done
    word = "interrupted" if signum == signal.SIGINT else "terminated"
    total = GRID[0] * GRID[1]
    kept = f"antiresonance: {word}; {done} of {total} points kept in {path}, rerun the same command to resume"
    return code == 130 and len(lines) == 1 and lines[0] in (kept, f"antiresonance: {word}")  # bare: before the map


def trial(path: Path, rounds: int, seed: int) -> dict:
    """Kill the map ``rounds`` times at random moments, then let it finish; the figures of the trial."""
    rng = random.Random(seed)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    figures = {"kills": 0, "hangs": 0, "lost": 0, "recomputed": 0, "unreadable": 0, "noisy_stops": 0, "runs": 0,
               "parts_left": 0}
    done, stamps = _state(path)
    for k in range(rounds + 1):
        process = subprocess.Popen([sys.executable, "-m", "antiresonance.cli", *MAP, "--out", str(path)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                                   start_new_session=True)
        figures["runs"] += 1
        killed = None
        if k < rounds:
            started = time.monotonic()  # wait for the store (workers up, first points) or a random delay
            while process.poll() is None and not path.exists() and time.monotonic() - started < 60:
                time.sleep(0.05)
            time.sleep(rng.uniform(0.0, 1.5))
            if process.poll() is None:
                killed = rng.choice(SIGNALS)
                (os.killpg if killed != signal.SIGTERM else os.kill)(process.pid if killed == signal.SIGTERM
                                                                     else os.getpgid(process.pid), killed)
                figures["kills"] += 1
        try:
            stdout, stderr = process.communicate(timeout=120)
        except subprocess.TimeoutExpired:  # a run that does not end after its signal
            figures["hangs"] += 1
            os.killpg(os.getpgid(process.pid), signal.SIGKILL)
            stdout, stderr = process.communicate()
            killed = signal.SIGKILL
        try:
            now_done, now_stamps = _state(path)
        except (OSError, ValueError):
            figures["unreadable"] += 1
            continue
        if killed in (signal.SIGTERM, signal.SIGINT) and not _quiet_stop(process.returncode, stdout, stderr, killed,
                                                                          path, int(now_done.sum())):
            figures["noisy_stops"] += 1
            figures.setdefault("noisy_stderr", []).append(f"{process.returncode}: {stderr[-400:]}")
        figures["lost"] += int(np.sum(done & ~now_done))
        figures["recomputed"] += int(np.sum(done & now_done & (now_stamps != stamps)))
        if killed is None:
            assert process.returncode == 0, stderr
            summary = json.loads(stdout)
            assert summary["computed_now"] == int((~done).sum())  # only the missing points were computed
            figures["parts_left"] += len(list(path.parent.glob(".*.part")))
            break
        done, stamps = now_done, now_stamps
    figures["complete"] = bool(_state(path)[0].all())
    return figures


def test_kill_at_random_moments_and_resume(tmp_path):
    figures = trial(tmp_path / "map.nc", rounds=4, seed=12)
    assert figures["complete"], figures
    assert figures["lost"] == figures["recomputed"] == figures["unreadable"] == 0, figures
    with xr.open_dataset(tmp_path / "map.nc") as data:  # the resumed map equals one computed in one go
        resumed = data["decay_rate"].values
    from antiresonance.analysis.design.maps import DesignProblem, floquet_map
    from antiresonance.io.model_file import load_model

    spec = load_model(ROOT / "examples" / "jeffcott.toml")
    omega_ex, eps = np.linspace(1000, 1600, GRID[0]), np.linspace(0.2, 0.8, GRID[1])
    system = spec.model.system()
    from antiresonance.analysis.linear.modes import critical_speeds

    speed = float(critical_speeds(spec.model.system(float(critical_speeds(system)[0])))[0])
    direct = floquet_map(DesignProblem(spec.model.system(speed), spec.excitation), omega_ex, eps)
    assert np.allclose(resumed, direct.values["decay_rate"], rtol=1e-9, atol=1e-12)
    assert figures["parts_left"] == 0, figures
    # every SIGINT / SIGTERM ended within 120 s with exit 130 and its one line, counting the points on disk
    assert figures["kills"] >= 1 and figures["hangs"] == figures["noisy_stops"] == 0, str(figures)


if __name__ == "__main__":  # pragma: no cover - the report's figures
    import argparse
    import tempfile

    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--trials", type=int, default=1)
    options = parser.parse_args()
    for seed in range(options.trials):
        with tempfile.TemporaryDirectory() as tmp:
            print(trial(Path(tmp) / "map.nc", options.rounds, seed))
