r"""The run-up of a rotor on nonlinear fluid films: a :class:`~antiresonance.analysis.transient.stepper.Stepper`
for the compiled kernel :func:`antiresonance.solvers.film_rk4.film_runup_chunk`.

The rotor is a :class:`FilmRotor`: mass, stiffness, damping and gyroscopic matrices without the bearings, in
coordinates q whose journal dofs are physical (:func:`jeffcott_rotor`: the Jeffcott rotor's own four;
:func:`shaft_line_rotor`: a shaft line reduced by Craig-Bampton), its weight and unbalance, and the map T_o from
q to its output stations.  Every bearing slot carries a :class:`FilmBearing` instead of coefficients (a
Reynolds geometry's film table, the static load it carries and its pads' motion).

Static equilibrium at each speed of ``speeds``: each film carries its load (Newton on the table's force, from
the direct solver's equilibrium), the other dofs follow from the rotor's stiffness with the journals held
there.  The run starts from the equilibrium at its first speed, which must be > 0 (a film carries no load at
rest), and records the motion about the equilibrium at the current speed.

``law = "linear"`` integrates the same model with each film linearised at its (direct-solver) equilibrium at
each speed: the linear run-up the nonlinear one is compared with.  Its pads move only by the linear pad-motion
model (:meth:`FilmRK4.with_linear_pad_motion`: K(τ), C(τ) and the induced force of a
:func:`~antiresonance.bearings.pad_motion.pad_motion` analysis at one speed, about the speed's coefficients).

``sine``: instead of moving pads, the paper's sine law ε sin Ω_ex t on each film's dynamic force (its departure
from the static load; :mod:`antiresonance.solvers.film_rk4`), on either law: on the linear one it is the paper's
K(t), C(t); on the nonlinear one it separates what the film's nonlinearity does from what the pads' physics does.

Step: the RK4 rule (:mod:`antiresonance.analysis.transient.rk4_stepper`) on the eigenvalues of the linearised
system at every equilibrium speed (at low speed the film stiffens fast as the journal sinks), and the pads'
frequency among the forcing ones; with a modulation, at its extremes, (1 ± ε) K, C for the sine law and
K + ΔK(τ), C + ΔC(τ) at 16 pad phases for moving pads; the stable step (a growth beyond it is the integrator's,
in words) over the same eigenvalues.

The verdict on a modulated run (sine law or moving pads) goes through the driver's Floquet check: the stepper's
:meth:`FilmRK4.modulation` is the linearised film's periodic law at a speed (the sine law; the linear pad-motion
model's K(τ), C(τ), for nonlinear moving pads solved at that speed), and :meth:`FilmRK4.growth_rate` the largest
Floquet exponent of the linearised system under it, so that a response forced by the pads (which can stand far
above the small unbalance's) is not taken for an instability.  The film stiffens
as the orbit grows, so a large orbit can need a smaller step: :func:`check_convergence` style step halving is
the test (``runup --check-convergence``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ...bearings.equilibrium import bearing_coefficients
from ...bearings.excitation import Excitation
from ...bearings.film_table import FilmTable
from ...bearings.periodic import PeriodicCoefficients
from ...bearings.reynolds import FilmModel
from ...errors import InputError, require
from ...models.system import BearingSlot, RotorSystem, Station, place_bearings
from ...solvers import film_rk4
from ...solvers.film_table_kernels import PAD_MOVABLE, PAD_PHASE
from ...solvers.step_rule import StepControl, step_rule
from ..linear.static import STANDARD_GRAVITY, static_reactions
from ..periodic.harmonic_balance import major_axis
from .rk4_stepper import SystemStations, rk4_stability_radius
from .stepper import RunUp, Steady

LAWS = ("nonlinear", "linear")
PAD_HARMONICS = 4  # harmonics of the linear pad-motion model (as the TTMM studies take)
PAD_PHASES = 32  # pad phases per period of the linear pad-motion model
STEP_PHASES = 16  # pad phases at which the step rule takes a moving film's eigenvalues
EQUILIBRIUM_SPEEDS = 121  # speeds at which the direct solver's equilibrium and coefficients are solved
STATIC_SPEEDS = 801  # speeds of the table's static equilibrium q_0(Ω) that the recorded motion is taken about


@dataclass(frozen=True, eq=False)
class PadMotion:
    """Movable pads at d_k(t) = ``amplitude`` sin(``omega_ex`` t + ``phases_deg``[k]) (m, rad/s, degrees; one phase
    per pad, default all 0: the pads move together, as in the paper)."""

    amplitude: float
    omega_ex: float
    phases_deg: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        require(math.isfinite(self.amplitude) and self.amplitude >= 0, "amplitude", self.amplitude, "must be ≥ 0 m")
        require(math.isfinite(self.omega_ex) and self.omega_ex >= 0, "omega_ex", self.omega_ex, "must be ≥ 0 rad/s")


@dataclass(frozen=True, eq=False)
class FilmBearing:
    """A bearing slot's nonlinear film: its ``table``, the static ``load`` (W_y, W_z) N it carries, and its
    pads' ``motion`` (None: at rest)."""

    table: FilmTable
    load: np.ndarray
    motion: PadMotion | None = None

    @property
    def clearance(self) -> float:
        return self.table.bearing.clearance

    def pads(self) -> np.ndarray:
        """The table's pad rows with the motion's phases (rad)."""
        rows = self.table.pads.copy()
        if self.motion is not None and self.motion.phases_deg:
            phases = np.radians(np.asarray(self.motion.phases_deg, dtype=float))
            require(phases.size == rows.shape[0], "phases_deg", list(self.motion.phases_deg),
                    f"needs one phase per pad ({rows.shape[0]})")
            rows[:, PAD_PHASE] = phases
        return rows

    def equilibrium(self, speed: float, start=None) -> np.ndarray:
        """Journal position (m) where the table's film carries the load at ``speed`` (Newton from ``start``)."""
        c = self.clearance
        e = np.array(start, dtype=float)
        for _ in range(30):
            residual = self.table.force(speed, e) + self.load
            if np.hypot(*residual) <= 1e-9 * np.hypot(*self.load):
                return e
            jac = np.empty((2, 2))
            for j in range(2):
                step = np.zeros(2)
                step[j] = 1e-5 * c
                jac[:, j] = (self.table.force(speed, e + step) - self.table.force(speed, e - step)) / (2e-5 * c)
            e = e - np.linalg.solve(jac, residual)
        raise InputError("load", self.load.tolist(), f"the film table found no equilibrium at {speed:g} rad/s")


