"""Peaks of amplitude-vs-speed curves near the critical speeds.

For each critical speed ω_c the peak is the largest amplitude within the window
[ω_c (1 - window), ω_c (1 + window)]; ``interior`` says whether it is a true local maximum rather than the
window's edge (a curve still rising or falling there).  For smooth curves sampled on a grid (the steady
response) ``refine=True`` places an interior peak at the vertex of the parabola through it and its two
neighbours.
"""

from __future__ import annotations

import numpy as np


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
