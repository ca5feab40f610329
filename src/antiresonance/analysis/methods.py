r"""The one place where a model's type picks its methods.

=================  ==========================================  ============================================
model type         run-up, steady response                     critical speeds
=================  ==========================================  ============================================
``ShaftLine``      TTMM (:func:`~antiresonance.analysis.transient.ttmm.  peaks of the steady unbalance response, the
                   ttmm_run_up`) and transfer matrices          bearings at each speed
                   (:func:`~antiresonance.analysis.
                   transfer_matrix.unbalance_response`): the
                   bearing coefficients follow the speed
any other model    RK4 (:func:`~antiresonance.analysis.transient.runup.  the fixed point :math:`\omega_k(\Omega) =
(Jeffcott rotor,   run_up`) and the analytic response          \Omega` of the damped natural frequencies of
RotorSystem)       (:func:`~antiresonance.analysis.linear.response.   ``system(Ω)``, two passes from rest (exact
                   unbalance_response`) on ``model.system()``  when the matrices do not depend on speed)
=================  ==========================================  ============================================

A model is anything with the :class:`~antiresonance.models.protocol.RotorModel` interface.  A new model type
adds a row to :data:`METHODS` (or none, if the assembled-system methods suit it); commands, analyses and sweeps
call :func:`model_run_up`, :func:`steady_response` and :func:`find_critical_speeds` and never ask for a type.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..models.shaft_line import ShaftLine
from ..solvers.step_rule import StepControl
from .linear.modes import critical_speeds
from .linear.response import ResponseResult, unbalance_response
from .linear.response import station_response as assembled_amplitudes
from .linear.transfer_matrix import line_critical_speeds
from .linear.transfer_matrix import station_response as line_amplitudes
from .linear.transfer_matrix import unbalance_response as line_response
from .transient.runup import RunUpResult, run_up
from .transient.ttmm import ttmm_run_up

MERGE = 5e-3  # response peaks closer than this (relative) are one critical speed (y and z of a round rotor)
DIP = 0.05  # consecutive critical speeds are one peak of the orbit unless it dips by more than this between them
BETWEEN = 41  # speeds on which the orbit is evaluated between two consecutive critical speeds
SPLIT = 0.2  # the two peaks of a split critical lie within 20 % of each other (the design's critical window)
MINOR = 0.5  # a critical speed whose orbit is below half its neighbour's, under the same orbit peak, is minor
RESOLUTION = 2.5e-3  # speed step of a critical-speed sweep beyond the bearing tables, relative to the lowest mode
MAX_POINTS = 20001
EXTENSIONS = 2


@dataclass(frozen=True)
class Methods:
    """How one model type is analysed.

    ``run_up(model, excitation, runup, control, history_interval=, progress=)`` → :class:`RunUpResult`;
    ``steady_response(model, speeds)`` → :class:`ResponseResult`; ``station_response(model, speeds)`` → the
    complex (y, z) amplitudes (n_speeds, n_stations, 2), m, without peak finding; ``critical_speeds(model, count)`` → up to
    ``count`` (label, rad/s) pairs, ascending; ``critical_speeds_from`` says how they are found."""

    run_up: Callable[..., RunUpResult]
    steady_response: Callable[..., ResponseResult]
    critical_speeds: Callable[..., list[tuple[str, float]]]
    critical_speeds_from: str
    station_response: Callable[..., np.ndarray]
    vertical: Callable[..., np.ndarray]


def assembled_run_up(model, excitation, runup, control: StepControl = StepControl(), **options) -> RunUpResult:
    """RK4 run-up of ``model.system()`` (its nominal matrices all the way)."""
    return run_up(model.system(), excitation, runup, control, **options)


def assembled_response(model, speeds) -> ResponseResult:
    """Analytic steady response of ``model.system()``."""
    return unbalance_response(model.system(), speeds)


def assembled_station_response(model, speeds) -> np.ndarray:
    """Analytic complex (y, z) amplitudes of ``model.system()`` at its stations."""
    return assembled_amplitudes(model.system(), speeds)


def assembled_vertical(model) -> np.ndarray:
    """1 at the y dof of every station of ``model.system()`` (all its dofs are stations' y and z)."""
    system = model.system()
    shape = np.zeros(system.n_dof)
    shape[[s.iy for s in system.stations]] = 1.0
    return shape


def assembled_critical_speeds(model, count: int) -> list[tuple[str, float]]:
    """The lowest ``count`` fixed points :math:`\\omega_k(\\Omega) = \\Omega` (merged damped natural frequencies
    of ``model.system(Ω)``, :func:`~antiresonance.analysis.linear.modes.critical_speeds`), each by two passes from
    rest: exact for speed-independent matrices, first-order for slowly varying ones."""
    at_rest = critical_speeds(model.system(0.0))
    rows = []
    for k in range(min(count, at_rest.size)):
        again = critical_speeds(model.system(float(at_rest[k])))
        value = float(again[k]) if k < again.size else float(at_rest[k])
        rows.append((f"mode {k + 1}", value))
    return rows


def shaft_line_critical_speeds(line: ShaftLine, count: int) -> list[tuple[str, float]]:
    """The lowest ``count`` peaks of the steady unbalance response (:func:`~antiresonance.analysis.
    transfer_matrix.line_critical_speeds`), the bearings at each speed, peaks within :data:`MERGE` of each
    other taken as one.

    The response is swept over the bearing tables' span, as far as it holds ``count`` peaks.  Where it holds
    fewer (constant coefficients, a one-row table: a span of 0 rad/s), the sweep goes up to 1.5 times the
    2·count-th merged natural frequency at rest (y and z of each mode, and backward whirl, count apart),
    doubled at most :data:`EXTENSIONS` times until ``count`` peaks are found (modes the unbalance does not
    excite have no peak), on a grid of :data:`RESOLUTION` of the lowest natural frequency; the peaks found on
    the tables' span are kept, the longer sweep adds those above it."""
    high = line.speed_range[1]
    rows = merged(line_critical_speeds(line, high)) if 0 < high < math.inf else []
    estimates = critical_speeds(line.system(0.0))
    if len(rows) >= count or estimates.size == 0:
        return rows[:count]
    top = max(1.5 * estimates[min(2 * count, estimates.size) - 1], high if high < math.inf else 0.0)
    within = rows  # found on the tables' own span: a coarser, longer sweep must not lose them
    for _ in range(EXTENSIONS + 1):
        points = int(min(MAX_POINTS, max(801, math.ceil(top / (RESOLUTION * estimates[0])) + 1)))
        beyond = [row for row in line_critical_speeds(line, top, points) if not within or row[1] > high]
        rows = merged(within + beyond)
        if len(rows) >= count:
            break
        top *= 2
    return rows[:count]


def merged(rows: list[tuple[str, float]]) -> list[tuple[str, float]]:
    """Ascending (label, speed) rows with those within :data:`MERGE` of the previous kept one joined
    (labels ``"y critical 1 / z critical 1"``, the first speed kept)."""
    out: list[tuple[str, float]] = []
    for label, value in sorted(rows, key=lambda row: row[1]):
        if out and value <= out[-1][1] * (1 + MERGE):
            out[-1] = (f"{out[-1][0]} / {label}", out[-1][1])
        else:
            out.append((label, value))
    return out


ASSEMBLED = Methods(assembled_run_up, assembled_response, assembled_critical_speeds,
                    "damped natural frequencies at that speed", assembled_station_response, assembled_vertical)
METHODS: dict[type, Methods] = {
    ShaftLine: Methods(ttmm_run_up, line_response, shaft_line_critical_speeds,
                       "steady unbalance response peaks, bearings at each speed", line_amplitudes, ShaftLine.vertical),
}


def methods_of(model) -> Methods:
    """The :class:`Methods` of ``model``'s type (the nearest registered base class), else :data:`ASSEMBLED`."""
    return next((METHODS[t] for t in type(model).__mro__ if t in METHODS), ASSEMBLED)


def model_run_up(model, excitation, runup, control: StepControl = StepControl(), **options) -> RunUpResult:
    """The run-up of ``model`` by its method (module table)."""
    return methods_of(model).run_up(model, excitation, runup, control, **options)


def steady_response(model, speeds: np.ndarray) -> ResponseResult:
    """The steady unbalance response of ``model`` at ``speeds`` (rad/s) by its method."""
    return methods_of(model).steady_response(model, np.asarray(speeds, dtype=float))


def station_response(model, speeds: np.ndarray) -> np.ndarray:
    """Complex (y, z) amplitudes of ``model`` at its output stations (n_speeds, n_stations, 2), m, by its method."""
    return methods_of(model).station_response(model, np.asarray(speeds, dtype=float))


def static_equilibrium(model, gravity: float):
    """The bearings' static reactions and the shaft's deflection under ``gravity`` m/s²
    (:func:`~antiresonance.analysis.linear.static.static_reactions`, rigid supports; a shaft line's seals are
    left out: no support, and their fluid added mass has no weight)."""
    from .linear.static import static_reactions

    if getattr(model, "seals", ()):
        model = model.without_seals()
    return static_reactions(model.system(0.0), methods_of(model).vertical(model), gravity)


def find_critical_speeds(model, count: int) -> list[tuple[str, float]]:
    """Up to ``count`` labelled critical speeds of ``model`` (rad/s), ascending, by its method."""
    return methods_of(model).critical_speeds(model, count)


def orbit_critical_speeds(model, count: int) -> list[tuple[str, float]]:
    r"""Up to ``count`` critical speeds without the minor ones: the ones a design is for.

    :math:`R(\Omega)` is the largest major semi-axis of the steady unbalance orbit over the output stations.
    A critical speed of :func:`find_critical_speeds` is *minor* beside a consecutive one within :data:`SPLIT`
    when R there is below :data:`MINOR` of R at the other and R does not dip by more than :data:`DIP` below the
    smaller of the two between them (:data:`BETWEEN` speeds): a peak of one direction on the flank of the
    other's orbit peak (the ROSS tutorial rotor on plain bearings: z at 109 rad/s under the 111 rad/s orbit
    peak).  A minor critical joins its neighbour; each group is the member where R is largest, labelled with
    every member's label.  Critical speeds of comparable orbits (the y and z criticals of a split pair),
    farther apart, or with a dip between them stay apart."""
    labelled = find_critical_speeds(model, 2 * count)
    if len(labelled) < 2:
        return labelled[:count]
    speeds = np.array([value for _, value in labelled])
    grid = np.concatenate([np.linspace(a, b, BETWEEN) for a, b in zip(speeds[:-1], speeds[1:])])
    orbit = _largest_orbit(model, grid).reshape(speeds.size - 1, BETWEEN)
    at = np.append(orbit[:, 0], orbit[-1, -1])  # R at each critical speed
    groups = [[0]]
    for k in range(1, speeds.size):
        low, high = sorted((at[k - 1], at[k]))
        minor = (speeds[k] <= (1 + SPLIT) * speeds[k - 1] and low < MINOR * high
                 and orbit[k - 1].min() >= (1 - DIP) * low)
        if minor:
            groups[-1].append(k)
        else:
            groups.append([k])
    rows = []
    for members in groups:
        best = max(members, key=lambda k: at[k])
        rows.append((" / ".join(labelled[k][0] for k in members), float(speeds[best])))
    return rows[:count]


def _largest_orbit(model, speeds: np.ndarray) -> np.ndarray:
    """R(Ω) of :func:`orbit_critical_speeds` at ``speeds`` (rad/s), m."""
    from .linear.response import station_amplitudes

    return station_amplitudes(station_response(model, speeds))[0][..., 2].max(axis=-1)