@dataclass(frozen=True, eq=False)
class Linearised:
    """Per equilibrium speed (``speeds``) and film: the direct solver's film force F_0, position e_0 and coefficients
    K, C; q_0 (m, n) at ``static_speeds``: the static equilibrium of the run's law (for the linear law, e_0
    interpolated as the law does; for the nonlinear one the table's own, solved densely, since the journal rises
    fast at low speed and a coarse q_0 would show as motion)."""

    speeds: np.ndarray
    static_speeds: np.ndarray
    static: np.ndarray
    f0: np.ndarray
    e0: np.ndarray
    k: np.ndarray
    c: np.ndarray
    journals: np.ndarray


@dataclass(frozen=True, eq=False)
class FilmRotor:
    """A rotor without its bearings, in coordinates q (n,) whose bearing slots' dofs are physical journal
    displacements: ``mass``, ``stiffness``, ``damping``, ``gyroscopic`` (n, n; the damping is C + Ω G),
    ``unbalance`` (n,) complex kg·m, ``gravity`` (n,) N, ``bearing_slots`` (indices into q), ``outputs`` (n_o, n)
    T_o giving the output ``stations``' (y, z) (their indices into T_o q), ``parameters`` of the model."""

    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    unbalance: np.ndarray
    gravity: np.ndarray
    bearing_slots: tuple[BearingSlot, ...]
    outputs: np.ndarray
    stations: tuple[Station, ...]
    parameters: dict

    @property
    def n_dof(self) -> int:
        return self.mass.shape[0]

    def place_bearings(self, per_slot) -> np.ndarray:
        """The n×n matrix with slot s's 2×2 matrix ``per_slot[s]`` (× its count) at its dofs."""
        return place_bearings(self.n_dof, self.bearing_slots, per_slot)


