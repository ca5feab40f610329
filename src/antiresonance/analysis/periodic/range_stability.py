r"""Floquet stability of a modulated rotor over a speed range: the checked speeds, the parametric onset, the map.

* **Checked speeds.**  :func:`stability_speeds` checks the Floquet exponents (all of them,
  :func:`~antiresonance.analysis.periodic.floquet.floquet_growth`) at a uniform grid of speeds over the range
  *and* at the speeds where a parametric resonance condition :math:`n\Omega_{ex} = \omega_j(\Omega) \pm
  \omega_k(\Omega)` (n = 1, 2; j = k the principal one) is met (:func:`resonance_speeds`),
  :math:`\omega_j(\Omega)` the damped frequencies of the Floquet basis at each grid speed (crossings
  interpolated; one within :data:`MERGE` (0.5 %) of the range of a speed already checked is not checked
  again).  A narrow instability band sits at such a speed, so it is not missed between grid points.  A model
  whose matrices do not depend on speed (the Jeffcott rotor) has the same exponents at every speed and is
  checked once.
* **The verdict** (:func:`parametric_stability`, :class:`ParametricStability`): the checks on a grid of
  :data:`PARAMETRIC_GRID` speeds plus the resonance speeds; the first unstable one is bisected against the
  stable check below it to :data:`PARAMETRIC_TOLERANCE`; ``unstable`` when any checked speed in the assessed
  range is.  :func:`modulated_stability_threshold` puts it beside the frozen eigenvalues' verdict
  (:func:`~antiresonance.analysis.linear.stability.stability_threshold`); ``stability``, ``response``, the
  run-up's range check and the design checks all use it, so they agree.
* **The map** (:func:`stability_map`): the largest real part of all Floquet exponents over (Ω_ex, speed) at one ε.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..linear.stability import StabilityResult, bisect_onset, stability_threshold
from .floquet import FloquetControl, check_basis_at, floquet_basis, floquet_growth, mode_labels

MERGE = 0.005  # resonance speeds within 0.5 % of the range of a checked speed are not checked again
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


def speed_dependent(model) -> bool:
    """True when the model's matrices depend on speed (the model protocol's ``speed_dependent``)."""
    return model.speed_dependent


def _frequencies(model, speed: float, n_modes, kind) -> tuple[np.ndarray, np.ndarray]:
    """Damped frequencies (rad/s) and damping ratios of the oscillatory modes of the Floquet basis at ``speed``,
    ascending."""
    system = model.system(speed)
    basis = check_basis_at(model, speed, system, n_modes, kind)
    values = np.linalg.eigvals(basis.state_matrix(system))
    upper = values[(mode_labels(values) > 0) & (values.imag > 0)]
    upper = upper[np.argsort(upper.imag)]
    return upper.imag, -upper.real / np.abs(upper)


def resonance_speeds(model, omega_ex: float, speeds: np.ndarray, n_modes=None, kind="ritz",
                     orders=(1, 2)) -> list[dict]:
    """Speeds in ``speeds``' range where n Ω_ex = ω_j(Ω) ± ω_k(Ω) (module docstring); ω on the ``speeds`` grid."""
    if not speed_dependent(model):
        return []
    table = [_frequencies(model, float(s), n_modes, kind)[0] for s in speeds]
    count = min(len(f) for f in table)
    omega = np.array([f[:count] for f in table])
    rows = []
    for j in range(count):
        for k in range(j, count):
            for sign, name in ((1, "+"), (-1, "-")):
                if sign == -1 and j == k:
                    continue
                combination = omega[:, k] + sign * omega[:, j]
                for n in orders:
                    gap = combination - n * omega_ex
                    for i in np.flatnonzero(((gap[:-1] <= 0) & (gap[1:] > 0)) | ((gap[:-1] >= 0) & (gap[1:] < 0))):
                        fraction = gap[i] / (gap[i] - gap[i + 1])
                        rows.append({"speed_rad_s": float(speeds[i] + fraction * (speeds[i + 1] - speeds[i])),
                                     "reason": f"{n}·Ω_ex = ω{k + 1} {name} ω{j + 1}"})
    return rows


