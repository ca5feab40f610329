r"""Sideband (combination) resonances of a modulated run-up: where :math:`\Omega \pm \Omega_{ex}` meets a
natural frequency.

With the bearings modulated at Ω_ex, the unbalance force at Ω drives the rotor also at the combination
frequencies :math:`\Omega \pm \Omega_{ex}` (and at :math:`|\Omega - \Omega_{ex}|` for Ω < Ω_ex).  A lightly
damped mode k of natural frequency :math:`\omega_k(\Omega)` resonates at the speeds where

.. math::

    \Omega + \Omega_{ex} = \omega_k(\Omega) \qquad\text{or}\qquad |\Omega - \Omega_{ex}| = \omega_k(\Omega),

found here on the tracked Campbell lines (:func:`~antiresonance.analysis.linear.campbell.campbell`, linear between
its speeds).  :func:`sideband_peaks` then names the run-up's response at each such speed: the largest orbit
radius of a station within ``WINDOW`` of it, beside the same window of an unmodulated run-up, so that a
sideband the modulation really excites stands out by its ratio.
"""

from __future__ import annotations

import numpy as np

from ..linear.peaks import peak_in

WINDOW = 0.03  # relative half-width of the speed window searched around each combination speed


def sideband_crossings(campbell, omega_ex: float, speed_low: float, speed_high: float) -> list[dict]:
    """Speeds in [speed_low, speed_high] (rad/s) where Ω + Ω_ex or |Ω − Ω_ex| equals a tracked natural
    frequency: rows {"combination", "mode", "whirl", "speed_rad_s", "frequency_rad_s"}, by speed."""
    rows = []
    speeds = campbell.speeds
    for m in range(campbell.frequencies.shape[1]):
        omega = campbell.frequencies[:, m]
        for label, excitation in (("Ω + Ω_ex", speeds + omega_ex), ("|Ω − Ω_ex|", np.abs(speeds - omega_ex))):
            gap = excitation - omega
            for k in np.flatnonzero(np.sign(gap[:-1]) * np.sign(gap[1:]) < 0):
                f = gap[k] / (gap[k] - gap[k + 1])
                speed = float(speeds[k] + f * (speeds[k + 1] - speeds[k]))
                if speed_low <= speed <= speed_high:
                    rows.append({"combination": f"{label} = ω_{m + 1}", "mode": m + 1,
                                 "whirl": str(campbell.whirl[k if f < 0.5 else k + 1, m]), "speed_rad_s": speed,
                                 "frequency_rad_s": float(omega[k] + f * (omega[k + 1] - omega[k]))})
    return sorted(rows, key=lambda row: row["speed_rad_s"])


def sideband_peaks(crossings: list[dict], modulated, unmodulated, dof: str) -> list[dict]:
    """Each crossing with the modulated run-up's largest ``dof`` amplitude near it ("amplitude_m", at
    "peak_speed_rad_s") and the unmodulated run-up's in the same window ("unmodulated_m", "ratio")."""
    rows = []
    for row in crossings:
        window = (row["speed_rad_s"] * (1 - WINDOW), row["speed_rad_s"] * (1 + WINDOW))
        at, amplitude = peak_in(modulated.speeds, modulated.curves()[dof], *window)
        reference = peak_in(unmodulated.speeds, unmodulated.curves()[dof], *window)[1]
        ratio = amplitude / reference if reference > 0 else float("nan")
        rows.append({**row, "dof": dof, "peak_speed_rad_s": at, "amplitude_m": amplitude, "unmodulated_m": reference,
                     "ratio": ratio})
    return rows
