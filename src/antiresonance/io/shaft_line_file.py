"""The ``shaft_line`` model type: a multi-station rotor (segments, added masses, disks, bearings, seals, unbalances).

Every dimensional key takes a number in SI units or a quantity string (``"50 mm"``, ``"211 GPa"``).

.. code-block:: toml

    [model]
    type = "shaft_line"
    [rotor]
    start = "coupling"          # name of the left-end station
    youngs_modulus = 2.1e11     # Pa, default for every segment
    density = 7850.0            # kg/m³, default for every segment
    poisson_ratio = 0.3         # ν, default for every segment (shear modulus G = E / 2(1 + ν))
    shear_deformation = false   # Timoshenko segments (shear coefficient: Cowper's, or segment.shear_coefficient)
    gyroscopic = true
    gravity = 0.0               # m/s²: the static deflection (0: off) and a geometry bearing's default load
    nominal_speed = 700.0       # rad/s (or "6685 rpm"): speed of the assembled system for `modes`
    [[segment]]                 # joins the previous station to the station named `end`
    length = 0.3                # m
    outer_diameter = 0.4        # m
    inner_diameter = 0.0        # m
    divisions = 3               # split into equal sub-segments (unnamed interior stations)
    end = "bearing1"            # optional name of the right-end station (named stations are outputs)
    [materials.rotor_steel]     # optional: own materials beside the built-in steel, stainless_steel, cast_iron,
    youngs_modulus = "205 GPa"  # aluminium, titanium; any segment (or [rotor]) may say material = "rotor_steel"
    density = 7800.0            # instead of youngs_modulus / density / poisson_ratio
    poisson_ratio = 0.29
    [[disk]]                    # a rigid disk from its geometry: m, Ip, Id (AddedMass.disk)
    station = "stage1"
    outer_diameter = "800 mm"
    inner_diameter = 0.4        # m (default 0)
    width = 0.1                 # m
    material = "steel"          # default: the rotor's material; or density = …
    [[added_mass]]
    station = "stage1"
    mass = 120.0                # kg
    polar = 10.0                # kg·m²
    diametral = 5.0             # kg·m²
    [[bearing]]                 # constant, a table file, inline rows or a Reynolds geometry: see
    station = "bearing1"        # :mod:`antiresonance.io.shaft_line_bearings`
    stiffness = [[1e8, 2e7], [-3e7, 5e7]]       # N/m
    damping = [[1e6, 1e5], [1e5, 8e5]]          # N·s/m
    [[seal]]                    # K and C over speed (and an added mass): see
    station = "stage1"          # :mod:`antiresonance.io.shaft_line_bearings`
    coefficients = [[0.0, 2e5, 4e5, -4e5, 2e5, 800.0, 40.0, -40.0, 800.0]]
    [[unbalance]]
    station = "midspan"
    magnitude = 1.0e-3          # kg·m
    phase_deg = 0.0
"""

from __future__ import annotations

import math
from pathlib import Path

from ..bearings.periodic import BearingExcitations
from ..errors import InputError
from ..models.materials import MATERIALS, Material
from ..models.shaft_line import AddedMass, Segment, ShaftLine, StationBearing, Unbalance, discretise
from . import common_sections as common
from .model_spec import ModelSpec
from .schema import Key, check_section, check_sections, section, tables, under
from .shaft_line_bearings import BEARING, SEAL, station_bearings, station_films, station_seals

