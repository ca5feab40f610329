r"""(Ω_ex, ε) maps: the design problem, the two map kinds and the map they fill.

A :class:`DesignProblem` is one question put to a model: its speed, the excitation template (waveform, phase,
ratio ε_C/ε_K), and how to run the Floquet analyses and the run-ups.  A :class:`MapKind` says what one point of
a map is:

* :data:`FLOQUET_MAP` at the problem's speed: σ, the decay rate of the least-damped oscillatory mode (1/s) or of
  the chosen target ``mode`` (its number at ε = 0), its equivalent damping ratio ζ_eq = σ/ω_ref, and
  :math:`\max_k\mathrm{Re}\,\rho_k` over *all* exponents (> 0: unstable), one task per Ω_ex computing every ε by
  one continuation in ε (:func:`floquet_line`);
* :data:`RUNUP_MAP`: one run-up per point (:func:`~antiresonance.analysis.methods.model_run_up`: the model's own
  integrator), the peak of one output (default the first station's orbit radius) near the problem's speed (a
  critical speed; default the lowest) and its maximum over the operating range :math:`\Omega \le \Omega_{op}`.

Each kind carries its fields (name → units, meaning), its tasks, its best-point rule and the settings that
identify a stored map (the sweep store's resume key, :mod:`antiresonance.sweeps.store`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from ...bearings.excitation import Excitation, excitation_attrs
from ...errors import require
from ...solvers.step_rule import StepControl
from ..linear.peaks import peaks_near
from ..methods import model_run_up
from ..periodic.floquet import FloquetControl, floquet_path
from ..transient.runup import RunUp, first_critical_peak


@dataclass(frozen=True, eq=False)
class DesignProblem:
    """One design question.

    Parameters
    ----------
    model : a :class:`~antiresonance.models.protocol.RotorModel` (or an assembled RotorSystem).
    excitation : the template of every point: waveform, phase, ε_C/ε_K ratio (each point sets Ω_ex and ε).
    speed : rotor speed of the Floquet analyses, and the critical speed whose run-up peak is recorded
        (rad/s; None: the model's nominal speed, and the lowest critical speed the run-up finds).
    runup, control : the run-ups' speed ramp and step rule (run-up maps and verification).
    floquet_control, n_modes, mode : steps and basis of the Floquet analyses, their reduced basis (lowest
        ``n_modes`` modes) and the target mode (number at ε = 0; None: the least-damped exponent).
    output : run-up output dof (default: the first station's r); operating_max : top of the operating range
        over which the run-up maximum is taken (rad/s; default the run-up end).
    """

    model: Any
    excitation: Excitation
    speed: float | None = None
    runup: RunUp | None = None
    control: StepControl = StepControl()
    floquet_control: FloquetControl = FloquetControl()
    n_modes: int | None = None
    mode: int | None = None
    output: str | None = None
    operating_max: float | None = None

    def __post_init__(self) -> None:
        if self.operating_max is not None:
            require(math.isfinite(self.operating_max) and self.operating_max > 0, "operating_max",
                    self.operating_max, "must be > 0 rad/s")

    @cached_property
    def system(self):
        """The model assembled at :attr:`speed` (what the Floquet analyses work on)."""
        return self.model.system(self.speed)


def at_depth(excitation, eps: float, omega_ex: float | None = None):
    """``excitation`` at ε_K = ``eps`` (and Ω_ex = ``omega_ex`` if given): an :class:`Excitation` keeps its ratio
    ε_C/ε_K (equal when ``eps_c`` is unset or ε_K = 0 in the template); per-bearing laws
    (:class:`~antiresonance.bearings.periodic.BearingExcitations`) are scaled alike, the deepest to ``eps``."""
    law = excitation.at_depth(float(eps))
    return law if omega_ex is None else law.at_frequency(omega_ex)


def floquet_line(system, excitation: Excitation, omega_ex: float, eps_values,
                 control: FloquetControl = FloquetControl(), n_modes: int | None = None,
                 mode: int | None = None) -> dict[str, np.ndarray]:
    """The fields of :data:`FLOQUET_MAP` at one Ω_ex for each ε of ``eps_values`` (ascending), by one
    continuation in ε, for the target ``mode`` (default: the least-damped exponent).

    ε_C follows ε_K in the ratio of ``excitation`` (equal when ``eps_c`` is unset)."""
    eps_values = np.asarray(eps_values, dtype=float)
    top = float(eps_values[-1])
    template = at_depth(excitation, top, omega_ex)
    scales = eps_values / top if top > 0 else np.zeros_like(eps_values)
    results = floquet_path(system, template, scales, control, n_modes)
    return {"decay_rate": np.array([r.decay_rate_of(mode) for r in results]),
            "effective_damping": np.array([r.effective_damping_of(mode) for r in results]),
            "max_real": np.array([float(np.max(r.exponents.real)) for r in results]),
            "least_damped_mode": np.array([int(r.modes[r.mode_index(mode)]) for r in results], dtype=float)}


def runup_point(model, excitation: Excitation, runup: RunUp, control: StepControl = StepControl(),
                output: str | None = None, operating_max: float | None = None, critical: float | None = None,
                progress=None) -> dict[str, float]:
    """The fields of :data:`RUNUP_MAP` for one run-up of ``model`` by its own integrator
    (:func:`~antiresonance.analysis.methods.model_run_up`).

    ``output`` a dof name (``disc_r``, default the first output station's r); ``critical`` the critical speed
    (rad/s) whose peak is reported, the largest value within ±20 % of it (default: the lowest critical speed the
    run-up looked for); ``progress`` a callable taking the fraction done."""
    result = model_run_up(model, excitation, runup, control, progress=progress)
    curves = result.curves()
    output = output or f"{result.station_names[0]}_r"
    require(output in curves, "output", output, f"must be one of {', '.join(curves)}")
    values = curves[output]
    if critical is None:
        peak = first_critical_peak(result, output)
    else:
        rows = peaks_near(result.speeds, {output: values}, [("critical", critical)])
        peak = rows[0] if rows else None
    operating = result.speeds <= (operating_max if operating_max is not None else runup.speed_end)
    return {"peak_first_critical": peak["amplitude_m"] if peak else math.nan,
            "speed_first_critical": peak["speed_rad_s"] if peak else math.nan,
            "max_operating": float(np.max(values[operating])) if operating.any() else math.nan,
            "stable": float(result.stable)}


def runup_map_point(model, excitation: Excitation, omega_ex: float, eps: float, runup: RunUp,
                    control: StepControl, output, operating_max, critical) -> dict[str, float]:
    """One task of a run-up map: :func:`runup_point` at (Ω_ex, ε) of the template ``excitation``."""
    return runup_point(model, at_depth(excitation, eps, omega_ex), runup, control, output, operating_max, critical)


@dataclass(frozen=True)
class MapKind:
    """What a point of a map is: ``fields`` (name → (units, meaning)), ``objective`` the field the best point
    is chosen by, printed in ``unit`` after multiplying by ``scale``."""

    name: str
    fields: dict = field(hash=False)
    objective: str
    unit: str
    scale: float

    @property
    def shows_stability(self) -> bool:
        """Whether the map holds the largest real part of the exponents (a stability chart can be drawn)."""
        return "max_real" in self.fields

    def map_speed(self, problem: DesignProblem) -> float | None:
        """The fixed speed of the whole map (rad/s), None if it has none."""
        raise NotImplementedError

    def settings(self, problem: DesignProblem) -> dict:
        """The settings that identify a stored map of ``problem`` (part of its resume key)."""
        raise NotImplementedError

    def tasks(self, problem: DesignProblem, omega_ex, eps, done) -> list[tuple]:
        """``(index, function, arguments)`` of every task whose points are not ``done`` (n_omega_ex, n_eps)."""
        raise NotImplementedError

    def score(self, design_map: "DesignMap") -> np.ndarray:
        """(n_omega_ex, n_eps) merit of each point by the kind's rule, −inf where a point does not qualify."""
        raise NotImplementedError

    def best(self, design_map: "DesignMap") -> tuple[int, int] | None:
        """Grid indices (Ω_ex, ε) of the map's best point, or None if no point qualifies."""
        ranked = self.ranked(design_map)
        return ranked[0] if ranked else None

    def ranked(self, design_map: "DesignMap") -> list[tuple[int, int]]:
        """Grid indices of every qualifying point, best first."""
        score = self.score(design_map)
        score = np.where(np.isnan(score), -np.inf, score)
        order = np.argsort(-score, axis=None, kind="stable")
        return [tuple(int(v) for v in np.unravel_index(k, score.shape)) for k in order if np.isfinite(score.flat[k])]


# fields added to the run-up settings after the first stored maps, with their defaults: left out of the resume
# key while they hold the default, so a store written before them resumes
FIELDS_SINCE_FIRST_STORE = {"amplitude_limit": None}


def _stored_fields(settings) -> dict:
    """``asdict(settings)`` without the :data:`FIELDS_SINCE_FIRST_STORE` that hold their default."""
    return {key: value for key, value in asdict(settings).items()
            if key not in FIELDS_SINCE_FIRST_STORE or value != FIELDS_SINCE_FIRST_STORE[key]}


def _settings(kind: str, problem: DesignProblem, **changing) -> dict:
    """The stored-map settings common to both kinds, in the layout the sweep store has always hashed."""
    return {"kind": kind, "modulation": excitation_attrs(problem.excitation), "speed": changing["speed"],
            "n_modes": changing["n_modes"], "floquet_control": asdict(problem.floquet_control),
            "output": problem.output, "operating_max": problem.operating_max, "critical": changing["critical"],
            "mode": changing["mode"], "runup": changing["runup"], "control": changing["control"]}


class FloquetMapKind(MapKind):
    def map_speed(self, problem):
        return problem.speed

    def settings(self, problem):
        return _settings(self.name, problem, speed=problem.speed, n_modes=problem.n_modes, critical=None,
                         mode=problem.mode, runup=None, control=None)

    def tasks(self, problem, omega_ex, eps, done):
        return [((i, slice(None)), floquet_line, (problem.system, problem.excitation, w, eps,
                                                  problem.floquet_control, problem.n_modes, problem.mode))
                for i, w in enumerate(omega_ex) if not done[i].all()]

    def score(self, design_map):
        """The decay rate of stable points whose Ω_ex neighbours at the same ε are stable too (a point next to an
        instability band is not robust)."""
        unstable = design_map.values["max_real"] >= 0
        near = unstable.copy()
        near[1:] |= unstable[:-1]
        near[:-1] |= unstable[1:]
        return np.where(near, -np.inf, design_map.values["decay_rate"])


class RunUpMapKind(MapKind):
    def map_speed(self, problem):
        return None

    def settings(self, problem):
        require(problem.runup is not None, "runup", problem.runup, "a run-up map needs the run-up settings")
        return _settings(self.name, problem, speed=None, n_modes=None, critical=problem.speed, mode=None,
                         runup=_stored_fields(problem.runup), control=_stored_fields(problem.control))

    def tasks(self, problem, omega_ex, eps, done):
        # deepest modulation first: its run-ups are the longest (the step shrinks as 1/(1 + ε) once stability
        # limits it), so the workers finish together instead of one waiting on a long last task
        return [((i, j), runup_map_point, (problem.model, problem.excitation, w, eps[j], problem.runup,
                                           problem.control, problem.output, problem.operating_max, problem.speed))
                for j in np.argsort(-np.asarray(eps), kind="stable") for i, w in enumerate(omega_ex)
                if not done[i, j]]

    def score(self, design_map):
        """Minus the peak near the watched critical speed, among bounded run-ups (the smallest peak is best)."""
        return np.where(design_map.values["stable"] == 1, -design_map.values["peak_first_critical"], -np.inf)


FLOQUET_MAP = FloquetMapKind("floquet", {
    "decay_rate": ("1/s", "decay rate of the target (default least-damped) oscillatory mode, -max Re rho"),
    "effective_damping": ("1", "equivalent damping ratio of that mode, decay_rate / omega_ref"),
    "max_real": ("1/s", "largest real part of all Floquet exponents (> 0: unstable)"),
    "least_damped_mode": ("1", "mode number (at eps = 0) of that exponent"),
}, objective="decay_rate", unit="1/s", scale=1.0)
RUNUP_MAP = RunUpMapKind("runup", {
    "peak_first_critical": ("m", "run-up peak of the output near the watched (default 1st) critical speed"),
    "speed_first_critical": ("rad/s", "speed of that peak"),
    "max_operating": ("m", "maximum of the output over the operating range"),
    "stable": ("1", "1 if the run-up stayed bounded"),
}, objective="peak_first_critical", unit="µm", scale=1e6)
MAP_KINDS = {kind.name: kind for kind in (FLOQUET_MAP, RUNUP_MAP)}


@dataclass(frozen=True, eq=False)
class DesignMap:
    """A map over (Ω_ex, ε): ``values[name]`` (n_omega_ex, n_eps) for the fields of ``kind``."""

    kind: MapKind
    omega_ex: np.ndarray
    eps: np.ndarray
    values: dict
    speed: float | None
    attrs: dict

    def best(self) -> tuple[int, int] | None:
        """Grid indices of the best point by the kind's rule (:meth:`MapKind.best`)."""
        return self.kind.best(self)

    def ranked(self) -> list[tuple[int, int]]:
        """Grid indices of every qualifying point, best first (:meth:`MapKind.ranked`)."""
        return self.kind.ranked(self)

    def to_xarray(self):
        import xarray as xr

        fields = self.kind.fields
        data = {name: (("omega_ex", "eps"), self.values[name], {"units": fields[name][0],
                                                               "long_name": fields[name][1]})
                for name in fields if name in self.values}
        return xr.Dataset(data, coords={"omega_ex": ("omega_ex", self.omega_ex, {"units": "rad/s"}),
                                        "eps": ("eps", self.eps, {"units": "1"})},
                          attrs={"analysis": f"map_{self.kind.name}", **self.attrs})

    def to_dict(self) -> dict:
        """Grid and fields as lists (JSON), NaN as None."""
        def clean(array):
            return [[None if not np.isfinite(v) else float(v) for v in row] for row in np.asarray(array, float)]

        return {"kind": self.kind.name, "omega_ex_rad_s": self.omega_ex.tolist(), "eps": self.eps.tolist(),
                "speed_rad_s": self.speed, "values": {name: clean(v) for name, v in self.values.items()}}


def floquet_map(problem: DesignProblem, omega_ex_values, eps_values, progress=None) -> DesignMap:
    """Floquet map of ``problem`` in this process (the Dask version is
    :func:`antiresonance.sweeps.maps.run_map`); ``progress``, a callable, is told the fraction of the Ω_ex
    lines done after each."""
    lines = []
    for w in omega_ex_values:
        lines.append(floquet_line(problem.system, problem.excitation, w, eps_values, problem.floquet_control,
                                  problem.n_modes, problem.mode))
        if progress is not None:
            progress(len(lines) / len(omega_ex_values))
    values = {name: np.array([line[name] for line in lines]) for name in FLOQUET_MAP.fields}
    speed = problem.speed
    return DesignMap(FLOQUET_MAP, np.asarray(omega_ex_values, float), np.asarray(eps_values, float), values, speed,
                     {"speed_rad_s": math.nan if speed is None else speed})
