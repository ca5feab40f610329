r"""Search the adjustable-pad journal bearings for one whose film coefficients match the paper's Table 1 (issue 20
item 3).

Table 1 (the Jeffcott rotor of section 3) gives one bearing's coefficients, y vertical, z horizontal,

    K_b = K [[1.5, -10], [-1, 7]] N/m (K = m_d Ω0² = 2.88e8),   C_b = 1e5 [[60, -19], [-15, 8]] N·s/m,

each bearing carrying half the rotor's weight, W = (5000 + 2·500) kg · g / 2 = 29.42 kN along −y.  The film is
evaluated at Ω = 233 rad/s = 0.971 Ω0, the paper's λ1 (the 1st critical, where the coefficients matter most).

Conventions.  The package (``antiresonance.bearings.frames``, ``models.jeffcott``) has y up, z horizontal, the
journal turning from +y towards +z (the paper's own unbalance forcing of eq. 1, F_y = −m δ Ω² sin, F_z = m δ Ω²
cos, turns the same way), and restoring coefficients, F = −K q − C q̇, with K_yz the force along y per unit
displacement along z — the paper's eq. 2 (F_Y enters eq. 1 as −2F_Y).  In that frame a film pushes the journal
ahead in the sense of rotation: K_yz > 0 > K_zy for every ordinary bearing, and C_yz ≈ C_zy.  Table 1 has
K_yz < 0 *and* K_zy < 0, and C_yz, C_zy < 0.  Two mappings are therefore scored:

* ``as_printed``: Table 1 compared entry by entry with the film's K, C in the package frame;
* ``mirrored``: Table 1 read with the film turning the other way (z → −z; K_yz, K_zy, C_yz, C_zy change sign),
  i.e. compared with diag(1, −1) K diag(1, −1).  This is the mapping under which the cross-coupled stiffness
  −10 K has the sign of a film's; the small K_zy = −1 K then has the sign opposite to an ordinary film's.

Objective (per mapping): the largest entry error of each matrix normalised by that matrix's largest Table 1
entry, e = max(max_ij |K_ij − K1_ij| / max|K1|, max_ij |C_ij − C1_ij| / max|C1|) (max|K1| = 10 K = 2.88e9 N/m,
max|C1| = 6e6 N·s/m); the per-entry ratios K_ij / K1_ij, C_ij / C1_ij are reported beside it.

Family.  The paper's adjustable bearing (figure 1; ``geometry.adjustable``: 2 or 3 equal movable pads, what
``bearings.pad_motion`` needs), with pad arc, orientation of the first pad centre (180°: a pad under the load;
90° for 2 arcs or 0°/60° for 3: the load between pads), preload m and L/D; and, for comparison, the plain 360°
bearing and a single partial arc (not movable).  Diameter D, viscosity μ and clearance c enter the coefficients
only through the Sommerfeld number S = μ N L D / W (R/c)² and the scales W/c (K) and W/(cω) (C): for each
geometry the dimensionless coefficients K c/W, C c ω/W are computed over S (Reynolds film; coarse grid 72 × 8),
c is chosen to minimise the objective (a 1-D convex problem) among the clearances that some plausible bearing
realises at that S — D in 0.15–0.40 m, c/R in 0.8–3 ‰, μ in 0.01–0.05 Pa·s (turbine oils) — and D, μ are then
picked in that window (c/R nearest 1.5 ‰).  Every candidate must also carry the load at 50 rad/s.  The coarse
grid of geometries × S is followed by Nelder-Mead (scipy) on the continuous parameters (arc, orientation,
preload, L/D, log S) from its best points, on a 144 × 16 Reynolds grid (the shipped bearing file has 108 × 12,
within 1.3 % of it for that bearing, to keep its nonlinear film table quick to build; the 72 × 8
film of the thinner-film, preloaded candidates is 10-25 % off in the damping; the count of cells per pad jumps with
the arc, so the objective has steps of ~0.02-0.04 that the optimiser can exploit: check a candidate's arc away
from a cell boundary and on finer grids).

Found (docs/table1_bearing.json): only the mirrored mapping gets anywhere; its best objective is 0.39 for 2- and
3-arc adjustable bearings alike (the 2-arc of examples/bearing_jeffcott_table1.toml: 0.40 rounded), 0.52-0.54
for plain and partial arcs; as printed 0.68 at best.  Every good match has K_yy ≈ 3.5 × Table 1's, and no film
of the coarse grid has K_zz ≥ 2 K_yy with Ω C_zz/K_zz below 0.31 (Table 1: 4.7 K_yy and 0.09; key ``evidence``).

Run: ``PYTHONPATH=src python examples/search_table1_bearing.py [--quick] [--json docs/table1_bearing.json]``
(the full search: about 7600 film equilibria on the coarse grid and 15 refinements, about 11 CPU minutes).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize, minimize_scalar

from antiresonance.analysis.linear.modes import modes
from antiresonance.bearings import geometry
from antiresonance.bearings.equilibrium import bearing_coefficients
from antiresonance.bearings.linear import LinearBearing
from antiresonance.bearings.reynolds import FilmModel, Grid
from antiresonance.models.jeffcott import JeffcottRotor

G = 9.80665
DISC, JOURNAL, OMEGA0 = 5000.0, 500.0, 240.0
K_SHAFT = DISC * OMEGA0**2                                  # 2.88e8 N/m
LOAD = np.array([-0.5 * G * (DISC + 2 * JOURNAL), 0.0])     # per bearing, N (the Jeffcott model's bearing_load)
W = float(-LOAD[0])
SPEED = 233.0                                               # 0.971 Ω0, rad/s
GRID = Grid(72, 8)          # the coarse grid's film
FINE_GRID = Grid(144, 16)   # the refinement's (72 × 8: up to 25 % off in C)
TABLE1_K = K_SHAFT * np.array([[1.5, -10.0], [-1.0, 7.0]])
TABLE1_C = 1e5 * np.array([[60.0, -19.0], [-15.0, 8.0]])
MIRROR = np.diag([1.0, -1.0])
MAPPINGS = ("as_printed", "mirrored")
REFERENCE_D, REFERENCE_C, REFERENCE_MU = 0.2, 150e-6, 0.03  # the dimensionless film does not depend on them
D_RANGE = (0.15, 0.40)             # plausible journal diameters for this 6 t rotor, m (Table 2: 0.18, 0.20 m)
CLEARANCE_RATIO = (0.8e-3, 3e-3)   # plausible c/R
VISCOSITY = (0.01, 0.05)           # turbine oils (ISO VG 32-68) at their operating temperatures, Pa·s
INFEASIBLE = 5.0                   # the objective of a row that no plausible (D, c, μ) realises

COARSE = {
    "adjustable_2": {"arc_deg": (120.0, 150.0, 165.0), "centre_deg": (0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0),
                     "preload": (0.0, 0.25, 0.5, 0.7), "l_over_d": (0.4, 0.6, 0.8, 1.0)},
    "adjustable_3": {"arc_deg": (80.0, 100.0, 110.0), "centre_deg": (0.0, 30.0, 60.0, 90.0),
                     "preload": (0.0, 0.25, 0.5, 0.7), "l_over_d": (0.4, 0.6, 0.8, 1.0)},
    "plain": {"l_over_d": (0.3, 0.4, 0.6, 0.8, 1.0, 1.2)},
    "partial_arc": {"arc_deg": (120.0, 150.0, 180.0), "centre_deg": (150.0, 180.0, 210.0),
                    "l_over_d": (0.4, 0.6, 0.8, 1.0)},
}
QUICK = {"adjustable_2": {"arc_deg": (150.0,), "centre_deg": (90.0, 180.0), "preload": (0.0, 0.5),
                          "l_over_d": (0.6,)},
         "adjustable_3": {"arc_deg": (100.0,), "centre_deg": (0.0,), "preload": (0.5,), "l_over_d": (0.6,)},
         "plain": {"l_over_d": (0.6,)}, "partial_arc": {"arc_deg": (150.0,), "centre_deg": (180.0,),
                                                         "l_over_d": (0.6,)}}
SOMMERFELD = tuple(np.geomspace(0.01, 10.0, 14))
LIFT_SPEED = 50.0  # rad/s: the film must also carry the load here (where the run-ups start)
BOUNDS = {"arc_deg": (60.0, 175.0), "preload": (0.0, 0.8), "l_over_d": (0.25, 1.5), "log_s": (math.log(0.01),
                                                                                               math.log(30.0))}
ARC_LIMIT = {"adjustable_2": 175.0, "adjustable_3": 115.0, "partial_arc": 300.0}


def build(kind: str, diameter: float, clearance: float, viscosity: float, arc_deg=None, centre_deg=None,
          preload=0.0, l_over_d=0.6, name="") -> geometry.JournalBearing:
    """The bearing of ``kind`` (adjustable_2, adjustable_3, plain, partial_arc)."""
    length = l_over_d * diameter
    if kind.startswith("adjustable"):
        return geometry.adjustable(diameter, length, clearance, viscosity, int(kind[-1]), arc_deg, centre_deg,
                                   preload=preload, name=name)
    if kind == "plain":
        return geometry.plain(diameter, length, clearance, viscosity, name=name)
    return geometry.partial_arc(diameter, length, clearance, viscosity, arc_deg, centre_deg, name=name)


def min_film(bearing: geometry.JournalBearing, position: np.ndarray) -> float:
    """h_min / c of the film over the bearing's pads with the journal at ``position`` / c (geometry module)."""
    x = np.asarray(position, dtype=float)
    if bearing.periodic:
        return 1.0 - math.hypot(*x)
    lowest = math.inf
    for pad in bearing.pads:
        theta = pad.start + np.linspace(0.0, pad.extent, 721)
        cp = 1.0 / (1.0 - pad.preload)
        h = (cp - (cp - 1.0 + pad.displacement / bearing.clearance) * np.cos(theta - pad.centre_line)
             - x[0] * np.cos(theta) - x[1] * np.sin(theta))
        lowest = min(lowest, float(h.min()))
    return lowest


