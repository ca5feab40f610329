r"""A design in pad motion (issue 20 item 5): the actuation itself, d0, Ω_ex and the pads' relative phase, chosen
to lower a critical's peak, searched with the linear periodic model and verified on the nonlinear film.

The linear pad-motion model.  Each bearing's Reynolds pad-motion coefficients K(τ), C(τ) and the force the pads
induce (:func:`~antiresonance.bearings.pad_motion.pad_motion`, at the design speed Ω_d, the film linearised at its
static equilibrium there) drive a run-up through Ω_d (±``WINDOW``); the objective is the largest orbit of the
output there (within ±``BAND``).  A shaft line runs up by TTMM on its films' linear speed tables; a Jeffcott rotor
(its two bearings alike: one film, moving its pads alike) by the film run-up's linear law, the film linearised at
each speed with the pads' harmonics about it (:meth:`~antiresonance.analysis.transient.film_stepper.FilmRK4.
with_linear_pad_motion`).

Search.  A grid of Ω_ex (the allowed range) × d0 (up to ``amplitude_max`` c, the same fraction of each bearing's
clearance) × symmetric phase patterns (``together``: every pad in phase; ``opposed``: alternate pads of a bearing
half a period apart).  With the pattern ``free`` every pad's phase is free: from the best grid point (of the
symmetric patterns asked for, or of both when ``free`` is asked alone) a compass search (:func:`free_search`)
moves the phase of every pad but the line's first (the reference, at 0°) in [0, 360), Ω_ex within its range and
d0 within [``amplitude_max``/10, ``amplitude_max``], one coordinate at a time by ± a step (90° for a phase, half
the grid's spacing for Ω_ex and d0), keeping a move only when it lowers the peak, halving the steps after a sweep
without one; it stops after ``free_budget`` run-ups or when the phase step falls below ``MIN_PHASE_STEP``.  It never
ends above its start, and its point joins the grid's as the ``free`` candidate.

Verification.  The ``verify`` best points of the search and the unmodulated rotor, run up on the nonlinear film
of moving pads (:mod:`antiresonance.analysis.transient.film_stepper`) over a wider window (``VERIFY``): the
critical's peak before and after, the largest orbit outside ±15 % of Ω_d (a sideband), the thinnest film.  The
chosen point is the verified one with the lowest nonlinear peak; it is ``recommended`` only when the nonlinear
film confirms a lower peak than the unmodulated rotor's and the run is stable.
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
from ...errors import InputError, require
from ...models.jeffcott import JeffcottRotor
from ..linear.peaks import peak_in
from ..transient.film_stepper import PadMotion, film_run_up, film_stepper
from ..transient.stepper import RunUp
from ..transient.ttmm import ttmm_run_up

PATTERNS = ("together", "opposed")  # the symmetric patterns
FREE = "free"  # every pad's phase free (module docstring)
WINDOW = 0.2  # search run-ups over (1 ± WINDOW) Ω_d
VERIFY = (0.6, 1.6)  # × Ω_d: the verifying run-ups
BAND = 0.15  # the critical's peak lies within ±BAND Ω_d
HARMONICS = 4
PHASES = 32
FREE_BUDGET = 30  # run-ups of the free-phase search
MIN_PHASE_STEP = 2.0  # degrees: the free-phase search stops when its phase step falls below this
MIN_AMPLITUDE = 0.1  # × amplitude_max: the smallest d0 of the free-phase search


def pattern_phases(pattern: str, pads: int) -> tuple[float, ...]:
    """Phases (degrees) of a bearing's ``pads`` for the symmetric ``pattern``."""
    require(pattern in PATTERNS, "pattern", pattern, f"must be one of {', '.join(PATTERNS)}")
    return tuple(0.0 if pattern == "together" or k % 2 == 0 else 180.0 for k in range(pads))


