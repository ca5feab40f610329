r"""A multi-station shaft line as a lumped-mass (Myklestad-Prohl) model.

The rotor is a chain of stations 0..N-1 joined by massless Euler-Bernoulli beam segments.  Each segment's mass
:math:`m_e = \rho A L` is split into two equal halves at its end stations, each half carrying the rotary
inertia of its cross-section (a Rayleigh beam lumped):

.. math::

    m = \tfrac12 m_e, \qquad I_d = \tfrac12 m_e\,\frac{r_o^2 + r_i^2}{4}, \qquad
    I_p = \tfrac12 m_e\,\frac{r_o^2 + r_i^2}{2},

and added masses (blading, couplings) add their mass, diametral :math:`I_d` and polar :math:`I_p` inertia at a
station.  Degrees of freedom per station, in this order: :math:`[y, z, \theta_y, \theta_z]` with y vertical,
z horizontal (m) and the slopes :math:`\theta_y = dy/dx`, :math:`\theta_z = dz/dx` (rad).  The rotor spins
about +x at Ω (the unbalance force turns from +z towards −y, as in :mod:`antiresonance.models.system`).

Equations of motion (the assembled :class:`~antiresonance.models.system.RotorSystem` at a speed Ω):

.. math::

    M\ddot q + \bigl(\Omega G + C_b(\Omega)\bigr)\dot q + \bigl(K_s + K_b(\Omega)\bigr) q = f,

with :math:`K_s` the exact stiffness of the massless beam segments (per plane, on :math:`(w_a, \theta_a, w_b,
\theta_b)`: :math:`\tfrac{EI}{L^3}[[12, 6L, -12, 6L], [6L, 4L^2, -6L, 2L^2], [-12, -6L, 12, -6L],
[6L, 2L^2, -6L, 4L^2]]`), the gyroscopic matrix G with :math:`G_{\theta_y\theta_z} = I_p`,
:math:`G_{\theta_z\theta_y} = -I_p` at each station (forward whirl stiffens), and the bearings' 2×2 speed-
dependent stiffness and damping on (y, z) at their stations.

Seals (:class:`StationSeal`: labyrinth, hole-pattern, damper seals; ROSS's ``SealElement``) act on (y, z) at
their stations like a bearing, with a 2×2 stiffness K_s(Ω) and damping C_s(Ω) and, optionally, a constant 2×2
added (fluid) mass M_s: :math:`M_s\ddot q` joins the inertia forces (:meth:`ShaftLine.station_inertia`, not the
lumped :meth:`ShaftLine.lumped_inertia`: a fluid inertia has no weight), K_s and C_s join the rotor's own,
unmodulated matrices (a seal does not move with a bearing's pads; :meth:`ShaftLine.system`).  A seal is not a
support: the static reactions leave it out (:meth:`ShaftLine.without_seals`).

Shear deformation (``ShaftLine(shear=True)``) makes each segment a massless Timoshenko beam, exact under end
loads (Przemieniecki, *Theory of Matrix Structural Analysis*, 1968, §5.6):

.. math::

    K_e = \frac{EI}{(1+\Phi)L^3}\begin{bmatrix} 12 & 6L & -12 & 6L\\ 6L & (4+\Phi)L^2 & -6L & (2-\Phi)L^2\\
          -12 & -6L & 12 & -6L\\ 6L & (2-\Phi)L^2 & -6L & (4+\Phi)L^2\end{bmatrix}, \qquad
    \Phi = \frac{12EI}{\kappa G A L^2},

with :math:`G = E/(2(1+\nu))` and the shear coefficient κ of a hollow circle (Cowper, *J. Appl. Mech.* 33,
1966, table 1, with :math:`m = d_i/d_o`):
:math:`\kappa = 6(1+\nu)(1+m^2)^2 / \bigl((7+6\nu)(1+m^2)^2 + (20+12\nu)m^2\bigr)`.  With the lumped
rotary inertia this is a Timoshenko beam; without shear (the default) a Rayleigh beam.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from ..bearings.excitation import Excitation
from ..bearings.protocol import Bearing, coefficients_over
from ..bearings.speed_table import SpeedTable
from ..errors import InputError, require
from .system import BearingSlot, RotorSystem, Station, output_names

DOF_PER_STATION = 4  # y, z, θy, θz


def _positive(key: str, value: float, unit: str) -> None:
    require(isinstance(value, (int, float)) and math.isfinite(value) and value > 0, key, value,
            f"must be finite and > 0 {unit}")


@dataclass(frozen=True)
class Segment:
    """A uniform massless-beam segment whose mass is lumped at its ends.

    ``length`` (m), ``outer_diameter``, ``inner_diameter`` (m, 0 for solid), ``youngs_modulus`` E (Pa),
    ``density`` ρ (kg/m³)."""

    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    youngs_modulus: float = 2.1e11
    density: float = 7850.0
    poisson_ratio: float = 0.3
    shear_coefficient: float | None = None

    def __post_init__(self) -> None:
        _positive("length", self.length, "m")
        _positive("outer_diameter", self.outer_diameter, "m")
        _positive("youngs_modulus", self.youngs_modulus, "Pa")
        require(math.isfinite(self.density) and self.density >= 0, "density", self.density, "must be ≥ 0 kg/m³")
        require(math.isfinite(self.inner_diameter) and 0 <= self.inner_diameter < self.outer_diameter,
                "inner_diameter", self.inner_diameter, f"must be in [0, outer_diameter = {self.outer_diameter}) m")
        require(math.isfinite(self.poisson_ratio) and -1 < self.poisson_ratio < 0.5, "poisson_ratio",
                self.poisson_ratio, "must be in (-1, 0.5)")
        if self.shear_coefficient is not None:
            require(math.isfinite(self.shear_coefficient) and 0 < self.shear_coefficient <= 1, "shear_coefficient",
                    self.shear_coefficient, "must be in (0, 1]")

    @property
    def area(self) -> float:
        return math.pi / 4 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """I = π (D⁴ − d⁴)/64, m⁴."""
        return math.pi / 64 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def mass(self) -> float:
        return self.density * self.area * self.length

    @property
    def radius_of_gyration_squared(self) -> float:
        """(r_o² + r_i²)/4: diametral inertia per unit mass of the cross-section, m²."""
        return (self.outer_diameter**2 + self.inner_diameter**2) / 16

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + ν)), Pa."""
        return self.youngs_modulus / (2 * (1 + self.poisson_ratio))

    @property
    def timoshenko_coefficient(self) -> float:
        """κ: ``shear_coefficient`` if given, else Cowper's value for a hollow circle (module docstring)."""
        if self.shear_coefficient is not None:
            return self.shear_coefficient
        nu, m2 = self.poisson_ratio, (self.inner_diameter / self.outer_diameter) ** 2
        return 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)

    def shear_parameter(self) -> float:
        """Φ = 12 E I / (κ G A L²): bending over shear flexibility of the segment (module docstring)."""
        return 12 * self.youngs_modulus * self.second_moment / (
            self.timoshenko_coefficient * self.shear_modulus * self.area * self.length**2)

    def stiffness(self, shear: bool = False) -> np.ndarray:
        """8×8 stiffness on [y, z, θy, θz] at end a then end b (N/m, N, N·m); Timoshenko when ``shear``."""
        ei, length = self.youngs_modulus * self.second_moment, self.length
        phi = self.shear_parameter() if shear else 0.0
        plane = ei / ((1 + phi) * length**3) * np.array([
            [12, 6 * length, -12, 6 * length],
            [6 * length, (4 + phi) * length**2, -6 * length, (2 - phi) * length**2],
            [-12, -6 * length, 12, -6 * length],
            [6 * length, (2 - phi) * length**2, -6 * length, (4 + phi) * length**2]])
        out = np.zeros((8, 8))
        for w, theta in ((0, 2), (1, 3)):
            index = [w, theta, 4 + w, 4 + theta]
            out[np.ix_(index, index)] = plane
        return out