def dimensionless(kind: str, params: dict, sommerfelds, grid: Grid = GRID) -> list[tuple[float, np.ndarray, np.ndarray, float] | None]:
    """[(S, K c/W, C c ω/W (y/z frame), ε, h_min/c) or None where no equilibrium] at each S, from the lightest load down
    (each equilibrium warm-starts the next); S is set through the speed of a reference bearing."""
    bearing = build(kind, REFERENCE_D, REFERENCE_C, REFERENCE_MU, **params)
    film = FilmModel(bearing, grid)
    out, start = {}, None
    for s in sorted(sommerfelds, reverse=True):
        speed = bearing.speed_for_sommerfeld(s, W)
        try:
            r = bearing_coefficients(film, speed, LOAD, start=start)
        except Exception:  # no equilibrium (film too thin, not bracketed): the film cannot carry W at this S
            out[s], start = None, None
            continue
        start = r.position
        out[s] = (s, r.stiffness * REFERENCE_C / W, r.damping * REFERENCE_C * speed / W, r.eccentricity,
                  min_film(bearing, r.position / REFERENCE_C))
    return [out[s] for s in sommerfelds]


def target(mapping: str) -> tuple[np.ndarray, np.ndarray]:
    """Table 1 as the film's K, C in the package frame under ``mapping``."""
    if mapping == "as_printed":
        return TABLE1_K, TABLE1_C
    return MIRROR @ TABLE1_K @ MIRROR, MIRROR @ TABLE1_C @ MIRROR


