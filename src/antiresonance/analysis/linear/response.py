r"""Analytic steady-state unbalance response of the unmodulated system.

With :math:`f = \operatorname{Re}[u\,\Omega^2 e^{i\Omega t}]` the steady orbit is
:math:`q(t) = \operatorname{Re}[\hat q\,e^{i\Omega t}]`,

.. math::  \hat q = \bigl(K - \Omega^2 M + i\Omega C\bigr)^{-1} u\,\Omega^2 .

At a station, :math:`(y, z) = A\,(\cos\Omega t, \sin\Omega t)^T` with
:math:`A = \begin{bmatrix}\mathrm{Re}\,\hat y & -\mathrm{Im}\,\hat y\\ \mathrm{Re}\,\hat z & -\mathrm{Im}\,\hat z\end{bmatrix}`:
the 0-pk amplitudes are :math:`|\hat y|, |\hat z|` and the orbit ellipse's semi-axes are the singular values of A
(cross-coupled bearings make the orbit elliptic).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...models.system import RotorSystem
from ...units import to_rpm
from .modes import critical_speeds, modes
from .peaks import refined_peaks


@dataclass(frozen=True, eq=False)
class ResponseResult:
    """Steady unbalance response: ``amplitude`` (speed, station, component y|z|r) 0-pk m; ``minor`` semi-axis."""

    speeds: np.ndarray
    complex_response: np.ndarray
    amplitude: np.ndarray
    minor_axis: np.ndarray
    station_names: tuple[str, ...]
    peaks: list[dict]
    stable: bool
    parameters: dict

    def curves(self) -> dict[str, np.ndarray]:
        """dof name (``disc_y`` …) → amplitude vs speed, m."""
        return dof_curves(self.station_names, self.amplitude)

    def to_dict(self) -> dict:
        return {"peaks": self.peaks, "stable": self.stable, "speed_range_rad_s": [float(self.speeds[0]),
                float(self.speeds[-1])], "n_speeds": int(self.speeds.size), "parameters": self.parameters}

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {
                "amplitude": (("speed", "station", "component"), self.amplitude,
                              {"units": "m", "long_name": "steady 0-pk amplitude (r: major semi-axis)"}),
                "minor_axis": (("speed", "station"), self.minor_axis, {"units": "m"}),
                "response_real": (("speed", "station", "direction"), self.complex_response.real, {"units": "m"}),
                "response_imag": (("speed", "station", "direction"), self.complex_response.imag, {"units": "m"}),
            },
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "speed_rpm": ("speed", to_rpm(self.speeds), {"units": "rpm"}),
                    "station": list(self.station_names), "component": ["y", "z", "r"],
                    "direction": ["y", "z"]},
            attrs={"analysis": "response", "stable": int(self.stable)},
        )


def ellipse_axes(y_hat: np.ndarray, z_hat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Major and minor semi-axes of the orbit Re[(ŷ, ẑ) e^{iΩt}] (arrays of any matching shape)."""
    a = np.stack([np.stack([y_hat.real, -y_hat.imag], -1), np.stack([z_hat.real, -z_hat.imag], -1)], -2)
    singular = np.linalg.svd(a, compute_uv=False)
    return singular[..., 0], singular[..., 1]


def complex_amplitudes(system: RotorSystem, speeds: np.ndarray) -> np.ndarray:
    """q̂ (len(speeds), n) complex, m: (K − Ω²M + iΩC) q̂ = u Ω² at each speed."""
    mass, damping, stiffness = system.matrices()
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    dynamic = (stiffness[None] - speeds[:, None, None] ** 2 * mass[None]
               + 1j * speeds[:, None, None] * damping[None])
    return np.linalg.solve(dynamic, (system.unbalance[None] * speeds[:, None] ** 2)[..., None])[..., 0]


def station_amplitudes(station_response: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(amplitude (…, station, y|z|r), minor semi-axis (…, station)) of station phasors (…, station, y|z)."""
    major, minor = ellipse_axes(station_response[..., 0], station_response[..., 1])
    return np.concatenate([np.abs(station_response), major[..., None]], axis=-1), minor


def dof_curves(station_names, amplitude: np.ndarray) -> dict[str, np.ndarray]:
    """dof name (``disc_y`` …) → amplitude (…,) from an amplitude array (…, station, y|z|r)."""
    return {f"{name}_{c}": amplitude[..., s, k] for s, name in enumerate(station_names) for k, c in enumerate("yzr")}


def station_response(system: RotorSystem, speeds: np.ndarray) -> np.ndarray:
    """Phasors (len(speeds), station, y|z) of the output stations, m."""
    responses = complex_amplitudes(system, speeds)
    return np.stack([responses[:, [s.iy for s in system.stations]], responses[:, [s.iz for s in system.stations]]],
                    axis=-1)


def unbalance_response(system: RotorSystem, speeds: np.ndarray) -> ResponseResult:
    """Steady unbalance response at each speed (rad/s) of the unmodulated system; peaks refined on the analytic
    response (:func:`antiresonance.analysis.linear.peaks.refined_peaks`) and labelled ``mode k``."""
    speeds = np.asarray(speeds, dtype=float)
    phasors = station_response(system, speeds)
    amplitude, minor = station_amplitudes(phasors)
    names = tuple(s.name for s in system.stations)
    stable = bool(np.all(modes(system).eigenvalues.real < 0))
    labelled = [(f"mode {k + 1}", w) for k, w in enumerate(critical_speeds(system))]

    def evaluate(at):
        return dof_curves(names, station_amplitudes(station_response(system, at))[0])

    peaks = refined_peaks(speeds, dof_curves(names, amplitude), evaluate, labelled)
    return ResponseResult(speeds, phasors, amplitude, minor, names, peaks, stable, dict(system.parameters))


def steady_state(system: RotorSystem, speed: float) -> np.ndarray:
    """State [q, q̇] (m, m/s) of the steady unbalance orbit at constant ``speed`` with rotor angle φ = 0.

    A run-up started from it at Ω_s = ``speed`` has no start-up transient (useful for short windows)."""
    q_hat = complex_amplitudes(system, np.array([speed]))[0]
    return np.concatenate([q_hat.real, (1j * speed * q_hat).real])
