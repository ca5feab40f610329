r"""Campbell diagram and critical speeds from the assembled matrices, modes tracked by shape.

At each speed Ω the lowest oscillatory modes of the system at that speed (bearings and gyroscopic terms at Ω;
:func:`antiresonance.analysis.linear.eigen.damped_modes`) are computed, and each is matched to a mode of the previous
speed by its shape: the assignment maximises :math:`\sum \mathrm{MAC}` with a small penalty on the frequency
jump, cost :math:`1 - \mathrm{MAC}_{ij} + |\omega_j - \omega_i|/\omega_i` (Hungarian algorithm), so that lines
that cross or veer keep their identity instead of being re-sorted by frequency.  A few more modes than
reported are carried (:data:`SPARE`) so that a mode entering from above does not steal a reported line, and
where a reported mode's best match is weak (MAC < :data:`WEAK_MATCH`, e.g. where the bearing coefficients
change fast) the step is halved and tracked through the intermediate speed.

A critical speed of harmonic h is a root of :math:`g(\Omega) = \omega_m(\Omega) - h\Omega` for a tracked mode m:
bracketed on the grid and refined by the Illinois (modified regula falsi) method with a fresh eigensolution at
each trial speed, the mode taken as the one whose shape best matches (MAC) the bracketing mode; each critical
carries that mode's whirl, log decrement and damping ratio there.  Frequencies in rad/s; log dec
:math:`\delta = -2\pi\,\mathrm{Re}\,\lambda/\mathrm{Im}\,\lambda`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from .eigen import DENSE_MAX_STATES, DampedModes, ModalQuantities, log_dec, mac
from .speed_states import modes_at

SPARE = 4
WEAK_MATCH = 0.6  # MAC below which a step between two speeds is halved to keep the tracking
MAX_HALVINGS = 3
CROSSING_TOLERANCE = 1e-8  # relative speed change at which a crossing counts as converged
CROSSING_MISS = 1e-4  # relative |Im λ − hΩ| above which a refined crossing is dropped (the match was lost)
OVERDAMPED = 1.0 / np.sqrt(2.0)  # ζ at and above which a crossing is no critical speed: no resonance peak


@dataclass(frozen=True, eq=False)
class CampbellResult(ModalQuantities):
    """Tracked modes over speed: ``eigenvalues`` (speed, mode) complex 1/s; ``whirl`` (speed, mode) of
    forward|backward|mixed; ``critical_speeds`` rows (speed, frequency rad/s, whirl, log dec, harmonic, mode)
    of the crossings with ζ < :data:`OVERDAMPED`, ``overdamped_crossings`` the same rows of the others;
    ``continuity`` (speed, mode) the MAC of each mode with itself at the previous speed (1 at the first): below
    :data:`WEAK_MATCH` the line was not followed (a mode left or entered the reported set there)."""

    speeds: np.ndarray
    eigenvalues: np.ndarray
    whirl: np.ndarray
    critical_speeds: list[dict]
    harmonics: tuple[float, ...]
    method: str
    parameters: dict
    continuity: np.ndarray | None = None
    overdamped_crossings: tuple = ()

    def to_dict(self) -> dict:
        modes = [{"mode": m + 1, "frequency_rad_s": self.frequencies[:, m].tolist(),
                  "log_dec": self.log_decs[:, m].tolist(), "damping_ratio": self.damping_ratios[:, m].tolist(),
                  "whirl": [str(w) for w in self.whirl[:, m]],
                  "mac_with_previous": self.continuity[:, m].tolist()} for m in range(self.eigenvalues.shape[1])]
        return {"speeds_rad_s": self.speeds.tolist(), "modes": modes, "critical_speeds": self.critical_speeds,
                "overdamped_crossings": list(self.overdamped_crossings), "harmonics": list(self.harmonics),
                "method": self.method, "parameters": self.parameters}

    def to_xarray(self):
        import xarray as xr

        from ...units import to_rpm

        crit = self.critical_speeds
        return xr.Dataset(
            {"frequency": (("speed", "mode"), self.frequencies, {"units": "rad/s", "long_name": "damped ω_d"}),
             "log_dec": (("speed", "mode"), self.log_decs, {"units": "1"}),
             "damping_ratio": (("speed", "mode"), self.damping_ratios, {"units": "1"}),
             "whirl": (("speed", "mode"), self.whirl.astype(str)),
             "critical_speed": ("critical", np.array([c["speed_rad_s"] for c in crit], dtype=float),
                                {"units": "rad/s"}),
             "critical_frequency": ("critical", np.array([c["frequency_rad_s"] for c in crit], dtype=float),
                                    {"units": "rad/s"}),
             "critical_log_dec": ("critical", np.array([c["log_dec"] for c in crit], dtype=float), {"units": "1"}),
             "critical_harmonic": ("critical", np.array([c["harmonic"] for c in crit], dtype=float)),
             "critical_mode": ("critical", np.array([c["mode"] for c in crit], dtype=int)),
             "critical_whirl": ("critical", np.array([c["whirl"] for c in crit], dtype=str))},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "speed_rpm": ("speed", to_rpm(self.speeds), {"units": "rpm"}),
                    "mode": np.arange(1, self.eigenvalues.shape[1] + 1)},
            attrs={"analysis": "campbell", "method": self.method, "harmonics": np.asarray(self.harmonics)})


def match(previous: DampedModes, current: DampedModes) -> np.ndarray:
    """Index into ``current`` of the mode matching each mode of ``previous`` (module docstring)."""
    omega_old = previous.frequencies[:, None]
    cost = 1.0 - mac(previous.shapes, current.shapes) + np.abs(current.frequencies[None, :] - omega_old) / omega_old
    rows, columns = linear_sum_assignment(cost)
    order = np.empty(previous.eigenvalues.size, dtype=int)
    order[rows] = columns
    return order


def _reordered(modes: DampedModes, order: np.ndarray) -> DampedModes:
    return DampedModes(modes.eigenvalues[order], modes.shapes[:, order], tuple(modes.whirl[k] for k in order),
                       modes.kappa[:, order])


def _next(model, previous: DampedModes, speed_from: float, speed: float, carried: int, count: int,
          depth: int = 0) -> DampedModes:
    """The modes at ``speed`` in the order of ``previous`` (at ``speed_from``); where a reported mode's best match
    has MAC < :data:`WEAK_MATCH`, the step is halved (up to :data:`MAX_HALVINGS` times) and tracked through."""
    current = modes_at(model, speed, carried, start=previous.basis)
    width = min(previous.eigenvalues.size, current.eigenvalues.size)
    head = _reordered(previous, np.arange(width))
    order = match(head, current)
    quality = mac(head.shapes, current.shapes)[np.arange(width), order]
    if depth < MAX_HALVINGS and np.min(quality[:count]) < WEAK_MATCH:
        middle = _next(model, previous, speed_from, 0.5 * (speed_from + speed), carried, count, depth + 1)
        return _next(model, middle, 0.5 * (speed_from + speed), speed, carried, count, MAX_HALVINGS)
    rest = [k for k in range(current.eigenvalues.size) if k not in set(order)]
    return _reordered(current, np.concatenate([order, rest]).astype(int))


def tracked_modes(model, speeds: np.ndarray, count: int, progress=None) -> list[DampedModes]:
    """The modes at each speed, columns in the tracked order (``count`` + :data:`SPARE` carried);
    ``progress(fraction)`` told after each speed."""
    carried = count + SPARE
    found = [modes_at(model, float(speeds[0]), carried)]
    for before, speed in zip(speeds[:-1], speeds[1:]):
        found.append(_next(model, found[-1], float(before), float(speed), carried, count))
        if progress is not None:
            progress(len(found) / speeds.size)
    return found


def _mode_like(model, speed: float, shape: np.ndarray, carried: int, start=None) -> tuple[complex, str]:
    """Eigenvalue and whirl at ``speed`` of the mode whose shape best matches ``shape``."""
    modes = modes_at(model, speed, carried, start=start)
    k = int(np.argmax(mac(shape[:, None], modes.shapes)[0]))
    return complex(modes.eigenvalues[k]), modes.whirl[k]


def crossing(model, harmonic: float, low: tuple[float, complex], high: tuple[float, complex], shape: np.ndarray,
             carried: int, start=None, iterations: int = 12) -> tuple[float, complex, str]:
    r"""Root of :math:`\mathrm{Im}\,\lambda(\Omega) - h\Omega` between ``low`` = (Ω_a, λ_a) and ``high`` (Illinois)."""
    (a, lam_a), (b, lam_b) = low, high
    fa, fb = lam_a.imag - harmonic * a, lam_b.imag - harmonic * b
    whirl = ""
    speed, lam = (a, lam_a) if abs(fa) < abs(fb) else (b, lam_b)
    side = 0
    for _ in range(iterations):
        if fa == fb:
            break
        speed = b - fb * (b - a) / (fb - fa)
        lam, whirl = _mode_like(model, speed, shape, carried, start)
        f = lam.imag - harmonic * speed
        if f == 0 or abs(b - a) < CROSSING_TOLERANCE * abs(speed):
            break
        if np.sign(f) == np.sign(fb):
            b, fb = speed, f
            if side == -1:
                fa /= 2
            side = -1
        else:
            a, fa = speed, f
            if side == 1:
                fb /= 2
            side = 1
        if abs(f) < CROSSING_TOLERANCE * harmonic * speed:
            break
    if not whirl:
        lam, whirl = _mode_like(model, speed, shape, carried, start)
    return float(speed), lam, whirl


def critical_speeds(model, speeds: np.ndarray, found: list[DampedModes], count: int,
                    harmonics: tuple[float, ...]) -> list[dict]:
    """Crossings of each of the first ``count`` tracked modes with each harmonic line h·Ω, by speed (critical
    speeds and overdamped crossings alike: :func:`campbell` parts them)."""
    rows = []
    carried = found[0].eigenvalues.size
    for harmonic in harmonics:
        for m in range(count):
            lam = np.array([f.eigenvalues[m] for f in found])
            gap = lam.imag - harmonic * speeds
            for k in np.flatnonzero(np.sign(gap[:-1]) * np.sign(gap[1:]) < 0):
                speed, root, whirl = crossing(model, harmonic, (speeds[k], lam[k]), (speeds[k + 1], lam[k + 1]),
                                              found[k].shapes[:, m], carried, found[k].basis)
                if abs(root.imag - harmonic * speed) > CROSSING_MISS * harmonic * speed:
                    continue
                rows.append({"mode": m + 1, "harmonic": float(harmonic), "speed_rad_s": speed,
                             "frequency_rad_s": float(root.imag), "whirl": whirl,
                             "log_dec": float(log_dec(root)), "damping_ratio": float(-root.real / abs(root))})
    return sorted(rows, key=lambda row: (row["speed_rad_s"], row["harmonic"]))


def campbell(model, speeds, n_modes: int = 8, harmonics=(1.0,), progress=None) -> CampbellResult:
    """Campbell diagram of ``model`` over ``speeds`` (rad/s, ascending): the lowest ``n_modes`` modes tracked
    by shape, their whirl, and the critical speeds of each harmonic (module docstring); ``progress(fraction)``
    told as the speeds are tracked."""
    speeds = np.asarray(speeds, dtype=float)
    found = tracked_modes(model, speeds, n_modes, progress)
    count = min(n_modes, min(f.eigenvalues.size for f in found))
    eigenvalues = np.array([f.eigenvalues[:count] for f in found])
    whirl = np.array([f.whirl[:count] for f in found], dtype=object)
    continuity = np.ones((speeds.size, count))
    for k in range(1, speeds.size):
        continuity[k] = np.diag(mac(found[k - 1].shapes[:, :count], found[k].shapes[:, :count]))
    crossings = critical_speeds(model, speeds, found, count, tuple(harmonics))
    # a mode with ζ ≥ 1/√2 has no resonance: the unbalance response Ω²/|k − mΩ² + icΩ| of one degree of
    # freedom has a maximum only for ζ < 1/√2 (at Ω²/ω² = 1/(1 − 2ζ²)), so such a crossing (an overdamped
    # film root on soft low-speed bearings) is no critical speed
    criticals = [row for row in crossings if row["damping_ratio"] < OVERDAMPED]
    overdamped = tuple(row for row in crossings if row["damping_ratio"] >= OVERDAMPED)
    system = model.system(float(speeds[0]))
    method = "dense" if 2 * system.n_dof <= DENSE_MAX_STATES else "shift-invert"
    parameters = {key: value for key, value in system.parameters.items() if key != "speed_rad_s"}
    return CampbellResult(speeds, eigenvalues, whirl, criticals, tuple(float(h) for h in harmonics), method,
                          parameters, continuity, overdamped)