@dataclass(frozen=True)
class AddedMass:
    """Mass (kg), polar and diametral moments of inertia (kg·m²) added at a station (blading, coupling)."""

    station: str
    mass: float
    polar: float = 0.0
    diametral: float = 0.0

    def __post_init__(self) -> None:
        for key in ("mass", "polar", "diametral"):
            value = getattr(self, key)
            require(math.isfinite(value) and value >= 0, key, value, "must be finite and ≥ 0")

    @classmethod
    def disk(cls, station: str, outer_diameter: float, width: float, density: float,
             inner_diameter: float = 0.0) -> "AddedMass":
        r"""A rigid disk (a ring with ``inner_diameter`` > 0) of axial ``width`` (m) and ``density`` (kg/m³):

        .. math::

            m =
horac{\pi}{4}(D^2 - d^2)\,w, \qquad I_p = rac{m}{8}(D^2 + d^2), \qquad
            I_d = m\Bigl(rac{D^2 + d^2}{16} + rac{w^2}{12}\Bigr)."""
        _positive("outer_diameter", outer_diameter, "m")
        _positive("width", width, "m")
        _positive("density", density, "kg/m³")
        require(math.isfinite(inner_diameter) and 0 <= inner_diameter < outer_diameter, "inner_diameter",
                inner_diameter, f"must be in [0, outer_diameter = {outer_diameter}) m")
        squares = outer_diameter ** 2 + inner_diameter ** 2
        mass = density * math.pi / 4 * (outer_diameter ** 2 - inner_diameter ** 2) * width
        return cls(station, mass, mass * squares / 8, mass * (squares / 16 + width ** 2 / 12))


