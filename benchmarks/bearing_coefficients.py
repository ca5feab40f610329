"""Benchmark of the Reynolds bearing model (issue 3, point 9).

Prints: one equilibrium + 8 coefficients on the default grid (90 × 10, about 1.5 % from the mesh limit, see
tests/test_bearing_validation.py::test_mesh_convergence_richardson) from a cold film (targets ≤ 50 ms), a
50-speed table of the Table 2 bearing #1 over 0 < Ω/Ω0 < 5 (target ≤ 3 s), and, when ROSS
(ross-rotordynamics 2.3.0) is importable (``--ross``), its time for the same plain bearing and grid and the ratio.

Run: ``PYTHONPATH=src python benchmarks/bearing_coefficients.py`` (add ``--ross`` in an environment with ROSS to time it again; otherwise the recorded ROSS time is used).
"""

from __future__ import annotations

import sys
import time

import numpy as np

from antiresonance.bearings import geometry
from antiresonance.bearings.equilibrium import bearing_coefficients, coefficient_table
from antiresonance.bearings.reynolds import FilmModel, Grid

ROSS_SECONDS = 19.0  # benchmarks/ross_reference.py, ROSS 2.3.0, this machine, 2026-12-13


def best_of(function, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def main() -> None:
    grid = Grid(90, 10)
    table2 = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, arcs=2, arc_deg=150.0, name="Table 2 bearing #1")
    load = np.array([-26e3, 0.0])
    bearing_coefficients(FilmModel(table2, grid), 700.0, load)  # compile / load the cache
    single, result = best_of(lambda: bearing_coefficients(FilmModel(table2, grid), 700.0, load))
    print(f"equilibrium + 8 coefficients, Table 2 bearing #1 at 700 rad/s, grid 90x10, cold film: "
          f"{single * 1e3:.1f} ms (ε = {result.eccentricity:.4f})")
    plain = geometry.plain(0.18, 0.12, 180e-6, 0.03)
    single_plain, _ = best_of(lambda: bearing_coefficients(FilmModel(plain, grid), 700.0, load))
    print(f"equilibrium + 8 coefficients, plain 360° bearing, same load and grid: {single_plain * 1e3:.1f} ms")
    speeds = np.linspace(319.4 * 0.1, 319.4 * 5, 50)
    table_time, _ = best_of(lambda: coefficient_table(FilmModel(table2, grid), load, speeds), repeats=3)
    print(f"50-speed table, 0.1 < Ω/Ω0 < 5: {table_time:.2f} s")
    if "--ross" in sys.argv:  # in an environment with ROSS 2.3.0
        from ross_reference import ross_plain_bearing

        ross_time, _ = ross_plain_bearing()
        source = "measured now"
    else:
        ross_time, source = ROSS_SECONDS, "recorded in tests/test_bearing_ross.py"
    print(f"ROSS 2.3.0 BearingFluidFlow, same plain bearing, grid 91 x 21 (full length; ours 90 x 10 on the half): "
          f"{ross_time:.1f} s ({source}); ratio ROSS / this = {ross_time / single_plain:.0f}x")


if __name__ == "__main__":
    main()
