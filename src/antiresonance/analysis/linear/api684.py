r"""API 684 unbalance-response assessment: amplification factors and separation margins of the critical speeds.

For each refined peak of the steady unbalance response (:mod:`antiresonance.analysis.linear.peaks`) at each
probe (:func:`probe_assessment`, :mod:`antiresonance.analysis.linear.probes`: by default each output station's
vertical ``<station>_y``, horizontal ``<station>_z`` and orbit major semi-axis ``<station>_r``, the largest
reading a probe of any orientation would give; :func:`assessment` reads given dofs of a response):

* **Amplification factor** by the half-power method (API Standard 684, 2nd ed., 2005, the lateral-analysis
  chapter; API Standard 617, 8th ed., 2014, Part 1, lateral analysis): :math:`AF = N_{c}/(N_2 - N_1)`, with :math:`N_1 < N_c < N_2` the speeds where the amplitude is
  :math:`A_{peak}/\sqrt2`, going out from the refined peak (found on the analytic response: bracketed on the
  grid, narrowed on :data:`ZOOM` speeds of the bracketing interval, then solved by Brent's method).  A half-power point beyond the
  sweep is looked for on the analytic response beyond it, down to :math:`N_c/`:data:`EXTENSION` and up to
  :data:`EXTENSION` :math:`N_c`.  Where the curve still does not fall to :math:`A_{peak}/\sqrt2` on one side
  (it rises again first: another peak overlaps; or not within those speeds), the AF is *not determined*: the
  row says why (``amplification_factor_status``) and is held to the largest margin any AF requires
  (:data:`MAX_REQUIRED`: 16 % below, 26 % above the range), so an unknown AF never passes a close critical.
* **Separation margin** from the operating range :math:`[N_{min}, N_{max}]` (minimum operating speed and maximum
  continuous speed): :math:`SM = 100\,(N_{min} - N_c)/N_{min}` for a critical below the range,
  :math:`SM = 100\,(N_c - N_{max})/N_{max}` above it, and the larger (negative) of the two inside it.
* **Required margin** (API 617 7th ed., 2002, and 8th ed., 2014, Part 1, separation-margin rule, restated in
  API 684 2nd ed.; written here from the published rule, the standards themselves are not in this repository):
  none when :math:`AF < 2.5` (critically damped, both half-power points found); otherwise
  :math:`SM_{req} = \min\bigl(16,\ 17\,(1 - 1/(AF - 1.5))\bigr)\ \%` for a critical below the minimum operating
  speed and :math:`SM_{req} = \min\bigl(26,\ 10 + 17\,(1 - 1/(AF - 1.5))\bigr)\ \%` above the maximum continuous
  speed (inside the range: the rule of the nearer edge).  A row passes when no margin is required or
  :math:`SM \ge SM_{req}`.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
from scipy.optimize import brentq

CRITICALLY_DAMPED_AF = 2.5
ZOOM = 17
HALF_POWER = 1.0 / math.sqrt(2.0)
EXTENSION = 4.0  # a half-power point beyond the sweep is looked for down to N_c / 4 and up to 4 N_c
EXTENSION_POINTS = 401
MAX_REQUIRED = {True: 16.0, False: 26.0}  # the largest margin any AF requires, below / above the range, %
OVERLAP = "another peak overlaps"  # why a half-power point is not found: the curve rises again first


def required_separation_margin(amplification_factor: float | None, below: bool) -> float:
    """API 617 / API 684 required separation margin, % (module docstring); 0 for AF < 2.5 (and for None: the
    caller holds an undetermined AF to :data:`MAX_REQUIRED`)."""
    if amplification_factor is None or amplification_factor < CRITICALLY_DAMPED_AF:
        return 0.0
    base = 17.0 * (1.0 - 1.0 / (amplification_factor - 1.5))
    return min(16.0, base) if below else min(26.0, 10.0 + base)


def separation_margin(critical: float, speed_min: float, speed_max: float) -> tuple[float, bool]:
    """(SM %, whether the below-range rule applies) of a critical speed against the operating range."""
    below = 100.0 * (speed_min - critical) / speed_min if speed_min > 0 else -math.inf
    above = 100.0 * (critical - speed_max) / speed_max
    return max(below, above), below >= above


def _falls_to(speeds, values, target, evaluate, dof) -> tuple[float | None, str | None]:
    """(speed, None) where ``values`` along ``speeds`` (ordered away from the peak, the peak first) first fall
    to ``target``; (None, why) where they rise again first or never fall."""
    for j in range(speeds.size - 1):
        if values[j + 1] > values[j]:  # rising again before falling to the target: overlapping peaks
            return None, OVERLAP
        if values[j + 1] <= target:
            zoom = np.linspace(speeds[j], speeds[j + 1], ZOOM)
            fine = np.asarray(evaluate(np.sort(zoom))[dof])
            if zoom[-1] < zoom[0]:
                fine = fine[::-1]
            below = np.flatnonzero(fine <= target)
            if below.size == 0 or below[0] == 0:
                return float(zoom[0 if below.size else -1]), None
            i = below[0]
            return float(brentq(lambda speed: float(evaluate(np.array([speed]))[dof][0]) - target, zoom[i - 1],
                                zoom[i], xtol=1e-12 * abs(zoom[i]), rtol=1e-12)), None
    return None, "the curve does not fall to it"


def _half_power_side(speeds, values, peak, target, step, evaluate, dof) -> tuple[float | None, str | None]:
    """(speed, None) where the curve first falls to ``target`` going from the ``peak`` (speed, amplitude) in
    direction ``step``, along the grid and then, past its end, on the analytic response beyond it (module
    docstring); (None, why) where it does not."""
    peak_speed, peak_amplitude = peak
    away = np.flatnonzero(speeds > peak_speed) if step > 0 else np.flatnonzero(speeds < peak_speed)[::-1]
    found, why = _falls_to(np.concatenate([[peak_speed], speeds[away]]),
                           np.concatenate([[peak_amplitude], values[away]]), target, evaluate, dof)
    if found is not None or why == OVERLAP:
        return found, why
    edge = speeds[away[-1]] if away.size else peak_speed
    limit = peak_speed * EXTENSION if step > 0 else peak_speed / EXTENSION
    if (limit - edge) * step > 0:  # the analytic response beyond the grid, up to the extension's limit
        beyond = np.linspace(edge, limit, EXTENSION_POINTS)
        found, why = _falls_to(beyond, np.asarray(evaluate(np.sort(beyond))[dof])[:: 1 if step > 0 else -1],
                               target, evaluate, dof)
    if found is None and why != OVERLAP:
        why = f"{why} between {min(peak_speed, limit):.4g} and {max(peak_speed, limit):.4g} rad/s"
    return found, why


def half_power_points(speeds, values, peak_speed, peak_amplitude, evaluate, dof) -> tuple[tuple, tuple]:
    """((N1, why), (N2, why)) of a peak: the speeds below and above it where the amplitude is peak/√2, each
    with None and the reason where it is not found."""
    speeds, values = np.asarray(speeds), np.asarray(values)
    target, peak = HALF_POWER * peak_amplitude, (peak_speed, peak_amplitude)
    return (_half_power_side(speeds, values, peak, target, -1, evaluate, dof),
            _half_power_side(speeds, values, peak, target, +1, evaluate, dof))


def assessment(response, evaluate: Callable[[np.ndarray], dict[str, np.ndarray]], operating: tuple[float, float],
               dofs=None) -> list[dict]:
    """API 684 rows (module docstring) for the peaks of ``response`` at ``dofs`` (default every ``*_r``).

    ``evaluate``: speeds (rad/s) → dof → amplitude (m), the analytic response of the same model."""
    wanted = (lambda dof: dof.endswith("_r")) if dofs is None else (lambda dof: dof in dofs)
    peaks = [peak for peak in response.peaks if wanted(peak["dof"])]
    return peak_rows(peaks, response.speeds, response.curves(), evaluate, operating)


def probe_assessment(response, phasors: Callable[[np.ndarray], np.ndarray], operating: tuple[float, float],
                     probes=None) -> list[dict]:
    """API 684 rows per probe (:mod:`~antiresonance.analysis.linear.probes`; default: each output station's
    vertical, horizontal and major-semi-axis readings), each row with its ``probe`` (station, orientation).

    The peaks of each probe's reading are refined on the analytic response
    (:func:`~antiresonance.analysis.linear.peaks.refined_peaks`) and labelled with the critical speeds of
    ``response``'s own peaks; ``phasors``: speeds (rad/s) → station phasors (speed, station, y|z), m, of the same
    model.  A split critical gives one row per direction where each direction carries its own peak."""
    from .peaks import refined_peaks
    from .probes import default_probes, probe_curves

    probes = list(probes or default_probes(response.station_names))
    names = response.station_names

    def evaluate(at):
        return probe_curves(probes, names, phasors(np.asarray(at, dtype=float)))

    curves = probe_curves(probes, names, response.complex_response)
    criticals = sorted({(p["near"], p["near_speed_rad_s"]) for p in response.peaks}, key=lambda c: c[1])
    rows = peak_rows(refined_peaks(response.speeds, curves, evaluate, criticals), response.speeds, curves,
                     evaluate, operating)
    by_name = {probe.name: probe for probe in probes}
    return [{**row, "probe": {"station": by_name[row["dof"]].station,
                              "orientation": by_name[row["dof"]].orientation}} for row in rows]


def peak_rows(peaks, speeds, curves, evaluate, operating: tuple[float, float]) -> list[dict]:
    """One API 684 row per peak (``dof``, ``near``, ``speed_rad_s``, ``amplitude_m``) of the amplitude
    ``curves`` (dof → values over ``speeds``), half-power points searched on ``evaluate``."""
    speed_min, speed_max = operating
    rows = []
    for peak in peaks:
        dof = peak["dof"]
        (n1, why1), (n2, why2) = half_power_points(speeds, curves[dof], peak["speed_rad_s"],
                                                   peak["amplitude_m"], evaluate, dof)
        factor = None if n1 is None or n2 is None or n2 <= n1 else peak["speed_rad_s"] / (n2 - n1)
        margin, below = separation_margin(peak["speed_rad_s"], speed_min, speed_max)
        if factor is None:  # not determined: held to the largest margin any AF requires (module docstring)
            reasons = [f"{side} half-power point: {why}" for side, why in (("lower", why1), ("upper", why2)) if why]
            status, required = "not determined: " + "; ".join(reasons), MAX_REQUIRED[below]
        else:
            status, required = "determined", required_separation_margin(factor, below)
        rows.append({"dof": dof, "near": peak["near"], "speed_rad_s": peak["speed_rad_s"],
                     "amplitude_m": peak["amplitude_m"], "half_power_rad_s": [n1, n2],
                     "amplification_factor": factor, "amplification_factor_status": status,
                     "separation_margin_pct": margin, "required_separation_margin_pct": required,
                     "pass": bool(required == 0.0 or margin >= required)})
    return rows