def stability_speeds(model, excitation, speed_min: float, speed_max: float, grid: int = 8, n_modes=None,
                     kind: str = "ritz", control: FloquetControl = FloquetControl()) -> list[dict]:
    """Largest real part of all Floquet exponents at the grid and resonance speeds (module docstring):
    ``[{"speed_rad_s", "reason", "max_real_per_s", "stable"}]`` ascending in speed."""
    control = replace(control, basis=kind)
    if not speed_dependent(model):
        points = [{"speed_rad_s": float(speed_min), "reason": "the matrices do not depend on speed: one check"}]
    else:
        speeds = np.linspace(speed_min, speed_max, grid)
        points = [{"speed_rad_s": float(s), "reason": "grid"} for s in speeds]
        close = MERGE * (speed_max - speed_min)  # a crossing this near a checked speed is the same check
        for row in sorted(resonance_speeds(model, excitation.omega_ex, speeds, n_modes, kind),
                          key=lambda r: r["speed_rad_s"]):
            if min(abs(row["speed_rad_s"] - p["speed_rad_s"]) for p in points) > close:
                points.append(row)
    rows = []
    for point in sorted(points, key=lambda p: p["speed_rad_s"]):
        top, frequency = floquet_growth(model, excitation, point["speed_rad_s"], n_modes, control)
        rows.append({**point, "max_real_per_s": top, "frequency_rad_s": frequency, "stable": bool(top < 0)})
    return rows


def parametric_stability(model, excitation, low: float, high: float, n_modes: int = 8) -> ParametricStability:
    """:class:`ParametricStability` of ``model`` under ``excitation`` over ``low``–``high`` rad/s."""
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


def modulated_stability_threshold(model, speeds, n_modes: int = 8, operating: tuple[float, float] | None = None,
                                  excitation=None) -> StabilityResult:
    """:func:`~antiresonance.analysis.linear.stability.stability_threshold` over ``speeds`` and, with an active
    ``excitation``, the Floquet verdict (:func:`parametric_stability`) over the same range."""
    frozen = stability_threshold(model, speeds, n_modes, operating)
    if excitation is None or not excitation.active:
        return frozen
    return replace(frozen, parametric=parametric_stability(model, excitation, float(frozen.speeds[0]),
                                                           float(frozen.speeds[-1]), n_modes))


@dataclass(frozen=True, eq=False)
class StabilityMap:
    """Largest real part of all Floquet exponents (1/s; > 0 unstable) over (Ω_ex, speed) at one ε."""

    omega_ex: np.ndarray
    speeds: np.ndarray
    max_real: np.ndarray
    eps: float

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset({"max_real": (("omega_ex", "speed"), self.max_real,
                                        {"units": "1/s", "long_name": "largest Floquet exponent real part"})},
                          coords={"omega_ex": ("omega_ex", self.omega_ex, {"units": "rad/s"}),
                                  "speed": ("speed", self.speeds, {"units": "rad/s"})},
                          attrs={"analysis": "stability_map", "eps": self.eps})


def stability_map(model, excitation, omega_ex_values, speeds, n_modes=None, kind: str = "ritz",
                  control: FloquetControl = FloquetControl()) -> StabilityMap:
    """:class:`StabilityMap` of ``model`` at ``excitation``'s ε over ``omega_ex_values`` × ``speeds`` (rad/s);
    a speed-independent model is computed at one speed and repeated along the speed axis."""
    control = replace(control, basis=kind)
    speeds = np.asarray(speeds, dtype=float)
    columns = speeds if speed_dependent(model) else speeds[:1]
    values = np.empty((len(omega_ex_values), columns.size))
    for j, speed in enumerate(columns):
        for i, omega_ex in enumerate(omega_ex_values):
            values[i, j] = floquet_growth(model, excitation.at_frequency(omega_ex), float(speed), n_modes, control)[0]
    if columns.size < speeds.size:
        values = np.repeat(values, speeds.size, axis=1)
    return StabilityMap(np.asarray(omega_ex_values, float), speeds, values, float(excitation.eps))