@dataclass(frozen=True, eq=False)
class FilmRK4(SystemStations):
    """RK4 on ``system`` (a :class:`FilmRotor`) with the nonlinear ``films`` at its bearing slots (module
    docstring)."""

    system: FilmRotor
    films: tuple[FilmBearing, ...]
    law: str = "nonlinear"
    sine: Excitation | None = None
    linear_pads: tuple | None = None
    name: str = "rk4-film"
    speed_dependent = True
    _cache: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        require(self.law in LAWS, "film", self.law, f"must be one of {', '.join(LAWS)}")
        require(len(self.films) == len(self.system.bearing_slots), "films", len(self.films),
                f"needs one film per bearing slot ({len(self.system.bearing_slots)})")
        if self.sine is not None:
            _check_sine(self.sine, self.films)
            require(self.linear_pads is None, "pad_motion", "linear", "the sine law and moving pads exclude each other")
        if self.linear_pads is not None:
            require(self.law == "linear", "film", self.law, "the linear pad-motion model is the linear law's")
            require(len(self.linear_pads) == len(self.films) and all(r is not None for r in self.linear_pads),
                    "pad_motion", len(self.linear_pads), f"needs one pad-motion result per film ({len(self.films)})")
            omegas = {r.omega_ex for r in self.linear_pads}
            require(len(omegas) == 1, "omega_ex", sorted(omegas), "every bearing must move at the same Ω_ex")

    @property
    def clearances(self) -> np.ndarray:
        """No orbit limit: the film itself stops the run at contact."""
        return np.full(len(self.system.stations), np.inf)

    @property
    def parameters(self) -> dict:
        out = dict(self.system.parameters)
        out["film"] = self.law
        if self.sine is not None:
            out["film_modulation"] = f"sine law: eps = {self.sine.eps:g} at omega_ex = {self.sine.omega_ex:g} rad/s"
        return out

    @property
    def omega_ex(self) -> float:
        if self.sine is not None:
            return self.sine.omega_ex
        if self.linear_pads is not None:
            return self.linear_pads[0].omega_ex
        return max((f.motion.omega_ex for f in self.films if f.motion is not None), default=0.0)

    def linearised(self, runup: RunUp) -> Linearised:
        """The static equilibrium and linear coefficients over the run's speeds (cached per run-up)."""
        require(runup.speed_start > 0, "runup.speed_start", runup.speed_start,
                "must be > 0 rad/s with a nonlinear film (a film carries no load at rest)")
        key = (runup.speed_start, runup.speed_end)
        if key not in self._cache:
            self._cache[key] = _linearise(self, np.linspace(runup.speed_start, runup.speed_end, EQUILIBRIUM_SPEEDS))
        return self._cache[key]

    def _system_at(self, speed: float, k: np.ndarray, c: np.ndarray) -> RotorSystem:
        """The linear system at ``speed`` with film b's 2×2 coefficients ``k[b]``, ``c[b]`` (damping C + Ω G)."""
        s = self.system
        return RotorSystem(s.mass, s.stiffness, s.damping + speed * s.gyroscopic, s.place_bearings(k),
                           s.place_bearings(c), s.unbalance, s.stations, s.parameters, s.bearing_slots)

    def _linear_system(self, lin: Linearised, index: int) -> RotorSystem:
        """The linear system with the films' coefficients at equilibrium speed ``index``."""
        return self._system_at(lin.speeds[index], lin.k[:, index], lin.c[:, index])

    def _eigenvalues(self, lin: Linearised, index: int) -> np.ndarray:
        return np.linalg.eigvals(self._linear_system(lin, index).state_matrix())

    def _nearest(self, speed: float | None) -> tuple[Linearised, int]:
        """The run's equilibria and the index of the speed nearest ``speed`` (None: the middle one)."""
        lin = next(v for v in self._cache.values() if isinstance(v, Linearised))
        return lin, lin.speeds.size // 2 if speed is None else int(np.argmin(np.abs(lin.speeds - speed)))

    def modulation(self, speed: float | None = None):
        """The linearised films' periodic law at the equilibrium speed nearest ``speed`` (default: the run's middle
        one): the sine law, the linear pad-motion table, or for moving pads on the nonlinear film their linear
        pad-motion model at that speed; an inactive ``Excitation`` when nothing moves."""
        if self.sine is not None:
            return self.sine
        if self.linear_pads is not None:
            return PeriodicCoefficients.from_pad_motion(list(self.linear_pads), PAD_HARMONICS, induced_force=True)
        if not any(f.motion is not None for f in self.films):
            return Excitation()
        lin, index = self._nearest(speed)
        # the cache is shared with the steppers of other pad motions (with_pad_motion): the key names this one's
        key = ("modulation", index, tuple(None if f.motion is None else
                                          (f.motion.amplitude, f.motion.omega_ex, f.motion.phases_deg)
                                          for f in self.films))
        if key not in self._cache:
            self._cache[key] = PeriodicCoefficients.from_pad_motion(
                [_pad_model(f, float(lin.speeds[index]), self.omega_ex) for f in self.films], PAD_HARMONICS,
                induced_force=True)
        return self._cache[key]

    def _spectra(self, lin: Linearised, indices=None, law=None) -> list[np.ndarray]:
        """Eigenvalues of the linearised system at the equilibrium speeds ``indices`` (default every one: the
        film's stiffness changes fast where the journal rises at low speed), under ``law`` (default
        :meth:`modulation`) at its extremes: (1 ± ε) K, C for the sine law, K + ΔK(τ), C + ΔC(τ) at
        ``STEP_PHASES`` pad phases for moving pads."""
        law = law or self.modulation()
        indices = range(lin.speeds.size) if indices is None else indices
        if not law.active:
            return [self._eigenvalues(lin, i) for i in indices]
        if isinstance(law, Excitation):
            return [np.linalg.eigvals(self._linear_system(lin, i).state_matrix(1 + a * law.eps, 1 + b * law.eps))
                    for i in indices for a in (-1, 1) for b in (-1, 1)]
        tau = np.linspace(0.0, 2 * math.pi, STEP_PHASES, endpoint=False)
        h = np.arange(1, law.harmonics + 1)
        cos, sin = np.cos(np.outer(tau, h)), np.sin(np.outer(tau, h))  # (phases, H)
        dk = np.einsum("ph,bhij->pbij", cos, law.stiffness_cos) + np.einsum("ph,bhij->pbij", sin, law.stiffness_sin)
        dc = np.einsum("ph,bhij->pbij", cos, law.damping_cos) + np.einsum("ph,bhij->pbij", sin, law.damping_sin)
        return [np.linalg.eigvals(self._system_at(lin.speeds[i], lin.k[:, i] + dk[p], lin.c[:, i] + dc[p])
                                  .state_matrix()) for i in indices for p in range(tau.size)]

    def step(self, excitation, runup: RunUp, control: StepControl) -> tuple[float, dict]:
        if control.step is not None:
            return control.step, {"rule": "fixed", "step_s": control.step}
        lin = self.linearised(runup)
        law = self.modulation()
        rule = step_rule(control.points_per_period, control.stability_factor,
                         (runup.speed_end, law.harmonics * self.omega_ex if law.active else self.omega_ex),
                         self._spectra(lin))
        return rule.step, {"rule": "min(kappa/|lambda|max, 2pi/(N omega_max))", "lambda_max_per_s": rule.lambda_max,
                           "omega_max_rad_s": rule.omega_max, "kappa": rule.stability_factor,
                           "N": rule.points_per_period, "limited_by": rule.limited_by}

    def steady(self, excitation, runup: RunUp) -> Steady:
        """The linearised films' steady unbalance response at the equilibrium speeds, and its peaks as the
        criticals (``critical k``)."""
        lin = self.linearised(runup)
        s = self.system
        radius = np.zeros((lin.speeds.size, len(s.stations)))
        for i, speed in enumerate(lin.speeds):
            mass, damping, stiffness = self._linear_system(lin, i).matrices()
            dynamic = stiffness - speed ** 2 * mass + 1j * speed * damping
            x = s.outputs @ np.linalg.solve(dynamic, speed ** 2 * s.unbalance)
            radius[i] = major_axis(x[[st.iy for st in s.stations]], x[[st.iz for st in s.stations]])
        total = radius.max(axis=1)
        peaks = [i for i in range(1, total.size - 1) if total[i] >= total[i - 1] and total[i] > total[i + 1]]
        return Steady(lin.speeds, radius, [(f"critical {k + 1}", float(lin.speeds[i])) for k, i in enumerate(peaks)])

    def stable_step(self, excitation) -> float:
        lam = np.concatenate(self._spectra(self._nearest(None)[0]))
        lam = lam[(lam.real < 0) & (np.abs(lam) > 0)]
        return float(np.min(rk4_stability_radius(np.angle(lam)) / np.abs(lam))) if lam.size else np.inf

    def growth_rate(self, speed: float, excitation) -> float:
        """Largest real part (1/s) of the linearised system's eigenvalues at the equilibrium speed nearest
        ``speed``, or with an active ``excitation`` (the driver passes :meth:`modulation`) of its Floquet exponents
        under the films' periodic law at that speed (full state)."""
        from ..periodic.floquet import MIN_STEPS, FloquetControl, monodromy

        lin, index = self._nearest(speed)
        if not excitation.active:
            return float(np.max(self._eigenvalues(lin, index).real))
        # the coefficients at ``speed`` itself, interpolated as the kernel does (a parametric band can be
        # narrower than the equilibria's spacing)
        w = float(np.clip(np.interp(speed, lin.speeds, np.arange(lin.speeds.size)), 0, lin.speeds.size - 1))
        i0 = min(int(w), lin.speeds.size - 2)
        f = w - i0
        system = self._system_at(speed, (1 - f) * lin.k[:, i0] + f * lin.k[:, i0 + 1],
                                 (1 - f) * lin.c[:, i0] + f * lin.c[:, i0 + 1])
        law = self.modulation(speed)
        # the steps from the frozen spectra over the period (a pad motion can take K + ΔK(τ) through zero)
        control, period = FloquetControl(), 2 * math.pi / law.omega_ex
        rule = step_rule(control.points_per_period, control.stability_factor, (law.harmonics * law.omega_ex,),
                         self._spectra(lin, [index], law))
        steps = max(rule.steps_over(period), MIN_STEPS)
        multipliers = np.linalg.eigvals(monodromy(system, law, steps))
        return float(np.log(max(np.max(np.abs(multipliers)), 1e-300)) / period)

    def start(self, excitation, runup: RunUp, h: float, initial_state=None):
        lin = self.linearised(runup)
        n = self.system.n_dof
        x = np.zeros(2 * n)
        x[:n] = _static_displacements(self.system, lin.journals)  # at rest in the equilibrium of the first speed
        if initial_state is not None:
            x = np.array(initial_state, dtype=float)
        state = FilmState(x, _operands(self, lin), runup, h, np.zeros(4), _new_track(len(self.films)))
        self._cache["state"] = state  # the film summary of the run reads it
        return state, 0.0

    def with_pad_motion(self, motions) -> "FilmRK4":
        """This stepper with film b's pads moving as ``motions[b]`` (a :class:`PadMotion` or None), sharing its
        cached equilibria and coefficients (they are those of the pads at rest)."""
        return replace(self, films=tuple(replace(f, motion=m) for f, m in zip(self.films, motions, strict=True)),
                       sine=None, linear_pads=None)

    def with_linear_pad_motion(self, results) -> "FilmRK4":
        """This linear-law stepper with film b's pads moving by the linear pad-motion model ``results[b]`` (a
        :class:`~antiresonance.bearings.pad_motion.PadMotionResult` at one speed): its harmonics of K(τ),
        C(τ) and of the induced force about each speed's coefficients (:mod:`antiresonance.solvers.film_rk4`)."""
        return replace(self, films=tuple(replace(f, motion=None) for f in self.films), sine=None,
                       linear_pads=tuple(results))

    def with_sine_law(self, excitation: Excitation) -> "FilmRK4":
        """This stepper with its pads at rest and the sine law ``excitation`` on every film (module docstring),
        sharing its cached equilibria and coefficients."""
        return replace(self, films=tuple(replace(f, motion=None) for f in self.films), sine=excitation,
                       linear_pads=None)

    def advance(self, state, begin: int, end: int, recorder) -> int:
        return film_rk4.film_runup_chunk(state.operands, state.runup.speed_start, state.runup.acceleration, state.h,
                                         begin, end, state.x, recorder, state.info, state.track)


