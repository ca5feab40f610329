"""``map --scheduler`` on a real Dask cluster: a scheduler and two workers started by the ``dask`` command as
separate processes, one worker killed (SIGKILL) mid-map, once a quarter of the points are on disk; the map
completes on the other and its values equal a local run's (issue 22, item 5).

The workers run without a nanny (``--no-nanny``), so the process killed is the worker itself and nothing
restarts it: the scheduler sees the worker gone and runs its unfinished tasks on the survivor, and only those
(the tasks it had finished are on disk: the sweep no longer holds them, so they are not computed again).  What
the run did (when the worker was killed, how many tasks ran twice, the largest difference from the local run)
is printed; ``pytest -s`` shows it.  Every process started here is ended, whatever happens.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

ROOT = Path(__file__).resolve().parents[2]
GRID = (200, 5)  # one Floquet task per Ω_ex line of 5 ε points, ~20 ms each: seconds, so the kill lands mid-map
MAP = ["map", str(ROOT / "examples" / "jeffcott.toml"), "--omega-ex", f"1000:1600:{GRID[0]}",
       "--eps", f"0.2:0.8:{GRID[1]}", "--no-progress", "--json"]
FIELDS = ("decay_rate", "effective_damping", "max_real", "least_damped_mode")
KILL_AT = 0.25  # of the points on disk when a worker is killed: it has finished tasks, and holds more
RERUN_SLACK = 4  # tasks run again besides those the killed worker held: results it had but not yet sent
START = 120.0  # s for the scheduler to write its file, the workers to register, the map to store its first points
FINISH = 300.0  # s for a map to finish (a few seconds on a quiet machine)
# the scheduler's transition log long enough for every task's transitions (default 1000 entries: ~100 tasks)
LOG_LENGTH = {"DASK_DISTRIBUTED__ADMIN__LOW_LEVEL_LOG_LENGTH": "100000"}
ONE_THREAD = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


def _dask() -> str | None:
    """The ``dask`` command of this interpreter's environment, else the one on PATH."""
    beside = Path(sys.executable).with_name("dask")
    return str(beside) if beside.is_file() else shutil.which("dask")


DASK = _dask()


def _start(command: list[str], log: Path, env: dict) -> subprocess.Popen:
    """``command`` in its own session (ended with its children by one ``killpg``), its output in ``log``."""
    with log.open("w") as stream:
        return subprocess.Popen(command, stdout=stream, stderr=subprocess.STDOUT, env=env, cwd=ROOT,
                                start_new_session=True)


def _end(process: subprocess.Popen) -> None:
    if process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:  # pragma: no cover - a SIGKILLed process that is not reaped: say so
        pass


def _wait(condition, timeout: float, what: str, processes=()) -> None:
    """Poll ``condition`` until it holds; fail naming ``what`` after ``timeout`` s or when one of ``processes``
    has ended."""
    started = time.monotonic()
    while not condition():
        for process in processes:
            assert process.poll() is None, f"{' '.join(process.args[:3])} ended (status {process.returncode}) " \
                                           f"before {what}"
        assert time.monotonic() - started < timeout, f"no {what} within {timeout:g} s"
        time.sleep(0.05)


def _reruns():
    """A function to run on the scheduler: how many tasks went to a worker more than once (the scheduler's
    transition log, kept whole by :data:`LOG_LENGTH`).  Made here so that it is pickled by value: the
    scheduler cannot import this test module."""

    def reruns(dask_scheduler) -> dict:
        import collections

        starts = collections.Counter(entry[0] for entry in dask_scheduler.transition_log
                                     if entry[2] == "processing")
        return {"tasks": len(starts), "rerun": sum(count > 1 for count in starts.values())}

    return reruns


def _values(path: Path) -> dict[str, np.ndarray]:
    with xr.open_dataset(path, engine="netcdf4") as data:
        return {name: data[name].values.copy() for name in (*FIELDS, "done")}


def _map(tmp_path: Path, name: str, options: list[str], env: dict) -> subprocess.Popen:
    return _start([sys.executable, "-m", "antiresonance.cli", *MAP, *options, "--out", str(tmp_path / f"{name}.nc")],
                  tmp_path / f"{name}.log", env)


