r"""Stability over speed: least logarithmic decrement, onset speed of instability, whirl frequency ratio.

At each speed the lowest oscillatory modes of the assembled system (:func:`antiresonance.analysis.eigen.damped_modes`)
give the least log decrement :math:`\delta_{min}(\Omega) = \min_m -2\pi\,\mathrm{Re}\,\lambda_m/\mathrm{Im}\,\lambda_m`.
The system is unstable where :math:`\delta_{min} < -\delta_0`, :math:`\delta_0 = 2\pi\cdot10^{-9}` (the stiff
local modes of a long shaft line are undamped to rounding, :math:`|\mathrm{Re}\,\lambda| \sim 10^{-10}|\lambda|`,
either sign).  The onset speed is the first sign change of :math:`\delta_{min} + \delta_0` on the grid, located
by bisection on the eigenvalues to a relative width of :data:`ONSET_TOLERANCE` (0.1 % or better); the whirl
frequency ratio is :math:`\mathrm{WFR} = \omega_d/\Omega` of the mode going unstable there (about 0.4-0.5 for
oil whirl).

Acceptance, API 684 Level I style (API Standard 684, 2nd ed., 2005, the stability chapter; API 617, 8th ed.,
2014, Part 1, stability analysis): the least log decrement over the operating range must be at least :data:`REQUIRED_LOG_DEC` = 0.1.  This
code has no aerodynamic cross-coupling estimate (the Q_A of Level I) — the verdict is for the rotor-bearing
system as modelled: ``pass`` (δ_min ≥ 0.1), ``marginal`` (0 ≤ δ_min < 0.1: a Level II analysis is needed),
``unstable`` (δ_min < 0).

With the bearings modulated (an active excitation) the frozen eigenvalues are no verdict: the system is
time-periodic.  :func:`stability_threshold` then also checks the largest real part of its Floquet exponents
(:func:`~antiresonance.analysis.floquet.floquet_growth`) at the speeds the design checks use
(:func:`~antiresonance.analysis.design_constraints.stability_speeds`: a uniform grid of
:data:`PARAMETRIC_GRID` speeds and every combination-resonance speed :math:`n\Omega_{ex} = \omega_j \pm
\omega_k`), locates the first unstable one by bisection between it and the stable check below it to
:data:`PARAMETRIC_TOLERANCE`, and the verdict is ``unstable`` when any checked speed in the assessed range is
(:class:`ParametricStability`).  The run-up's verdict calls the same function, so the two agree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .eigen import damped_modes
from .floquet import FloquetControl, floquet_basis, floquet_growth

REQUIRED_LOG_DEC = 0.1
DELTA_FLOOR = 2.0 * math.pi * 1e-9
ONSET_TOLERANCE = 5e-4
PARAMETRIC_GRID = 8  # uniform speeds of the Floquet check of a modulated system (plus its resonance speeds)
PARAMETRIC_TOLERANCE = 5e-3  # relative width to which a parametric onset is bisected


@dataclass(frozen=True, eq=False)
class ParametricStability:
    """The Floquet verdict of the modulated system (module docstring): ``checks``, the rows
    ``{"speed_rad_s", "reason", "max_real_per_s", "frequency_rad_s", "stable"}`` ascending in speed, the
    ``onset_speed`` (rad/s) of the first unstable band, None when every check is stable, and whether the
    model's matrices depend on speed (if not, its one check holds at every speed)."""

    checks: tuple
    excitation: object
    basis: str
    onset_speed: float | None
    speed_dependent: bool

    def unstable_in(self, low: float, high: float) -> list[dict]:
        return [row for row in self.checks if not row["stable"] and low <= row["speed_rad_s"] <= high]

    @property
    def stable(self) -> bool:
        return all(row["stable"] for row in self.checks)

    def message(self) -> str:
        top = max(self.checks, key=lambda row: row["max_real_per_s"])
        count = (f"{len(self.checks)} checked speeds" if self.speed_dependent else
                 "one check, the matrices do not depend on speed")
        where = f"ε = {self.excitation.eps:g}, Ω_ex = {self.excitation.omega_ex:.4g} rad/s, {count}, {self.basis}"
        at = f" at {top['speed_rad_s']:.1f} rad/s" if self.speed_dependent else ""
        largest = (f"largest exponent real part {top['max_real_per_s']:.3g} 1/s{at}, frequency "
                   f"{abs(top['frequency_rad_s']):.1f} rad/s")
        if self.stable:
            return f"parametric (Floquet, {where}): stable, {largest}"
        bad = [row["speed_rad_s"] for row in self.checks if not row["stable"]]
        band = (f"from {self.onset_speed:.1f} rad/s (unstable at {len(bad)} of the checked speeds, "
                f"{min(bad):.1f}–{max(bad):.1f} rad/s)" if self.speed_dependent else "at every speed")
        return f"parametric (Floquet, {where}): UNSTABLE {band}; {largest}"

    def to_dict(self) -> dict:
        return {"stable": self.stable, "onset_speed_rad_s": self.onset_speed, "basis": self.basis,
                "checks": list(self.checks), "message": self.message()}


