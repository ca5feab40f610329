"""Ctrl-C during a map on two Dask workers ends in the one "interrupted" line (issue 21, adversarial run).

A worker still busy with its first task (Numba compiling) when the sweep stopped and closed the cluster found
the scheduler gone at its next heartbeat and logged a ``distributed.comm.core.CommClosedError`` traceback
before the line; the worker processes' own Dask loggers are now silenced below critical
(``antiresonance.sweeps.cluster._quiet_worker_logs``).  SIGINT goes to the whole process group, as a terminal
sends it: once the workers run their first tasks, and once the first points are stored.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MAP = ["map", str(ROOT / "examples" / "jeffcott.toml"), "--omega-ex", "1000:1600:60", "--eps", "0.2:0.8:5",
       "--workers", "2", "--no-progress", "--json"]
NOTES = ("critical speeds ",)  # what the map says on stderr before it runs


def _children(pid: int) -> int:
    """The number of processes whose parent is ``pid`` (the resource tracker and the Dask worker processes)."""
    count = 0
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            count += int(fields[1]) == pid
    return count


def _interrupted(tmp_path: Path, moment: str) -> tuple[int, str]:
    out = tmp_path / f"{moment}.nc"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    process = subprocess.Popen([sys.executable, "-m", "antiresonance.cli", *MAP, "--out", str(out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                               start_new_session=True)
    started = time.monotonic()
    try:
        if moment == "stored":
            while process.poll() is None and not out.exists() and time.monotonic() - started < 90:
                time.sleep(0.05)
        else:  # the two workers (and the resource tracker) are up: their first tasks are compiling
            while process.poll() is None and _children(process.pid) < 3 and time.monotonic() - started < 90:
                time.sleep(0.05)
            time.sleep(float(moment))
        assert process.poll() is None, process.communicate()[1]
        os.killpg(os.getpgid(process.pid), signal.SIGINT)
        _, stderr = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            os.killpg(os.getpgid(process.pid), signal.SIGKILL)
            process.communicate()
    return process.returncode, stderr


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc").is_dir(), reason="counts the worker processes in /proc")
@pytest.mark.parametrize("moment", ["0.5", "1.0", "stored"])
def test_ctrl_c_during_a_dask_map_is_one_line(tmp_path, moment):
    code, stderr = _interrupted(tmp_path, moment)
    assert "Traceback" not in stderr and "CommClosedError" not in stderr, stderr
    lines = [line for line in stderr.splitlines() if line.strip() and not line.startswith(NOTES)]
    assert code == 130 and len(lines) == 1 and lines[0].startswith("antiresonance: interrupted"), (code, stderr)
    if moment == "stored":
        assert "rerun the same command to resume" in lines[0]
