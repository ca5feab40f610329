r"""Stability over speed: least logarithmic decrement, onset speed of instability, whirl frequency ratio.

At each speed the lowest oscillatory modes of the assembled system (:func:`antiresonance.analysis.linear.eigen.damped_modes`)
give the least log decrement :math:`\delta_{min}(\Omega) = \min_m -2\pi\,\mathrm{Re}\,\lambda_m/\mathrm{Im}\,\lambda_m`.
The system is unstable where :math:`\delta_{min} < -\delta_0`, :math:`\delta_0 = 2\pi\cdot10^{-9}` (the stiff
local modes of a long shaft line are undamped to rounding, :math:`|\mathrm{Re}\,\lambda| \sim 10^{-10}|\lambda|`,
either sign).  The onset speed is the first sign change of :math:`\delta_{min} + \delta_0` on the grid, located
by bisection on the eigenvalues to a relative width of :data:`ONSET_TOLERANCE` (0.1 % or better); the whirl
frequency ratio is :math:`\mathrm{WFR} = \omega_d/\Omega` of the mode going unstable there (about 0.4-0.5 for
oil whirl).

Acceptance, API 684 Level I style (API Standard 684, 2nd ed., 2005, the stability chapter; API 617, 8th ed.,
2014, Part 1, stability analysis): the least log decrement over the operating range must be at least
:data:`REQUIRED_LOG_DEC` = 0.1, checked *over that range* whatever speeds were asked for (speeds that do not
cover it get :data:`OPERATING_GRID` more inside it: a verdict never speaks of speeds it did not check).  This
code has no aerodynamic cross-coupling estimate (the Q_A of Level I) — the verdict is for the rotor-bearing
system as modelled: ``pass`` (δ_min ≥ 0.1), ``marginal`` (0 ≤ δ_min < 0.1: a Level II analysis is needed),
``unstable`` (δ_min < 0).

With the bearings modulated the frozen eigenvalues are no verdict: the system is time-periodic, and
:mod:`antiresonance.analysis.periodic.range_stability` adds its Floquet verdict (``parametric``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .speed_states import modes_at

REQUIRED_LOG_DEC = 0.1
DELTA_FLOOR = 2.0 * math.pi * 1e-9
ONSET_TOLERANCE = 5e-4
OPERATING_GRID = 9  # speeds added over an operating range that the given speeds do not cover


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
    parametric: object = None  # ParametricStability (periodic.range_stability) of a modulated system, or None

    @property
    def whirl_frequency_ratio(self) -> float | None:
        """ω_d/Ω of the mode going unstable at the onset; None without an onset or when the system is unstable
        from standstill (no ratio to a speed of 0)."""
        if self.onset_speed is None or self.onset_speed <= 0:
            return None
        return self.onset_frequency / self.onset_speed

    @property
    def stable(self) -> bool:
        return bool(self.onset_speed is None and np.all(self.min_log_dec >= -DELTA_FLOOR)
                    and (self.parametric is None or self.parametric.stable))

    def assessed(self) -> tuple[float, float, float]:
        """(least log dec, at speed, speed range low/high) over the operating range (or the whole grid); the
        speeds always cover the operating range (:func:`stability_threshold` adds speeds there)."""
        low, high = self.operating if self.operating else (self.speeds[0], self.speeds[-1])
        inside = (self.speeds >= low) & (self.speeds <= high)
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
        if self.onset_speed is None:
            onset = "no onset of instability in the range"
        elif self.whirl_frequency_ratio is None:
            onset = (f"unstable from {self.onset_speed:.2f} rad/s, the lowest speed checked (a mode at "
                     f"{self.onset_frequency:.1f} rad/s)")
        else:
            onset = (f"onset of instability at {self.onset_speed:.2f} rad/s (whirl frequency ratio "
                     f"{self.whirl_frequency_ratio:.3f})")
        k = int(np.argmin(np.abs(self.speeds - at)))
        mode = f"the mode at {self.frequency[k]:.1f} rad/s"
        if self.frequency[k] > self.speeds[-1]:
            mode += ", above every speed checked"
        frozen = (f"least log dec {least:.4f} at {at:.1f} rad/s ({mode}) over {low:.1f}–{high:.1f} rad/s "
                  f"(required ≥ {REQUIRED_LOG_DEC})")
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
    modes = modes_at(model, speed, n_modes)
    k = int(np.argmin(modes.log_decs))
    return float(modes.log_decs[k]), float(modes.frequencies[k])


def stability_threshold(model, speeds, n_modes: int = 8,
                        operating: tuple[float, float] | None = None) -> StabilityResult:
    """Least log dec over ``speeds`` (rad/s, ascending) and the onset of instability (module docstring); with
    modulated bearings :func:`antiresonance.analysis.periodic.range_stability.modulated_stability_threshold`
    adds the Floquet verdict over the same range."""
    speeds = np.asarray(speeds, dtype=float)
    if operating is not None:  # the verdict is for the operating range: check it there, whatever the grid
        low, high = operating
        if speeds[0] > low or speeds[-1] < high or np.count_nonzero((speeds >= low) & (speeds <= high)) < 2:
            speeds = np.union1d(speeds, np.linspace(low, high, OPERATING_GRID))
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
    return StabilityResult(speeds, delta, frequency, onset, onset_frequency, operating, parameters)
