"""Benchmark of the BLAS threads a command runs with (issue 22 item 2, :mod:`antiresonance.solvers.threads`).

Times ``campbell examples/turbine.toml --speeds 0:1600:50`` as a user runs it (a fresh process each time,
best of ``--repeats``), with the command's default of one BLAS thread and with ``ANTIRESONANCE_BLAS_THREADS=N``
for N = 2 (all the cores of the development machine), first on a quiet machine, then beside one busy process
(``--busy``: a NumPy matrix-product loop with its own default threads, as another user's job would be), and
prints the ratios.  The outputs of both settings are compared (the critical speeds agree to 1e-9 relative).

Run: ``PYTHONPATH=src python benchmarks/blas_threads.py [--busy] [--repeats 3]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

COMMAND = [sys.executable, "-m", "antiresonance.cli", "campbell", "examples/turbine.toml", "--speeds", "0:1600:50",
           "--json"]
BUSY = "import numpy as np\na = np.random.rand(1500, 1500)\nwhile True:\n    a @ a\n"


def timed(threads: int | None, repeats: int) -> tuple[float, list]:
    env = dict(os.environ)
    env.pop("ANTIRESONANCE_BLAS_THREADS", None)
    if threads is not None:
        env["ANTIRESONANCE_BLAS_THREADS"] = str(threads)
    best, speeds = float("inf"), []
    for _ in range(repeats):
        start = time.perf_counter()
        done = subprocess.run(COMMAND, capture_output=True, text=True, env=env, check=True)
        best = min(best, time.perf_counter() - start)
        speeds = [row["speed_rad_s"] for row in json.loads(done.stdout)["critical_speeds"]]
    return best, speeds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--busy", action="store_true", help="also time beside one busy process")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    settings = [("quiet", False)] + ([("beside one busy process", True)] if args.busy else [])
    for label, busy in settings:
        other = subprocess.Popen([sys.executable, "-c", BUSY]) if busy else None
        try:
            one, speeds_one = timed(None, args.repeats)
            two, speeds_two = timed(2, args.repeats)
        finally:
            if other is not None:
                other.kill()
        worst = max((abs(a - b) / abs(b) for a, b in zip(speeds_one, speeds_two)), default=0.0)
        print(f"{label}: campbell turbine, 50 speeds: 1 BLAS thread (default) {one:.2f} s, 2 threads {two:.2f} s, "
              f"ratio {two / one:.2f}; critical speeds differ by ≤ {worst:.1e} (relative)")


if __name__ == "__main__":
    main()
