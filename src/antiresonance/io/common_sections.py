"""Sections shared by every model type: excitation, run-up, solver and response settings."""

from __future__ import annotations

import math

from ..analysis.transient.stepper import RunUp
from ..bearings.excitation import WAVEFORMS, Excitation
from ..errors import InputError
from ..solvers.step_rule import StepControl
from .model_spec import ModelSpec
from .schema import Key, check_section, section, under

MASS = (1e-3, 1e6)  # kg: a gram to a thousand tonnes
INERTIA = (1e-6, 1e6)  # kg·m²
ECCENTRICITY = (1e-9, 1e-2)  # m: a mass-centre offset
UNBALANCE = (1e-9, 10.0)  # kg·m
ORBIT = (1e-7, 1.0)  # m: an orbit radius at which a run-up stops
EXCITATION = {
    "eps": Key("number", "stiffness modulation depth ε_K", 0.0, bounds="[0, 1)"),
    "eps_c": Key("number", "damping modulation depth ε_C; default = eps", None, bounds="[0, 1)"),
    "omega_ex": Key("speed", "excitation frequency Ω_ex (> 0 when a depth is > 0)", 0.0, bounds="≥ 0"),
    "phase_c_deg": Key("number", "phase lead of the damping modulation, degrees", 0.0),
    "waveform": Key("string", "unit waveform w of the modulation", "sin", choices=WAVEFORMS),
    "fourier_cos": Key("list", "cosine coefficients a_1.. of the fourier waveform", []),
    "fourier_sin": Key("list", "sine coefficients b_1.. of the fourier waveform", []),
}
RUNUP = {
    "speed_start": Key("speed", "run-up start speed", 0.0, bounds="≥ 0"),
    "speed_end": Key("speed", "run-up end speed (> speed_start)", None, required=True),
    "acceleration": Key("number", "angular acceleration Ω̇", None, unit="rad/s**2", bounds="> 0", required=True),
    "amplitude_limit": Key("number", "orbit radius at which the run stops as failed, e.g. the bearing clearance",
                           None, unit="m", plausible=ORBIT, bounds="> 0"),
    "film": Key("string", "bearing film of runup: the linear coefficients, or the nonlinear Reynolds film of the "
                          "bearing's geometry (jeffcott: bearing.film)", "linear", choices=("linear", "nonlinear")),
}
SOLVER = {
    "points_per_period": Key("number", "RK4 steps per period of the fastest oscillation", 16.0, bounds="≥ 8"),
    "stability_factor": Key("number", "h·max|λ| bound of the step rule", 2.0, bounds="(0, 2.5]"),
    "step": Key("number", "fixed step (overrides the rule)", None, unit="s", bounds="> 0"),
}
RESPONSE = {"points": Key("integer", "number of speeds for the steady response", 2001, bounds="[3, 1000000]")}
OPERATING = {
    "speed_min": Key("speed", "minimum operating speed, for the API 684 separation margins", bounds="≥ 0"),
    "speed_max": Key("speed", "maximum continuous speed (≥ speed_min)", bounds="≥ 0"),
}


def excitation_section(data) -> Excitation:
    values = check_section(data, EXCITATION, "excitation")
    if not math.isfinite(values["phase_c_deg"]):
        raise InputError("excitation.phase_c_deg", values["phase_c_deg"], "must be finite")
    law = under("excitation", Excitation, eps=values["eps"], omega_ex=values["omega_ex"], eps_c=values["eps_c"],
                phase_c=math.radians(values["phase_c_deg"]), waveform=values["waveform"],
                fourier_cos=tuple(values["fourier_cos"]), fourier_sin=tuple(values["fourier_sin"]))
    depth = max(law.eps, law.eps_damping)
    if depth > 0 and law.omega_ex == 0:  # the API's constant law; in a file, a forgotten frequency
        raise InputError("excitation.omega_ex", law.omega_ex,
                         f"a modulation depth ε = {depth:g} > 0 needs an excitation frequency Ω_ex > 0 rad/s "
                         "(set eps = 0 for unmodulated bearings)")
    return law


def runup(data) -> RunUp:
    values = check_section(data, RUNUP, "runup")
    values.pop("film")  # a choice of the run-up command: film_law
    return under("runup", RunUp, **values)


def film_law(data) -> str:
    """``[runup] film`` of a file's parsed ``runup`` section."""
    return check_section(data, RUNUP, "runup")["film"]


def solver(data) -> StepControl:
    return under("solver", StepControl, **check_section(data, SOLVER, "solver"))


def response_points(data) -> int:
    return check_section(data, RESPONSE, "response")["points"]


def operating_range(data) -> tuple[float, float] | None:
    """(speed_min, speed_max) rad/s of a file's ``[operating]`` section, or None when it has none."""
    values = check_section(data, OPERATING, "operating")
    if values["speed_min"] is None and values["speed_max"] is None:
        return None
    for key in ("speed_min", "speed_max"):
        if values[key] is None:
            raise InputError(f"operating.{key}", None, "required with [operating]: " + OPERATING[key].help)
    if not values["speed_max"] >= values["speed_min"]:
        raise InputError("operating.speed_max", values["speed_max"], "must be ≥ operating.speed_min")
    return values["speed_min"], values["speed_max"]


MODEL = {"type": Key("string", "model type, the builder of the file", required=True),
         "name": Key("string", "free-text name", "")}
SHARED = {"model": section("what the file is", MODEL),
          "excitation": section("the pad-motion law of every bearing (paper eqs. 3-4)", EXCITATION),
          "runup": section("the transient run-up: speed ramp and stop rule", RUNUP),
          "solver": section("the run-up integrator's step rule", SOLVER),
          "response": section("the steady unbalance response", RESPONSE),
          "operating": section("the operating speed range (both keys, or neither)", OPERATING)}


def model_spec(kind: str, model, data: dict, excitation=None) -> ModelSpec:
    """The :class:`ModelSpec` of a built ``model`` with the shared sections of its file ``data``;
    ``excitation`` replaces the file's ``[excitation]`` law (per-bearing laws)."""
    excitation = excitation_section(data.get("excitation")) if excitation is None else excitation
    return ModelSpec(kind, model, excitation, runup(data.get("runup")),
                     solver(data.get("solver")), response_points(data.get("response")), source=data)
