r"""Checks of an anti-resonance design point over the whole operating range (issue 14, items 3-4).

* **Target mode.**  :func:`target_mode`: the mode that carries the unbalance response at the design speed,
  from the modal expansion of the steady response in first-order form,
  :math:`\hat x = \sum_k \phi_k\,(\psi_k^T b)/(i\Omega - \lambda_k)`, :math:`b = [0, M^{-1}u\Omega^2]`; the
  mode of the largest contribution at the output stations.  A nearly undamped local mode carries no
  unbalance response, so it is never chosen.
* **Stability at every speed.**  :func:`~antiresonance.analysis.periodic.range_stability.stability_speeds`:
  the Floquet exponents at a uniform grid and at every combination-resonance speed of the range.
* **Sidebands.**  :func:`sideband_flags`: the local maxima over speed of the ±1 sideband amplitudes
  :math:`|q_{\pm1}|` of the harmonic-balance response at the output, which sit where :math:`|\Omega \pm
  \Omega_{ex}|` meets a natural frequency, with the mode of that frequency, its damping ratio and the amplitude.
* :func:`verify_design` puts these together with the harmonic-balance operating-range and critical maxima,
  modulated and unmodulated, into the fields of ``design --json``.
"""

from __future__ import annotations

import numpy as np

from ..linear.peaks import peak_in
from ..linear.speed_states import modes_at
from ..periodic.floquet import FloquetControl, mode_labels
from ..periodic.harmonic_balance import harmonic_balance
from ..periodic.range_stability import speed_dependent, stability_speeds

CRITICAL_WINDOW = 0.2  # the critical peak is the largest value within ±20 % of the design speed
SIDEBAND_THRESHOLD = 0.01  # sidebands below 1 % of the unmodulated operating maximum are not flagged
SIDEBAND_MODES = 12  # modes solved first for a sideband's nearest mode


def target_mode(system, speed: float) -> int:
    """Number (as :func:`~antiresonance.analysis.periodic.floquet.mode_labels` counts) of the mode that carries the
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
            frequency = abs(speeds[i] + order * balance.omega_ex)
            mode, value = _nearest_mode(model, float(speeds[i]) if speed_dependent(model) else 0.0, frequency)
            rows.append({"speed_rad_s": float(speeds[i]), "mode": mode, "order": order,
                         "frequency_rad_s": float(frequency), "damping_ratio": float(-value.real / abs(value)),
                         "amplitude_m": float(curve[i])})
    return sorted(rows, key=lambda r: -r["amplitude_m"])


def _nearest_mode(model, speed: float, frequency: float) -> tuple[int, complex]:
    """(number, eigenvalue) of the oscillatory mode at ``speed`` whose damped frequency is nearest ``frequency``
    rad/s: the lowest modes (:func:`~antiresonance.analysis.linear.speed_states.modes_at`), doubled in number
    until one lies above ``frequency`` or every mode is in (a dense solve of every state at each sideband peak
    was 4 s of each candidate on the turbine)."""
    count = SIDEBAND_MODES
    while True:
        modes = modes_at(model, speed, count)
        if modes.eigenvalues.size < count or modes.frequencies[-1] > frequency:
            break
        count *= 2
    k = int(np.argmin(np.abs(modes.frequencies - frequency)))
    return k + 1, complex(modes.eigenvalues[k])


def verify_design(model, excitation, design_speed: float, speeds: np.ndarray, output: str,
                  operating_max: float | None = None, omega_ex_range: tuple | None = None,
                  basis: dict | None = None, n_modes=None, kind: str = "ritz", stability_grid: int = 8,
                  control: FloquetControl = FloquetControl(), unmodulated=None, balance=None) -> dict:
    """The fields of ``design --json`` (issue 14) for the point ``excitation`` (its Ω_ex and ε):
    ``{"omega_ex_rad_s", "eps", "stable_all_speeds", "unstable_speeds_rad_s", "operating_max_m",
    "operating_max_unmodulated_m", "critical_peak_m", "critical_peak_unmodulated_m", "sidebands",
    "on_range_edge", "basis", "stability_checks", "harmonics"}``, on the harmonic-balance response at
    ``speeds`` (rad/s) of ``output``; ``omega_ex_range`` (low, high, step) the searched range; ``unmodulated``
    the harmonic balance at ε = 0 on the same speeds if already computed (it is the same for every point),
    ``balance`` the one at ``excitation`` likewise."""
    top = speeds[-1] if operating_max is None else operating_max
    balance = harmonic_balance(model, excitation, speeds) if balance is None else balance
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
