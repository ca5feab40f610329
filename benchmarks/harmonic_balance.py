"""Harmonic-balance and full-state Floquet benchmarks on examples/turbine.toml (prints numbers; asserts nothing).

1. harmonic balance at 300 speeds (0 → 1597 rad/s, ε = 0.8 at the paper's Ω_ex = 942.2 rad/s, the harmonic
   count chosen by the convergence check), target ≤ 3 s; against, in the same run, the same speeds and H solved
   as one sparse LU of the whole Hill block system per speed (``PeriodicSystem.block_matrix``), and the
   analytic (transfer-matrix) response without the excitation;
2. one full-state Floquet point (Hill's method, 488 states, mode 3 at 310 rad/s, ε = 0.8), target ≤ 10 s.

Run: ``PYTHONPATH=src python benchmarks/harmonic_balance.py`` (``--speeds N`` to change the grid).
"""

from __future__ import annotations

import argparse
import os
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import scipy.sparse.linalg as spla

from antiresonance.analysis.linear.transfer_matrix import unbalance_response
from antiresonance.analysis.periodic.harmonic_balance import HarmonicControl, harmonic_balance
from antiresonance.analysis.periodic.hill import hill_exponent
from antiresonance.analysis.periodic.system import periodic_system
from antiresonance.io.model_file import load_model

MODEL = Path(__file__).resolve().parents[1] / "examples" / "turbine.toml"


def timed(function):
    """(value, wall s, CPU s of this process): on a shared machine the CPU time is the fairer number."""
    start, cpu = time.perf_counter(), time.process_time()
    value = function()
    return value, time.perf_counter() - start, time.process_time() - cpu


def full_block_solve(model, excitation, speeds, harmonics: int) -> None:
    """The reference way: assemble and LU-factor the whole (2H+1)·n block system at each speed."""
    for speed in speeds:
        system = model.system(float(speed))
        periodic = periodic_system(system, excitation, 2 * harmonics)
        rhs = np.zeros((2 * harmonics + 1) * system.n_dof, complex)
        rhs[harmonics * system.n_dof:(harmonics + 1) * system.n_dof] = system.unbalance * speed**2
        spla.splu(periodic.block_matrix(1j * speed, harmonics)).solve(rhs)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--speeds", type=int, default=300)
    args = parser.parse_args()
    spec = load_model(MODEL)
    excitation = replace(spec.excitation, eps=0.8)
    speeds = np.linspace(0.0, spec.runup.speed_end, args.speeds)
    harmonic_balance(spec.model, excitation, speeds[:3])  # imports and caches
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    result, *t_auto = timed(lambda: harmonic_balance(spec.model, excitation, speeds))
    h = result.convergence["harmonics"]
    _, *t_fixed = timed(lambda: harmonic_balance(spec.model, excitation, speeds, HarmonicControl(harmonics=h)))
    _, *t_block = timed(lambda: full_block_solve(spec.model, excitation, speeds[::10], h))  # every 10th speed
    _, *t_analytic = timed(lambda: unbalance_response(spec.model, speeds, criticals=[]))
    history = ", ".join(f"H={row['harmonics']}: {row['max_relative_change']}" for row in result.convergence["history"])
    print(f"harmonic balance, {args.speeds} speeds, H chosen = {h} ({history})   [wall s, CPU s]")
    print(f"  with the convergence check (H = 1..{h}): {t_auto[0]:.2f}, {t_auto[1]:.2f}   (target ≤ 3 s)")
    print(f"  at fixed H = {h}:                         {t_fixed[0]:.2f}, {t_fixed[1]:.2f}")
    per_speed = t_block[1] / speeds[::10].size / (t_fixed[1] / speeds.size)
    print(f"  whole block system, sparse LU, every 10th speed: {t_block[0]:.2f}, {t_block[1]:.2f}"
          f"   per speed {per_speed:.1f}× the condensed solve (CPU)")
    print(f"  analytic response at ε = 0 (transfer matrices + 9 stability checks): {t_analytic[0]:.2f},"
          f" {t_analytic[1]:.2f}")
    system = spec.model.system(310.0)
    point, *t_point = timed(lambda: hill_exponent(system, excitation, 3))
    print(f"full-state Floquet (Hill), 488 states, mode 3 at 310 rad/s, ε = 0.8: σ = {point.decay_rate:.4f} 1/s,"
          f" H = {point.harmonics}: {t_point[0]:.2f}, {t_point[1]:.2f}   (target ≤ 10 s)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
