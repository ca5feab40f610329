r"""Coefficients of an adjustable bearing whose pads move periodically (paper section 2, figure 2).

The movable pads are displaced radially by :math:`d(t) = d_0\sin\Omega_{ex}t` about their static position.
The journal is held at its static equilibrium :math:`q_0` (found with the pads at rest), and at each pad phase
:math:`\tau = \Omega_{ex}t` the film is solved quasi-statically with the pad displacement d(τ) in the film
thickness and the pad velocity :math:`\dot d = d_0\Omega_{ex}\cos\tau` in the squeeze term.  Linearising about
:math:`q_0` at each phase gives :math:`K(\tau)`, :math:`C(\tau)` (:func:`~antiresonance.bearings.coefficients.
film_coefficients`), and the film force the pad motion itself induces at the fixed journal position,
:math:`\Delta F(\tau) = F(q_0, d(\tau), \dot d(\tau)) - F(q_0, 0, 0)` — a direct forcing that the paper's
linear model :math:`K(t) = (1+\varepsilon\sin\Omega_{ex}t)K` leaves out.

Quasi-static means the film has no inertia: valid while the squeeze number stays small, which the Reynolds
equation assumes anyway.  Summaries per coefficient :math:`K_{ij}(\tau)`:

* the mean :math:`\bar K_{ij}` and the equivalent modulation depth
  :math:`\varepsilon_{ij} = \tfrac12(\max K_{ij} - \min K_{ij})/|\bar K_{ij}|` (the ε of the (1 + ε sin) law);
* the Fourier content :math:`K_{ij}(\tau) = \bar K_{ij} + \sum_h a_h\cos h\tau + b_h\sin h\tau`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, require
from .coefficients import BearingCoefficients, film_coefficients
from .equilibrium import bearing_coefficients
from .reynolds import FilmModel


@dataclass(frozen=True, eq=False)
class PadMotionResult:
    """K(τ), C(τ) (N/m, N·s/m, y/z frame) and the induced force ΔF(τ) (N) over one pad period.

    ``phase`` (n,) rad, ``time`` (n,) s over one period 2π/Ω_ex, ``stiffness``/``damping`` (n, 2, 2),
    ``force`` (n, 2); ``static`` the equilibrium with the pads at rest; ``amplitude`` d0/c."""

    amplitude: float
    omega_ex: float
    phase: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    force: np.ndarray
    static: BearingCoefficients

    @property
    def time(self) -> np.ndarray:
        return self.phase / self.omega_ex if self.omega_ex > 0 else np.zeros_like(self.phase)

    @property
    def mean_stiffness(self) -> np.ndarray:
        return self.stiffness.mean(axis=0)

    @property
    def mean_damping(self) -> np.ndarray:
        return self.damping.mean(axis=0)

    def depth(self) -> tuple[np.ndarray, np.ndarray]:
        """Equivalent modulation depths (ε_K, ε_C), each 2×2: half peak-to-peak over |mean|."""
        def eps(values):
            mean = np.abs(values.mean(axis=0))
            return 0.5 * (values.max(axis=0) - values.min(axis=0)) / np.where(mean > 0, mean, np.inf)
        return eps(self.stiffness), eps(self.damping)

    def harmonics(self, values: np.ndarray, count: int = 4) -> tuple[np.ndarray, np.ndarray]:
        """(a_h, b_h), h = 1..count, each (count, 2, 2): values(τ) − mean = Σ a_h cos hτ + b_h sin hτ."""
        n = self.phase.size
        require(2 * count < n, "harmonics", count, f"need fewer than {n // 2} harmonics for {n} phases")
        spectrum = np.fft.rfft(values, axis=0) * 2.0 / n
        return spectrum[1:count + 1].real, -spectrum[1:count + 1].imag

    def to_dict(self) -> dict:
        eps_k, eps_c = self.depth()
        a_k, b_k = self.harmonics(self.stiffness)
        a_c, b_c = self.harmonics(self.damping)
        return {"amplitude_d0_over_c": self.amplitude, "omega_ex_rad_s": self.omega_ex,
                "speed_rad_s": self.static.speed, "sommerfeld": self.static.sommerfeld,
                "eccentricity": self.static.eccentricity,
                "mean": {"K": self.mean_stiffness.tolist(), "C": self.mean_damping.tolist()},
                "depth": {"K": eps_k.tolist(), "C": eps_c.tolist()},
                "harmonics": {"K_cos": a_k.tolist(), "K_sin": b_k.tolist(), "C_cos": a_c.tolist(),
                              "C_sin": b_c.tolist()},
                "induced_force_amplitude_N": (0.5 * (self.force.max(axis=0) - self.force.min(axis=0))).tolist(),
                "induced_force_over_load": float(np.max(np.hypot(*self.force.T)) / self.static.load_magnitude)}


def pad_motion(film: FilmModel, speed: float, load, amplitude: float, omega_ex: float, phases: int = 32,
               static: BearingCoefficients | None = None, pad_phases=None) -> PadMotionResult:
    """K(τ), C(τ) and ΔF(τ) for d_k(t) = d0 sin(Ω_ex t + φ_k) of the bearing's movable pads (d0 = amplitude · c;
    ``pad_phases`` φ_k in rad, one per pad, default all 0: the pads move together)."""
    bearing = film.bearing
    movable = np.array([pad.movable for pad in bearing.pads], dtype=float)
    if not movable.any():
        raise InputError("bearing.geometry", bearing.kind, "pad motion needs movable pads (geometry = "
                         "'adjustable', or movable = true on a [[bearing.pad]])")
    require(math.isfinite(amplitude) and 0 <= amplitude < 1, "amplitude", amplitude, "d0/c must be in [0, 1)")
    require(math.isfinite(omega_ex) and omega_ex >= 0, "omega_ex", omega_ex, "must be ≥ 0 rad/s")
    require(isinstance(phases, int) and phases >= 8, "phases", phases, "must be an integer ≥ 8")
    static = static or bearing_coefficients(film, speed, load)
    c = bearing.clearance
    base = film.base_displacements
    phase = np.linspace(0.0, 2 * math.pi, phases, endpoint=False)
    lead = np.zeros(movable.size) if pad_phases is None else np.asarray(pad_phases, dtype=float)
    require(lead.shape == movable.shape, "pad_phases", list(lead), f"needs one phase per pad ({movable.size})")
    stiffness = np.zeros((phases, 2, 2))
    damping = np.zeros((phases, 2, 2))
    force = np.zeros((phases, 2))
    static_force = -static.load
    for k, tau in enumerate(phase):
        d = base + movable * amplitude * c * np.sin(tau + lead)
        rate = movable * amplitude * c * omega_ex * np.cos(tau + lead)
        f, stiffness[k], damping[k] = film_coefficients(film, speed, static.position, displacement=d, rate=rate)
        force[k] = f - static_force
    return PadMotionResult(amplitude, omega_ex, phase, stiffness, damping, force, static)


def pad_motion_dataset(results: list[PadMotionResult]):
    """The results of several (d0, Ω_ex) cases as one xarray Dataset over (case, phase, row, col)."""
    import xarray as xr

    phase = results[0].phase
    data = {"K": (("case", "phase", "row", "col"), np.array([r.stiffness for r in results]), {"units": "N/m"}),
            "C": (("case", "phase", "row", "col"), np.array([r.damping for r in results]), {"units": "N s/m"}),
            "induced_force": (("case", "phase", "component"), np.array([r.force for r in results]),
                              {"units": "N", "long_name": "film force induced by the pad motion at fixed journal"}),
            "depth_K": (("case", "row", "col"), np.array([r.depth()[0] for r in results]), {"units": "1"}),
            "depth_C": (("case", "row", "col"), np.array([r.depth()[1] for r in results]), {"units": "1"})}
    coords = {"phase": ("phase", phase, {"units": "rad", "long_name": "pad phase Ω_ex t"}),
              "amplitude": ("case", [r.amplitude for r in results], {"units": "1", "long_name": "d0/c"}),
              "omega_ex": ("case", [r.omega_ex for r in results], {"units": "rad/s"}),
              "row": ["y", "z"], "col": ["y", "z"], "component": ["y", "z"]}
    static = results[0].static
    return xr.Dataset(data, coords=coords, attrs={"analysis": "bearing_pad_motion", "speed_rad_s": static.speed,
                                                  "sommerfeld": static.sommerfeld,
                                                  "eccentricity": static.eccentricity})