@dataclass(frozen=True, eq=False)
class FilmState:
    x: np.ndarray
    operands: film_rk4.FilmOperands
    runup: RunUp
    h: float
    info: np.ndarray
    track: np.ndarray


def _new_track(count: int) -> np.ndarray:
    track = np.zeros((count, 4))
    track[:, film_rk4.TRACK_MIN_FILM] = np.inf
    return track


def _linearise(stepper: FilmRK4, speeds: np.ndarray) -> Linearised:
    s = stepper.system
    nb = len(stepper.films)
    f0, e0 = np.zeros((nb, speeds.size, 2)), np.zeros((nb, speeds.size, 2))
    k, c = np.zeros((nb, speeds.size, 2, 2)), np.zeros((nb, speeds.size, 2, 2))
    for b, film in enumerate(stepper.films):
        model = FilmModel(film.table.bearing, film.table.grid)
        for i, speed in enumerate(speeds):
            direct = bearing_coefficients(model, float(speed), film.load)
            e0[b, i] = direct.position
            k[b, i], c[b, i] = direct.stiffness, direct.damping
            f0[b, i] = -film.load
    if stepper.law == "linear":
        static_speeds, journals = speeds, np.transpose(e0, (1, 0, 2))
    else:
        static_speeds = np.linspace(speeds[0], speeds[-1], STATIC_SPEEDS)
        journals = np.zeros((static_speeds.size, nb, 2))
        for b, film in enumerate(stepper.films):
            start = e0[b, 0]
            for i, speed in enumerate(static_speeds):
                start = journals[i, b] = film.equilibrium(float(speed), start)
    static = np.array([s.outputs @ _static_displacements(s, journals[i]) for i in range(static_speeds.size)])
    return Linearised(speeds, static_speeds, static, f0, e0, k, c, journals[0])


