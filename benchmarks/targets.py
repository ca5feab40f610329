"""The command timings of issue 22's target table, this tree beside a baseline tree, in one run.

Each command runs as a user runs it: a fresh process, wall clock, best of ``--repeats``, one after the other
on the same machine, with this tree's ``src`` (and, with ``--baseline DIR``, a checkout of an earlier commit,
e.g. ``git worktree add /tmp/base <rev>``, whose ``src`` goes first on ``PYTHONPATH``), so that the figures
beside each other come from the same machine and the same minutes.  ``--busy`` runs everything again beside one
busy process (a NumPy matrix-product loop with its own default threads).  The issue's "today" and target
columns are printed beside them; the load average at the start of each command is in the last column.

The outputs are compared too: each command's ``--json`` of this tree against the baseline's, the largest
relative difference over every number they share (``max rel. diff``; ``-`` without a baseline).

Run: ``python benchmarks/targets.py [--baseline /tmp/base] [--busy] [--repeats 1] [--only campbell,response]``
(about 8 min with a baseline).  The ROSS-side figures of the compressor rows are ROSS's own
(``benchmarks/ross_compressor.py``, Python 3.13).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TWO_DISC = str(ROOT / "benchmarks" / "data" / "two_disc_180dof.toml")  # a baseline tree may not have it
BUSY = "import numpy as np\na = np.random.rand(1500, 1500)\nwhile True:\n    a @ a\n"

# (name, arguments, the "today", target), the table in its order
TARGETS = [
    ("design", ["design", "examples/turbine.toml", "--speed", "critical3", "--omega-ex-range", "600:1600",
                "--eps-max", "0.8", "--grid", "24x4", "--output", "midspan_y", "--no-progress"], "196 s", "≤ 20 s"),
    ("design_two_disc", ["design", TWO_DISC, "--speed", "critical1", "--omega-ex-range", "150:900", "--eps-max",
                         "0.8", "--no-progress"], "> 25 min", "≤ 60 s"),
    ("response", ["response", "examples/turbine.toml", "--set", "excitation.eps=0.8", "--speeds", "0:1600:300"],
     "62 s", "≤ 5 s"),
    ("campbell", ["campbell", "examples/turbine.toml", "--speeds", "0:1600:50"], "5.9 s", "≤ 2 s"),
    ("runup", ["runup", "examples/turbine.toml"], "12.9 s", "≤ 6 s"),
    ("report", ["report", "examples/jeffcott.toml", "--out", "{tmp}/report"], "35 s", "≤ 15 s"),
    ("modes_compressor", ["modes", "examples/ross_compressor.toml"], "4.15 s", "≤ 0.4 s"),
    ("response_compressor", ["response", "examples/ross_compressor.toml", "--speeds", "0:1500:1001"], "39.7 s",
     "≤ 4 s"),
]
JSON_FREE = ("report",)  # commands without --json


def run(arguments: list[str], tree: Path, tmp: str) -> tuple[float, dict | None, float]:
    """(wall s, the --json output or None, load average before) of one command of ``tree`` (its ``src`` first on
    the path, run in it: its own example files, which a baseline may read in its own older form)."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    command = [sys.executable, "-m", "antiresonance.cli", *[a.format(tmp=tmp) for a in arguments]]
    json_wanted = arguments[0] not in JSON_FREE
    load = os.getloadavg()[0]
    start = time.perf_counter()
    done = subprocess.run(command + (["--json"] if json_wanted else []), capture_output=True, text=True, env=env,
                          cwd=tree)
    wall = time.perf_counter() - start
    if done.returncode not in (0, 1):  # 1: a verdict that fails (unstable, API 684, no recommendation)
        raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr[-2000:]}")
    return wall, (json.loads(done.stdout) if json_wanted else None), load


def largest_difference(a, b) -> float:
    """Largest relative difference over the numbers ``a`` and ``b`` (parsed JSON) share."""
    if isinstance(a, dict) and isinstance(b, dict):
        return max((largest_difference(a[k], b[k]) for k in a.keys() & b.keys()), default=0.0)
    if isinstance(a, list) and isinstance(b, list):
        return max((largest_difference(x, y) for x, y in zip(a, b)), default=0.0)
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        scale = max(abs(a), abs(b))
        return abs(a - b) / scale if scale > 0 else 0.0
    return 0.0


def table(baseline: Path | None, repeats: int, only: set[str] | None) -> list[str]:
    rows = ["| command | issue's today | baseline | this tree | target | max rel. diff | load |",
            "|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, arguments, today, target in TARGETS:
            if only and name not in only:
                continue
            ours = min((run(arguments, ROOT, tmp) for _ in range(repeats)), key=lambda r: r[0])
            theirs = (min((run(arguments, baseline, tmp) for _ in range(repeats)), key=lambda r: r[0])
                      if baseline else None)
            difference = (f"{largest_difference(theirs[1], ours[1]):.1e}" if theirs and ours[1] is not None
                          else "-")
            rows.append(f"| {name} | {today} | {f'{theirs[0]:.1f} s' if theirs else '-'} | {ours[0]:.1f} s | "
                        f"{target} | {difference} | {ours[2]:.2f} |")
            print(rows[-1], flush=True)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="a checkout of an earlier commit (its src and examples)")
    parser.add_argument("--busy", action="store_true", help="also time beside one busy process")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--only", help="comma-separated names of the rows to time")
    args = parser.parse_args()
    only = set(args.only.split(",")) if args.only else None
    for label, busy in [("quiet", False)] + ([("beside one busy process", True)] if args.busy else []):
        print(f"\n{label}:")
        other = subprocess.Popen([sys.executable, "-c", BUSY]) if busy else None
        try:
            rows = table(args.baseline, args.repeats, only)
        finally:
            if other is not None:
                other.kill()
        print("\n".join(rows))


if __name__ == "__main__":
    main()
