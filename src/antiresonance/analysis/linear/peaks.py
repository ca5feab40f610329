r"""Peaks of amplitude-vs-speed curves: near the critical speeds, and refined on a steady (analytic) response.

* **Near a critical** (:func:`peaks_near`, run-ups and sampled curves).  For each critical speed ω_c the peak
  is the largest amplitude within the window [ω_c (1 - window), ω_c (1 + window)]; ``interior`` says whether it
  is a true local maximum rather than the window's edge (a curve still rising or falling there).  For smooth
  curves sampled on a grid (the steady response) ``refine=True`` places an interior peak at the vertex of the
  parabola through it and its two neighbours.
* **Refined on the analytic response** (:func:`refined_peaks`).  A peak is an interior local maximum of a dof's
  amplitude curve on the speed grid, at least :data:`FLOOR` of that curve's largest value.  It is refined on
  the analytic response itself: the response is evaluated on :data:`ZOOM` speeds spanning the two grid
  intervals around the grid maximum, again on :data:`ZOOM` speeds spanning the two zoom intervals around the
  largest of those, and the vertex of the parabola through the largest and its two neighbours is taken (error
  :math:`O(h^3)` for a smooth peak, h = 4Δ/(ZOOM − 1)², Δ the grid spacing; all dofs with their grid peak in
  the same place share the first, batched, evaluation).  Each peak is labelled with the nearest of the given
  critical speeds; a dof keeps one row per label (the largest).

Every room above ``linear`` picks its peaks here (run-up envelopes, harmonic balance, design checks).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

FLOOR = 0.02
ZOOM = 41


def peak_in(speeds: np.ndarray, values: np.ndarray, low: float, high: float) -> tuple[float, float]:
    """(speed, value) of the largest value with low ≤ speed ≤ high; (NaN, NaN) when no speed is inside (e.g. a
    run-up that stopped before ``low``)."""
    speeds = np.asarray(speeds)
    inside = np.flatnonzero((speeds >= low) & (speeds <= high))
    if inside.size == 0:
        return float("nan"), float("nan")
    k = inside[np.argmax(np.asarray(values)[inside])]
    return float(speeds[k]), float(values[k])


def peaks_near(speeds: np.ndarray, amplitudes: dict[str, np.ndarray], criticals, window: float = 0.2,
               refine: bool = False) -> list[dict]:
    """Peaks per dof near each critical speed.

    Parameters
    ----------
    speeds : (N,) rad/s, ascending.
    amplitudes : dof name → (N,) amplitude, m.
    criticals : iterable of (label, speed in rad/s).
    """
    speeds = np.asarray(speeds)
    rows = []
    for label, critical in criticals:
        inside = np.flatnonzero((speeds >= critical * (1 - window)) & (speeds <= critical * (1 + window)))
        if inside.size < 3:
            continue
        for dof, amplitude in amplitudes.items():
            values = np.asarray(amplitude)[inside]
            if not np.all(np.isfinite(values)):
                continue
            k = int(np.argmax(values))
            interior = 0 < k < inside.size - 1
            speed, peak = float(speeds[inside[k]]), float(values[k])
            if refine and interior:
                speed, peak = _vertex(speeds[inside[k - 1:k + 2]], values[k - 1:k + 2])
            rows.append({"dof": dof, "speed_rad_s": speed, "amplitude_m": peak, "near": label,
                         "near_speed_rad_s": float(critical), "interior": bool(interior)})
    return rows


def _vertex(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Vertex of the parabola through three points (the middle one the largest)."""
    a, b, c = np.polyfit(x - x[1], y, 2)
    if a >= 0:
        return float(x[1]), float(y[1])
    return float(x[1] - b / (2 * a)), float(c - b * b / (4 * a))


def peak_of(rows: list[dict], dof: str, near: str) -> dict | None:
    """The row for ``dof`` near the critical labelled ``near``, or None."""
    for row in rows:
        if row["dof"] == dof and row["near"] == near:
            return row
    return None


def local_maxima(values: np.ndarray, floor: float = FLOOR) -> np.ndarray:
    """Indices of the interior local maxima of ``values`` that reach ``floor`` × its maximum."""
    values = np.asarray(values)
    if values.size < 3 or not np.all(np.isfinite(values)):
        return np.array([], dtype=int)
    inner = np.flatnonzero((values[1:-1] > values[:-2]) & (values[1:-1] >= values[2:])) + 1
    return inner[values[inner] >= floor * values.max()]


def _evaluated(evaluate, grids: list[np.ndarray]) -> list[dict[str, np.ndarray]]:
    """``evaluate`` of each grid, in one call on all of them (a sweep's cost is mostly per call)."""
    if not grids:
        return []
    values = evaluate(np.concatenate(grids))
    ends = np.cumsum([0] + [g.size for g in grids])
    return [{dof: np.asarray(v)[a:b] for dof, v in values.items()} for a, b in zip(ends[:-1], ends[1:])]


def refined_peaks(speeds: np.ndarray, curves: dict[str, np.ndarray],
                  evaluate: Callable[[np.ndarray], dict[str, np.ndarray]], criticals) -> list[dict]:
    """Refined, de-duplicated peaks (module docstring).

    Parameters
    ----------
    speeds : (N,) rad/s, ascending grid of ``curves`` (dof → (N,) amplitude, m).
    evaluate : speeds (rad/s) → dof → amplitudes (m), the analytic response at any speeds.
    criticals : iterable of (label, speed rad/s) used to label each peak (nearest one).
    """
    speeds = np.asarray(speeds, dtype=float)
    criticals = list(criticals)
    found = {(dof, int(k)) for dof, values in curves.items() for k in local_maxima(values)}
    rows: dict[tuple[str, str], dict] = {}
    grid = sorted({k for _, k in found})
    zooms = [np.linspace(speeds[k - 1], speeds[k + 1], ZOOM) for k in grid]
    closer_grids = {}
    for k, zoom, fine in zip(grid, zooms, _evaluated(evaluate, zooms)):
        for dof in sorted(d for d, j in found if j == k):
            j = int(np.clip(np.argmax(np.asarray(fine[dof])), 1, ZOOM - 2))
            closer_grids[k, dof] = np.linspace(zoom[j - 1], zoom[j + 1], ZOOM)
    for ((k, dof), closer), fine in zip(closer_grids.items(), _evaluated(evaluate, list(closer_grids.values()))):
        values = np.asarray(fine[dof])
        j = int(np.clip(np.argmax(values), 1, ZOOM - 2))
        speed, amplitude = _vertex(closer[j - 1:j + 2], values[j - 1:j + 2])
        if criticals:
            label, near = min(criticals, key=lambda c: abs(c[1] - speed))
        else:
            label, near = f"peak {k}", speed
        row = {"dof": dof, "speed_rad_s": speed, "amplitude_m": amplitude, "near": label,
               "near_speed_rad_s": float(near), "interior": True}
        key = (dof, label)
        if key not in rows or rows[key]["amplitude_m"] < amplitude:
            rows[key] = row
    order = {dof: n for n, dof in enumerate(curves)}
    return sorted(rows.values(), key=lambda r: (r["near_speed_rad_s"], order[r["dof"]]))
