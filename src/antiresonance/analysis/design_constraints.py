r"""Checks of an anti-resonance design point over the whole operating range (issue 14, items 3-4).

* **Target mode.**  :func:`target_mode`: the mode that carries the unbalance response at the design speed,
  from the modal expansion of the steady response in first-order form,
  :math:`\hat x = \sum_k \phi_k\,(\psi_k^T b)/(i\Omega - \lambda_k)`, :math:`b = [0, M^{-1}u\Omega^2]`; the
  mode of the largest contribution at the output stations.  A nearly undamped local mode carries no
  unbalance response, so it is never chosen.
* **Stability at every speed.**  :func:`stability_speeds` checks the Floquet exponents (all of them) at a
  uniform grid of speeds over the range *and* at the speeds where a parametric resonance condition
  :math:`n\Omega_{ex} = \omega_j(\Omega) \pm \omega_k(\Omega)` (n = 1, 2; j = k the principal one) is met,
  :math:`\omega_j(\Omega)` the damped frequencies of the Floquet basis at each grid speed (crossings
  interpolated; one within 0.5 % of the range of a speed already checked is not checked again).  A narrow
  instability band sits at such a speed, so it is not missed between grid points.
  A model whose matrices do not depend on speed (the Jeffcott rotor) has the same exponents at every speed and
  is checked once.
* **Sidebands.**  :func:`sideband_flags`: the local maxima over speed of the ±1 sideband amplitudes
  :math:`|q_{\pm1}|` of the harmonic-balance response at the output, which sit where :math:`|\Omega \pm
  \Omega_{ex}|` meets a natural frequency, with the mode of that frequency, its damping ratio and the amplitude.
* :func:`verify_design` puts these together with the harmonic-balance operating-range and critical maxima,
  modulated and unmodulated, into the fields of ``design --json``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .floquet import FloquetControl, floquet_growth, mode_labels, reduced_basis
from .harmonic_balance import harmonic_balance
from .peaks import peak_in

CRITICAL_WINDOW = 0.2  # the critical peak is the largest value within ±20 % of the design speed
MERGE = 0.005  # resonance speeds within 0.5 % of the range of a checked speed are not checked again
SIDEBAND_THRESHOLD = 0.01  # sidebands below 1 % of the unmodulated operating maximum are not flagged


def speed_dependent(model) -> bool:
    """True when the model's matrices depend on speed (the model protocol's ``speed_dependent``)."""
    return model.speed_dependent


def target_mode(system, speed: float) -> int:
    """Number (as :func:`~antiresonance.analysis.floquet.mode_labels` counts) of the mode that carries the
    unbalance response at ``speed`` (module docstring)."""
    n = system.n_dof
    values, vectors = np.linalg.eig(system.state_matrix())
    labels = mode_labels(values)
    b = np.concatenate([np.zeros(n), np.linalg.solve(system.mass, system.unbalance * speed**2)])
    weights = np.linalg.solve(vectors, b) / (1j * speed - values)
    outputs = np.array([[s.iy, s.iz] for s in system.stations]).ravel()
    contribution = np.linalg.norm(vectors[outputs] * weights[None, :], axis=0)
    contribution = np.where((labels > 0) & (values.imag > 0), contribution, -1.0)
    return int(labels[int(np.argmax(contribution))])


def _frequencies(system, n_modes, kind) -> tuple[np.ndarray, np.ndarray]:
    """Damped frequencies (rad/s) and damping ratios of the oscillatory modes of the Floquet basis, ascending."""
    basis = reduced_basis(system, n_modes, kind)
    values = np.linalg.eigvals(basis.project(system.state_matrix()))
    upper = values[(mode_labels(values) > 0) & (values.imag > 0)]
    upper = upper[np.argsort(upper.imag)]
    return upper.imag, -upper.real / np.abs(upper)


def resonance_speeds(model, omega_ex: float, speeds: np.ndarray, n_modes=None, kind="ritz",
                     orders=(1, 2)) -> list[dict]:
    """Speeds in ``speeds``' range where n Ω_ex = ω_j(Ω) ± ω_k(Ω) (module docstring); ω on the ``speeds`` grid."""
    if not speed_dependent(model):
        return []
    table = [_frequencies(model.system(float(s)), n_modes, kind)[0] for s in speeds]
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
    from dataclasses import replace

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


def sideband_flags(balance, model, output: str, speed_max: float, scale: float) -> list[dict]:
    """Local maxima of the ±1 sideband amplitudes of ``output`` (a ``<station>_r`` name) over speeds ≤
    ``speed_max``, above ``SIDEBAND_THRESHOLD`` × ``scale`` (m): ``[{"speed_rad_s", "mode", "order",
    "frequency_rad_s", "damping_ratio", "amplitude_m"}]``, largest first."""
    station = balance.station_names.index(output.rsplit("_", 1)[0])
    bands = balance.sidebands()[:, :, station]
    speeds = balance.speeds
    rows = []
    for order in (-1, 1):
        if order not in balance.orders:
            continue
        curve = bands[:, int(np.flatnonzero(balance.orders == order)[0])]
        inner = np.flatnonzero((curve[1:-1] > curve[:-2]) & (curve[1:-1] >= curve[2:])) + 1
        for i in inner:
            if speeds[i] > speed_max or curve[i] < SIDEBAND_THRESHOLD * scale:
                continue
            system = model.system(float(speeds[i])) if speed_dependent(model) else (
                model.system() if hasattr(model, "system") else model)
            values = np.linalg.eigvals(system.state_matrix())
            labels = mode_labels(values)
            upper = np.flatnonzero((labels > 0) & (values.imag > 0))
            frequency = abs(speeds[i] + order * balance.omega_ex)
            k = upper[np.argmin(np.abs(values.imag[upper] - frequency))]
            rows.append({"speed_rad_s": float(speeds[i]), "mode": int(labels[k]), "order": order,
                         "frequency_rad_s": float(frequency), "damping_ratio": float(-values[k].real / abs(values[k])),
                         "amplitude_m": float(curve[i])})
    return sorted(rows, key=lambda r: -r["amplitude_m"])