def error(k: np.ndarray, c: np.ndarray, mapping: str) -> float:
    """The objective: max over both matrices of the largest entry error over the largest Table 1 entry."""
    tk, tc = target(mapping)
    return float(max(np.max(np.abs(k - tk)) / np.max(np.abs(tk)), np.max(np.abs(c - tc)) / np.max(np.abs(tc))))


def diameter_for(sommerfeld: float, l_over_d: float, clearance, viscosity):
    """D (m) at which a bearing of clearance c and viscosity μ has Sommerfeld number S at SPEED:
    S = μ N (L/D) D² (D/2c)² / W."""
    n = SPEED / (2 * math.pi)
    return (sommerfeld * W * 4 * np.asarray(clearance) ** 2 / (n * l_over_d * viscosity)) ** 0.25


def diameter_window(sommerfeld: float, l_over_d: float, clearance):
    """(lowest, highest) D that realise (S, c) within D_RANGE, CLEARANCE_RATIO and VISCOSITY (empty where
    lowest > highest)."""
    clearance = np.asarray(clearance, dtype=float)
    low = np.maximum.reduce([np.full_like(clearance, D_RANGE[0]), 2 * clearance / CLEARANCE_RATIO[1],
                             diameter_for(sommerfeld, l_over_d, clearance, VISCOSITY[1])])
    high = np.minimum.reduce([np.full_like(clearance, D_RANGE[1]), 2 * clearance / CLEARANCE_RATIO[0],
                              diameter_for(sommerfeld, l_over_d, clearance, VISCOSITY[0])])
    return low, high