@dataclass(frozen=True, eq=False)
class StationBearing:
    """A bearing (any :class:`~antiresonance.bearings.protocol.Bearing`) supporting the shaft at a station.

    ``excitation``: this bearing's own periodic law (its pads' motion); ``None`` takes the run's excitation
    (see :mod:`antiresonance.bearings.periodic`).  ``clearance``: its radial (set) clearance, m, the orbit
    radius a run-up stops at (None: not known)."""

    station: str
    bearing: Bearing
    excitation: Excitation | None = None
    clearance: float | None = None

    def __post_init__(self) -> None:
        require(isinstance(self.bearing, Bearing), "bearing", type(self.bearing).__name__,
                "must be a bearing: LinearBearing, SpeedTable or FluidFilmBearing")
        if self.clearance is not None:
            require(math.isfinite(self.clearance) and self.clearance > 0, "bearing.clearance", self.clearance,
                    "must be a radial clearance > 0 m")

    @classmethod
    def from_rows(cls, station: str, rows, name: str = "", extrapolate: str = "error") -> "StationBearing":
        """A :class:`~antiresonance.bearings.speed_table.SpeedTable` from rows ``[speed, kyy, kyz, kzy, kzz, cyy,
        cyz, czy, czz]`` (rad/s, N/m, N·s/m) at ``station``; one row is a constant bearing."""
        return cls(station, SpeedTable.from_rows(rows, name or station, extrapolate))

    @property
    def name(self) -> str:
        return self.bearing.name or self.station

    @property
    def speeds(self) -> np.ndarray:
        """Breakpoints in speed (rad/s) of the bearing's piecewise-linear form."""
        return self.bearing.breakpoints()[0]

    @property
    def stiffness(self) -> np.ndarray:
        """(n, 2, 2) K at the :attr:`speeds`, N/m."""
        return self.bearing.breakpoints()[1]

    @property
    def damping(self) -> np.ndarray:
        """(n, 2, 2) C at the :attr:`speeds`, N·s/m."""
        return self.bearing.breakpoints()[2]

    def table(self, span: tuple[float, float] | None = None) -> np.ndarray:
        """(n, 9) rows [speed, K (row-major), C (row-major)] of the piecewise-linear form, held beyond the ends;
        with ``span`` = (low, high) rad/s also exact over that range where the table extrapolates linearly."""
        return _table(self.bearing, span)

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) at ``speed`` rad/s; :class:`InputError` outside the bearing's speed range."""
        return self.bearing.coefficients(speed)


