"""The ``[[bearing]]`` tables of a shaft-line file: a bearing as a user thinks of it, attached at a station.

Each ``[[bearing]]`` is exactly one of

.. code-block:: toml

    [[bearing]]                         # constant linear coefficients, any speed
    station = "bearing1"
    stiffness = [[1e9, 2e8], [-3e8, 8e8]]       # N/m, [[yy, yz], [zy, zz]]
    damping = [[1e6, 1e5], [1e5, 8e5]]          # N·s/m

    [[bearing]]                         # a table file, as `antiresonance bearing --out` writes it
    station = "bearing1"
    table = "bearing1.nc"               # or .csv; relative to the model file
    extrapolate = "hold"                # outside the table's speeds: "error" (default), "hold" the end values,
                                        # or "linear" (on with the end slopes)
    interpolation = "pchip"             # between its speeds: "linear" (default) or "pchip" (shape-preserving cubic)

    [[bearing]]                         # inline rows [Ω rad/s, kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]
    station = "bearing1"
    coefficients = [[8.0, 1e9, …], [1597.0, …]]  # one row: constant at every speed
    extrapolate = "hold"

    [[bearing]]                         # a Reynolds geometry, solved when the model is loaded (cached)
    station = "bearing1"
    geometry = "bearing_table2_1.toml"  # a bearing file (its [bearing], [load], [grid]), or an inline table
    load = [-26000.0, 0.0]              # (W_y, W_z) on the journal, N (default: the bearing file's [load])
    speeds = {start = 8.0, count = 50}  # default: 50 speeds from the run's start (or speed_end/200) to its end
    grid = {n_theta = 72, n_axial = 8}  # default: the bearing file's [grid]

An inline geometry is a table with the keys of a bearing file's ``[bearing]`` section
(``[bearing.geometry]``, ``geometry = "adjustable"``, ``diameter``, …, and ``[[bearing.geometry.pad]]``); it needs
``load``.  A geometry's table holds its lowest computed speed's coefficients below it (the film carries no load
at rest) unless ``extrapolate = "error"``.  A table's speed range must cover the speeds an analysis uses (the
run-up's range for ``runup``, the swept speeds for ``stability``, the nominal speed for ``modes``): else an error
names the bearing and both ranges, when that analysis asks (not when the file is loaded).

``[bearing.excitation]`` is this bearing's own pad motion: the keys of ``[excitation]``, those not given taken
from the model's ``[excitation]`` (so ``eps = 0.0`` holds one bearing still).  Every moving bearing moves at the
same Ω_ex.

A ``[[seal]]`` (labyrinth, hole-pattern, damper seal; ROSS's ``SealElement``) is a speed table of K and C at a
station, beside a bearing there or not, with an optional constant added mass; it is not modulated, not a
support, and has no film:

.. code-block:: toml

    [[seal]]
    station = "eye1"
    name = "impeller eye seal"
    coefficients = [[418.9, 2.1e5, 4.4e5, -4.4e5, 2.1e5, 845.0, 42.0, -42.0, 845.0], …]  # as a bearing's
    interpolation = "pchip"             # as a bearing's (default linear)
    extrapolate = "linear"              # as a bearing's (default error)
    mass = [[0.5, 0.0], [0.0, 0.5]]     # kg, [[m_yy, m_yz], [m_zy, m_zz]] (default 0)

(or ``stiffness`` and ``damping``, constant, or ``table``, a table file, as a bearing's).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from ..bearings.frames import load_vector
from ..bearings.grid import Grid
from ..bearings.linear import LinearBearing
from ..bearings.speed_table import EXTRAPOLATION, INTERPOLATION, SpeedTable
from ..errors import InputError
from . import bearing_file
from .bearing_cache import cached_table
from .bearing_table import read_bearing_table
from .common_sections import EXCITATION
from .limits import require_film_cells
from .schema import Key, check_section, under

SOURCES = ("coefficients", "stiffness", "table", "geometry")
SPEEDS = {"start": Key("speed", "first speed (default: the run's start, or stop/200 on a run from rest)",
                       bounds="> 0"),
          "stop": Key("speed", "last speed (default: the run's end)", bounds="> 0"),
          "count": Key("integer", "number of speeds", 50, bounds=bearing_file.COUNT)}
BEARING = {
    "station": Key("string", "station name", required=True),
    "name": Key("string", "bearing name (default: the table's, else the station's)", ""),
    "coefficients": Key("rows", "rows [Ω rad/s, kyy, kyz, kzy, kzz (N/m), cyy, cyz, czy, czz (N·s/m)]", size=9,
                        bounds="≥ 0"),
    "stiffness": Key("matrix", "constant K, [[yy, yz], [zy, zz]] (with damping)", unit="N/m"),
    "damping": Key("matrix", "constant C, [[yy, yz], [zy, zz]] (with stiffness)", unit="N*s/m"),
    "table": Key("string", "bearing table file (.nc or .csv, as `antiresonance bearing --out` writes it), "
                           "relative to the model file"),
    "geometry": Key("geometry", "a Reynolds geometry solved when the model is loaded (cached): a bearing file "
                                "(.toml) or an inline table of its [bearing] keys", keys=bearing_file.BEARING),
    "load": Key("list", "static load (W_y, W_z) on the journal (geometry; default the bearing file's [load], else "
                        "the station's static reaction under [rotor] gravity, 9.80665 m/s² where it is 0: "
                        "'antiresonance static')",
                unit="N", size=2),
    "speeds": Key("section", "speeds of a geometry's table", keys=SPEEDS),
    "grid": Key("section", "Reynolds grid of a geometry (default the bearing file's [grid])", keys=bearing_file.GRID),
    "clearance": Key("number", "radial (set) clearance: a run-up stops when the orbit here passes it (default: "
                               "a geometry's own clearance, else none)", unit="m", plausible=(1e-6, 1e-2),
                     bounds="> 0"),
    "extrapolate": Key("string", "outside a table's speeds: an error, hold the end values, or linear (on with the "
                                 "end slopes) (default error; hold for a geometry)", choices=EXTRAPOLATION),
    "interpolation": Key("string", "between a table's speeds: linear, or pchip (shape-preserving piecewise-cubic "
                                   "Hermite, as ROSS 3.x) (default linear)", choices=INTERPOLATION),
    "excitation": Key("section", "this bearing's own pad motion; every moving bearing moves at the same Ω_ex",
                      keys=EXCITATION, defaults_from="excitation"),
    "film": Key("string", "bearing file (geometry, grid) of the Reynolds film for runup --film nonlinear, e.g. the "
                          "one a table came from (default: a geometry bearing's own file)"),
    "film_set": Key("names", "KEY=VALUE overrides of the film's bearing file, as --set (e.g. 'bearing.preload=0.75')"),
    "pad_amplitude": Key("number", "d0 of the film's movable pads in a nonlinear run-up, d0 sin(Ω_ex t + phase)",
                         0.0, unit="m", plausible=(0.0, 1e-2), bounds="≥ 0"),
    "pad_phases_deg": Key("list", "one phase per pad of the film, degrees (default: all 0)", []),
}
SEAL = {key: BEARING[key] for key in ("station", "coefficients", "stiffness", "damping", "table", "extrapolate",
                                      "interpolation")}
SEAL["name"] = Key("string", "seal name (default 'seal at <station>')", "")
SEAL_SOURCES = ("coefficients", "stiffness", "table")
SEAL["mass"] = Key("matrix", "constant added (fluid) mass [[m_yy, m_yz], [m_zy, m_zz]] (m_yy, m_zz ≥ 0)", unit="kg")
GEOMETRY_ONLY = ("load", "speeds", "grid")
LOW_SPEED_FRACTION = 1 / 200  # default first speed of a geometry's table on a run from rest, × its last speed


def _geometry(item: dict, values: dict, path: str, base: Path, run: tuple[float, float],
              allow_large: bool = False, static_loads=None) -> SpeedTable:
    """The Reynolds table of a ``geometry`` bearing over the run's speeds, from the cache when it is there; a grid
    above the film-cell limit is refused first (:func:`~antiresonance.io.limits.require_film_cells`).  Without a
    ``load`` (the key's, else the bearing file's) the load is its station's static reaction under gravity,
    ``static_loads()`` → station → (W_y, W_z) N."""
    given = item["geometry"]
    key = f"{path}.geometry"
    if isinstance(given, str):
        try:
            spec = bearing_file.load_bearing_file(base / given)
        except InputError as error:
            raise InputError(key, given, f"{error.key} = {error.value!r}: {error.allowed}") from None
        geometry, load, grid = spec.bearing, spec.load, spec.grid
        grid_key = None  # the bearing file's own [grid]: its error is placed under the geometry key
    else:
        geometry = bearing_file.build_bearing(check_section(given, bearing_file.BEARING, key), values["name"], key)
        load, grid = None, Grid()
        grid_key = f"{path}.grid"
    if values["load"] is not None:
        load = values["load"]
    if load is None and static_loads is not None:
        load = static_loads().get(values["station"])
    if load is None:
        raise InputError(f"{path}.load", None, "required with an inline geometry: " + BEARING["load"].help)
    load = load_vector(load, f"{path}.load")
    if "grid" in item:
        grid = under(f"{path}.grid", Grid, **check_section(item["grid"], bearing_file.GRID, f"{path}.grid"))
        grid_key = f"{path}.grid"
    try:
        require_film_cells(grid, grid_key or "grid", allow_large)
    except InputError as error:
        if grid_key:
            raise
        raise InputError(key, given, f"{error.key} = {error.value!r}: {error.allowed}") from None
    speeds = check_section(item.get("speeds"), SPEEDS, f"{path}.speeds")
    stop = run[1] if speeds["stop"] is None else speeds["stop"]
    start = speeds["start"]
    if start is None:
        start = run[0] if run[0] > 0 else LOW_SPEED_FRACTION * stop
    grid_speeds = bearing_file.parse_speed_range(start, stop, speeds["count"], f"{path}.speeds")
    extrapolate = values["extrapolate"] or "hold"
    table, _ = cached_table(geometry, load, grid, grid_speeds, extrapolate)
    return table, geometry.clearance


def _source(item: dict, values: dict, path: str, base: Path, run: tuple[float, float],
            allow_large: bool = False, static_loads=None) -> tuple[str, object, float | None]:
    """(the key that gives it, the bearing, its clearance) of one ``[[bearing]]``: exactly one of
    :data:`SOURCES`; the clearance is the ``clearance`` key's, else a geometry's own, else None."""
    given = [key for key in SOURCES if key in item]
    if "damping" in item and "stiffness" not in given:
        given.append("stiffness")
    if len(given) != 1:
        extra = given[1] if len(given) > 1 else "stiffness"
        raise InputError(f"{path}.{extra}", item.get(extra),
                         "give exactly one of: stiffness and damping (constant), table (file), coefficients "
                         "(inline rows), geometry (Reynolds)" + (f"; this [[bearing]] also has {given[0]}"
                                                                  if len(given) > 1 else ""))
    source = given[0]
    for key in GEOMETRY_ONLY:
        if key in item and source != "geometry":
            raise InputError(f"{path}.{key}", item[key], "only for a geometry bearing")
    name = values["name"] or values["station"]
    if source == "stiffness":
        if values["stiffness"] is None or values["damping"] is None:
            missing = "damping" if values["damping"] is None else "stiffness"
            raise InputError(f"{path}.{missing}", None, "required: " + BEARING[missing].help)
        for key in ("extrapolate", "interpolation"):
            if values[key] is not None:
                raise InputError(f"{path}.{key}", values[key], "a constant bearing is the same at every speed")
        return source, LinearBearing(np.array(values["stiffness"]), np.array(values["damping"]), name), \
            values["clearance"]
    if source == "coefficients":
        return source, under(path, SpeedTable.from_rows, rows=values["coefficients"], name=name,
                             extrapolate=values["extrapolate"] or "error",
                             interpolation=values["interpolation"] or "linear"), values["clearance"]
    clearance = values["clearance"]
    if source == "table":
        table = read_bearing_table(base / values["table"], values["extrapolate"] or "error", f"{path}.table")
    else:
        table, own = _geometry(item, values, path, base, run, allow_large, static_loads)
        clearance = own if clearance is None else clearance
    if values["interpolation"] is not None:
        table = replace(table, interpolation=values["interpolation"])
    return source, table if table.name and not values["name"] else replace(table, name=name), clearance


def station_bearings(data: dict, base: Path, run: tuple[float, float], allow_large: bool = False,
                     static_loads=None) -> list[tuple]:
    """(station, bearing, own excitation section or None, clearance or None) of each ``[[bearing]]`` of ``data``
    (files relative to ``base``; a geometry's table computed over the run's speeds ``run`` = (start, end)).  Its
    speed range is checked where speeds are used (a table refuses a speed outside it, a run-up its range:
    :meth:`~antiresonance.models.shaft_line.ShaftLine.require_speeds`), not here.  An own
    excitation section is the bearing's ``[bearing.excitation]`` over the model's ``[excitation]``.  One
    ``[[bearing]]`` per station: a second at a station is refused naming its ``station`` key (stacked bearings
    would add up silently; a file says what one bearing at a station is).  ``allow_large`` lifts the film-cell
    limit of a geometry's grid; ``static_loads`` (a callable: station → (W_y, W_z) N) gives a geometry without
    a ``load`` its static reaction."""
    items = data.get("bearing") or []
    default = data.get("excitation") if isinstance(data.get("excitation"), dict) else {}
    out, first = [], {}
    for k, item in enumerate(items):
        path = f"bearing[{k}]"
        values = check_section(item, BEARING, path)
        station = values["station"]
        if station in first:
            raise InputError(f"{path}.station", station, f"bearing[{first[station]}] is at this station already: "
                                                         "one [[bearing]] per station (give its combined "
                                                         "coefficients in one)")
        first[station] = k
        source, bearing, clearance = _source(item, values, path, base, run, allow_large, static_loads)
        out.append((values["station"], bearing, {**default, **item["excitation"]} if "excitation" in item else None,
                    clearance))
    return out


def station_films(data: dict, base: Path) -> tuple:
    """Per ``[[bearing]]`` of ``data``: its :class:`~antiresonance.bearings.film_source.FilmSource` from its ``film``
    key (with ``film_set``), else from a ``geometry`` bearing file, else None; the files are read when a
    nonlinear-film run asks."""
    out = []
    for k, item in enumerate(data.get("bearing") or []):
        values = check_section(item, BEARING, f"bearing[{k}]")
        given = values["film"] or (item["geometry"] if isinstance(item.get("geometry"), str) else None)
        if given is None:
            if values["pad_amplitude"]:
                raise InputError(f"bearing[{k}].pad_amplitude", values["pad_amplitude"], "needs film (a bearing file)")
            out.append(None)
            continue
        out.append(under(f"bearing[{k}]", bearing_file.film_source, path=base / given, key=f"bearing[{k}].film",
                         overrides=tuple(values["film_set"] or ()), pad_amplitude=values["pad_amplitude"],
                         pad_phases_deg=tuple(float(p) for p in values["pad_phases_deg"])))
    return tuple(out)


def station_seals(data: dict, base: Path) -> tuple:
    """The :class:`~antiresonance.models.shaft_line.StationSeal` of each ``[[seal]]`` of ``data`` (files relative
    to ``base``): exactly one of ``coefficients``, ``stiffness`` + ``damping`` or ``table``, as a bearing's; one
    per station (a second is refused naming its ``station`` key)."""
    from ..models.shaft_line import StationSeal

    out, first = [], {}
    for k, item in enumerate(data.get("seal") or []):
        path = f"seal[{k}]"
        values = check_section(item, SEAL, path)
        station = values["station"]
        if station in first:
            raise InputError(f"{path}.station", station, f"seal[{first[station]}] is at this station already: one "
                                                         "[[seal]] per station (give their summed coefficients in one)")
        first[station] = k
        sources = [key for key in SEAL_SOURCES if key in item or (key == "stiffness" and "damping" in item)]
        if len(sources) != 1:
            key = sources[1] if len(sources) > 1 else "coefficients"
            raise InputError(f"{path}.{key}", item.get(key), "give exactly one of: coefficients (inline rows), "
                                                             "stiffness and damping (constant), table (file)")
        given = {key: item[key] for key in item if key != "mass"}
        bearing_values = {**check_section(given, BEARING, path), "name": values["name"] or f"seal at {station}"}
        _, coefficients, _ = _source(given, bearing_values, path, base, (0.0, 0.0))
        out.append(under(path, StationSeal, station=station, coefficients=coefficients, mass=values["mass"]))
    return tuple(out)
