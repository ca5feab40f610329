"""Floquet and sweep benchmarks on the paper's Jeffcott rotor (prints numbers; nothing is asserted).

1. one Floquet point (ε = 0.8 at the paper's Ω_ex = 5.576 Ω0, continuation in 8 steps), target ≤ 5 ms;
2. a 100 × 20 Floquet map (Ω_ex 0.5..15 Ω0, ε 0.04..0.8) on a 2-worker LocalCluster, target ≤ 30 s;
3. a run-up map (16 points, run-up 0 → 720 rad/s at 5 rad/s²) on 1 and on 2 workers, target speed-up ≥ 1.8.

Run: ``PYTHONPATH=src python benchmarks/floquet.py`` (``--quick`` for a smaller run-up map).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from antiresonance.analysis.design.maps import FLOQUET_MAP, RUNUP_MAP, DesignProblem, floquet_map
from antiresonance.analysis.periodic.floquet import FloquetControl, floquet, monodromy, steps_per_period
from antiresonance.analysis.transient.runup import RunUp
from antiresonance.io.model_file import load_model
from antiresonance.sweeps.cluster import dask_client
from antiresonance.sweeps.maps import run_map

MODEL = Path(__file__).resolve().parents[1] / "examples" / "jeffcott.toml"


def best_of(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="8-point run-up map instead of 16")
    args = parser.parse_args()
    spec = load_model(MODEL)
    system, omega0 = spec.model.system(), spec.model.reference_speed
    problem = DesignProblem(system, spec.excitation)
    point = replace(spec.excitation, eps=0.8)
    floquet(system, point)  # compile / load the kernels
    single = best_of(lambda: floquet(system, point), 200)
    n_steps = steps_per_period(system, point, FloquetControl())
    bare = best_of(lambda: monodromy(system, point, n_steps), 500)
    print(f"1. one Floquet point (8 monodromy matrices, {n_steps} RK4 steps/period, 8 columns): "
          f"{single * 1e3:.2f} ms median (target ≤ 5 ms); one monodromy matrix {bare * 1e6:.0f} µs")

    omega_ex = np.linspace(0.5, 15.0, 100) * omega0
    eps = np.linspace(0.04, 0.8, 20)
    start = time.perf_counter()
    floquet_map(problem, omega_ex, eps)
    serial = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as tmp, dask_client(workers=2) as client:
        client.run(lambda: floquet(system, point))  # warm the workers' kernels
        start = time.perf_counter()
        run_map(FLOQUET_MAP, problem, omega_ex, eps, Path(tmp) / "map.nc", client=client)
        parallel = time.perf_counter() - start
    print(f"2. 100 × 20 Floquet map: {parallel:.2f} s on a 2-worker LocalCluster (target ≤ 30 s), "
          f"{serial:.2f} s in one process")

    count = 8 if args.quick else 16
    grid = np.linspace(5.0, 6.0, count // 2) * omega0
    runup = RunUp(0.0, 720.0, 5.0)
    timings = {1: [], 2: []}
    for _ in range(3):  # alternating, so that a slow spell of the (shared) machine hits both counts
        for workers in (1, 2):
            with tempfile.TemporaryDirectory() as tmp, dask_client(workers=workers) as client:
                run_map(RUNUP_MAP, replace(problem, runup=RunUp(200.0, 210.0, 50.0)), grid[:workers], [0.4],
                        Path(tmp) / "warm.nc", client=client)  # load the kernels on every worker
                start = time.perf_counter()
                run_map(RUNUP_MAP, replace(problem, runup=runup), grid, [0.4, 0.8], Path(tmp) / "runup.nc",
                        client=client)
                timings[workers].append(time.perf_counter() - start)
    ratios = sorted(one / two for one, two in zip(timings[1], timings[2]))
    load = os.getloadavg()[0]
    print(f"3. run-up map, {count} run-ups of {runup.duration:.0f} s simulated, 3 alternating rounds: "
          f"{np.median(timings[1]):.2f} s on 1 worker, {np.median(timings[2]):.2f} s on 2 workers (medians); "
          f"speed-up {np.median(ratios):.2f} median, {ratios[0]:.2f}-{ratios[-1]:.2f} over the rounds "
          f"(target ≥ 1.8); load average {load:.1f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