def clearance_range(sommerfeld: float, l_over_d: float) -> tuple[float, float] | None:
    """The clearances (m) for which some D realises S with a plausible D, c/R and μ (None: none)."""
    clearances = np.geomspace(20e-6, 2e-3, 600)
    low, high = diameter_window(sommerfeld, l_over_d, clearances)
    ok = clearances[low <= high]
    return (float(ok.min()), float(ok.max())) if ok.size else None


def best_scale(k_bar: np.ndarray, c_bar: np.ndarray, mapping: str, sommerfeld: float, l_over_d: float
               ) -> tuple[float, float]:
    """(W/c, objective) minimising the objective over the realisable clearances: K = (W/c) K̄, C = (W/c) C̄/ω
    (objective INFEASIBLE where no plausible bearing has this S and L/D)."""
    window = clearance_range(sommerfeld, l_over_d)
    if window is None:
        return W / REFERENCE_C, INFEASIBLE

    def objective(scale):
        return error(scale * k_bar, scale * c_bar / SPEED, mapping)
    found = minimize_scalar(objective, bounds=(W / window[1], W / window[0]), method="bounded",
                            options={"xatol": 1e-6 * W / window[1]})
    return float(found.x), float(found.fun)


def realise(sommerfeld: float, scale: float, l_over_d: float) -> dict:
    """D, c, μ (SI) of a bearing with Sommerfeld number S at SPEED and clearance c = W/scale: the D of the
    plausible window with c/R nearest 1.5 ‰ (rounded to 5 mm where that stays in the window), μ from S."""
    clearance = W / scale
    low, high = (float(v[0]) for v in diameter_window(sommerfeld, l_over_d, np.array([clearance])))
    diameter = float(np.clip(2 * clearance / 1.5e-3, low, high)) if low <= high else 2 * clearance / 1.5e-3
    rounded = round(diameter / 0.005) * 0.005
    diameter = rounded if low <= rounded <= high else diameter
    n = SPEED / (2 * math.pi)
    mu = sommerfeld * W * (2 * clearance / diameter) ** 2 / (n * l_over_d * diameter * diameter)
    return {"diameter_m": diameter, "length_m": l_over_d * diameter, "clearance_m": clearance,
            "viscosity_pa_s": mu, "clearance_over_radius": clearance / (diameter / 2),
            "specific_load_MPa": W / (l_over_d * diameter * diameter) / 1e6, "plausible": bool(low <= high)}


def jeffcott_modes(k: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, float]:
    """The damped natural frequencies (rad/s, ascending) of the paper's Jeffcott rotor on two bearings (K, C)
    and its largest eigenvalue real part (1/s; > 0: unstable)."""
    found = modes(JeffcottRotor(DISC, JOURNAL, K_SHAFT, LinearBearing(k, c)).system())
    return found.natural_frequencies(), float(found.eigenvalues.real.max())


