r"""A design in pad motion (issue 20 item 5): the actuation itself, d0, Ω_ex and the pads' relative phase, chosen
to lower a critical's peak, searched with the linear periodic model and verified on the nonlinear film.

Search.  Over a grid of Ω_ex (the allowed range) × d0 (up to ``amplitude_max`` c, the same fraction of each
bearing's clearance) × phase patterns (``together``: every pad in phase; ``opposed``: alternate pads of a bearing
half a period apart), each bearing's Reynolds pad-motion coefficients K(τ), C(τ) and the force the pads induce
(:func:`~antiresonance.bearings.pad_motion.pad_motion`, at the design speed Ω_d) drive a TTMM run-up of the line on
its films' linear speed tables through Ω_d (±``WINDOW``); the objective is the largest orbit of the output there.

Verification.  The ``verify`` best points of the search and the unmodulated line, run up on the nonlinear film
of moving pads (:mod:`antiresonance.analysis.transient.film_stepper`) over a wider window (``VERIFY``): the
critical's peak before and after, the largest orbit outside ±15 % of Ω_d (a sideband), the thinnest film.  The
chosen point is the verified one with the lowest nonlinear peak; it is ``recommended`` only when the nonlinear
film confirms a lower peak than the unmodulated line's and the run is stable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...bearings.equilibrium import bearing_coefficients
from ...bearings.excitation import Excitation
from ...bearings.pad_motion import pad_motion
from ...bearings.periodic import PeriodicCoefficients
from ...bearings.reynolds import FilmModel
from ...errors import require
from ..linear.peaks import peak_in
from ..transient.film_stepper import PadMotion, film_run_up, film_stepper
from ..transient.stepper import RunUp
from ..transient.ttmm import ttmm_run_up

PATTERNS = ("together", "opposed")
WINDOW = 0.2  # search run-ups over (1 ± WINDOW) Ω_d
VERIFY = (0.6, 1.6)  # × Ω_d: the verifying run-ups
BAND = 0.15  # the critical's peak lies within ±BAND Ω_d
HARMONICS = 4
PHASES = 32


def pattern_phases(pattern: str, pads: int) -> tuple[float, ...]:
    """Phases (degrees) of a bearing's ``pads`` for ``pattern``."""
    require(pattern in PATTERNS, "pattern", pattern, f"must be one of {', '.join(PATTERNS)}")
    return tuple(0.0 if pattern == "together" or k % 2 == 0 else 180.0 for k in range(pads))


@dataclass(frozen=True)
class PadDesignProblem:
    """Ω_ex in [``omega_ex_low``, ``omega_ex_high``] rad/s (``n_omega`` points), d0 up to ``amplitude_max`` c
    (``n_amplitude`` points), the phase ``patterns``, for the critical at ``speed`` (rad/s) of ``output``."""

    speed: float
    omega_ex_low: float
    omega_ex_high: float
    output: str
    amplitude_max: float = 0.1
    n_omega: int = 8
    n_amplitude: int = 3
    patterns: tuple[str, ...] = PATTERNS
    verify: int = 3

    def __post_init__(self) -> None:
        require(0 < self.omega_ex_low < self.omega_ex_high, "omega_ex_range", (self.omega_ex_low, self.omega_ex_high),
                "need 0 < A < B rad/s")
        require(math.isfinite(self.amplitude_max) and 0 < self.amplitude_max < 0.5, "pad_amplitude_max",
                self.amplitude_max, "must be in (0, 0.5) of the clearance (the paper: 1-10 %)")
        require(self.n_omega >= 2 and self.n_amplitude >= 1, "pad_grid", (self.n_omega, self.n_amplitude),
                "need N ≥ 2 Ω_ex and M ≥ 1 amplitudes")
        require(isinstance(self.verify, int) and self.verify >= 1, "pad_candidates", self.verify, "need N ≥ 1")
        for pattern in self.patterns:
            pattern_phases(pattern, 1)


def _peak(result, output: str, speed: float) -> float:
    curves = result.curves()
    return float(peak_in(result.speeds, curves[output], (1 - BAND) * speed, (1 + BAND) * speed)[1])


def _sideband(result, output: str, speed: float) -> float | None:
    outside = np.abs(result.speeds / speed - 1) > BAND
    values = result.curves()[output][outside]
    return float(values.max()) if values.size else None


