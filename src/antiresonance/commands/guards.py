"""Resource guards: the work and memory a command asks for, estimated before it starts.

Each estimate is compared with a documented limit of :data:`LIMITS`; above it the command stops with exit 2
and one line naming the input that asks for it, the estimate, the limit and the knob, ``--allow-large``,
which lifts every limit (one knob for every command).  The limits are some 30-100 times what the examples
need and keep a run within minutes and a few GiB on a workstation:

==================  ==========  ===================================================================
``runup_steps``     1e8         integration steps of one run-up, at least ``duration / h`` with
                                ``h = 2π / (N ω_max)`` (``solver.points_per_period`` N,
                                ω_max = max(Ω_end, H Ω_ex)) or the fixed ``solver.step``
``floquet_steps``   1e6         RK4 steps per excitation period of a Floquet monodromy
``film_cells``      2e4         cells of the Reynolds grid, ``grid.n_theta × grid.n_axial`` (also checked
                                when a model file's geometry bearing is loaded)
``grid_points``     1e5         points of a map or a design grid (Ω_ex × ε)
``speeds``          1e6         speeds of a steady response or a speed table
``dof``             1000        degrees of freedom of an assembled model (dense n × n matrices,
                                n³ eigen-solves)
``saved_values``    1e8         values saved by a run-up history (800 MB as float64)
==================  ==========  ===================================================================
"""

from __future__ import annotations

import math

from ..errors import InputError
from ..io.limits import FILM_CELLS, LARGE, require_film_cells

LIMITS = {"runup_steps": 1e8, "floquet_steps": 1e6, "film_cells": FILM_CELLS, "grid_points": 1e5, "speeds": 1e6,
          "dof": 1000, "saved_values": 1e8}
WHAT = {"runup_steps": "integration steps", "floquet_steps": "RK4 steps per excitation period",
        "film_cells": "film cells", "grid_points": "grid points", "speeds": "speeds",
        "dof": "degrees of freedom", "saved_values": "saved values"}
KNOB = LARGE


def add_argument(parser) -> None:
    parser.add_argument(KNOB, action="store_true",
                        help="lift the resource limits (run-up steps, Floquet steps, film cells, grid points, "
                             "speeds, model size, saved values) that refuse very large work before it starts")


def check(args, name: str, estimate: float, key: str, value: object, detail: str = "") -> None:
    """Refuse ``estimate`` of resource ``name`` above its limit unless ``--allow-large`` was given."""
    if getattr(args, "allow_large", False):
        return
    limit = LIMITS[name]
    if not estimate <= limit:  # also refuses a NaN estimate
        raise InputError(key, value, f"asks for {estimate:.3g} {WHAT[name]}{detail}, above the limit of {limit:.3g}: "
                                     f"change it or pass {KNOB}")


def model_size(args, spec) -> None:
    """The assembled model's degrees of freedom (a shaft line split into too many stations)."""
    check(args, "dof", spec.model.n_dof, "segment.divisions", f"{len(spec.model.stations)} output stations")


def runup_steps(args, runup, control, excitation, n_dof: int | None = None) -> float:
    """A run-up's step count (a lower bound, module table) and, with ``--history``, its saved values."""
    harmonics = excitation.harmonics
    modulation = harmonics * excitation.omega_ex if excitation.active else 0.0
    omega_max = max(runup.speed_end, modulation)
    step = control.step if control.step is not None else 2 * math.pi / (control.points_per_period * omega_max)
    steps = runup.duration / step
    if control.step is not None:
        key, value = "solver.step", control.step
    elif modulation > runup.speed_end:
        key, value = "excitation.omega_ex", excitation.omega_ex
    elif runup.acceleration < 1.0:
        key, value = "runup.acceleration", runup.acceleration
    else:
        key, value = "runup.speed_end", runup.speed_end
    check(args, "runup_steps", steps, key, value,
          f" ({runup.duration:.3g} s of run-up from {runup.speed_start:g} to {runup.speed_end:g} rad/s at "
          f"{runup.acceleration:g} rad/s², step ≤ {step:.3g} s)")
    history = getattr(args, "history", None)
    if history is not None and n_dof is not None:
        check(args, "saved_values", runup.duration / history * n_dof, "--history", history,
              f" ({runup.duration:.3g} s every {history:g} s, {n_dof} coordinates)")
    return steps


def floquet_steps(args, system, excitation, control) -> None:
    """RK4 steps per excitation period of the full-state monodromy (an upper bound of a reduced basis')."""
    from ..analysis.periodic.floquet import steps_per_period

    if excitation.omega_ex > 0:
        steps = steps_per_period(system, excitation, control)
        check(args, "floquet_steps", steps, "excitation.omega_ex", excitation.omega_ex,
              f" (period {2 * math.pi / excitation.omega_ex:.3g} s)")


def grid_points(args, count: float, key: str, value: object) -> None:
    check(args, "grid_points", count, key, value)


def speeds(args, count: float, key: str, value: object) -> None:
    check(args, "speeds", count, key, value)


def film_cells(args, grid) -> None:
    """A bearing file's ``[grid]`` (a shaft-line geometry bearing's is checked when its model is loaded, by the
    same :func:`~antiresonance.io.limits.require_film_cells`)."""
    require_film_cells(grid, "grid", getattr(args, "allow_large", False))