def row_of(kind: str, params: dict, entry, mapping: str) -> dict:
    s, k_bar, c_bar, eps, h_min = entry
    scale, objective = best_scale(k_bar, c_bar, mapping, s, params["l_over_d"])
    k, c = scale * k_bar, scale * c_bar / SPEED
    tk, tc = target(mapping)
    frequencies, growth = jeffcott_modes(k, c)
    return {"kind": kind, **params, "sommerfeld": s, "eccentricity": eps, "h_min_over_c": h_min, "mapping": mapping,
            "objective": objective, "scale_W_over_c": scale,
            "K": k.tolist(), "C": c.tolist(), "K_ratio": (k / tk).tolist(), "C_ratio": (c / tc).tolist(),
            "K_bar": k_bar.tolist(), "C_bar": c_bar.tolist(),
            "modes_over_omega0": (frequencies / OMEGA0).tolist(), "max_growth_rate": growth}


def coarse(family: dict) -> tuple[list[dict], list[dict]]:
    """(rows, discarded): the rows of every grid geometry at every S where the film carries the load at SPEED
    and, no less surely, at LIFT_SPEED (an equilibrium at a grid S ≤ S · LIFT_SPEED / SPEED: conservative by up
    to one grid step); ``discarded`` the rows that fail the second condition."""
    rows, discarded = [], []
    for kind, grid in family.items():
        for values in itertools.product(*grid.values()):
            params = dict(zip(grid, values))
            entries = dimensionless(kind, params, SOMMERFELD)
            carried = [e[0] for e in entries if e is not None]
            for entry in entries:
                if entry is None:
                    continue
                lifts = entry[0] * LIFT_SPEED / SPEED >= min(carried) * (1 - 1e-9)
                (rows if lifts else discarded).extend(row_of(kind, params, entry, mapping) for mapping in MAPPINGS)
    return rows, discarded


def _continuous(kind: str) -> tuple[str, ...]:
    return {"adjustable_2": ("arc_deg", "centre_deg", "preload", "l_over_d"),
            "adjustable_3": ("arc_deg", "centre_deg", "preload", "l_over_d"),
            "plain": ("l_over_d",), "partial_arc": ("arc_deg", "centre_deg", "l_over_d")}[kind]


def refine(row: dict, evaluations: int = 250) -> dict:
    """Nelder-Mead from a grid row over its kind's continuous parameters and log S, on FINE_GRID (bounds by
    clipping; a film that cannot carry the load at SPEED or at LIFT_SPEED scores 10)."""
    kind, mapping = row["kind"], row["mapping"]
    names = _continuous(kind)
    x0 = np.array([row[n] for n in names] + [math.log(row["sommerfeld"])])
    best = {"objective": math.inf}

    def clipped(x):
        params = {}
        for name, value in zip(names, x):
            low, high = BOUNDS.get(name, (-math.inf, math.inf))
            if name == "arc_deg":
                high = min(high, ARC_LIMIT[kind])
            params[name] = float(np.clip(value, low, high))
        return params, float(math.exp(np.clip(x[-1], *BOUNDS["log_s"])))

    def objective(x):
        nonlocal best
        params, s = clipped(x)
        entry, lift = dimensionless(kind, params, [s, s * LIFT_SPEED / SPEED], FINE_GRID)
        if entry is None or lift is None:
            return 10.0
        candidate = row_of(kind, params, entry, mapping)
        if candidate["objective"] < best["objective"]:
            best = candidate
        return candidate["objective"]

    steps = np.array([{"arc_deg": 10.0, "centre_deg": 15.0, "preload": 0.1, "l_over_d": 0.1}[n] for n in names]
                     + [0.4])
    simplex = np.vstack([x0] + [x0 + np.diag(steps)[i] for i in range(len(x0))])
    minimize(objective, x0, method="Nelder-Mead",
             options={"maxfev": evaluations, "initial_simplex": simplex, "xatol": 1e-3, "fatol": 1e-5})
    return best


