r"""Anti-resonance design: where to put Ω_ex and ε, inside the actuator's limits.

:func:`anti_resonance` scans Ω_ex at one depth and compares the Floquet optimum with the rule of the paper
(:mod:`antiresonance.analysis.design.rules`) and with the first-order averaging estimate
(:mod:`antiresonance.analysis.periodic.averaging`); :func:`recommend` picks the best point of a Floquet map
(:mod:`antiresonance.analysis.design.maps`) inside :class:`Constraints` and verifies it by a run-up and by its Floquet
exponents.  Both answer a :class:`~antiresonance.analysis.design.maps.DesignProblem`.
"""

from __future__ import annotations

import functools
import math
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace

import numpy as np

from ...errors import require
from ..linear.modes import modes
from ..periodic.averaging import averaged_decay_rate, combination_group, least_damped_index, modal_form
from ..periodic.floquet import floquet, mode_labels
from ..periodic.harmonic_balance import harmonic_balance
from .constraints import verify_design
from .maps import DesignProblem, at_depth, floquet_map, runup_point
from .rules import rule_frequencies


class _Stopped(Exception):
    """Ends a verification run-up whose partner failed or was interrupted (its result is never read)."""


def _refine(function, grid: np.ndarray) -> tuple[float, float]:
    """Maximum of ``function`` over ``grid``, refined by golden-section search between the neighbours."""
    values = np.array([function(x) for x in grid])
    k = int(np.argmax(values))
    if k in (0, grid.size - 1):
        return float(grid[k]), float(values[k])
    a, b = grid[k - 1], grid[k + 1]
    ratio = (math.sqrt(5) - 1) / 2
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = function(c), function(d)
    for _ in range(30):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = function(c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = function(d)
        if b - a < 1e-5 * grid[k]:
            break
    x = 0.5 * (a + b)
    return float(x), float(function(x))


def anti_resonance(problem: DesignProblem, omega_ex_values) -> dict:
    """Ω_ex of the largest decay rate of the least-damped mode at the problem's excitation depth ε (its Ω_ex
    scanned over ``omega_ex_values`` and refined), at the problem's speed, compared with the rule
    and with the first-order averaging estimate of the nearest difference-type combination of the least-damped
    mode (its group: the modes within 5 % of each of the two frequencies, :func:`combination_group`).
    ``problem.n_modes``: Floquet on that reduced modal basis (the averaging works on the full modal form); the
    truncation check of the optimum is returned as ``truncation``.  ``problem.mode``: damp that mode (its number at
    ε = 0) instead of the least-damped one; the rule is then the nearest difference involving it.

    Returns ``{"eps", "omega_ex_rad_s", "decay_rate_per_s", "effective_damping", "decay_rate_eps0_per_s",
    "averaging": {"omega_ex_rad_s", "decay_rate_per_s"}, "rule": nearest difference-type rule row,
    "scan": {"omega_ex_rad_s": [...], "decay_rate_per_s": [...], "averaging_decay_rate_per_s": [...]}}``."""
    omega_ex_values = np.asarray(omega_ex_values, dtype=float)
    system, excitation, control = problem.system, problem.excitation, problem.floquet_control
    speed, n_modes, mode = problem.speed, problem.n_modes, problem.mode

    @functools.cache  # the scan below asks again for the refinement's grid points
    def decay(omega_ex):
        return floquet(system, excitation.at_frequency(omega_ex), control, n_modes, speed,
                       check_truncation=False).decay_rate_of(mode)

    best, rate = _refine(decay, omega_ex_values)
    at_best = floquet(system, excitation.at_frequency(best), control, n_modes, speed, mode=mode)
    target = least_damped_index(at_best.eigenvalues) if mode is None else at_best.mode_index(mode)
    number = int(at_best.modes[target])  # the target mode's number (ε = 0), as the rules number them
    frequencies = modes(system).natural_frequencies()[:n_modes]
    differences = [r for r in rule_frequencies(system, n_modes=n_modes) if r["kind"] == "difference"
                   and number in (r["mode_i"], r["mode_j"])]
    rule = min(differences, key=lambda r: abs(r["omega_ex_rad_s"] - best)) if differences else None
    form = modal_form(system, excitation.at_frequency(1.0))
    members = None
    if rule is not None:
        pair = (frequencies[rule["mode_i"] - 1], frequencies[rule["mode_j"] - 1])
        members = combination_group(form, pair[0], pair[1], rule["n"], "difference")

    labels = mode_labels(form.eigenvalues)  # the target mode's own exponent (issue 14: every curve the target's)
    own = None if mode is None else int(np.flatnonzero((labels == mode) & (form.eigenvalues.imag > 0))[0])

    def averaged(omega_ex):
        return float(averaged_decay_rate(system, excitation, [omega_ex], members, form=form, target=own)[0])

    best_avg, rate_avg = _refine(averaged, omega_ex_values)
    return {"eps": excitation.eps, "eps_c": excitation.eps_damping, "omega_ex_rad_s": best,
            "decay_rate_per_s": rate, "effective_damping": at_best.effective_damping_of(mode), "mode": mode,
            "decay_rate_eps0_per_s": floquet(system, excitation.scaled(0.0).at_frequency(best),
                                             control, n_modes, check_truncation=False).decay_rate_of(mode),
            "averaging": {"omega_ex_rad_s": best_avg, "decay_rate_per_s": rate_avg},
            "rule": rule, "stable": at_best.stable, "truncation": at_best.truncation,
            "scan": {"omega_ex_rad_s": omega_ex_values.tolist(),
                     "decay_rate_per_s": [decay(w) for w in omega_ex_values],
                     "averaging_decay_rate_per_s": averaged_decay_rate(system, excitation, omega_ex_values,
                                                                       members, form=form, target=own).tolist()}}


@dataclass(frozen=True)
class Constraints:
    """The actuator's limits: Ω_ex in [omega_ex_min, omega_ex_max] (rad/s) and ε ≤ eps_max."""

    omega_ex_min: float
    omega_ex_max: float
    eps_max: float

    def __post_init__(self) -> None:
        require(math.isfinite(self.omega_ex_min) and self.omega_ex_min > 0, "omega_ex_min", self.omega_ex_min,
                "must be > 0 rad/s")
        require(math.isfinite(self.omega_ex_max) and self.omega_ex_max > self.omega_ex_min, "omega_ex_max",
                self.omega_ex_max, f"must be > omega_ex_min = {self.omega_ex_min} rad/s")
        require(math.isfinite(self.eps_max) and 0 < self.eps_max < 1, "eps_max", self.eps_max, "must be in (0, 1)")


OBJECTIVES = ("decay", "operating-max")


@dataclass(frozen=True)
class WholeRange:
    """The checks over the whole speed range a recommended point must pass (issue 14 item 3), by
    :func:`~antiresonance.analysis.design.constraints.verify_design` on each candidate: Floquet-stable at
    ``stability_grid`` uniform speeds of the run-up range plus every speed where a combination resonance
    Ω_ex ± ω_j ± ω_k can sit, and a harmonic-balance operating-range maximum of ``output`` (over ``speeds``,
    rad/s) no larger than the unmodulated one unless ``allow_increase``.  ``objective``: ``decay`` takes the
    first candidate, in the map's order, that passes; ``operating-max`` the passing one of the ``candidates``
    best map points with the smallest operating-range maximum.  ``basis`` (kind, modes, converged) and
    ``kind`` describe the Floquet basis."""

    speeds: np.ndarray
    output: str
    stability_grid: int = 8
    allow_increase: bool = False
    objective: str = "decay"
    candidates: int = 5
    basis: dict | None = None
    kind: str = "ritz"

    def __post_init__(self) -> None:
        require(self.objective in OBJECTIVES, "objective", self.objective, f"one of {', '.join(OBJECTIVES)}")
        require(isinstance(self.candidates, int) and self.candidates >= 1, "candidates", self.candidates,
                "must be an integer ≥ 1")

    def unmodulated(self, problem: DesignProblem):
        """The harmonic balance at ε = 0 on :attr:`speeds`: the same for every point checked."""
        return harmonic_balance(problem.model, at_depth(problem.excitation, 0.0), self.speeds)

    def check(self, problem: DesignProblem, point, omega_ex_range, unmodulated) -> dict:
        """:func:`~antiresonance.analysis.design.constraints.verify_design` of ``point`` (an excitation law)."""
        return verify_design(problem.model, point, problem.speed, self.speeds, self.output, problem.operating_max,
                             omega_ex_range, self.basis, problem.n_modes, self.kind, self.stability_grid,
                             problem.floquet_control, unmodulated)

    def reasons(self, checks: dict) -> list[str]:
        """Why a point fails the checks (empty: it passes)."""
        out = []
        if not checks["stable_all_speeds"]:
            out.append("Floquet-unstable at " + ", ".join(f"{s:.0f}" for s in checks["unstable_speeds_rad_s"])
                       + " rad/s")
        if not self.allow_increase and checks["operating_max_m"] > checks["operating_max_unmodulated_m"] * (1 + 1e-6):
            out.append(f"operating-range maximum {checks['operating_max_m'] * 1e6:.3g} µm above the unmodulated "
                       f"{checks['operating_max_unmodulated_m'] * 1e6:.3g} µm")
        return out


def _whole_range_choice(problem: DesignProblem, design_map, ranked, whole_range: WholeRange, omega_ex_range,
                        plain, progress=None):
    """(index into ``ranked`` of the chosen point, its checks, the candidates tried) by the rule of
    :class:`WholeRange`; the best-ranked point when none passes.  ``plain``: :meth:`WholeRange.unmodulated`.
    ``progress(fraction)`` is told the fraction of the candidates checked after each (1 when it stops early)."""
    tried, checks = [], []
    candidates = ranked[:whole_range.candidates]
    for i, j in candidates:
        point = at_depth(problem.excitation, float(design_map.eps[j]), float(design_map.omega_ex[i]))
        result = whole_range.check(problem, point, omega_ex_range, plain)
        reasons = whole_range.reasons(result)
        checks.append(result)
        tried.append({"omega_ex_rad_s": result["omega_ex_rad_s"], "eps": result["eps"],
                      "decay_rate_per_s": float(design_map.values["decay_rate"][i, j]),
                      "operating_max_m": result["operating_max_m"], "stable_all_speeds": result["stable_all_speeds"],
                      "accepted": not reasons, "reasons": reasons})
        stop = not reasons and whole_range.objective == "decay"
        if progress is not None:
            progress(1.0 if stop else len(tried) / len(candidates))
        if stop:
            break
    passing = [k for k, row in enumerate(tried) if row["accepted"]]
    if not passing:
        return 0, checks[0], tried
    chosen = min(passing, key=lambda k: tried[k]["operating_max_m"]) if whole_range.objective == "operating-max" \
        else passing[0]
    return chosen, checks[chosen], tried


# the stages of recommend() as its ``stage`` callback names them (the first two with their sizes)
STAGES = ("Floquet map", "whole-range checks", "refining Ω_ex", "verifying by run-up (unmodulated, design point)")


def recommend(problem: DesignProblem, constraints: Constraints, n_omega_ex: int = 60, n_eps: int = 8,
              progress=None, whole_range: WholeRange | None = None, stage=None) -> dict:
    """Best design point inside ``constraints``: the grid point of largest least-damped (or ``problem.mode``)
    decay rate of the Floquet map at the problem's speed among those that are stable and whose Ω_ex neighbours
    at the same ε are stable too (:meth:`~antiresonance.analysis.design.maps.MapKind.best`), refined in Ω_ex, then
    verified by a run-up against the unmodulated one (the model's own integrator, the peak near the problem's
    speed, the operating range up to ``problem.operating_max``) and by its Floquet exponents.  Reports the
    distance in Ω_ex to the nearest unstable grid point of the map (any ε ≤ eps_max).  The ratio ε_C/ε_K and
    the waveform are those of ``problem.excitation``.

    With ``whole_range`` the point must also pass the checks over the whole speed range (:class:`WholeRange`):
    the map's best points are tried in order and the first that passes (or the one of smallest operating-range
    maximum) is taken, its grid Ω_ex then refined only if the refined point passes too; the result has the
    checks' fields, ``"constraints_met"`` and ``"candidates"`` (each point tried, with why it was refused).

    ``stage(name)`` is told each stage as it begins (:data:`STAGES`: the Floquet map, the whole-range checks
    (harmonic balance and Floquet stability over the speeds, candidate by candidate), the refinement in Ω_ex
    with its Floquet exponents, the verification run-ups), ``progress(fraction)`` how far the current stage has
    come (0 to 1: the map's Ω_ex lines, the candidates checked, the two run-ups)."""
    def begin(name):
        if stage is not None:
            stage(name)

    require(problem.runup is not None, "runup", problem.runup, "the verification needs the run-up settings")
    system, excitation, control = problem.system, problem.excitation, problem.floquet_control
    speed, n_modes, mode = problem.speed, problem.n_modes, problem.mode
    omega_grid = np.linspace(constraints.omega_ex_min, constraints.omega_ex_max, n_omega_ex)
    eps_grid = np.linspace(0.0, constraints.eps_max, n_eps + 1)[1:]
    begin(f"{STAGES[0]} ({n_omega_ex} × {n_eps} points)")
    design_map = floquet_map(problem, omega_grid, eps_grid, progress)
    ranked = design_map.ranked()
    require(bool(ranked), "constraints", constraints, "no stable point inside the constraints")
    omega_ex_range = (constraints.omega_ex_min, constraints.omega_ex_max,
                      (constraints.omega_ex_max - constraints.omega_ex_min) / max(n_omega_ex - 1, 1))
    whole = {}
    pick = 0
    if whole_range is not None:
        require(speed is not None, "speed", speed, "the whole-range checks need the design speed")
        begin(f"{STAGES[1]}, up to {min(whole_range.candidates, len(ranked))} candidates")
        plain = whole_range.unmodulated(problem)
        pick, checks, tried = _whole_range_choice(problem, design_map, ranked, whole_range, omega_ex_range, plain,
                                                  progress)
        whole = {**checks, "constraints_met": any(row["accepted"] for row in tried), "candidates": tried,
                 "objective": whole_range.objective}
    i, j = ranked[pick]
    unstable_omegas = design_map.omega_ex[np.any(design_map.values["max_real"] >= 0, axis=1)]
    eps = float(eps_grid[j])
    chosen = at_depth(excitation, eps)
    begin(STAGES[2])
    local = omega_grid[max(0, i - 1): i + 2]
    refined = anti_resonance(replace(problem, excitation=chosen), local) if local.size == 3 else None
    omega_ex = refined["omega_ex_rad_s"] if refined and refined["stable"] else float(omega_grid[i])
    if whole_range is not None and omega_ex != float(omega_grid[i]) and whole["constraints_met"]:
        again = whole_range.check(problem, chosen.at_frequency(omega_ex), omega_ex_range, plain)
        if whole_range.reasons(again):
            omega_ex = float(omega_grid[i])  # the refinement left the checked region: keep the grid point
        else:
            whole.update(again)
    chosen = chosen.at_frequency(omega_ex)
    exponents = floquet(system, chosen, control, n_modes, speed, mode=mode)

    done, stop = [0.0, 0.0], threading.Event()

    def told(k):  # between two chunks of run-up k: its share of the progress, and where a stop ends it
        def tell(fraction):
            if stop.is_set():
                raise _Stopped
            done[k] = fraction
            if progress is not None:
                progress(0.5 * (done[0] + done[1]))
        return tell

    def verify(law, k):
        return runup_point(problem.model, law, problem.runup, problem.control, problem.output,
                           problem.operating_max, critical=speed, progress=told(k))

    begin(STAGES[3])
    with ThreadPoolExecutor(1) as other:  # the two run-ups side by side: their kernels release the GIL
        unmodulated = other.submit(verify, excitation.scaled(0.0), 0)
        try:
            verified = verify(chosen, 1)
            reference = unmodulated.result()
        except BaseException:  # Ctrl-C, an error: the other run-up stops at its next chunk, not at its end
            stop.set()
            raise
    reduction = 1 - verified["peak_first_critical"] / reference["peak_first_critical"]
    return {"omega_ex_rad_s": omega_ex, "eps": eps, "eps_c": chosen.eps_damping,
            "floquet": {"decay_rate_per_s": exponents.decay_rate_of(mode),
                        "effective_damping": exponents.effective_damping_of(mode), "mode": mode,
                        "stable": exponents.stable, "truncation": exponents.truncation,
                        "decay_rate_eps0_per_s": floquet(system, chosen.scaled(0.0), control,
                                                         n_modes, check_truncation=False).decay_rate_of(mode)},
            "runup": verified, "runup_reference": reference, "peak_reduction": reduction,
            "instability_margin_rad_s": float(np.min(np.abs(unstable_omegas - omega_ex)))
            if unstable_omegas.size else None,
            "operating_range_ok": bool(verified["max_operating"] <= reference["max_operating"] * (1 + 1e-6)),
            "constraints": {"omega_ex_min_rad_s": constraints.omega_ex_min, "omega_ex_max_rad_s": constraints.omega_ex_max,
                            "eps_max": constraints.eps_max, "operating_max_rad_s": problem.operating_max},
            "map": design_map, **whole}
