"""The turbine shaft line on its Reynolds bearings given three ways: inline rows, a table file, a geometry.

    PYTHONPATH=src python benchmarks/bearing_sources.py

``examples/turbine.toml`` carries its two bearings as inline rows; ``examples/data/bearing{1,2}_reynolds.csv``
are the tables ``antiresonance bearing`` wrote for them (``--set bearing.preload=0.75 --speeds 32:1600:17``,
docs/turbine.md); the geometry form gives the same bearing files' ``[bearing]`` keys with that preload inline,
solved when the model is loaded.  Prints the model load time with a cold and a warm bearing cache (a fresh
temporary cache folder), the largest difference between the bearing tables, and the run-up peaks (TTMM,
ε = 0, the file's full run) of each form.  Numbers only; nothing is asserted.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

os.environ["ANTIRESONANCE_CACHE"] = tempfile.mkdtemp(prefix="antiresonance-bearing-cache-")

import numpy as np  # noqa: E402

from antiresonance.analysis.transient.ttmm import ttmm_run_up
from antiresonance.io.bearing_file import load_bearing_file
from antiresonance.io.model_file import load_model

ROOT = Path(__file__).resolve().parents[1]
TURBINE = ROOT / "examples" / "turbine.toml"
BEARINGS = (("bearing1", "bearing #1 (2-arc, Reynolds)"), ("bearing2", "bearing #2 (2-arc, Reynolds)"))
PRELOAD = 0.75


def inline_geometry(k: int) -> str:
    """The bearing file's [bearing] keys with the turbine's preload, as a TOML inline table."""
    source = load_bearing_file(ROOT / "examples" / f"bearing_table2_{k}.toml").source["bearing"]
    keys = {**source, "preload": PRELOAD}
    return "{" + ", ".join(f"{key} = {value!r}".replace("'", '"') for key, value in keys.items()) + "}"


def overrides(form: str) -> list[str]:
    out = []
    for k, (station, name) in enumerate(BEARINGS, start=1):
        head = f'bearing[{k - 1}]={{station = "{station}", name = "{name}", '
        if form == "table file":
            out.append(head + f'table = "data/bearing{k}_reynolds.csv", extrapolate = "hold"}}')
        elif form == "geometry":
            load = load_bearing_file(ROOT / "examples" / f"bearing_table2_{k}.toml").load.tolist()
            out.append(head + f"geometry = {inline_geometry(k)}, load = {load}, grid = {{n_theta = 72, n_axial = 8}}, "
                              "speeds = {start = 32.0, stop = 1600.0, count = 17}}")
    return out


def main() -> None:
    load_model(TURBINE)  # imports
    specs = {}
    for form in ("inline rows", "table file", "geometry"):
        times = []
        for _ in range(2):
            start = time.perf_counter()
            specs[form] = load_model(TURBINE, overrides(form))
            times.append(time.perf_counter() - start)
        label = "cold cache, warm cache" if form == "geometry" else "twice"
        print(f"load ({form}, {label}): {times[0]:.3f} s, {times[1]:.3f} s")
    rows = specs["inline rows"].model.bearings
    for form in ("table file", "geometry"):
        for j, bearing in enumerate(specs[form].model.bearings):
            k_ref, k = rows[j].bearing.stiffness, bearing.bearing.stiffness
            print(f"{form} bearing {j + 1}: max |ΔK|/max|K| against the inline rows "
                  f"{np.max(np.abs(k - k_ref)) / np.max(np.abs(k_ref)):.2e}")
    print(f"{'form':<12}{'dof':<12}{'near':<12}{'speed rad/s':>12}{'amplitude µm':>14}")
    for form, spec in specs.items():
        start = time.perf_counter()
        result = ttmm_run_up(spec.model, spec.excitation, spec.runup, spec.control)
        for peak in result.peaks:
            if peak["dof"] in ("midspan_y", "midspan_z") and peak["near"][0] == peak["dof"][-1]:
                print(f"{form:<12}{peak['dof']:<12}{peak['near']:<12}{peak['speed_rad_s']:>12.3f}"
                      f"{peak['amplitude_m'] * 1e6:>14.6f}")
        print(f"{form:<12}run-up {time.perf_counter() - start:.1f} s, {result.message}")


if __name__ == "__main__":
    main()
