"""Search the paper's bearing family for a turbine bearing with ζ1 ≈ 0.02 that stays stable to 5 Ω0 (issue 20
item 4).

The Table 2 turbine of ``examples/turbine.toml`` (variant b's rotor) on 2-arc bearings of the paper's family
(figure 1: two pads centred at the bottom and top), both bearings alike but for their loads (26 and 30 kN, the
variants' bearing files): pad arc × preload × set clearance × L/D × viscosity.  For each: the Reynolds speed
tables (32-1600 rad/s, 17 speeds, grid 72 × 8), then :func:`antiresonance.reproduce.turbine_variants.characterise`:
Ω0 (mid-span |y| peak), ζ1 of the 1st vertical mode, and the eigenvalue stability onset over 400-1600 rad/s.

Run: ``PYTHONPATH=src python examples/search_bearing_family.py [--quick]``; prints one row per candidate and the
ones with ζ1 ≤ 0.03 and stable to 5 Ω0 (1597 rad/s).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from antiresonance.bearings import geometry
from antiresonance.bearings.reynolds import Grid
from antiresonance.io.bearing_cache import cached_table
from antiresonance.io.model_file import load_model
from antiresonance.reproduce.turbine_variants import characterise

HERE = Path(__file__).parent
LOADS = (np.array([-26000.0, 0.0]), np.array([-30000.0, 0.0]))
DIAMETER = 0.180
SPEEDS = np.linspace(32.0, 1600.0, 17)
GRID = Grid(72, 8)
FAMILY = {"arc_deg": (120.0, 150.0), "preload": (0.0, 0.5, 0.75), "clearance_um": (90.0, 180.0),
          "length_over_diameter": (0.5, 0.8), "viscosity_pa_s": (0.015, 0.03, 0.06)}
QUICK = {"arc_deg": (150.0,), "preload": (0.5, 0.75), "clearance_um": (90.0,), "length_over_diameter": (0.8,),
         "viscosity_pa_s": (0.03, 0.06)}


def candidate(line, arc_deg, preload, clearance_um, length_over_diameter, viscosity_pa_s):
    bearing = geometry.lobed(DIAMETER, length_over_diameter * DIAMETER, clearance_um * 1e-6, viscosity_pa_s, 2,
                             preload, arc_deg=arc_deg, first_centre_deg=0.0)
    tables = [cached_table(bearing, load, GRID, SPEEDS, "hold")[0] for load in LOADS]
    return replace(line, bearings=tuple(replace(b, bearing=t) for b, t in zip(line.bearings, tables)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a 4-candidate subset")
    parser.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    args = parser.parse_args()
    line = load_model(HERE / "turbine.toml").model
    family = QUICK if args.quick else FAMILY
    rows = []
    for values in itertools.product(*family.values()):
        params = dict(zip(family, values))
        start = time.perf_counter()
        try:
            found = characterise(candidate(line, **params))
        except Exception as error:  # a film that cannot carry its load at 32 rad/s, a Ω0 outside the search
            print(params, "skipped:", error, flush=True)
            continue
        onset = found["onset_rad_s"]
        row = {**params, "omega0_rad_s": found["omega0_rad_s"], "zeta1": found["zeta1"],
               "onset_rad_s": None if onset is None or not math.isfinite(onset) else onset,
               "seconds": time.perf_counter() - start}
        rows.append(row)
        print(json.dumps(row), flush=True)
    good = [r for r in rows if r["zeta1"] <= 0.03 and r["onset_rad_s"] is None]
    print(f"{len(good)} of {len(rows)} candidates have ζ1 ≤ 0.03 and no instability to 1600 rad/s:")
    for row in sorted(good, key=lambda r: r["zeta1"]):
        print(json.dumps(row))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