POISSON = "(-1, 0.5)"
ROTOR = {
    "start": Key("string", "name of the left-end station", "end_left"),
    "material": Key("string", "material of every segment (instead of E, ρ, ν): a built-in or [materials.NAME]"),
    "youngs_modulus": Key("number", "default E of the segments", 2.1e11, "Pa", (1e9, 1e12), bounds="> 0"),
    "density": Key("number", "default ρ of the segments", 7850.0, "kg/m**3", (500.0, 25000.0), bounds="≥ 0"),
    "poisson_ratio": Key("number", "default ν of the segments (shear modulus G = E / 2(1 + ν))", 0.3,
                         bounds=POISSON),
    "shear_deformation": Key("boolean", "Timoshenko segments (shear deformation)", False),
    "gyroscopic": Key("boolean", "include the gyroscopic moments", True),
    "gravity": Key("number", "g for the static deflection (0: off) and for the static reaction that is a geometry "
                              "bearing's default load (0: 9.80665)", 0.0, "m/s**2", bounds="≥ 0"),
    "nominal_speed": Key("speed", "speed of the assembled system (modes)", 0.0, bounds="≥ 0"),
    "outputs": Key("names", "the named stations a run-up and a response record (default: every named station)"),
}
SEGMENT = {
    "length": Key("number", "segment length", unit="m", plausible=(1e-4, 100.0), bounds="> 0", required=True),
    "outer_diameter": Key("number", "outer diameter", unit="m", plausible=(1e-3, 10.0), bounds="> 0",
                          required=True),
    "inner_diameter": Key("number", "inner diameter (0: solid; < outer_diameter)", 0.0, "m", (1e-3, 10.0),
                          bounds="≥ 0"),
    "youngs_modulus": Key("number", "E (default rotor.youngs_modulus)", unit="Pa", plausible=(1e9, 1e12),
                          bounds="> 0"),
    "density": Key("number", "ρ (default rotor.density)", unit="kg/m**3", plausible=(500.0, 25000.0), bounds="≥ 0"),
    "poisson_ratio": Key("number", "ν (default rotor.poisson_ratio)", bounds=POISSON),
    "shear_coefficient": Key("number", "Timoshenko κ (default Cowper's for a hollow circle)", bounds="(0, 1]"),
    "material": Key("string", "material (instead of E, ρ, ν; default the rotor's)"),
    "divisions": Key("integer", "number of equal sub-segments (unnamed interior stations)", 1, bounds="≥ 1"),
    "end": Key("string", "name of the station at the right end (named stations are outputs)", ""),
}
ADDED_MASS = {"station": Key("string", "station name", required=True),
              "mass": Key("number", "mass", unit="kg", plausible=common.MASS, bounds="≥ 0", required=True),
              "polar": Key("number", "polar moment of inertia", 0.0, "kg*m**2", common.INERTIA, bounds="≥ 0"),
              "diametral": Key("number", "diametral moment of inertia", 0.0, "kg*m**2", common.INERTIA,
                               bounds="≥ 0")}
UNBALANCE = {"station": Key("string", "station name", required=True),
             "magnitude": Key("number", "unbalance m·e", unit="kg*m", plausible=common.UNBALANCE, bounds="≥ 0",
                              required=True),
             "phase_deg": Key("number", "angular position at φ = 0, degrees", 0.0)}
MATERIAL = {"youngs_modulus": Key("number", "E", None, "Pa", (1e9, 1e12), bounds="> 0", required=True),
            "density": Key("number", "ρ", None, "kg/m**3", (500.0, 25000.0), bounds="> 0", required=True),
            "poisson_ratio": Key("number", "ν", 0.3, bounds=POISSON)}
MATERIAL_KEYS = tuple(MATERIAL)
DISK = {"station": Key("string", "station name", required=True),
        "outer_diameter": Key("number", "outer diameter D", unit="m", plausible=(1e-3, 10.0), bounds="> 0",
                              required=True),
        "inner_diameter": Key("number", "bore d (< outer_diameter)", 0.0, "m", (1e-3, 10.0), bounds="≥ 0"),
        "width": Key("number", "axial width w", unit="m", plausible=(1e-4, 10.0), bounds="> 0", required=True),
        "material": Key("string", "material (default the rotor's)"),
        "density": Key("number", "ρ (instead of a material)", None, "kg/m**3", (500.0, 25000.0), bounds="> 0")}