def _static_displacements(system: FilmRotor, journals: np.ndarray) -> np.ndarray:
    """q_0 with the journal dofs at ``journals`` (nb, 2) m and the rest in equilibrium under the rotor's weight
    and stiffness (K_ff q_f = f_f − K_fj q_j)."""
    n = system.n_dof
    fixed = [i for slot in system.bearing_slots for i in (slot.iy, slot.iz)]
    free = [i for i in range(n) if i not in fixed]
    q = np.zeros(n)
    q[fixed] = np.asarray(journals, dtype=float).reshape(-1)
    if free:
        k = system.stiffness
        q[free] = np.linalg.solve(k[np.ix_(free, free)], system.gravity[free] - k[np.ix_(free, fixed)] @ q[fixed])
    return q


def _operands(stepper: FilmRK4, lin: Linearised) -> film_rk4.FilmOperands:
    s = stepper.system
    inv = np.linalg.inv(s.mass)
    shapes, tables, pads, rows = [], [], [], []
    resolution = {f.table.values.shape[1:] for f in stepper.films}
    require(len(resolution) == 1, "films", sorted(resolution), "the films' tables must share one resolution")
    for b, (slot, film) in enumerate(zip(s.bearing_slots, stepper.films)):
        first = sum(len(p) for p in pads)
        offset = len(shapes)
        film_pads = film.pads()
        film_pads[:, 0] += offset
        shapes.extend(film.table.shapes)
        tables.extend(film.table.values)
        pads.append(film_pads)
        motion = film.motion
        amplitude = 0.0 if motion is None else motion.amplitude / film.clearance
        if amplitude > 0 and not np.any(film_pads[:, PAD_MOVABLE] > 0):
            raise InputError("pad_motion", motion.amplitude, f"bearing {slot.name!r} has no movable pads")
        if amplitude > 0 and stepper.law == "linear":
            raise InputError("runup.film", "linear", f"bearing {slot.name!r}'s pads move (pad_amplitude > 0): the "
                                                     "linear film takes pad motion only by the linear pad-motion "
                                                     "model at one speed (reproduce film); use --film nonlinear")
        law = film_rk4.LAW_NONLINEAR if stepper.law == "nonlinear" else film_rk4.LAW_LINEAR
        rows.append([film.clearance, film.table.force_unit, amplitude, law, slot.iy, slot.iz, slot.count,
                     first, first + len(film_pads)])
    force = inv @ s.unbalance
    table = stepper.films[0].table
    return film_rk4.FilmOperands(
        np.ascontiguousarray(inv @ s.stiffness), np.ascontiguousarray(inv @ s.damping),
        np.ascontiguousarray(inv @ s.gyroscopic), np.ascontiguousarray(s.outputs, dtype=float),
        np.ascontiguousarray(force.real), np.ascontiguousarray(force.imag), inv @ s.gravity,
        np.ascontiguousarray(inv), np.array(rows, dtype=float), np.ascontiguousarray(np.array(tables)),
        np.array(shapes, dtype=float), np.concatenate(pads), float(stepper.omega_ex),
        0.0 if stepper.sine is None else float(stepper.sine.eps), table.w_min, table.power,
        lin.speeds, lin.static_speeds, lin.static, lin.f0, lin.e0, lin.k, lin.c, _pad_waves(stepper))