def verify_design(model, excitation, design_speed: float, speeds: np.ndarray, output: str,
                  operating_max: float | None = None, omega_ex_range: tuple | None = None,
                  basis: dict | None = None, n_modes=None, kind: str = "ritz", stability_grid: int = 8,
                  control: FloquetControl = FloquetControl(), unmodulated=None) -> dict:
    """The fields of ``design --json`` (issue 14) for the point ``excitation`` (its Ω_ex and ε):
    ``{"omega_ex_rad_s", "eps", "stable_all_speeds", "unstable_speeds_rad_s", "operating_max_m",
    "operating_max_unmodulated_m", "critical_peak_m", "critical_peak_unmodulated_m", "sidebands",
    "on_range_edge", "basis", "stability_checks", "harmonics"}``, on the harmonic-balance response at
    ``speeds`` (rad/s) of ``output``; ``omega_ex_range`` (low, high, step) the searched range; ``unmodulated``
    the harmonic balance at ε = 0 on the same speeds if already computed (it is the same for every point)."""
    top = speeds[-1] if operating_max is None else operating_max
    balance = harmonic_balance(model, excitation, speeds)
    plain = harmonic_balance(model, excitation.scaled(0.0), speeds) if unmodulated is None else unmodulated
    curve, reference = balance.curves()[output], plain.curves()[output]
    window = (design_speed * (1 - CRITICAL_WINDOW), design_speed * (1 + CRITICAL_WINDOW))
    checks = stability_speeds(model, excitation, float(speeds[0]), float(top), stability_grid, n_modes, kind,
                              control)
    unmodulated_max = peak_in(speeds, reference, 0.0, top)[1]
    edge = None
    if omega_ex_range is not None:
        low, high, step = omega_ex_range
        edge = bool(excitation.omega_ex <= low + 0.5 * step or excitation.omega_ex >= high - 0.5 * step)
    return {"omega_ex_rad_s": float(excitation.omega_ex), "eps": float(excitation.eps),
            "stable_all_speeds": all(row["stable"] for row in checks),
            "unstable_speeds_rad_s": [row["speed_rad_s"] for row in checks if not row["stable"]],
            "operating_max_m": peak_in(speeds, curve, 0.0, top)[1],
            "operating_max_unmodulated_m": unmodulated_max,
            "critical_peak_m": peak_in(speeds, curve, *window)[1],
            "critical_peak_unmodulated_m": peak_in(speeds, reference, *window)[1],
            "sidebands": [{k: row[k] for k in ("speed_rad_s", "mode", "amplitude_m")}
                          for row in sideband_flags(balance, model, output, top, unmodulated_max)],
            "on_range_edge": edge,
            "basis": basis if basis is not None else {"kind": "full" if n_modes is None else kind,
                                                      "modes": n_modes, "converged": None},
            "stability_checks": checks, "harmonics": balance.convergence["harmonics"]}


def runup_agreement(design: dict, acceleration: float) -> dict:
    """How far the verification run-ups of ``recommend`` (``runup``, ``runup_reference``) are from the
    harmonic-balance figures of :func:`verify_design` (relative differences; the run-up's transient
    attenuation at ``acceleration`` rad/s² is part of the difference)."""
    pairs = {"critical_peak": (design["runup"]["peak_first_critical"], design["critical_peak_m"]),
             "critical_peak_unmodulated": (design["runup_reference"]["peak_first_critical"],
                                           design["critical_peak_unmodulated_m"]),
             "operating_max": (design["runup"]["max_operating"], design["operating_max_m"]),
             "operating_max_unmodulated": (design["runup_reference"]["max_operating"],
                                           design["operating_max_unmodulated_m"])}
    differences = {f"{name}_relative_difference": float(runup / balance - 1) for name, (runup, balance) in pairs.items()}
    return {**differences, "within_5_percent": all(abs(v) <= 0.05 for v in differences.values()),
            "acceleration_rad_s2": acceleration,
            "note": "run-up minus harmonic balance; a run-up through a resonance peaks lower than the steady "
                    "response by its transient attenuation, which grows with the acceleration"}


def flat_objective(decay_rates: np.ndarray, index: int, tolerance: float = 0.01) -> bool:
    """True when the objective (decay rates along Ω_ex at the chosen ε) varies by less than ``tolerance``
    (relative) over the chosen grid point and its neighbours: the optimum's position is then not meaningful."""
    values = np.asarray(decay_rates, dtype=float)[max(0, index - 1): index + 2]
    return bool(np.ptp(values) < tolerance * np.max(np.abs(values)))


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
    from dataclasses import replace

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
