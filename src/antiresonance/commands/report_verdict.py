"""The verdict block at the top of the design-review report: one row per acceptance check, each naming the
section that holds its numbers.

=====================================  ===========================================================================
check                                  passes when
=====================================  ===========================================================================
critical speeds and separation         no critical speed of the Campbell diagram (ζ < 1/√2) lies inside the
                                       operating range
API 684 amplification and margins      every API 684 row (per probe) passes its required separation margin
stability (API 684 Level I style)      the least log decrement over the operating range is ≥ 0.1 ("marginal":
                                       0 to 0.1, which is not a pass; "unstable": < 0)
clearance                              the steady unbalance orbit (0-pk major semi-axis) at every station with a
                                       bearing clearance stays ≤ :data:`CLEARANCE_FRACTION` of the radial
                                       clearance over the speed range (API 617's 75 % of the running clearance,
                                       applied to the model's unbalance), and a run-up, when run, did not stop
                                       at its amplitude limit (a growing run is the stability check's)
=====================================  ===========================================================================

A check without its data (no operating range, no bearing clearance in the model) says ``not assessed`` and
why; the overall verdict is ``fail`` when any check fails, else ``marginal`` when one is marginal (exit status 0,
as ``stability`` gives a marginal verdict), ``pass`` when every assessed check passes.
"""

from __future__ import annotations

import math

import numpy as np

CLEARANCE_FRACTION = 0.75
PASS, FAIL, MARGINAL, NOT_ASSESSED = "pass", "fail", "marginal", "not assessed"


def _row(check: str, verdict: str, detail: str, section: str) -> dict:
    return {"check": check, "verdict": verdict, "detail": detail, "section": section}


def separation_row(diagram, operating, unit, section: str) -> dict:
    """Critical speeds of the Campbell diagram inside the operating range, or the nearest one and its margin."""
    name, factor = unit
    check = "critical speeds and separation"
    if not operating:
        return _row(check, NOT_ASSESSED, "no operating range ([operating] or --operating-range)", section)
    low, high = operating
    speeds = [r["speed_rad_s"] for r in diagram.critical_speeds]
    inside = [s for s in speeds if low <= s <= high]
    if inside:
        return _row(check, FAIL, f"{len(inside)} critical speed(s) inside the operating range {low / factor:.0f}–"
                                 f"{high / factor:.0f} {name}: " + ", ".join(f"{s / factor:.0f}" for s in inside)
                    + f" {name}", section)
    if not speeds:
        return _row(check, PASS, "no critical speed on the Campbell diagram's speed range", section)
    margins = [(100 * (low - s) / low if s < low else 100 * (s - high) / high, s) for s in speeds if low > 0]
    margin, nearest = min(margins) if margins else (math.inf, speeds[0])
    return _row(check, PASS, f"none inside {low / factor:.0f}–{high / factor:.0f} {name}; nearest "
                             f"{nearest / factor:.0f} {name}, {margin:.1f} % away", section)


def api_row(api, operating, section: str) -> dict:
    """Every API 684 row's pass, the worst row named."""
    check = "API 684 amplification factors and separation margins"
    if not operating:
        return _row(check, NOT_ASSESSED, "no operating range", section)
    if not api:
        return _row(check, PASS, "no response peak on the swept speeds", section)
    worst = min(api, key=lambda r: r["separation_margin_pct"] - r["required_separation_margin_pct"])
    failed = [r for r in api if not r["pass"]]
    undetermined = sum(r["amplification_factor"] is None for r in api)
    factor = "AF not determined" if worst["amplification_factor"] is None else f"AF {worst['amplification_factor']:.1f}"
    detail = (f"{len(failed)} of {len(api)} rows fail; " if failed else f"all {len(api)} rows pass; ") + \
        (f"worst {worst['dof']} at {worst['speed_rad_s']:.1f} rad/s: {factor}, SM {worst['separation_margin_pct']:.1f} "
         f"% vs required {worst['required_separation_margin_pct']:.1f} %")
    if undetermined:
        detail += f"; {undetermined} AF not determined (held to the largest required margin)"
    return _row(check, FAIL if failed else PASS, detail, section)


def stability_row(stability, section: str) -> dict:
    """The Level I style verdict of :class:`~antiresonance.analysis.linear.stability.StabilityResult`."""
    verdict = {"stable": PASS, "marginal": MARGINAL, "unstable": FAIL}.get(stability.verdict, FAIL)
    return _row("stability (API 684 Level I style)", verdict, stability.message(), section)


def clearance_row(stations, response, runup, section: str) -> dict:
    """Steady orbit against each station's radial clearance (module table), and the run-up's stop."""
    check = "clearance"
    known = [(k, s) for k, s in enumerate(stations) if math.isfinite(s.clearance)]
    parts, verdict = [], PASS
    if known:
        ratios = []
        for k, station in known:
            s = list(response.station_names).index(station.name)
            orbit = response.amplitude[:, s, 2]
            j = int(np.argmax(orbit))
            ratios.append((orbit[j] / station.clearance, station.name, float(response.speeds[j])))
        ratio, name, at = max(ratios)
        verdict = PASS if ratio <= CLEARANCE_FRACTION else FAIL
        parts.append(f"largest steady orbit {100 * ratio:.1f} % of the radial clearance at {name} "
                     f"({at:.1f} rad/s; limit {100 * CLEARANCE_FRACTION:.0f} %)")
    if runup is not None and runup.verdict == "amplitude limit":
        verdict = FAIL
        parts.append(f"run-up: {runup.message}")
    if not parts:
        return _row(check, NOT_ASSESSED, "no bearing clearance in the model (bearing clearance / geometry)", section)
    return _row(check, verdict, "; ".join(parts), section)


def overall(rows) -> str:
    """``fail`` when a check fails, else ``marginal`` when one is marginal (not a pass: API 684 asks δ ≥ 0.1),
    else ``pass`` (checks not assessed are listed, not passed)."""
    verdicts = {r["verdict"] for r in rows}
    return FAIL if FAIL in verdicts else MARGINAL if MARGINAL in verdicts else PASS