SECTIONS = {**common.SHARED, "rotor": section("the shaft line's defaults and options", ROTOR),
            "segment": tables("a uniform shaft segment joining the previous station to the station named `end`",
                              SEGMENT, required=True),
            "materials": Key("named", "own materials beside the built-in ones (steel, stainless_steel, cast_iron, "
                                      "aluminium, titanium; a built-in name only with its exact values), named "
                                      "by any material key", keys=MATERIAL),
            "disk": tables("a rigid disk from its geometry (m, Ip, Id)", DISK),
            "added_mass": tables("a rigid mass at a station", ADDED_MASS),
            "bearing": tables("a bearing at a station: exactly one of stiffness + damping, table, coefficients, "
                              "geometry (a rotor on no bearings has rigid-body modes and no critical speeds)",
                              BEARING, required=True),
            "seal": tables("a seal at a station (labyrinth, hole-pattern; ROSS SealElement): K and C over speed as a "
                           "bearing's, and an optional constant added mass; beside a bearing or not, never modulated, "
                           "no support", SEAL),
            "unbalance": tables("an unbalance at a station", UNBALANCE)}


def _rows(data, name: str) -> list[dict]:
    """Validate an array of tables ``[[name]]``."""
    keys = SECTIONS[name].keys
    return [check_section(item, keys, f"{name}[{k}]") for k, item in enumerate(data.get(name) or [])]


def materials(data: dict) -> dict[str, Material]:
    """The built-in materials and the ``[materials.NAME]`` tables of a checked file (:func:`check_sections`).

    A table may not redefine a built-in material: ``[materials.steel]`` with other values is refused naming it
    (every ``material = "steel"`` of the file, and of any file that copies the table, would silently change
    meaning); one that restates a built-in's values exactly is accepted, as it changes nothing."""
    out = dict(MATERIALS)
    for name, table in (data.get("materials") or {}).items():
        values = check_section(table, MATERIAL, f"materials.{name}")
        material = under(f"materials.{name}", Material, name=name, **values)
        builtin = MATERIALS.get(name)
        if builtin is not None and material != builtin:
            raise InputError(f"materials.{name}", table, f"redefines the built-in material {name} (E = "
                                                         f"{builtin.youngs_modulus:g} Pa, ρ = {builtin.density:g} "
                                                         f"kg/m³, ν = {builtin.poisson_ratio:g}): give it another "
                                                         "name")
        out[name] = material
    return out


def _material(name: str, known: dict[str, Material], key: str) -> Material:
    if name not in known:
        raise InputError(key, name, f"unknown material; known: {', '.join(sorted(known))} (or add "
                                    f"[materials.{name}])")
    return known[name]


def _elastic(raw: dict, values: dict, defaults: dict, known: dict[str, Material], path: str) -> dict:
    """E, ρ, ν of a [rotor] or [[segment]]: its ``material``, else its own keys, else ``defaults``."""
    if values["material"] is None:
        return {key: defaults[key] if values[key] is None else values[key] for key in MATERIAL_KEYS}
    given = [key for key in MATERIAL_KEYS if key in raw]
    if given:
        raise InputError(f"{path}.{given[0]}", raw[given[0]], f"give either material = "
                                                              f"'{values['material']}' or {', '.join(MATERIAL_KEYS)}")
    material = _material(values["material"], known, f"{path}.material")
    return {key: getattr(material, key) for key in MATERIAL_KEYS}


def _disk(raw: dict, values: dict, density: float, known: dict[str, Material], path: str) -> AddedMass:
    if values["material"] is not None and values["density"] is not None:
        raise InputError(f"{path}.density", values["density"], f"give either material = '{values['material']}' "
                                                               f"or density")
    if values["material"] is not None:
        density = _material(values["material"], known, f"{path}.material").density
    elif values["density"] is not None:
        density = values["density"]
    return under(path, AddedMass.disk, station=values["station"], outer_diameter=values["outer_diameter"],
                 width=values["width"], density=density, inner_diameter=values["inner_diameter"])


def _station_bearing(station: str, bearing, own: dict | None, clearance: float | None) -> StationBearing:
    return StationBearing(station, bearing, None if own is None else common.excitation_section(own), clearance)