@dataclass(frozen=True, eq=False)
class StationSeal:
    """A seal acting on the shaft at a station (module docstring).

    ``coefficients``: its K(Ω) (N/m) and C(Ω) (N·s/m) on (y, z), any
    :class:`~antiresonance.bearings.protocol.Bearing` (usually a
    :class:`~antiresonance.bearings.speed_table.SpeedTable`); ``mass``: its constant added mass
    [[m_yy, m_yz], [m_zy, m_zz]], kg (default zero), whose diagonal must be ≥ 0."""

    station: str
    coefficients: Bearing
    mass: np.ndarray | None = None

    def __post_init__(self) -> None:
        require(isinstance(self.coefficients, Bearing), "seal", type(self.coefficients).__name__,
                "must give K and C as a bearing does: LinearBearing or SpeedTable")
        mass = np.zeros((2, 2)) if self.mass is None else np.asarray(self.mass, dtype=float)
        require(mass.shape == (2, 2) and bool(np.all(np.isfinite(mass))), "mass",
                np.asarray(self.mass).tolist(), "must be a finite 2×2 matrix [[m_yy, m_yz], [m_zy, m_zz]], kg")
        require(bool(np.all(np.diag(mass) >= 0)), "mass", mass.tolist(), "m_yy and m_zz must be ≥ 0 kg")
        mass.flags.writeable = False
        object.__setattr__(self, "mass", mass)

    @property
    def name(self) -> str:
        return self.coefficients.name or f"seal at {self.station}"

    @property
    def speeds(self) -> np.ndarray:
        """Breakpoints in speed (rad/s) of the seal's piecewise-linear form."""
        return self.coefficients.breakpoints()[0]

    def table(self, span: tuple[float, float] | None = None) -> np.ndarray:
        """(n, 9) rows [speed, K, C] of the piecewise-linear form (as :meth:`StationBearing.table`)."""
        return _table(self.coefficients, span)

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) at ``speed`` rad/s; :class:`InputError` outside the seal's speed range."""
        return self.coefficients.coefficients(speed)


def _table(bearing, span: tuple[float, float] | None) -> np.ndarray:
    """(n, 9) rows [speed, K (row-major), C (row-major)] of ``bearing``'s piecewise-linear form, held beyond the
    ends; with ``span`` = (low, high) rad/s, rows added at low and high where they go past it, at the bearing's
    own coefficients there (a linear extrapolation carried over a run's range)."""
    if span is not None and hasattr(bearing, "over"):
        bearing = bearing.over(*span)
    speeds, stiffness, damping = bearing.breakpoints()
    return np.column_stack([speeds, stiffness.reshape(-1, 4), damping.reshape(-1, 4)])


@dataclass(frozen=True)
class Unbalance:
    """Unbalance ``magnitude`` (kg·m) at a station, angular position ``phase`` (rad) at φ = 0."""

    station: str
    magnitude: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        require(math.isfinite(self.magnitude) and self.magnitude >= 0, "magnitude", self.magnitude,
                "must be finite and ≥ 0 kg·m")
        require(math.isfinite(self.phase), "phase", self.phase, "must be a finite angle, rad")