@dataclass(frozen=True)
class PadDesignProblem:
    """Ω_ex in [``omega_ex_low``, ``omega_ex_high``] rad/s (``n_omega`` points), d0 up to ``amplitude_max`` c
    (``n_amplitude`` points), the phase ``patterns`` (``free`` among them: every pad's phase free, searched in
    ``free_budget`` run-ups), for the critical at ``speed`` (rad/s) of ``output``."""

    speed: float
    omega_ex_low: float
    omega_ex_high: float
    output: str
    amplitude_max: float = 0.1
    n_omega: int = 8
    n_amplitude: int = 3
    patterns: tuple[str, ...] = PATTERNS
    verify: int = 3
    free_budget: int = FREE_BUDGET

    def __post_init__(self) -> None:
        require(0 < self.omega_ex_low < self.omega_ex_high, "omega_ex_range", (self.omega_ex_low, self.omega_ex_high),
                "need 0 < A < B rad/s")
        require(math.isfinite(self.amplitude_max) and 0 < self.amplitude_max < 0.5, "pad_amplitude_max",
                self.amplitude_max, "must be in (0, 0.5) of the clearance (the paper: 1-10 %)")
        require(self.n_omega >= 2 and self.n_amplitude >= 1, "pad_grid", (self.n_omega, self.n_amplitude),
                "need N ≥ 2 Ω_ex and M ≥ 1 amplitudes")
        require(isinstance(self.verify, int) and self.verify >= 1, "pad_candidates", self.verify, "need N ≥ 1")
        require(isinstance(self.free_budget, int) and self.free_budget >= 1, "pad_free_budget", self.free_budget,
                "need N ≥ 1 run-ups")
        require(len(self.patterns) >= 1, "pad_patterns", list(self.patterns), "need at least one pattern")
        for pattern in self.patterns:
            require(pattern in PATTERNS + (FREE,), "pad_patterns", pattern,
                    f"must be one of {', '.join(PATTERNS + (FREE,))}")

    @property
    def grid_patterns(self) -> tuple[str, ...]:
        """The symmetric patterns of the grid: those asked for, or both when ``free`` is asked alone."""
        return tuple(p for p in self.patterns if p != FREE) or PATTERNS

    @property
    def free(self) -> bool:
        return FREE in self.patterns


def _peak(result, output: str, speed: float) -> float:
    curves = result.curves()
    return float(peak_in(result.speeds, curves[output], (1 - BAND) * speed, (1 + BAND) * speed)[1])


def _sideband(result, output: str, speed: float) -> float | None:
    outside = np.abs(result.speeds / speed - 1) > BAND
    values = result.curves()[output][outside]
    return float(values.max()) if values.size else None


def _objective(row: dict) -> float:
    """What the search lowers: a stable run's finite peak (m), else inf."""
    peak = row["critical_peak_m"]
    return peak if row["stable"] and math.isfinite(peak) else math.inf


class LinearPadModel:
    """The linear pad-motion model of ``model`` (a shaft line or a Jeffcott rotor) on its ``setup``'s films at
    ``speed`` (module docstring): :meth:`evaluate` is one run-up of it, :attr:`reference` its unmodulated
    peak."""

    def __init__(self, model, setup, speed: float, output: str, acceleration: float, control):
        self.speed, self.output, self.control = speed, output, control
        self.films = [FilmModel(geometry, grid) for geometry, grid in setup.geometries]
        self.loads = setup.loads
        self.statics = [bearing_coefficients(film, speed, load) for film, load in zip(self.films, self.loads)]
        self.window = RunUp((1 - WINDOW) * speed, (1 + WINDOW) * speed, acceleration)
        self.line = setup.linear_line
        self.stepper = None if self.line is not None else film_stepper(model, Excitation(), "linear", setup.tables,
                                                                       self.window)
        self.pads = [len(film.bearing.pads) for film in self.films]
        self.reference = _peak(self.run(None), output, speed)
        self.evaluations = 0

    def run(self, motions):
        """The run-up of the model with its pads at rest (``motions`` None) or moving as ``motions`` (one
        :class:`~antiresonance.bearings.pad_motion.PadMotionResult` per bearing)."""
        if self.line is not None:
            law = Excitation() if motions is None else PeriodicCoefficients.from_pad_motion(motions, HARMONICS,
                                                                                           induced_force=True)
            return ttmm_run_up(self.line, law, self.window, self.control, criticals=[("design speed", self.speed)])
        stepper = self.stepper if motions is None else self.stepper.with_linear_pad_motion(motions)
        return film_run_up(stepper, self.window, self.control)

    def motions(self, phases_deg, omega_ex: float, amplitude: float) -> list:
        """The pad-motion results at pads' ``phases_deg`` (one list per bearing), Ω_ex, d0/c."""
        return [pad_motion(film, self.speed, load, float(amplitude), float(omega_ex), PHASES, static,
                           np.radians(np.asarray(phases, dtype=float)))
                for film, load, static, phases in zip(self.films, self.loads, self.statics, phases_deg)]

    def evaluate(self, pattern: str, phases_deg, omega_ex: float, amplitude: float) -> dict:
        """A candidate row: the linear model's critical peak at this pad motion."""
        phases = [[float(p) for p in bearing] for bearing in phases_deg]
        run = self.run(self.motions(phases, omega_ex, amplitude))
        self.evaluations += 1
        peak = _peak(run, self.output, self.speed)
        return {"pattern": pattern, "phases_deg": phases, "omega_ex_rad_s": float(omega_ex),
                "amplitude_over_clearance": float(amplitude), "critical_peak_m": peak,
                "change_percent": (peak / self.reference - 1) * 100, "stable": bool(run.stable)}


