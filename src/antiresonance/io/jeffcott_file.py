"""The ``jeffcott`` model type (paper section 3, Table 1).

.. code-block:: toml

    [model]
    type = "jeffcott"
    [rotor]
    disc_mass = 5000.0             # kg
    journal_mass = 500.0           # kg, at each end
    omega0 = 240.0                 # rad/s → k = m_d Ω0²; or shaft_stiffness (N/m); or youngs_modulus, length, diameter
    unbalance_eccentricity = 1.2e-6  # m
    [bearing]                      # one bearing; two identical ones support the rotor
    stiffness_relative = [[1.5, -10.0], [-1.0, 7.0]]   # × k; or stiffness = [[…]] in N/m
    damping = [[6.0e6, -1.9e6], [-1.5e6, 8.0e5]]        # N·s/m
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..bearings.linear import LinearBearing
from ..errors import InputError
from ..models.jeffcott import JeffcottRotor, beam_stiffness
from . import common_sections as common
from .model_spec import ModelSpec
from .schema import Key, check_sections, section, under

ROTOR = {
    "disc_mass": Key("number", "disc mass m_d", unit="kg", plausible=common.MASS, bounds="> 0", required=True),
    "journal_mass": Key("number", "journal mass m_j at each end", unit="kg", plausible=common.MASS, bounds="> 0",
                        required=True),
    "shaft_stiffness": Key("number", "shaft stiffness k (or omega0, or youngs_modulus + length + diameter)",
                           unit="N/m", bounds="> 0"),
    "omega0": Key("speed", "rigid-support natural frequency Ω0: k = m_d Ω0²", bounds="> 0"),
    "youngs_modulus": Key("number", "E: k = 48EI/L³ with length and diameter", unit="Pa", plausible=(1e9, 1e12),
                          bounds="> 0"),
    "length": Key("number", "bearing span L", unit="m", plausible=(1e-3, 100.0), bounds="> 0"),
    "diameter": Key("number", "shaft diameter D", unit="m", plausible=(1e-3, 10.0), bounds="> 0"),
    "unbalance_eccentricity": Key("number", "disc mass-centre offset δ", 0.0, unit="m",
                                  plausible=common.ECCENTRICITY, bounds="≥ 0"),
    "gravity": Key("number", "g along −y (vertical): each bearing carries half the weight in a nonlinear-film run-up",
                   9.80665, unit="m/s**2", plausible=(0.0, 100.0), bounds="≥ 0"),
}
BEARING = {
    "stiffness": Key("matrix", "K of one bearing, [[yy, yz], [zy, zz]] (or stiffness_relative)", unit="N/m"),
    "stiffness_relative": Key("matrix", "K of one bearing as multiples of the shaft stiffness k"),
    "damping": Key("matrix", "C of one bearing, [[yy, yz], [zy, zz]]", unit="N*s/m", required=True),
    "clearance": Key("number", "radial clearance: a run-up stops when the journal orbit passes it (default: none)",
                     unit="m", plausible=(1e-6, 1e-2), bounds="> 0"),
    "film": Key("string", "bearing file (geometry, grid) of the Reynolds film for runup --film nonlinear; its load "
                          "is replaced by half the rotor's weight"),
    "pad_amplitude": Key("number", "d0 of the film's movable pads, d0 sin(Ω_ex t + phase), Ω_ex from [excitation]",
                         0.0, unit="m", plausible=(0.0, 1e-2), bounds="≥ 0"),
    "pad_phases_deg": Key("list", "one phase per pad of the film, degrees (default: all 0)", []),
}
SECTIONS = {**common.SHARED, "rotor": section("the rotor: disc, journals, shaft", ROTOR),
            "bearing": section("one bearing; two identical ones support the rotor", BEARING)}


def _shaft_stiffness(rotor: dict) -> float:
    beam = [rotor[k] for k in ("youngs_modulus", "length", "diameter")]
    given = [name for name, present in (("shaft_stiffness", rotor["shaft_stiffness"] is not None),
                                        ("omega0", rotor["omega0"] is not None),
                                        ("youngs_modulus/length/diameter", any(v is not None for v in beam)))
             if present]
    if len(given) != 1:
        raise InputError("rotor.shaft_stiffness", given or None,
                         "give exactly one of shaft_stiffness, omega0, or youngs_modulus + length + diameter")
    if rotor["shaft_stiffness"] is not None:
        return rotor["shaft_stiffness"]
    if rotor["omega0"] is not None:
        stiffness = rotor["disc_mass"] * rotor["omega0"] ** 2
        if not math.isfinite(stiffness):
            raise InputError("rotor.disc_mass", rotor["disc_mass"], f"k = m_d Ω0² overflows with omega0 = "
                                                                    f"{rotor['omega0']:g} rad/s: must be a mass in kg")
        return stiffness
    missing = [k for k, v in zip(("youngs_modulus", "length", "diameter"), beam) if v is None]
    if missing:
        raise InputError(f"rotor.{missing[0]}", None, "required with youngs_modulus/length/diameter")
    return under("rotor", beam_stiffness, youngs_modulus=beam[0], length=beam[1], diameter=beam[2])


def _bearing(bearing: dict, k: float) -> LinearBearing:
    if (bearing["stiffness"] is None) == (bearing["stiffness_relative"] is None):
        raise InputError("bearing.stiffness", bearing["stiffness"],
                         "give exactly one of stiffness (N/m) or stiffness_relative (× shaft stiffness)")
    stiffness = (np.array(bearing["stiffness"]) if bearing["stiffness"] is not None
                 else k * np.array(bearing["stiffness_relative"]))
    key = "stiffness" if bearing["stiffness"] is not None else "stiffness_relative"
    try:
        return LinearBearing(stiffness, np.array(bearing["damping"]))
    except InputError as error:
        raise InputError(f"bearing.{key if error.key == 'stiffness' else error.key}", error.value,
                         error.allowed) from None


def build_jeffcott(data: dict, base: Path, allow_large: bool = False) -> ModelSpec:
    """The jeffcott model of a parsed file (``base``: the folder its ``bearing.film`` is relative to;
    ``allow_large``: unused, a jeffcott file computes nothing at load)."""
    values = check_sections(data, SECTIONS)
    rotor, bearing = values["rotor"], values["bearing"]
    k = _shaft_stiffness(rotor)
    film = None
    if bearing["film"] is not None:
        from .bearing_file import film_source

        film = under("bearing", film_source, path=base / bearing["film"], key="bearing.film",
                     pad_amplitude=bearing["pad_amplitude"],
                     pad_phases_deg=tuple(float(p) for p in bearing["pad_phases_deg"]))
    elif bearing["pad_amplitude"]:
        raise InputError("bearing.pad_amplitude", bearing["pad_amplitude"], "needs bearing.film (a geometry)")
    model = under("rotor", JeffcottRotor, disc_mass=rotor["disc_mass"], journal_mass=rotor["journal_mass"],
                  shaft_stiffness=k, bearing=_bearing(bearing, k),
                  unbalance_eccentricity=rotor["unbalance_eccentricity"],
                  bearing_clearance=bearing["clearance"], gravity=rotor["gravity"], film=film)
    return common.model_spec("jeffcott", model, data)