def shaft_line(data: dict, base: Path = Path("."), run: tuple[float, float] | None = None,
               allow_large: bool = False) -> ShaftLine:
    """The :class:`ShaftLine` of a parsed model file (sections ``rotor``, ``segment``, ``added_mass``,
    ``bearing``, ``unbalance``); files it names are relative to ``base``; ``run`` (rad/s, default the file's
    ``[runup]``) is the speed range a geometry bearing's table is computed over; ``allow_large`` lifts the
    film-cell limit of its grid (:func:`~antiresonance.io.limits.require_film_cells`)."""
    layout = check_sections(data, SECTIONS)
    rotor = layout["rotor"]
    segment_rows = _rows(data, "segment")
    known = materials(data)
    shaft = _elastic(data.get("rotor") or {}, rotor, rotor, known, "rotor")
    segments, names, divisions = [], [rotor["start"]], []
    for k, row in enumerate(segment_rows):
        elastic = _elastic(data["segment"][k], row, shaft, known, f"segment[{k}]")
        segments.append(under(f"segment[{k}]", Segment, length=row["length"], outer_diameter=row["outer_diameter"],
                              inner_diameter=row["inner_diameter"], **elastic,
                              shear_coefficient=row["shear_coefficient"]))
        names.append(row["end"])
        divisions.append(row["divisions"])
    segments, names = under("segment", discretise, segments=segments, names=names, divisions=divisions)
    added = [under(f"added_mass[{k}]", AddedMass, **row) for k, row in enumerate(_rows(data, "added_mass"))]
    added += [_disk(data["disk"][k], row, shaft["density"], known, f"disk[{k}]")
              for k, row in enumerate(_rows(data, "disk"))]
    if run is None:
        runup = common.runup(data.get("runup"))
        run = (runup.speed_start, runup.speed_end)
    loads = _static_loads(segments, names, tuple(added), data, rotor["gravity"])
    bearings = tuple(under(f"bearing[{k}]", _station_bearing, station=station, bearing=bearing, own=own,
                           clearance=clearance)
                     for k, (station, bearing, own, clearance)
                     in enumerate(station_bearings(data, base, run, allow_large, loads)))
    unbalances = [under(f"unbalance[{k}]", Unbalance, station=row["station"], magnitude=row["magnitude"],
                        phase=math.radians(row["phase_deg"]))
                  for k, row in enumerate(_rows(data, "unbalance"))]
    return ShaftLine(segments=segments, station_names=names, added_masses=tuple(added),
                     bearings=bearings, unbalances=tuple(unbalances), gyroscopic=rotor["gyroscopic"],
                     gravity=rotor["gravity"], nominal_speed=rotor["nominal_speed"],
                     shear=rotor["shear_deformation"], output_names=rotor["outputs"] or (),
                     films=station_films(data, base), seals=station_seals(data, base))


def _static_loads(segments, names, added, data: dict, gravity: float):
    """A callable: station → (W_y, W_z) N, each bearing station's static reaction under gravity on rigid supports
    at every ``[[bearing]]`` station (:func:`~antiresonance.analysis.linear.static.static_reactions`), computed on
    its first call (only a geometry bearing without a ``load`` asks).  g is ``[rotor] gravity``, 9.80665 m/s²
    where it is 0."""
    from functools import cache

    stations = dict.fromkeys(item.get("station") for item in data.get("bearing") or [] if isinstance(item, dict))

    @cache
    def loads() -> dict:
        from ..analysis.linear.static import STANDARD_GRAVITY
        from ..analysis.methods import static_equilibrium

        rigid = [[0.0] * 9]  # the supports' own stiffness does not enter (rigid supports)
        line = ShaftLine(segments=segments, station_names=names, added_masses=added,
                         bearings=tuple(StationBearing.from_rows(s, rigid) for s in stations))
        return {row["station"]: row["load_N"] for row in static_equilibrium(line, gravity or STANDARD_GRAVITY).bearings}

    return loads


def build_shaft_line(data: dict, base: Path, allow_large: bool = False) -> ModelSpec:
    """The shaft-line model of a parsed file; a bearing with its own ``[bearing.excitation]`` makes the run's
    law a :class:`~antiresonance.bearings.periodic.BearingExcitations`."""
    model = shaft_line(data, base, allow_large=allow_large)
    default = common.excitation_section(data.get("excitation"))
    if not any(b.excitation is not None for b in model.bearings):
        return common.model_spec("shaft_line", model, data)
    try:
        law = BearingExcitations.of([b.excitation or default for b in model.bearings])
    except InputError as error:
        raise InputError(f"bearing{error.key}", error.value, error.allowed) from None
    return common.model_spec("shaft_line", model, data, law)