def bisect_onset(unstable, low: float, high: float, tolerance: float) -> tuple[float, float]:
    """(stable, unstable) speeds no farther apart than ``tolerance`` × the unstable one, bisected from ``low``
    (stable) and ``high`` (unstable: ``unstable(high)`` is True) on the predicate ``unstable(speed)``."""
    while high - low > tolerance * high:
        middle = 0.5 * (low + high)
        if unstable(middle):
            high = middle
        else:
            low = middle
    return low, high


def parametric_stability(model, excitation, low: float, high: float, n_modes: int = 8) -> ParametricStability:
    """:class:`ParametricStability` of ``model`` under ``excitation`` over ``low``–``high`` rad/s."""
    from .design_constraints import stability_speeds

    basis, control = floquet_basis(model, n_modes), FloquetControl(basis="ritz")
    checks = stability_speeds(model, excitation, low, high, PARAMETRIC_GRID, basis, "ritz", control)
    onset = None
    first = next((k for k, row in enumerate(checks) if not row["stable"]), None)
    if first is not None:
        onset = checks[first]["speed_rad_s"]
        if first > 0 and model.speed_dependent:
            onset = bisect_onset(lambda speed: floquet_growth(model, excitation, speed, basis, control)[0] >= 0,
                                 checks[first - 1]["speed_rad_s"], onset, PARAMETRIC_TOLERANCE)[1]
    words = "full state" if basis is None else f"{basis} Ritz modes"
    return ParametricStability(tuple(checks), excitation, words, onset, model.speed_dependent)