@pytest.mark.slow
@pytest.mark.skipif(DASK is None, reason="no `dask` command (the dask[distributed] extra: pip install -e '.[sweeps]')")
def test_a_map_on_a_dask_cluster_survives_a_killed_worker(tmp_path):
    from distributed import Client

    env = {**os.environ, **ONE_THREAD, **LOG_LENGTH, "PYTHONPATH": str(ROOT / "src")}
    local = _map(tmp_path, "local", ["--workers", "1"], env)
    try:
        assert local.wait(timeout=FINISH) == 0, (tmp_path / "local.log").read_text()
    finally:
        _end(local)

    started: list[subprocess.Popen] = []
    client = None
    try:
        file = tmp_path / "scheduler.json"
        started.append(_start([DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(file)], tmp_path / "scheduler.log", env))
        _wait(lambda: file.is_file() and file.stat().st_size > 0, START, "scheduler file", started)
        address = json.loads(file.read_text())["address"]
        workers = {}
        for name in ("worker-a", "worker-b"):  # killed with SIGKILL; --death-timeout: gone if the scheduler is
            workers[name] = _start([DASK, "worker", "--scheduler-file", str(file), "--name", name, "--nthreads", "1",
                                    "--no-nanny", "--no-dashboard", "--host", "127.0.0.1", "--death-timeout", "60",
                                    "--local-directory", str(tmp_path / name)], tmp_path / f"{name}.log", env)
            started.append(workers[name])
        client = Client(address, timeout="30s", set_as_default=False)
        client.wait_for_workers(2, timeout=START)

        out = tmp_path / "cluster.nc"
        begun = time.monotonic()
        mapped = _map(tmp_path, "cluster", ["--scheduler", address], env)
        started.append(mapped)
        _wait(lambda: out.is_file() and _values(out)["done"].mean() >= KILL_AT, START,
              f"{KILL_AT:.0%} of the points stored", [mapped])
        info = client.scheduler_info()["workers"]
        held = {info[worker]["name"]: len(keys) for worker, keys in client.processing().items() if worker in info}
        victim = max(held, key=held.get) if held else next(iter(workers))  # one running a task, if it can be told
        os.killpg(workers[victim].pid, signal.SIGKILL)
        killed_at = time.monotonic() - begun
        stored = int(_values(out)["done"].sum())

        assert mapped.wait(timeout=FINISH) == 0, (tmp_path / "cluster.log").read_text()
        wall = time.monotonic() - begun
        log = (tmp_path / "cluster.log").read_text()
        assert "Traceback" not in log and "KilledWorker" not in log, log
        summary = json.loads(log[log.index("{"): log.rindex("}") + 1])
        assert summary["points"] == GRID[0] * GRID[1], summary
        assert workers[victim].wait(timeout=30) == -signal.SIGKILL
        _wait(lambda: len(client.scheduler_info()["workers"]) == 1, 60, "killed worker removed")
        reruns = client.run_on_scheduler(_reruns())

        ours, theirs = _values(out), _values(tmp_path / "local.nc")
        assert ours["done"].all()
        differences = {}
        for name in FIELDS:
            np.testing.assert_allclose(ours[name], theirs[name], rtol=1e-12, atol=0, err_msg=name)
            differences[name] = float(np.nanmax(np.abs(ours[name] - theirs[name])))
        print(f"\ncluster map {GRID[0]}×{GRID[1]} points: {wall:.1f} s; {victim} (holding {held.get(victim, 0)} "
              f"task(s)) "
              f"SIGKILLed {killed_at:.1f} s after the map started, {stored} points on disk then, the map done "
              f"{wall - killed_at:.1f} s later; tasks run twice: {reruns['rerun']} of {reruns['tasks']} "
              f"({GRID[1]} points each); largest difference from the local run: {differences}")
        # only what the killed worker held is run again, not the tasks it had finished (their points on disk):
        # those were about half of the KILL_AT share, 25 or more tasks, while the sweep held their futures
        assert reruns["rerun"] <= held.get(victim, 0) + RERUN_SLACK, (reruns, held)
    finally:
        if client is not None:
            client.close(timeout=10)
        for process in reversed(started):
            _end(process)
