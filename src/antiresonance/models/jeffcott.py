r"""Jeffcott rotor with a mid-span disc and a journal mass at each end (paper section 3, eqs. 1-2).

Generalised coordinates :math:`q = [y, z, y_j, z_j]` (m): disc and journal displacements, y vertical,
z horizontal; both journals move alike by symmetry.  With :math:`k` the shaft stiffness between disc and
journals (:math:`k = 48EI/L^3` for a simply supported shaft, or :math:`k = m_d\Omega_0^2`):

.. math::

    m_d\ddot y + k(y - y_j) &= F^u_y \\
    2m_j\ddot y_j + k(y_j - y) + 2F_Y &= 0

and likewise in z, where :math:`F_Y, F_Z` is one bearing's film force (eq. 2).  The bearing matrices
enter the assembled system doubled (two identical bearings) and are the part that the modulation scales.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..bearings.film_source import FilmSource
from ..bearings.linear import LinearBearing
from ..errors import require
from .system import BearingSlot, RotorSystem, Station, output_names


def beam_stiffness(youngs_modulus: float, length: float, diameter: float) -> float:
    r"""Mid-span stiffness of a simply supported solid round shaft, :math:`48EI/L^3`, :math:`I = \pi D^4/64` (N/m)."""
    for key, value in (("youngs_modulus", youngs_modulus), ("length", length), ("diameter", diameter)):
        require(math.isfinite(value) and value > 0, key, value, "must be finite and > 0 (SI units)")
    second_moment = math.pi * diameter**4 / 64.0
    return 48.0 * youngs_modulus * second_moment / length**3


MAX_FREQUENCY = 1e12  # rad/s: a larger √(k/m) overflows the state matrix's eigen-solve (a mass of 1e-300 kg)


@dataclass(frozen=True, eq=False)
class JeffcottRotor:
    """The paper's Jeffcott rotor on two identical bearings.

    Parameters
    ----------
    disc_mass : float
        m_d, kg.
    journal_mass : float
        m_j at *each* end, kg.
    shaft_stiffness : float
        k between disc and journals, N/m.
    bearing : LinearBearing
        Coefficients of *one* bearing (N/m, N·s/m).
    unbalance_eccentricity : float
        δ, disc mass-centre offset, m (the unbalance is m_d δ).
    bearing_clearance : float, optional
        Radial clearance of the bearings, m: a run-up stops when the journal orbit passes it.
    film : FilmSource, optional
        The bearings' Reynolds film and pad motion, for the nonlinear-film run-up (the linear analyses use
        ``bearing``).
    gravity : float
        g, m/s², acting along −y (vertical); each bearing carries half the rotor's weight (m_d + 2 m_j) g / 2.
    """

    disc_mass: float
    journal_mass: float
    shaft_stiffness: float
    bearing: LinearBearing
    unbalance_eccentricity: float = 0.0
    bearing_clearance: float | None = None
    film: FilmSource | None = None
    gravity: float = 9.80665

    def __post_init__(self) -> None:
        require(math.isfinite(self.gravity) and self.gravity >= 0, "gravity", self.gravity, "must be ≥ 0 m/s²")
        require(math.isfinite(self.disc_mass) and self.disc_mass > 0, "disc_mass", self.disc_mass,
                "must be finite and > 0 kg")
        require(math.isfinite(self.journal_mass) and self.journal_mass > 0, "journal_mass", self.journal_mass,
                "must be finite and > 0 kg")
        require(math.isfinite(self.shaft_stiffness) and self.shaft_stiffness > 0, "shaft_stiffness",
                self.shaft_stiffness, "must be finite and > 0 N/m")
        require(math.isfinite(self.unbalance_eccentricity) and self.unbalance_eccentricity >= 0,
                "unbalance_eccentricity", self.unbalance_eccentricity, "must be finite and ≥ 0 m")
        if self.bearing_clearance is not None:
            require(math.isfinite(self.bearing_clearance) and self.bearing_clearance > 0, "bearing_clearance",
                    self.bearing_clearance, "must be a radial clearance > 0 m")
        stiffest = max(self.shaft_stiffness, float(np.max(np.abs(self.bearing.stiffness))))
        for key in ("disc_mass", "journal_mass"):
            mass = getattr(self, key)
            require(stiffest / mass <= MAX_FREQUENCY**2, key, mass,
                    f"too small for stiffnesses up to {stiffest:.3g} N/m: √(k/m) = {math.sqrt(stiffest / mass):.3g} "
                    f"rad/s exceeds {MAX_FREQUENCY:g} rad/s")

    @property
    def omega0(self) -> float:
        r"""1st natural frequency on rigid supports, :math:`\Omega_0 = \sqrt{k/m_d}` (rad/s)."""
        return math.sqrt(self.shaft_stiffness / self.disc_mass)

    @property
    def stations(self) -> tuple[Station, Station]:
        clearance = math.inf if self.bearing_clearance is None else self.bearing_clearance
        return Station("disc", 0, 1), Station("journal", 2, 3, clearance)

    speed_range = (0.0, math.inf)  # linear bearings: nothing depends on speed
    speed_dependent = False
    n_dof = 4  # y, z of the disc and of the journals

    @property
    def dof_names(self) -> list[str]:
        return output_names(self.stations)

    @property
    def reference_speed(self) -> float:
        """Ω0, the scale of the paper's figures (rad/s)."""
        return self.omega0

    def parameters(self, speed: float | None = None) -> dict:
        """The rotor's data (SI); the same at every speed."""
        return {
            "model": "jeffcott",
            "disc_mass_kg": self.disc_mass,
            "journal_mass_kg": self.journal_mass,
            "shaft_stiffness_N_per_m": self.shaft_stiffness,
            "omega0_rad_s": self.omega0,
            "unbalance_eccentricity_m": self.unbalance_eccentricity,
            "bearing_stiffness_N_per_m": self.bearing.stiffness.ravel().tolist(),
            "bearing_damping_Ns_per_m": self.bearing.damping.ravel().tolist(),
            **({} if self.bearing_clearance is None else {"bearing_clearance_m": self.bearing_clearance}),
        }

    def system(self, speed: float | None = None) -> RotorSystem:
        """The assembled 4-DOF system (see module docstring), the same at every ``speed``."""
        k = self.shaft_stiffness
        mass = np.diag([self.disc_mass, self.disc_mass, 2 * self.journal_mass, 2 * self.journal_mass])
        eye = np.eye(2)
        stiffness = np.block([[k * eye, -k * eye], [-k * eye, k * eye]])
        zeros = np.zeros((4, 4))
        bearing_stiffness, bearing_damping = zeros.copy(), zeros.copy()
        bearing_stiffness[2:, 2:] = 2.0 * self.bearing.stiffness
        bearing_damping[2:, 2:] = 2.0 * self.bearing.damping
        unbalance = np.zeros(4, dtype=complex)
        unbalance[0] = 1j * self.disc_mass * self.unbalance_eccentricity
        unbalance[1] = self.disc_mass * self.unbalance_eccentricity
        return RotorSystem(mass, stiffness, zeros, bearing_stiffness, bearing_damping, unbalance, self.stations,
                           self.parameters(), (BearingSlot("journal", 2, 3, 2.0),))

    def weight(self) -> np.ndarray:
        """The rotor's weight on its dofs, N: (m_d g, 2 m_j g) along −y."""
        return -self.gravity * np.array([self.disc_mass, 0.0, 2 * self.journal_mass, 0.0])

    def bearing_load(self) -> np.ndarray:
        """The static load (W_y, W_z) on each of the two bearings, N: half the weight."""
        return np.array([-0.5 * self.gravity * (self.disc_mass + 2 * self.journal_mass), 0.0])