@dataclass(frozen=True, eq=False)
class StabilityResult:
    """Least log dec per speed, its mode's damped frequency, the onset of instability and the Level I verdict."""

    speeds: np.ndarray
    min_log_dec: np.ndarray
    frequency: np.ndarray
    onset_speed: float | None
    onset_frequency: float | None
    operating: tuple[float, float] | None
    parameters: dict
    parametric: ParametricStability | None = None

    @property
    def whirl_frequency_ratio(self) -> float | None:
        return None if self.onset_speed is None else self.onset_frequency / self.onset_speed

    @property
    def stable(self) -> bool:
        return bool(self.onset_speed is None and np.all(self.min_log_dec >= -DELTA_FLOOR)
                    and (self.parametric is None or self.parametric.stable))

    def assessed(self) -> tuple[float, float, float]:
        """(least log dec, at speed, speed range low/high) over the operating range (or the whole grid)."""
        low, high = self.operating if self.operating else (self.speeds[0], self.speeds[-1])
        inside = (self.speeds >= low) & (self.speeds <= high)
        if not np.any(inside):
            inside = np.ones_like(self.speeds, dtype=bool)
        k = np.flatnonzero(inside)[np.argmin(self.min_log_dec[inside])]
        least = float(self.min_log_dec[k])
        if self.onset_speed is not None and low <= self.onset_speed <= high:
            least = min(least, 0.0)
        return least, float(self.speeds[k]), float(low), float(high)

    @property
    def verdict(self) -> str:
        least, _, low, high = self.assessed()
        if least < -DELTA_FLOOR or (self.onset_speed is not None and self.operating is None):
            return "unstable"
        if self.parametric is not None and self.parametric.unstable_in(low, high):
            return "unstable"
        return "pass" if least >= REQUIRED_LOG_DEC else "marginal"

    def message(self) -> str:
        least, at, low, high = self.assessed()
        onset = ("no onset of instability in the range" if self.onset_speed is None else
                 f"onset of instability at {self.onset_speed:.2f} rad/s (whirl frequency ratio "
                 f"{self.whirl_frequency_ratio:.3f})")
        frozen = (f"least log dec {least:.4f} at {at:.1f} rad/s over {low:.1f}–{high:.1f} rad/s (required ≥ "
                  f"{REQUIRED_LOG_DEC})")
        if self.parametric is None:
            return f"API 684 Level I style: {frozen}: {self.verdict}; {onset}"
        return (f"API 684 Level I style: {self.verdict}; the frozen (unmodulated) eigenvalues: {frozen}, {onset}; "
                f"{self.parametric.message()}")

    def to_dict(self) -> dict:
        least, at, low, high = self.assessed()
        return {"onset_speed_rad_s": self.onset_speed, "whirl_frequency_ratio": self.whirl_frequency_ratio,
                "onset_frequency_rad_s": self.onset_frequency, "speeds_rad_s": self.speeds.tolist(),
                "min_log_dec": self.min_log_dec.tolist(), "frequency_rad_s": self.frequency.tolist(),
                "stable": self.stable,
                "level1": {"least_log_dec": least, "at_speed_rad_s": at, "range_rad_s": [low, high],
                           "required_log_dec": REQUIRED_LOG_DEC, "verdict": self.verdict},
                "message": self.message(),
                "parametric": None if self.parametric is None else self.parametric.to_dict()}

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {"min_log_dec": ("speed", self.min_log_dec, {"units": "1"}),
             "frequency": ("speed", self.frequency, {"units": "rad/s",
                                                     "long_name": "damped frequency of the least-damped mode"})},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"})},
            attrs={"analysis": "stability", "onset_speed_rad_s": np.nan if self.onset_speed is None
                   else self.onset_speed, "verdict": self.verdict, "message": self.message()})


def least_damped(model, speed: float, n_modes: int) -> tuple[float, float]:
    """(least log dec, damped frequency rad/s of that mode) of the lowest ``n_modes`` modes at ``speed``."""
    modes = damped_modes(model.system(speed), n_modes)
    k = int(np.argmin(modes.log_decs))
    return float(modes.log_decs[k]), float(modes.frequencies[k])


def stability_threshold(model, speeds, n_modes: int = 8, operating: tuple[float, float] | None = None,
                        excitation=None) -> StabilityResult:
    """Least log dec over ``speeds`` (rad/s, ascending) and the onset of instability; with an active
    ``excitation`` also the Floquet verdict over the same range (module docstring)."""
    speeds = np.asarray(speeds, dtype=float)
    values = np.array([least_damped(model, float(s), n_modes) for s in speeds])
    delta, frequency = values[:, 0], values[:, 1]
    unstable = delta < -DELTA_FLOOR
    onset = onset_frequency = None
    if unstable[0]:
        onset, onset_frequency = float(speeds[0]), float(frequency[0])
    elif np.any(unstable):
        k = int(np.argmax(unstable))
        low, high = bisect_onset(lambda speed: least_damped(model, speed, n_modes)[0] < -DELTA_FLOOR,
                                 float(speeds[k - 1]), float(speeds[k]), ONSET_TOLERANCE)
        onset = 0.5 * (low + high)
        onset_frequency = least_damped(model, high, n_modes)[1]
    parameters = {key: value for key, value in model.system(float(speeds[0])).parameters.items()
                  if key != "speed_rad_s"}
    parametric = None
    if excitation is not None and excitation.active:
        parametric = parametric_stability(model, excitation, float(speeds[0]), float(speeds[-1]), n_modes)
    return StabilityResult(speeds, delta, frequency, onset, onset_frequency, operating, parameters, parametric)
