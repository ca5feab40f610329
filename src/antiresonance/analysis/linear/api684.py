r"""API 684 unbalance-response assessment: amplification factors and separation margins of the critical speeds.

For each refined peak of the steady unbalance response (:mod:`antiresonance.analysis.linear.peaks`) at the
orbit's major semi-axis of each output station (``<station>_r``, the largest reading a probe of any orientation
would give):

* **Amplification factor** by the half-power method (API Standard 684, 2nd ed., 2005, the lateral-analysis
  chapter; API Standard 617, 8th ed., 2014, Part 1, lateral analysis): :math:`AF = N_{c}/(N_2 - N_1)`, with :math:`N_1 < N_c < N_2` the speeds where the amplitude is
  :math:`A_{peak}/\sqrt2` (found on the analytic response: bracketed on the grid, then located on
  :data:`ZOOM` speeds of the bracketing interval by linear interpolation).  Where the curve does not fall to
  :math:`A_{peak}/\sqrt2` on one side before rising again (or before the end of the speeds), the peak is too broad
  for the method and is reported without AF and treated as critically damped.
* **Separation margin** from the operating range :math:`[N_{min}, N_{max}]` (minimum operating speed and maximum
  continuous speed): :math:`SM = 100\,(N_{min} - N_c)/N_{min}` for a critical below the range,
  :math:`SM = 100\,(N_c - N_{max})/N_{max}` above it, and the larger (negative) of the two inside it.
* **Required margin** (API 617 7th ed., 2002, and 8th ed., 2014, Part 1, separation-margin rule, restated in
  API 684 2nd ed.; written here from the published rule, the standards themselves are not in this repository):
  none when :math:`AF < 2.5` (critically damped); otherwise
  :math:`SM_{req} = \min\bigl(16,\ 17\,(1 - 1/(AF - 1.5))\bigr)\ \%` for a critical below the minimum operating
  speed and :math:`SM_{req} = \min\bigl(26,\ 10 + 17\,(1 - 1/(AF - 1.5))\bigr)\ \%` above the maximum continuous
  speed (inside the range: the rule of the nearer edge).  A row passes when no margin is required or
  :math:`SM \ge SM_{req}`.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

CRITICALLY_DAMPED_AF = 2.5
ZOOM = 17
HALF_POWER = 1.0 / math.sqrt(2.0)


def required_separation_margin(amplification_factor: float | None, below: bool) -> float:
    """API 617 / API 684 required separation margin, % (module docstring); 0 for AF < 2.5 or no AF."""
    if amplification_factor is None or amplification_factor < CRITICALLY_DAMPED_AF:
        return 0.0
    base = 17.0 * (1.0 - 1.0 / (amplification_factor - 1.5))
    return min(16.0, base) if below else min(26.0, 10.0 + base)


def separation_margin(critical: float, speed_min: float, speed_max: float) -> tuple[float, bool]:
    """(SM %, whether the below-range rule applies) of a critical speed against the operating range."""
    below = 100.0 * (speed_min - critical) / speed_min if speed_min > 0 else -math.inf
    above = 100.0 * (critical - speed_max) / speed_max
    return max(below, above), below >= above


def _half_power_side(speeds, values, k, target, step, evaluate, dof) -> float | None:
    """Speed where the curve first falls to ``target`` going from grid index k in direction ``step``."""
    j = k
    while 0 <= j + step < speeds.size:
        if values[j + step] > values[j]:  # rising again before falling to the target: overlapping peaks
            return None
        if values[j + step] <= target:
            lo, hi = sorted((speeds[j], speeds[j + step]))
            zoom = np.linspace(lo, hi, ZOOM)
            fine = np.asarray(evaluate(zoom)[dof])
            if step < 0:
                zoom, fine = zoom[::-1], fine[::-1]
            below = np.flatnonzero(fine <= target)
            if below.size == 0 or below[0] == 0:
                return float(zoom[0 if below.size else -1])
            i = below[0]
            return float(np.interp(target, [fine[i], fine[i - 1]], [zoom[i], zoom[i - 1]]))
        j += step
    return None


def half_power_points(speeds, values, peak_speed, peak_amplitude, evaluate, dof) -> tuple[float | None, ...]:
    """(N1, N2) of a peak: the speeds below and above it where the amplitude is peak/√2."""
    speeds, values = np.asarray(speeds), np.asarray(values)
    k = int(np.argmin(np.abs(speeds - peak_speed)))
    target = HALF_POWER * peak_amplitude
    return (_half_power_side(speeds, values, k, target, -1, evaluate, dof),
            _half_power_side(speeds, values, k, target, +1, evaluate, dof))


def assessment(response, evaluate: Callable[[np.ndarray], dict[str, np.ndarray]], operating: tuple[float, float],
               dofs=None) -> list[dict]:
    """API 684 rows (module docstring) for the peaks of ``response`` at ``dofs`` (default every ``*_r``).

    ``evaluate``: speeds (rad/s) → dof → amplitude (m), the analytic response of the same model."""
    speed_min, speed_max = operating
    curves = response.curves()
    rows = []
    for peak in response.peaks:
        dof = peak["dof"]
        if (dofs is None and not dof.endswith("_r")) or (dofs is not None and dof not in dofs):
            continue
        n1, n2 = half_power_points(response.speeds, curves[dof], peak["speed_rad_s"], peak["amplitude_m"],
                                   evaluate, dof)
        factor = None if n1 is None or n2 is None or n2 <= n1 else peak["speed_rad_s"] / (n2 - n1)
        margin, below = separation_margin(peak["speed_rad_s"], speed_min, speed_max)
        required = required_separation_margin(factor, below)
        rows.append({"dof": dof, "near": peak["near"], "speed_rad_s": peak["speed_rad_s"],
                     "amplitude_m": peak["amplitude_m"], "half_power_rad_s": [n1, n2],
                     "amplification_factor": factor, "separation_margin_pct": margin,
                     "required_separation_margin_pct": required,
                     "pass": bool(required == 0.0 or margin >= required)})
    return rows