def _pad_waves(stepper: FilmRK4) -> np.ndarray:
    """(nb, H, 2, 10) the linear pad-motion harmonics (:class:`~antiresonance.solvers.film_rk4.FilmOperands`)."""
    if stepper.linear_pads is None:
        return np.zeros((len(stepper.films), 0, 2, 10))
    waves = np.zeros((len(stepper.films), PAD_HARMONICS, 2, 10))
    for b, r in enumerate(stepper.linear_pads):
        for values, columns in ((r.stiffness, slice(0, 4)), (r.damping, slice(4, 8))):
            a, s = r.harmonics(values, PAD_HARMONICS)
            waves[b, :, 0, columns], waves[b, :, 1, columns] = a.reshape(-1, 4), s.reshape(-1, 4)
        a, s = r.harmonics(r.force, PAD_HARMONICS)
        waves[b, :, 0, 8:], waves[b, :, 1, 8:] = a, s
    return waves


def film_summary(stepper: FilmRK4, state: FilmState) -> dict:
    """JSON ``"film"``: per bearing its thinnest film (m) and largest eccentricity ratio over the run, and the
    contact that stopped it, if any."""
    rows = []
    for b, (slot, film) in enumerate(zip(stepper.system.bearing_slots, stepper.films)):
        track = state.track[b]
        rows.append({"station": slot.name, "min_film_thickness_m": float(track[0] * film.clearance)
                     if np.isfinite(track[0]) else None,
                     "max_eccentricity_ratio": float(track[2]), "time_of_min_film_s": float(track[1])})
    out = {"law": stepper.law, "modulation": _modulation(stepper), "bearings": rows}
    if state.info[film_rk4.INFO_STATUS] != 0:
        b = int(state.info[film_rk4.INFO_BEARING])
        t = float(state.info[film_rk4.INFO_TIME])
        out["contact"] = {"station": stepper.system.bearing_slots[b].name, "time_s": t,
                          "speed_rad_s": state.runup.speed_start + state.runup.acceleration * t,
                          "min_film_over_clearance": float(state.info[film_rk4.INFO_FILM])}
    return out


def _pad_model(film: FilmBearing, speed: float, omega_ex: float):
    """The linear pad-motion model (:func:`~antiresonance.bearings.pad_motion.pad_motion`) of ``film``'s moving
    pads at ``speed``; its coefficients at rest (no variation, no force) where its pads do not move."""
    from ...bearings.pad_motion import PadMotionResult, pad_motion

    model = FilmModel(film.table.bearing, film.table.grid)
    static = bearing_coefficients(model, speed, film.load)
    if film.motion is None:
        phase = np.linspace(0.0, 2 * math.pi, PAD_PHASES, endpoint=False)
        return PadMotionResult(0.0, omega_ex, phase, np.repeat(static.stiffness[None], PAD_PHASES, axis=0),
                               np.repeat(static.damping[None], PAD_PHASES, axis=0), np.zeros((PAD_PHASES, 2)),
                               static)
    phases = np.radians(film.motion.phases_deg) if film.motion.phases_deg else None
    return pad_motion(model, speed, film.load, film.motion.amplitude / film.clearance, film.motion.omega_ex,
                      PAD_PHASES, static, phases)


