"""TTMM performance: the full turbine run-up and the cost per step against the number of stations.

    PYTHONPATH=src python benchmarks/turbine_runup.py

Prints (1) the wall time of the examples/turbine.toml run-up (0 → 5 Ω0 at 10 rad/s², 160 s simulated, 60
segments) on one core, (2) the cost per Newmark step for shaft lines of 20, 60 and 120 segments (linear
growth expected: 4×4 work per station), and (3) the ratio against ROSS's Newmark time response per
simulated step, from the number printed by benchmarks/ross_crosscheck.py (ROSS is not imported here).
Numbers only; nothing is asserted.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from antiresonance.analysis.transient.runup import RunUp
from antiresonance.analysis.transient.ttmm import initial_state, transfer_operands, ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.io.model_file import load_model
from antiresonance.models.shaft_line import Segment, ShaftLine, discretise
from antiresonance.solvers.envelope import new_recorder
from antiresonance.solvers.ttmm import ttmm_chunk

ROOT = Path(__file__).resolve().parents[1]
ROSS_SECONDS_PER_STEP = 1.84 / 5000  # benchmarks/ross_crosscheck.py: 5000 Newmark steps, 102 dof (17 nodes)


def main() -> None:
    spec = load_model(ROOT / "examples" / "turbine.toml")
    line = spec.model
    ttmm_run_up(line, spec.excitation, RunUp(0.0, 50.0, 100.0))  # compile (cached)
    start = time.perf_counter()
    result = ttmm_run_up(line, spec.excitation, spec.runup, spec.control)
    elapsed = time.perf_counter() - start
    print(f"full turbine run-up: {spec.runup.duration:.0f} s simulated, {len(line.segments)} segments, "
          f"{result.n_steps} steps of {result.step:.3e} s: {elapsed:.1f} s wall "
          f"({elapsed / result.n_steps * 1e6:.1f} µs per step), {result.message}")

    rows = []
    excitation = Excitation(eps=0.4, omega_ex=942.2)
    runup, h, n_steps = RunUp(300.0, 320.0, 10.0), 2e-4, 5000
    for target in (20, 60, 120):
        base = ShaftLine(*_uniform(target, spec))
        operands = transfer_operands(base, excitation)
        stations = np.array([[s.iy, s.iz] for s in base.outputs()], dtype=np.int64)
        best = math.inf
        for _ in range(3):  # best of three: the machine is shared
            q, v, a = initial_state(operands, runup)
            recorder = new_recorder(stations, 1000, 0, 0, 1, np.inf)
            start = time.perf_counter()
            ttmm_chunk(operands, runup.speed_start, runup.acceleration, excitation.omega_ex, h, 0, n_steps, q, v, a,
                       recorder)
            best = min(best, time.perf_counter() - start)
        per_step = best / n_steps
        rows.append((len(base.segments), base.n_stations, per_step))
        print(f"{len(base.segments):4d} segments ({base.n_stations} stations): {per_step * 1e6:7.2f} µs per step "
              f"({per_step / base.n_stations * 1e9:.0f} ns per station)")
    slope = np.polyfit([r[1] for r in rows], [r[2] for r in rows], 1)
    print(f"linear fit: {slope[0] * 1e9:.0f} ns per station + {slope[1] * 1e6:.1f} µs per step")
    ours_17 = slope[0] * 17 + slope[1]
    print(f"ROSS Newmark time response, 17 nodes (102 dof): {ROSS_SECONDS_PER_STEP * 1e6:.0f} µs per step; "
          f"TTMM at 17 stations: {ours_17 * 1e6:.1f} µs per step: ratio {ROSS_SECONDS_PER_STEP / ours_17:.0f}×")


def _uniform(segments: int, spec):
    """A uniform version of the turbine shaft (same length, mass-equivalent core) with ``segments`` segments,
    its added masses moved to the nearest station, and the same bearings."""
    line = spec.model
    length = float(line.positions[-1])
    pieces, names = discretise([_segment(line, length)], ["coupling", "thrust"], [segments])
    names = list(names)
    positions = np.linspace(0.0, length, segments + 1)
    wanted = {name: float(line.positions[line.index(name)]) for name in line.station_names if name}
    for name, x in wanted.items():
        k = int(np.argmin(np.abs(positions - x)))
        if not names[k]:
            names[k] = name
    keep = set(names)
    added = tuple(a for a in line.added_masses if a.station in keep)
    bearings = tuple(b for b in line.bearings if b.station in keep)
    unbalances = tuple(u for u in line.unbalances if u.station in keep)
    return pieces, tuple(names), added, bearings, unbalances, line.gyroscopic


def _segment(line, length):
    core = line.segments[len(line.segments) // 2]
    return Segment(length, core.outer_diameter, core.inner_diameter, core.youngs_modulus, core.density)


if __name__ == "__main__":
    main()