def discretise(segments, names, divisions) -> tuple[tuple[Segment, ...], tuple[str, ...]]:
    """Split segment k into ``divisions[k]`` equal sub-segments.

    ``names`` holds the N+1 station names of the undivided line (``""`` for an unnamed station); interior
    stations of a split segment are unnamed.  Returns the sub-segments and their station names."""
    require(len(names) == len(segments) + 1, "names", len(names), f"need {len(segments) + 1} station names")
    out_segments, out_names = [], [names[0]]
    for segment, name, count in zip(segments, names[1:], divisions):
        require(isinstance(count, int) and count >= 1, "divisions", count, "must be an integer ≥ 1")
        piece = replace(segment, length=segment.length / count)
        out_segments += [piece] * count
        out_names += [""] * (count - 1) + [name]
    return tuple(out_segments), tuple(out_names)


@dataclass(frozen=True, eq=False)
class ShaftLine:
    """A rotor of beam segments, added masses, bearings and unbalances (module docstring).

    Parameters
    ----------
    segments : tuple of Segment
        Segment k joins stations k and k+1 (already discretised, see :func:`discretise`).
    station_names : tuple of str
        One per station; ``""`` for unnamed ones.  Named stations are the outputs (dof ``<name>_y|z|r``), or
        those of them in ``output_names`` when it is given.
    added_masses, bearings, unbalances : tuples of AddedMass, StationBearing, Unbalance
    seals : tuple of StationSeal
        Seals (module docstring), at most one per station, beside a bearing or not.
    gyroscopic : bool
        Include the gyroscopic moments Ω G.
    shear : bool
        Timoshenko segments (shear deformation, module docstring); Euler-Bernoulli when False.
    output_names : tuple of str
        The named stations recorded as outputs (``[rotor] outputs``); empty: every named station.
    gravity : float
        g (m/s², 0 = off): the vertical static load m g of every station, for :meth:`static_deflection`.
    nominal_speed : float
        Speed (rad/s) at which :meth:`system` is assembled when no speed is given.
    films : tuple
        Per bearing, its nonlinear film (:class:`~antiresonance.bearings.film_source.FilmSource`) or None: what a
        nonlinear-film run-up integrates instead of the bearing's coefficients.
    """

    segments: tuple[Segment, ...]
    station_names: tuple[str, ...]
    added_masses: tuple[AddedMass, ...] = ()
    bearings: tuple[StationBearing, ...] = ()
    unbalances: tuple[Unbalance, ...] = ()
    gyroscopic: bool = True
    gravity: float = 0.0
    nominal_speed: float = 0.0
    shear: bool = False
    output_names: tuple[str, ...] = ()
    films: tuple = ()
    seals: tuple[StationSeal, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "segments", tuple(self.segments))
        object.__setattr__(self, "station_names", tuple(self.station_names))
        require(len(self.segments) >= 1, "segments", len(self.segments), "need at least one segment")
        require(len(self.station_names) == len(self.segments) + 1, "station_names", len(self.station_names),
                f"need one name per station ({len(self.segments) + 1})")
        named = [n for n in self.station_names if n]
        duplicate = sorted({n for n in named if named.count(n) > 1})
        require(not duplicate, "segment.end", duplicate, "station names must be unique")
        object.__setattr__(self, "output_names", tuple(self.output_names))
        unknown = [n for n in self.output_names if n not in named]
        require(not unknown, "rotor.outputs", unknown, f"must name stations of the line ({', '.join(named)})")
        for group, key in ((self.added_masses, "added_mass"), (self.bearings, "bearing"),
                           (self.unbalances, "unbalance"), (self.seals, "seal")):
            for k, item in enumerate(group):
                require(item.station in named, f"{key}[{k}].station", item.station,
                        f"must be a named station: {', '.join(named)}")
        object.__setattr__(self, "seals", tuple(self.seals))
        stations = [seal.station for seal in self.seals]
        twice = sorted({s for s in stations if stations.count(s) > 1})
        require(not twice, "seal.station", twice, "one seal per station (give their summed coefficients in one)")
        require(math.isfinite(self.gravity) and self.gravity >= 0, "gravity", self.gravity, "must be ≥ 0 m/s²")
        require(math.isfinite(self.nominal_speed) and self.nominal_speed >= 0, "nominal_speed",
                self.nominal_speed, "must be ≥ 0 rad/s")

    @property
    def n_stations(self) -> int:
        return len(self.station_names)

    @property
    def n_dof(self) -> int:
        return DOF_PER_STATION * self.n_stations

    def index(self, name: str) -> int:
        """Station index of a named station."""
        if name not in self.station_names or not name:
            raise InputError("station", name, "unknown station")
        return self.station_names.index(name)

    @property
    def positions(self) -> np.ndarray:
        """Axial coordinate x of each station, m (station 0 at x = 0)."""
        return np.concatenate([[0.0], np.cumsum([s.length for s in self.segments])])

    def lumped_inertia(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(mass kg, diametral I_d kg·m², polar I_p kg·m²) at each station (read-only: computed once per line,
        it was 1.7 ms of each :meth:`system`, through :meth:`parameters`)."""
        return self._lumped_inertia

    @cached_property
    def _lumped_inertia(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        mass, diametral, polar = (np.zeros(self.n_stations) for _ in range(3))
        for k, segment in enumerate(self.segments):
            half = segment.mass / 2
            for station in (k, k + 1):
                mass[station] += half
                diametral[station] += half * segment.radius_of_gyration_squared
                polar[station] += 2 * half * segment.radius_of_gyration_squared
        for added in self.added_masses:
            k = self.index(added.station)
            mass[k] += added.mass
            diametral[k] += added.diametral
            polar[k] += added.polar
        for values in (mass, diametral, polar):
            values.flags.writeable = False
        return mass, diametral, polar

    @property
    def total_mass(self) -> float:
        return float(np.sum(self.lumped_inertia()[0]))

    def segment_stiffness(self) -> np.ndarray:
        """(n_segments, 8, 8) stiffness of each segment on its two stations' [y, z, θy, θz]."""
        return np.array([segment.stiffness(self.shear) for segment in self.segments])

    def station_inertia(self) -> tuple[np.ndarray, np.ndarray]:
        """Per-station 4×4 mass and gyroscopic blocks, (N, 4, 4) each (G multiplies Ω); the mass blocks include
        the seals' added masses on (y, z)."""
        mass, diametral, polar = self.lumped_inertia()
        m_blocks = np.zeros((self.n_stations, 4, 4))
        g_blocks = np.zeros((self.n_stations, 4, 4))
        m_blocks[:, 0, 0] = m_blocks[:, 1, 1] = mass
        for seal in self.seals:
            m_blocks[self.index(seal.station), :2, :2] += seal.mass
        m_blocks[:, 2, 2] = m_blocks[:, 3, 3] = diametral
        if self.gyroscopic:
            g_blocks[:, 2, 3] = polar
            g_blocks[:, 3, 2] = -polar
        return m_blocks, g_blocks

    def bearing_blocks(self, speed: float, seals: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Per-station 4×4 stiffness and damping of the bearings and (``seals``) the seals at ``speed`` rad/s,
        (N, 4, 4) each: what a station adds to the shaft beside its inertia (:meth:`bearing_blocks_over` at one
        speed)."""
        k_blocks, c_blocks = self.bearing_blocks_over([speed], seals)
        return k_blocks[0], c_blocks[0]

    def bearing_blocks_over(self, speeds: np.ndarray, seals: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`bearing_blocks` at each of ``speeds`` rad/s, (m, N, 4, 4) each: one vectorised table
        interpolation per bearing (the transfer-matrix sweep of 1001 speeds on ROSS's compressor spent 3 s
        interpolating the 14 tables one speed at a time)."""
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        k_blocks = np.zeros((speeds.size, self.n_stations, 4, 4))
        c_blocks = np.zeros((speeds.size, self.n_stations, 4, 4))
        for station, element in [(b.station, b.bearing) for b in self.bearings] + \
                [(s.station, s.coefficients) for s in (self.seals if seals else ())]:
            k, c = coefficients_over(element, speeds)
            s = self.index(station)
            k_blocks[:, s, :2, :2] += k
            c_blocks[:, s, :2, :2] += c
        return k_blocks, c_blocks

    def unbalance_vector(self) -> np.ndarray:
        """(N, 4) complex unbalance u (kg·m): u_y = i U e^{iβ}, u_z = U e^{iβ} (the convention of :mod:`antiresonance.models.system`)."""
        out = np.zeros((self.n_stations, 4), dtype=complex)
        for unbalance in self.unbalances:
            k = self.index(unbalance.station)
            phasor = unbalance.magnitude * np.exp(1j * unbalance.phase)
            out[k, 0] += 1j * phasor
            out[k, 1] += phasor
        return out

    def outputs(self) -> tuple[Station, ...]:
        """The output :class:`Station` s (indices into q): the ``output_names``, or every named station."""
        wanted = set(self.output_names) if self.output_names else None
        known = {b.station: b.clearance for b in self.bearings if b.clearance is not None}
        return tuple(Station(name, DOF_PER_STATION * k, DOF_PER_STATION * k + 1, known.get(name, math.inf))
                     for k, name in enumerate(self.station_names) if name and (wanted is None or name in wanted))

    @property
    def stations(self) -> tuple[Station, ...]:
        """The output stations (:meth:`outputs`)."""
        return self.outputs()

    @property
    def dof_names(self) -> list[str]:
        return output_names(self.outputs())

    @property
    def speed_range(self) -> tuple[float, float]:
        """(lowest, highest) speed of the bearing and seal tables, rad/s ((0, ∞) without any); the coefficients
        are held (or extrapolated) outside it, the gyroscopic moments follow the speed everywhere."""
        elements = (*self.bearings, *self.seals)
        if not elements:
            return 0.0, math.inf
        return (min(float(b.speeds[0]) for b in elements), max(float(b.speeds[-1]) for b in elements))

    reference_speed = None
    speed_dependent = True  # gyroscopic moments Ω G and the bearing tables

    def require_speeds(self, low: float, high: float, what: str = "the run") -> None:
        """:class:`InputError` naming the first bearing (or seal) whose coefficients are not defined over
        ``low``–``high`` rad/s (a table outside its speeds, unless it holds or extrapolates its end values): the
        analyses that sweep or integrate over a speed range check the range they use (a single speed is checked
        by the bearing itself)."""
        elements = [("bearing", b.bearing, b.station) for b in self.bearings]
        elements += [("seal", s.coefficients, s.station) for s in self.seals]
        for kind, element, station in elements:
            first, last = element.speed_range
            if not (first <= low and high <= last):
                table = getattr(element, "table_range", (first, last))
                raise InputError(kind, element.name or station,
                                 f"speed range [{table[0]:g}, {table[1]:g}] rad/s of the {kind} does not cover "
                                 f"{what}'s [{low:g}, {high:g}] rad/s; give extrapolate = 'hold' to hold its end "
                                 "values (or 'linear')")

    def system(self, speed: float | None = None) -> RotorSystem:
        """The assembled :class:`RotorSystem` at ``speed`` rad/s (default ``nominal_speed``).

        Gyroscopic moments are folded into the rotor damping as Ω G; the bearings at that speed form the
        modulated part (K_b, C_b); the seals at that speed join the rotor's own K and C (their added mass is in
        M: :meth:`station_inertia`)."""
        speed = self.nominal_speed if speed is None else float(speed)
        n = self.n_dof
        mass, stiffness, gyro = self._shaft_matrices
        damping = speed * gyro
        bearing_k, bearing_c = np.zeros((n, n)), np.zeros((n, n))
        k_blocks, c_blocks = self.bearing_blocks(speed, seals=False)
        for bearing in self.bearings:
            k = self.index(bearing.station)
            span = slice(4 * k, 4 * k + 4)
            bearing_k[span, span] = k_blocks[k]
            bearing_c[span, span] = c_blocks[k]
        if self.seals:
            stiffness = stiffness.copy()
            for seal in self.seals:
                k_s, c_s = seal.at(speed)
                at = slice(4 * self.index(seal.station), 4 * self.index(seal.station) + 2)
                stiffness[at, at] += k_s
                damping[at, at] += c_s
        return RotorSystem(mass, stiffness, damping, bearing_k, bearing_c, self.unbalance_vector().ravel(),
                           self.outputs(), self.parameters(speed), self.bearing_slots())

    def without_seals(self) -> "ShaftLine":
        """The same line without its seals (the static reactions: a seal is no support and its fluid mass has no
        weight)."""
        return replace(self, seals=()) if self.seals else self

    @cached_property
    def _shaft_matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, K, G) of the shaft and the added masses, which no speed changes: assembled once per line and
        shared, read-only, by every :meth:`system` (the turbine's 976-dof assembly was 6 ms of each of the
        hundreds of systems a command builds)."""
        n = self.n_dof
        mass, stiffness, gyro = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        for k, block in enumerate(self.segment_stiffness()):
            span = slice(4 * k, 4 * k + 8)
            stiffness[span, span] += block
        m_blocks, g_blocks = self.station_inertia()
        for k in range(self.n_stations):
            span = slice(4 * k, 4 * k + 4)
            mass[span, span] = m_blocks[k]
            gyro[span, span] = g_blocks[k]
        for matrix in (mass, stiffness, gyro):
            matrix.flags.writeable = False
        return mass, stiffness, gyro

    def bearing_slots(self) -> tuple[BearingSlot, ...]:
        """Where each bearing's (y, z) matrices enter the assembled system, in the order of :attr:`bearings`."""
        return tuple(BearingSlot(b.name, DOF_PER_STATION * self.index(b.station),
                                 DOF_PER_STATION * self.index(b.station) + 1) for b in self.bearings)

    def parameters(self, speed: float | None = None) -> dict:
        speed = self.nominal_speed if speed is None else speed
        mass, _, polar = self.lumped_inertia()
        return {"model": "shaft_line", "n_stations": self.n_stations, "n_segments": len(self.segments),
                "total_mass_kg": float(mass.sum()), "polar_moment_kg_m2": float(polar.sum()),
                "length_m": float(self.positions[-1]), "speed_rad_s": float(speed),
                "gyroscopic": int(self.gyroscopic), "shear": int(self.shear),
                "station_names": [n for n in self.station_names if n],
                "bearing_stations": [b.station for b in self.bearings],
                "unbalance_kg_m": [u.magnitude for u in self.unbalances],
                **({"seal_stations": [s.station for s in self.seals]} if self.seals else {})}

    def vertical(self) -> np.ndarray:
        """The unit rigid translation in +y of every station (1 at y, 0 at z and the rotations)."""
        shape = np.zeros(self.n_dof)
        shape[0::DOF_PER_STATION] = 1.0
        return shape

    @property
    def gyroscopic_matrix(self) -> np.ndarray:
        """G (n × n): the gyroscopic moments are Ω G q̇ (zero without ``gyroscopic``)."""
        return self._shaft_matrices[2]

    def static_deflection(self, speed: float | None = None) -> np.ndarray:
        """(N, 4) static deflection under gravity, m and rad (y positive up: the load is −m g)."""
        system = self.system(speed)
        load = np.zeros((self.n_stations, 4))
        load[:, 0] = -self.lumped_inertia()[0] * self.gravity
        stiffness = system.stiffness + system.bearing_stiffness
        return np.linalg.solve(stiffness, load.ravel()).reshape(-1, 4)