def free_search(linear: LinearPadModel, start: dict, problem: PadDesignProblem, progress=None) -> tuple[dict, dict]:
    """Every pad's phase free (module docstring), from the grid's row ``start``: (the ``free`` candidate row,
    what the search did)."""
    flat = [p for bearing in start["phases_deg"] for p in bearing]
    n_phase = len(flat) - 1  # the first pad is the reference
    low_amplitude = MIN_AMPLITUDE * problem.amplitude_max
    lower = np.array([0.0] * n_phase + [problem.omega_ex_low, low_amplitude])
    upper = np.array([360.0] * n_phase + [problem.omega_ex_high, problem.amplitude_max])
    step = np.array([90.0] * n_phase + [(problem.omega_ex_high - problem.omega_ex_low) / (problem.n_omega - 1) / 2,
                                        problem.amplitude_max / problem.n_amplitude / 2])
    x = np.array(flat[1:] + [start["omega_ex_rad_s"], start["amplitude_over_clearance"]], dtype=float)

    def unpack(point):
        phases, k = [], 0
        for count in linear.pads:
            phases.append([0.0 if k + j == 0 else float(point[k + j - 1]) for j in range(count)])
            k += count
        return phases, float(point[n_phase]), float(point[n_phase + 1])

    def fine(steps) -> bool:  # the steps are down to the search's resolution
        return steps[0] < MIN_PHASE_STEP if n_phase else steps[0] < 1e-3 * (upper[0] - lower[0])

    seen = {tuple(np.round(x, 9)): start}
    best, value, used, sweeps = start, _objective(start), 0, 0
    while used < problem.free_budget and not fine(step):
        moved = False
        for i in range(x.size):
            for sign in (1.0, -1.0):
                trial = x.copy()
                trial[i] += sign * step[i]
                trial[i] = trial[i] % 360.0 if i < n_phase else min(max(trial[i], lower[i]), upper[i])
                key = tuple(np.round(trial, 9))
                if key in seen or used >= problem.free_budget:
                    continue
                row = seen[key] = linear.evaluate(FREE, *unpack(trial))
                used += 1
                if progress is not None:
                    progress(used)
                if _objective(row) < value:
                    x, best, value, moved = trial, row, _objective(row), True
                    break
        sweeps += 1
        if not moved:
            step = step / 2
    row = {**best, "pattern": FREE, "start_pattern": start["pattern"], "start_critical_peak_m":
           start["critical_peak_m"]}
    info = {"method": "compass search (one coordinate at a time by ± a step; steps halved after a sweep "
                      "without a lower peak)", "budget": problem.free_budget, "evaluations": used, "sweeps": sweeps,
            "reference_pad": "the first pad of the first bearing, at 0°",
            "start": {key: start[key] for key in ("pattern", "phases_deg", "omega_ex_rad_s",
                                                  "amplitude_over_clearance", "critical_peak_m")},
            "critical_peak_m": row["critical_peak_m"],
            "at_smallest_amplitude": bool(math.isclose(row["amplitude_over_clearance"], low_amplitude)),
            "final_steps": {"phase_deg": float(step[0]) if n_phase else None, "omega_ex_rad_s": float(step[n_phase]),
                            "amplitude_over_clearance": float(step[n_phase + 1])}}
    return row, info