def _modulation(stepper: FilmRK4) -> str:
    if stepper.sine is not None:
        return "sine law"
    if stepper.linear_pads is not None:
        return "linear pad motion"
    return "pad motion" if any(f.motion is not None for f in stepper.films) else "none"


def _check_sine(sine: Excitation, films) -> None:
    """The film's sine law is the paper's: one depth on K and C, in phase, a sine, pads at rest."""
    require(sine.waveform == "sin", "excitation.waveform", sine.waveform,
            "must be 'sin' for the sine law on a film (runup --film)")
    require(sine.eps_c in (None, sine.eps) and sine.phase_c == 0, "excitation.eps_c", sine.eps_c,
            "the sine law on a film scales its whole dynamic force: eps_c must equal eps, phase_c 0")
    require(0 <= sine.eps < 1 and sine.omega_ex > 0, "excitation", (sine.eps, sine.omega_ex),
            "the sine law on a film needs 0 ≤ eps < 1 and omega_ex > 0 rad/s")
    moving = [b for b, f in enumerate(films) if f.motion is not None]
    require(not moving, "pad_amplitude", moving, "the sine law (eps > 0) and moving pads exclude each other: "
                                                 "set eps = 0 or pad_amplitude = 0")


def film_run_up(stepper: FilmRK4, runup: RunUp, control: StepControl = StepControl(),
                history_interval: float | None = None, progress=None):
    """Integrate ``stepper`` through ``runup`` (:func:`~antiresonance.analysis.transient.driver.integrate`) and
    return its :class:`~antiresonance.analysis.transient.driver.RunUpResult` with the ``film`` summary
    (:func:`film_summary`); a film contact is the verdict ``"film contact"``, in words."""
    from .driver import integrate

    stepper.linearised(runup)
    result = integrate(stepper, stepper.modulation(), runup, control, history_interval=history_interval,
                       progress=progress)
    film = film_summary(stepper, stepper._cache["state"])
    if "contact" in film:
        hit = film["contact"]
        message = (f"film contact: at {hit['station']} the film thinned below {stepper.films[0].table.w_min:g} of "
                   f"the clearance (the film table's limit) at t = {hit['time_s']:.3f} s, Ω = "
                   f"{hit['speed_rad_s']:.1f} rad/s; the run stopped there")
        return replace(result, stable=False, verdict="film contact", message=message, film=film)
    return replace(result, film=film)


def jeffcott_rotor(model) -> FilmRotor:
    """The Jeffcott rotor's own 4 dofs (its journal slot counting its two bearings), weight along −y."""
    system = model.system()
    n = system.n_dof
    return FilmRotor(system.mass, system.stiffness, system.damping, np.zeros((n, n)), system.unbalance,
                     model.weight(), system.bearing_slots, np.eye(n), system.stations, system.parameters)


CUTOFF_FACTOR = 3.0  # fixed-interface modes kept up to this × the fastest forcing frequency
MIN_CUTOFF = 2000.0  # rad/s, and at least up to this