def distinct_starts(rows: list[dict], per_group: int) -> list[dict]:
    """The best ``per_group`` rows of each adjustable kind under the mirrored mapping, and the best one of the
    other groups, with different discrete settings."""
    starts = []
    for kind, mapping in itertools.product(COARSE, MAPPINGS):
        wanted = per_group if kind.startswith("adjustable") and mapping == "mirrored" else 1
        group = sorted((r for r in rows if r["kind"] == kind and r["mapping"] == mapping),
                       key=lambda r: r["objective"])
        seen = []
        for r in group:
            key = tuple(r.get(n) for n in ("arc_deg", "centre_deg", "preload", "l_over_d"))
            if key in seen:
                continue
            seen.append(key)
            starts.append(r)
            if len(seen) == wanted:
                break
    return starts


def evidence(rows: list[dict]) -> dict:
    """What the family reaches, over every coarse equilibrium (one mapping: the ratios do not depend on it), beside
    Table 1: K_zz/K_yy, C_zz/C_yy, Ω C_zz/K_zz, Ω C_yy/K_yy, |K_yz|/K_yy and the sign of K_zy."""
    def stats(k, c):
        k, c = np.asarray(k), np.asarray(c)
        return {"Kzz/Kyy": k[1, 1] / k[0, 0], "Czz/Cyy": c[1, 1] / c[0, 0],
                "wCzz/Kzz": SPEED * c[1, 1] / k[1, 1], "wCyy/Kyy": SPEED * c[0, 0] / k[0, 0],
                "|Kyz|/Kyy": abs(k[0, 1]) / k[0, 0]}
    table = stats(TABLE1_K, TABLE1_C)
    direct = [r for r in rows if r["mapping"] == "mirrored" and min(r["K"][0][0], r["K"][1][1], r["C"][0][0],
                                                                    r["C"][1][1]) > 0]
    values = [stats(r["K"], r["C"]) for r in direct]
    out = {"table1": table, "rows": len(values), "note": "rows with positive direct K and C"}
    for key in table:
        column = np.array([v[key] for v in values])
        out[key] = {"min": float(column.min()), "max": float(column.max())}
    stiff_z = [v for v in values if v["Kzz/Kyy"] >= 2.0]
    out["rows_with_Kzz_over_Kyy_ge_2"] = len(stiff_z)
    if stiff_z:
        out["least_Czz/Cyy_where_Kzz_over_Kyy_ge_2"] = min(v["Czz/Cyy"] for v in stiff_z)
        out["least_wCzz/Kzz_where_Kzz_over_Kyy_ge_2"] = min(v["wCzz/Kzz"] for v in stiff_z)
    out["rows_with_Kzy_negative"] = sum(1 for r in direct if r["K"][1][0] < 0)
    out["rows_with_Kyz_negative"] = sum(1 for r in direct if r["K"][0][1] < 0)
    out["rows_with_Kyz_and_Kzy_negative"] = sum(1 for r in direct if r["K"][0][1] < 0 and r["K"][1][0] < 0)
    return out