def design_pad_motion(line, setup, problem: PadDesignProblem, acceleration: float, control, progress=None) -> dict:
    """Search and verify (module docstring); ``line`` a shaft line or a Jeffcott rotor whose bearings have films,
    ``setup`` its :class:`~antiresonance.io.film_models.FilmSetup` (for a Jeffcott rotor ``linear_line`` is not
    used); ``progress`` (a callable, optional) gets the fraction of the search done.  Returns ``{"pad_motion",
    "verified", "recommended", "on_range_edge", "candidates", "search"}``."""
    speed = problem.speed
    if isinstance(line, JeffcottRotor) and line.film is None:
        raise InputError("bearing.film", None, "design --actuation pads needs the bearing's geometry: "
                                               "bearing.film = 'a bearing file'")
    linear = LinearPadModel(line, setup, speed, problem.output, acceleration, control)
    reference = linear.reference
    candidates = []
    omegas = np.linspace(problem.omega_ex_low, problem.omega_ex_high, problem.n_omega)
    amplitudes = problem.amplitude_max * np.arange(1, problem.n_amplitude + 1) / problem.n_amplitude
    grid = len(omegas) * len(amplitudes) * len(problem.grid_patterns)
    total = grid + (problem.free_budget if problem.free else 0)
    for pattern in problem.grid_patterns:
        phases = [pattern_phases(pattern, count) for count in linear.pads]
        for omega_ex in omegas:
            for amplitude in amplitudes:
                candidates.append(linear.evaluate(pattern, phases, omega_ex, amplitude))
                if progress is not None:
                    progress(len(candidates) / total)
    free = None
    if problem.free:
        start = min(candidates, key=lambda c: (_objective(c), c["critical_peak_m"]))
        row, free = free_search(linear, start, problem,
                                None if progress is None else (lambda used: progress((grid + used) / total)))
        candidates.append(row)
    usable = [c for c in candidates if c["stable"] and math.isfinite(c["critical_peak_m"])]
    ranked, keys = [], set()
    for c in sorted(usable or candidates, key=lambda c: c["critical_peak_m"]):
        if _key(c) not in keys and len(ranked) < problem.verify:  # a free search that kept its start: once
            ranked.append(c)
            keys.add(_key(c))
    runup = RunUp(VERIFY[0] * speed, VERIFY[1] * speed, acceleration)
    # one reduction for the unmodulated rotor and every candidate: its modes cover the top of the searched Ω_ex
    base = film_stepper(line, Excitation(0.0, problem.omega_ex_high), "nonlinear", setup.tables, runup)
    before = film_run_up(base, runup, control)
    checks = [(_verify(setup, problem, c, runup, control, base, before), c) for c in ranked]
    for check, candidate in checks:
        for same in (c for c in candidates if _key(c) == _key(candidate)):
            same["nonlinear_critical_peak_m"] = check["critical_peak_m"]
    verified, best = min(checks, key=lambda pair: pair[0]["critical_peak_m"] if pair[0]["stable"] else math.inf)
    clearance = min(geometry.clearance for geometry, _ in setup.geometries)
    pad = {"amplitude_m": best["amplitude_over_clearance"] * clearance,
           "amplitude_over_clearance": best["amplitude_over_clearance"], "omega_ex_rad_s": best["omega_ex_rad_s"],
           "phases_deg": best["phases_deg"], "pattern": best["pattern"],
           "linear_critical_peak_m": best["critical_peak_m"], "linear_critical_peak_unmodulated_m": reference}
    recommended = verified["critical_peak_m"] < verified["critical_peak_unmodulated_m"] and verified["stable"]
    edge = (any(math.isclose(best["omega_ex_rad_s"], w) for w in (omegas[0], omegas[-1]))
            or math.isclose(best["amplitude_over_clearance"], amplitudes[-1]))
    search = {"speed_rad_s": speed, "output": problem.output, "window_rad_s": [linear.window.speed_start,
                                                                              linear.window.speed_end],
              "omega_ex_rad_s": omegas.tolist(), "amplitudes_over_clearance": amplitudes.tolist(),
              "patterns": list(problem.patterns), "verified_candidates": len(checks),
              "linear_model": "ttmm" if linear.line is not None else "rk4-film linear law (the film linearised at "
                                                                     "each speed, induced force included)",
              "linear_run_ups": linear.evaluations}
    if free is not None:
        search["free"] = free
    return {"pad_motion": pad, "verified": verified, "recommended": bool(recommended), "on_range_edge": bool(edge),
            "candidates": candidates, "search": search}


def _key(row: dict) -> tuple:
    """The pad motion of a candidate row."""
    return (tuple(tuple(p) for p in row["phases_deg"]), row["omega_ex_rad_s"], row["amplitude_over_clearance"])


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
            "stable": bool(after.stable), "verdict": after.verdict, "message": after.message,
            "unmodulated_stable": bool(before.stable), "unmodulated_message": before.message}