def shaft_line_rotor(model, fastest: float) -> FilmRotor:
    r"""A shaft line reduced by Craig-Bampton, its bearing stations' (y, z) the boundary dofs.

    q = [q_B, η]: the journals' displacements q_B (physical) and the amplitudes η of the interior's modes with the
    journals held, :math:`q_I = \Psi q_B + \Phi\eta`, :math:`\Psi = -K_{II}^{-1}K_{IB}` (constraint modes),
    Φ the fixed-interface modes below max(``CUTOFF_FACTOR`` × ``fastest``, ``MIN_CUTOFF``) rad/s (static shapes
    of the weight or unbalance added as Ritz vectors would bring frequencies far above the cutoff, and the RK4
    step with them: they are left out; the static equilibrium is the reduced model's own).  The rotations at the
    bearings are interior dofs (the films carry no moment)."""
    from scipy.linalg import eigh

    system = model.system(0.0)
    mass, stiffness, gyro = system.mass, system.stiffness, model.gyroscopic_matrix
    n = mass.shape[0]
    boundary = [i for slot in system.bearing_slots for i in (slot.iy, slot.iz)]
    interior = [i for i in range(n) if i not in boundary]
    weight = -(model.gravity or STANDARD_GRAVITY) * mass @ model.vertical()
    k_ii = stiffness[np.ix_(interior, interior)]
    m_ii = mass[np.ix_(interior, interior)]
    psi = -np.linalg.solve(k_ii, stiffness[np.ix_(interior, boundary)])
    cutoff = max(CUTOFF_FACTOR * fastest, MIN_CUTOFF)
    _, phi = eigh(k_ii, m_ii, subset_by_value=(-np.inf, cutoff ** 2))
    nb, nm = len(boundary), phi.shape[1]
    basis = np.zeros((n, nb + nm))
    basis[boundary, :nb] = np.eye(nb)
    basis[np.ix_(interior, range(nb))] = psi
    basis[np.ix_(interior, range(nb, nb + nm))] = phi
    slots = tuple(BearingSlot(slot.name, 2 * b, 2 * b + 1, slot.count) for b, slot in enumerate(system.bearing_slots))
    rows = [i for st in system.stations for i in (st.iy, st.iz)]
    stations = tuple(Station(st.name, 2 * k, 2 * k + 1, st.clearance) for k, st in enumerate(system.stations))
    parameters = {**system.parameters, "reduction": f"Craig-Bampton: {nb} journal dofs + {nm} interior modes "
                                                    f"(below {cutoff:.0f} rad/s)"}

    def project(matrix):
        return basis.T @ matrix @ basis

    return FilmRotor(project(mass), project(stiffness), np.zeros((nb + nm, nb + nm)), project(gyro),
                     basis.T @ system.unbalance, basis.T @ weight, slots, basis[rows], stations, parameters)


def film_stepper(model, excitation, law: str, tables, runup: RunUp | None = None) -> FilmRK4:
    """The :class:`FilmRK4` of ``model``: a Jeffcott rotor with a ``film`` (its two bearings carry half
    the weight each), or a shaft line whose bearings all have a film (each carrying its static reaction under
    gravity, rigid supports: :func:`~antiresonance.analysis.linear.static.static_reactions`), reduced for ``runup``.
    Movable pads move at their pad amplitude and ``excitation.omega_ex``; an active ``excitation`` (ε > 0) is the sine
    law on the films instead (pads at rest).  ``tables``: one
    :class:`FilmTable` per film (:func:`antiresonance.io.bearing_cache.cached_film_table`)."""
    from ...models.jeffcott import JeffcottRotor
    from ...models.shaft_line import ShaftLine

    tables = tuple(tables) if isinstance(tables, (list, tuple)) else (tables,)
    if isinstance(model, JeffcottRotor):
        if model.film is None:
            raise InputError("bearing.film", None, "runup --film nonlinear needs the bearing's geometry: "
                                                   "bearing.film = 'a bearing file'")
        motions = [(model.film.pad_amplitude, model.film.pad_phases_deg)]
        loads = [model.bearing_load()]
        rotor = jeffcott_rotor(model)
    elif isinstance(model, ShaftLine):
        missing = [b.name for b, film in zip(model.bearings, model.films or (None,) * len(model.bearings))
                   if film is None]
        if missing:
            raise InputError("bearing.film", missing, "runup --film nonlinear needs every bearing's geometry: "
                                                      "film = 'a bearing file' on each [[bearing]]")
        loads = film_loads(model)
        motions = [(film.pad_amplitude, film.pad_phases_deg) for film in model.films]
        top = runup.speed_end if runup is not None else model.nominal_speed
        rotor = shaft_line_rotor(model, max(top, excitation.omega_ex))
    else:
        raise InputError("runup.film", law, "the nonlinear film run-up is for jeffcott and shaft_line models")
    require(len(tables) == len(loads), "tables", len(tables), f"needs one film table per film ({len(loads)})")
    films = []
    for table, load, (amplitude, phases) in zip(tables, loads, motions, strict=True):
        motion = None
        if amplitude > 0:
            require(excitation.omega_ex > 0, "excitation.omega_ex", excitation.omega_ex,
                    "must be > 0 rad/s with a pad_amplitude > 0")
            motion = PadMotion(amplitude, excitation.omega_ex, phases)
        films.append(FilmBearing(table, load, motion))
    return FilmRK4(rotor, tuple(films), law, excitation if excitation.active else None)


def film_loads(model) -> list[np.ndarray]:
    """The static load (W_y, W_z) N each bearing of shaft line ``model`` carries: its reaction under gravity
    (``[rotor] gravity``, 9.80665 m/s² where it is 0) on rigid supports."""
    reactions = static_reactions(model.system(0.0), model.vertical(), model.gravity or STANDARD_GRAVITY).bearings
    return [np.array(row["load_N"], dtype=float) for row in reactions]


def film_geometries(model) -> list[tuple]:
    """(geometry, grid) of each film of ``model`` (what :func:`film_stepper` needs a table of), [] if none."""
    if getattr(model, "film", None) is not None:
        return [model.film.geometry()]
    return [film.geometry() for film in getattr(model, "films", ()) if film is not None]