def summary(row: dict) -> dict:
    """A row for the JSON: the parameters, the realised bearing, the objective and the per-entry ratios."""
    out = {k: v for k, v in row.items() if k not in ("K_bar", "C_bar")}
    out["bearing"] = realise(row["sommerfeld"], row["scale_W_over_c"], row["l_over_d"])
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a small grid and short refinement")
    parser.add_argument("--json", metavar="FILE", help="write the characterised rows as JSON")
    parser.add_argument("--starts", type=int, default=3, help="refined starts per (kind, mapping)")
    args = parser.parse_args()
    start = time.perf_counter()
    rows, discarded = coarse(QUICK if args.quick else COARSE)
    grid_time = time.perf_counter() - start
    print(f"coarse grid: {(len(rows) + len(discarded)) // 2} film equilibria with the film carrying the load, "
          f"{len(discarded) // 2} of them not at {LIFT_SPEED:g} rad/s, {grid_time:.0f} s", flush=True)
    for kind, mapping in itertools.product(COARSE, MAPPINGS):
        lost = [r["objective"] for r in discarded if r["kind"] == kind and r["mapping"] == mapping]
        if lost:
            print(f"  {kind} {mapping}: best objective without the {LIFT_SPEED:g} rad/s condition {min(lost):.3f}")
    refined = []
    for r in distinct_starts(rows, 1 if args.quick else args.starts):
        if r["objective"] > 0.95:  # the best fit of the group is no film at all (K, C → 0): nothing to refine
            continue
        t0 = time.perf_counter()
        better = refine(r, 60 if args.quick else 250)
        if not math.isfinite(better["objective"]):
            continue
        better["grid"] = [FINE_GRID.n_theta, FINE_GRID.n_axial]
        refined.append(better)
        print(f"{r['kind']:13s} {r['mapping']:10s} grid {r['objective']:.3f} -> refined {better['objective']:.3f} "
              f"({time.perf_counter() - t0:.0f} s)", json.dumps({k: better.get(k) for k in
                                                                 ("arc_deg", "centre_deg", "preload", "l_over_d",
                                                                  "sommerfeld", "eccentricity", "h_min_over_c")}), flush=True)
    best = {}  # the refined rows (fine grid) where a group has some, else its coarse rows
    for r in refined + [r for r in rows if not any((q["kind"], q["mapping"]) == (r["kind"], r["mapping"])
                                                   for q in refined)]:
        key = (r["kind"], r["mapping"])
        if key not in best or r["objective"] < best[key]["objective"]:
            best[key] = r
    print("best of each kind and mapping (objective; K/K1, C/C1 per entry [[yy, yz], [zy, zz]]):")
    for (kind, mapping), r in sorted(best.items(), key=lambda item: item[1]["objective"]):
        print(f"  {kind:13s} {mapping:10s} {r['objective']:.3f}  K/K1 {np.round(r['K_ratio'], 2).tolist()}  "
              f"C/C1 {np.round(r['C_ratio'], 2).tolist()}")
    overall = min(best.values(), key=lambda r: r["objective"])
    print("overall best:", json.dumps(summary(overall)))
    if args.json:
        # the coarse grid's envelope: for each kind and mapping, the best objective at each S (evidence of what the
        # family cannot reach), plus every refined row
        envelope = {}
        for r in rows:
            key = f"{r['kind']}/{r['mapping']}/S={r['sommerfeld']:.3g}"
            if key not in envelope or r["objective"] < envelope[key]["objective"]:
                envelope[key] = r
        data = {"description": __doc__.split("\n\n")[0], "speed_rad_s": SPEED, "load_N": LOAD.tolist(),
                "grid": [GRID.n_theta, GRID.n_axial], "refinement_grid": [FINE_GRID.n_theta, FINE_GRID.n_axial], "objective": "max(max|K-K1|/max|K1|, max|C-C1|/max|C1|)",
                "table1": {"K": TABLE1_K.tolist(), "C": TABLE1_C.tolist()},
                "coarse_evaluations": (len(rows) + len(discarded)) // 2, "lift_speed_rad_s": LIFT_SPEED,
                "evidence": evidence(rows + discarded),
                "best_without_lift_condition": [summary(min((r for r in discarded if r["mapping"] == m),
                                                            key=lambda r: r["objective"]))
                                                for m in MAPPINGS if any(r["mapping"] == m for r in discarded)], "seconds": time.perf_counter() - start,
                "best": summary(overall),
                "best_per_kind": [summary(r) for r in sorted(best.values(), key=lambda r: r["objective"])],
                "refined": [summary(r) for r in sorted(refined, key=lambda r: r["objective"])],
                "coarse_envelope": [{k: r[k] for k in ("kind", "mapping", "sommerfeld", "objective", "eccentricity",
                                                       "h_min_over_c", "arc_deg", "centre_deg", "preload", "l_over_d", "K_ratio",
                                                       "C_ratio") if k in r}
                                    for r in sorted(envelope.values(), key=lambda r: (r["kind"], r["mapping"],
                                                                                     r["sommerfeld"]))]}
        Path(args.json).write_text(json.dumps(data, indent=1, default=float) + "\n")


if __name__ == "__main__":
    main()