def design_pad_motion(line, setup, problem: PadDesignProblem, acceleration: float, control, progress=None) -> dict:
    """Search and verify (module docstring); ``setup`` a :class:`~antiresonance.io.film_models.FilmSetup` of
    ``line``; ``progress`` (a callable, optional) gets the fraction of the search done.  Returns ``{"pad_motion",
    "verified", "recommended", "candidates", "search"}``."""
    speed = problem.speed
    films = [FilmModel(geometry, grid) for geometry, grid in setup.geometries]
    statics = [bearing_coefficients(film, speed, load) for film, load in zip(films, setup.loads)]
    window = RunUp((1 - WINDOW) * speed, (1 + WINDOW) * speed, acceleration)
    criticals = [("design speed", speed)]
    reference = _peak(ttmm_run_up(setup.linear_line, Excitation(), window, control, criticals=criticals),
                      problem.output, speed)
    candidates = []
    omegas = np.linspace(problem.omega_ex_low, problem.omega_ex_high, problem.n_omega)
    amplitudes = problem.amplitude_max * np.arange(1, problem.n_amplitude + 1) / problem.n_amplitude
    total, done = len(omegas) * len(amplitudes) * len(problem.patterns), 0
    for pattern in problem.patterns:
        phases = [pattern_phases(pattern, len(film.bearing.pads)) for film in films]
        for omega_ex in omegas:
            for amplitude in amplitudes:
                motions = [pad_motion(film, speed, load, float(amplitude), float(omega_ex), PHASES, static,
                                      np.radians(phase))
                           for film, load, static, phase in zip(films, setup.loads, statics, phases)]
                law = PeriodicCoefficients.from_pad_motion(motions, HARMONICS, induced_force=True)
                run = ttmm_run_up(setup.linear_line, law, window, control, criticals=criticals)
                peak = _peak(run, problem.output, speed)
                candidates.append({"pattern": pattern, "phases_deg": [list(p) for p in phases],
                                   "omega_ex_rad_s": float(omega_ex), "amplitude_over_clearance": float(amplitude),
                                   "critical_peak_m": peak, "change_percent": (peak / reference - 1) * 100,
                                   "stable": run.stable})
                done += 1
                if progress is not None:
                    progress(done / total)
    usable = [c for c in candidates if c["stable"] and math.isfinite(c["critical_peak_m"])]
    ranked = sorted(usable or candidates, key=lambda c: c["critical_peak_m"])[:problem.verify]
    runup = RunUp(VERIFY[0] * speed, VERIFY[1] * speed, acceleration)
    # one reduction for the unmodulated line and every candidate: its modes cover the top of the searched Ω_ex
    base = film_stepper(line, Excitation(0.0, problem.omega_ex_high), "nonlinear", setup.tables, runup)
    before = film_run_up(base, runup, control)
    checks = [(_verify(setup, problem, c, runup, control, base, before), c) for c in ranked]
    for check, candidate in checks:
        candidate["nonlinear_critical_peak_m"] = check["critical_peak_m"]
    verified, best = min(checks, key=lambda pair: pair[0]["critical_peak_m"] if pair[0]["stable"] else math.inf)
    clearance = min(geometry.clearance for geometry, _ in setup.geometries)
    pad = {"amplitude_m": best["amplitude_over_clearance"] * clearance,
           "amplitude_over_clearance": best["amplitude_over_clearance"], "omega_ex_rad_s": best["omega_ex_rad_s"],
           "phases_deg": best["phases_deg"], "pattern": best["pattern"],
           "linear_critical_peak_m": best["critical_peak_m"], "linear_critical_peak_unmodulated_m": reference}
    recommended = verified["critical_peak_m"] < verified["critical_peak_unmodulated_m"] and verified["stable"]
    edge = best["omega_ex_rad_s"] in (omegas[0], omegas[-1]) or best["amplitude_over_clearance"] == amplitudes[-1]
    return {"pad_motion": pad, "verified": verified, "recommended": bool(recommended), "on_range_edge": bool(edge),
            "candidates": candidates,
            "search": {"speed_rad_s": speed, "output": problem.output, "window_rad_s": [window.speed_start,
                                                                                          window.speed_end],
                       "omega_ex_rad_s": omegas.tolist(), "amplitudes_over_clearance": amplitudes.tolist(),
                       "patterns": list(problem.patterns), "verified_candidates": len(checks)}}


def _verify(setup, problem, best, runup, control, base, before) -> dict:
    """The nonlinear run-up at candidate ``best`` beside the unmodulated one (``base``, its run ``before``)."""
    speed = problem.speed
    stepper = base.with_pad_motion([
        PadMotion(best["amplitude_over_clearance"] * geometry.clearance, best["omega_ex_rad_s"], tuple(p))
        for (geometry, _), p in zip(setup.geometries, best["phases_deg"])])
    after = film_run_up(stepper, runup, control)
    return {"film": "nonlinear", "window_rad_s": [runup.speed_start, runup.speed_end],
            "critical_peak_m": _peak(after, problem.output, speed),
            "critical_peak_unmodulated_m": _peak(before, problem.output, speed),
            "largest_sideband_m": _sideband(after, problem.output, speed),
            "min_film_thickness_m": min(row["min_film_thickness_m"] for row in after.film["bearings"]),
            "max_eccentricity_ratio": max(row["max_eccentricity_ratio"] for row in after.film["bearings"]),
            "stable": bool(after.stable), "verdict": after.verdict, "message": after.message}

