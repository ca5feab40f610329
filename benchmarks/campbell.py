"""Campbell diagram timing: 50 speeds of examples/turbine.toml by the assembled-matrix eigensolution
(antiresonance.analysis.linear.campbell), against the transfer-matrix roots (antiresonance.analysis.linear.transfer_matrix.
campbell, timed on 2 speeds and scaled to 50), and ROSS ``run_campbell`` on the ROSS tutorial rotor where ROSS is
importable (its recorded time otherwise, from benchmarks/ross_tutorial.py).

    python benchmarks/campbell.py        # prints a table (wall s) and the JSON

BLAS is held to one thread (these are many small problems; threads only contend)."""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import json  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from antiresonance.analysis.linear import transfer_matrix
from antiresonance.analysis.linear.campbell import campbell
from antiresonance.io.model_file import load_model

ROOT = Path(__file__).resolve().parents[1]
ROSS_RECORDED_S = 16.4  # ROSS 2.3.0 run_campbell, 50 speeds, tutorial rotor split 4 (benchmarks/ross_tutorial.py)


def timed(function, *args, **kwargs):
    """(wall s, value); the CPU seconds of this process are printed beside the wall time (a shared machine)."""
    start, cpu = time.perf_counter(), time.process_time()
    value = function(*args, **kwargs)
    CPU.append(time.process_time() - cpu)
    return time.perf_counter() - start, value


CPU: list[float] = []


def main() -> dict:
    rows = {}
    for name in ("turbine", "ross_tutorial"):
        model = load_model(ROOT / "examples" / f"{name}.toml").model
        top = 1600.0 if name == "turbine" else 1200.0
        speeds = np.linspace(0.0, top, 50)
        seconds, result = timed(campbell, model, speeds, 8)
        rows[f"{name}: antiresonance campbell, 50 speeds"] = seconds
        omega_max = 1.05 * float(np.max(result.frequencies))
        tm_seconds, _ = timed(transfer_matrix.campbell, model, speeds[[10, 11]], omega_max)
        rows[f"{name}: transfer-matrix roots, 2 speeds (× 25 for 50)"] = tm_seconds
    try:
        import importlib.util

        spec = importlib.util.spec_from_file_location("ross_tutorial_bench", ROOT / "benchmarks" / "ross_tutorial.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        seconds, _ = timed(module.rotor(4).run_campbell, np.linspace(0.0, 1200.0, 50), frequencies=8)
        rows["ross_tutorial: ROSS run_campbell, 50 speeds (live)"] = seconds
    except ImportError:
        rows["ross_tutorial: ROSS run_campbell, 50 speeds (recorded)"] = ROSS_RECORDED_S
    for (label, seconds), cpu in zip(rows.items(), CPU + [float("nan")]):
        print(f"{label:<62}{seconds:>9.2f} s wall{cpu:>9.2f} s CPU")
    return rows


if __name__ == "__main__":
    print(json.dumps(main(), indent=1))
