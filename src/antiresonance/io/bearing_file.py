"""Bearing files (TOML): one journal bearing, its load, the speeds to tabulate and the pad motion to analyse.

.. code-block:: toml

    [model]
    type = "bearing"
    name = "Table 2, bearing #1"
    [bearing]
    geometry = "adjustable"     # plain | two_axial_groove | lobed | partial_arc | adjustable | arcs
    diameter = 0.180            # m
    length = 0.120              # m
    clearance = 180e-6          # radial (set) clearance c, m
    viscosity = 0.03            # Pa·s
    arcs = 2                    # lobed / adjustable: number of arcs
    arc_deg = 150.0             # arc of each pad (two_axial_groove, lobed, partial_arc, adjustable)
    first_centre_deg = 180.0    # centre of the first arc, θ from +y (up) towards +z
    preload = 0.0               # lobe preload m
    displacement = 0.0          # static radial pad displacement d, m (adjustable)
    # geometry = "arcs": one [[bearing.pad]] per arc with start_deg, arc_deg, preload, offset, displacement, movable
    [load]
    force = [-26000.0, 0.0]     # (W_y, W_z) on the journal, N (gravity: W_y < 0)
    [speeds]                    # either speed = …, or start/stop/count (rad/s or "… rpm")
    start = 31.94
    stop = 1597.0
    count = 50
    [grid]
    n_theta = 90                # cells per 360°
    n_axial = 10                # cells over the half length
    [pad_motion]                # d(t) = d0 sin(Ω_ex t) of the movable pads
    amplitudes = [0.05, 0.10, 0.15]   # d0 / c
    omega_ex = [500.0, 1000.0, 2000.0] # rad/s
    sommerfeld = 1.0            # operating point (else speed)
    phases = 32                 # pad phases per period

Every error names its key (``bearing.clearance``, ``bearing.pad[1].arc_deg`` …).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable

import numpy as np

from ..bearings import geometry
from ..bearings.frames import load_vector
from ..bearings.grid import MIN_AXIAL, MIN_THETA, MIN_TOL, Grid
from ..errors import InputError
from ..units import speed as to_speed
from .schema import ImplausibleValue, Key, check_section, check_sections, interval, section, tables, under
from .toml_input import apply_overrides, read_toml


@dataclass(frozen=True)
class GeometryKind:
    """How the keys of a ``[bearing]`` section become the arguments of a geometry builder.

    ``arguments`` maps a file key to the builder's argument (keys left at ``None`` take the builder's default);
    ``required`` are file keys without a default; ``pads`` builders take the ``[[bearing.pad]]`` tables."""

    builder: Callable
    arguments: dict[str, str] = field(default_factory=dict)
    required: tuple[str, ...] = ()
    pads: bool = False


def _arcs_geometry(pads, **base) -> geometry.JournalBearing:
    return geometry.JournalBearing(pads=pads, kind="arcs", **base)


GEOMETRIES: dict[str, GeometryKind] = {
    "plain": GeometryKind(geometry.plain),
    "two_axial_groove": GeometryKind(geometry.two_axial_groove, {"arc_deg": "arc_deg"}),
    "lobed": GeometryKind(geometry.lobed, {"arcs": "lobes", "preload": "preload", "arc_deg": "arc_deg",
                                           "first_centre_deg": "first_centre_deg"}),
    "partial_arc": GeometryKind(geometry.partial_arc, {"arc_deg": "arc_deg", "first_centre_deg": "centre_deg"},
                                ("arc_deg",)),
    "adjustable": GeometryKind(geometry.adjustable, {"arcs": "arcs", "arc_deg": "arc_deg",
                                                     "first_centre_deg": "first_centre_deg", "preload": "preload",
                                                     "displacement": "displacement"}, ("arc_deg",)),
    "arcs": GeometryKind(_arcs_geometry, pads=True),
}


CLEARANCE_RATIO = (1e-4, 1e-2)  # plausible radial clearance / journal radius
ARC = "(0, 360)"
COUNT = "[2, 10000]"
PAD = {
    "start_deg": Key("number", "leading edge, degrees from +y towards +z", required=True),
    "arc_deg": Key("number", "arc, degrees", bounds=ARC, required=True),
    "preload": Key("number", "preload m", 0.0, bounds="[0, 1)"),
    "offset": Key("number", "offset α of the bore centre line, fraction of the arc", 0.5, bounds="[0, 1]"),
    "displacement": Key("number", "radial displacement d", 0.0, unit="m"),
    "movable": Key("boolean", "moved by the pad-motion analysis", False),
}
BEARING = {
    "geometry": Key("string", "the kind of bearing", "plain", choices=tuple(GEOMETRIES)),
    "diameter": Key("number", "journal diameter D", unit="m", plausible=(1e-3, 5.0), bounds="> 0", required=True),
    "length": Key("number", "axial length L", unit="m", plausible=(1e-3, 5.0), bounds="> 0", required=True),
    "clearance": Key("number", "radial (set) clearance c (< 5 % of D; plausible c/R: "
                               f"{CLEARANCE_RATIO[0]:g} to {CLEARANCE_RATIO[1]:g})", unit="m", bounds="> 0",
                     required=True),
    "viscosity": Key("number", "dynamic viscosity μ", unit="Pa*s", plausible=(1e-4, 2.0), bounds="> 0",
                     required=True),
    "arcs": Key("integer", "number of arcs (lobed, adjustable)", 2, bounds="[1, 8]"),
    "arc_deg": Key("number", "arc of each pad, degrees (required by "
                             f"{' and '.join(name for name, kind in GEOMETRIES.items() if 'arc_deg' in kind.required)})",
                   None, bounds=ARC),
    "first_centre_deg": Key("number", "centre of the first arc, degrees from +y (up) towards +z", None),
    "preload": Key("number", "lobe preload m", 0.0, bounds="[0, 1)"),
    "displacement": Key("number", "static radial pad displacement d (adjustable)", 0.0, unit="m"),
    "pad": tables("one arc of geometry = 'arcs'", PAD),
}
LOAD = {"force": Key("list", "load vector (W_y, W_z) on the journal (gravity: W_y < 0)", unit="N", size=2,
                     required=True)}
SPEEDS = {"speed": Key("speed", "one speed (instead of start/stop/count)", bounds="> 0"),
          "start": Key("speed", "first speed", bounds="> 0"), "stop": Key("speed", "last speed (> start)"),
          "count": Key("integer", "number of speeds", 50, bounds=COUNT)}
GRID = {"n_theta": Key("integer", "cells per 360°", 90, bounds=f"≥ {MIN_THETA}"),
        "n_axial": Key("integer", "cells over L/2", 10, bounds=f"≥ {MIN_AXIAL}"),
        "tol": Key("number", "projected-SOR tolerance", 1e-10, bounds=f"[{MIN_TOL:g}, 1e-3)")}
PAD_MOTION = {"amplitudes": Key("list", "d0 / c of the pad motion", [0.05, 0.10, 0.15], bounds="[0, 1)"),
              "omega_ex": Key("list", "pad-motion frequencies Ω_ex", None, unit="rad/s", bounds="≥ 0"),
              "sommerfeld": Key("number", "operating Sommerfeld number (instead of speed)", None, bounds="> 0"),
              "speed": Key("speed", "operating speed", None),
              "phases": Key("integer", "pad phases per period", 32, bounds="[8, 1024]")}
SECTIONS = {"model": section("what the file is", {"type": Key("string", "file type", required=True),
                                                  "name": Key("string", "free-text name", "")}),
            "bearing": section("one journal bearing", BEARING),
            "load": section("the static load", LOAD),
            "speeds": section("the speeds to tabulate (either speed, or start/stop/count)", SPEEDS),
            "grid": section("the Reynolds grid", GRID),
            "pad_motion": section("d(t) = d0 sin(Ω_ex t) of the movable pads", PAD_MOTION)}


@dataclass(frozen=True, eq=False)
class BearingSpec:
    """A validated bearing file."""

    bearing: geometry.JournalBearing
    load: np.ndarray
    speeds: np.ndarray | None
    grid: Grid
    pad_motion: dict
    source: dict


def _required(section: dict, key: str, path: str, table: dict):
    if section[key] is None:
        raise InputError(f"{path}.{key}", None, "required: " + table[key].help)
    return section[key]


def _pads(pads, section: str = "bearing") -> tuple:
    if not isinstance(pads, list) or not pads:
        raise InputError(f"{section}.pad", pads, f"geometry = 'arcs' needs one or more [[{section}.pad]] tables")
    out = []
    for k, data in enumerate(pads):
        path = f"{section}.pad[{k}]"
        pad = check_section(data, PAD, path)
        out.append(under(path, geometry.Pad, start=math.radians(pad["start_deg"]), extent=math.radians(pad["arc_deg"]),
                         preload=pad["preload"], offset=pad["offset"], displacement=pad["displacement"],
                         movable=pad["movable"]))
    return tuple(out)


def build_bearing(values: dict, name: str, path: str = "bearing") -> geometry.JournalBearing:
    """The :class:`JournalBearing` of a checked ``[bearing]`` section with its ``[[bearing.pad]]`` tables (errors
    under ``path``); the builder comes from :data:`GEOMETRIES`."""
    kind = GEOMETRIES.get(values["geometry"])
    if kind is None:
        raise InputError(f"{path}.geometry", values["geometry"], f"must be one of {', '.join(GEOMETRIES)}")
    base = {key: values[key] for key in ("diameter", "length", "clearance", "viscosity")}
    ratio = base["clearance"] / (0.5 * base["diameter"]) if base["diameter"] > 0 else math.nan
    if math.isfinite(ratio) and ratio > 0 and not CLEARANCE_RATIO[0] <= ratio <= CLEARANCE_RATIO[1]:
        warnings.warn(f"{path}.clearance = {base['clearance']!r}: clearance/radius = {ratio:.3g} is outside the "
                      f"plausible range {CLEARANCE_RATIO[0]:g} to {CLEARANCE_RATIO[1]:g} (SI units: m)",
                      ImplausibleValue, stacklevel=2)
    for key in kind.required:
        _required(values, key, path, BEARING)
    arc = values["arc_deg"]
    if "arcs" in kind.arguments:
        if arc is not None and values["arcs"] * arc >= 360:
            raise InputError(f"{path}.arc_deg", arc, f"{values['arcs']} arcs of {arc}° overlap (total ≥ 360°)")
    pads = values["pad"]
    if kind.pads:
        return under(path, kind.builder, pads=_pads(pads, path), name=name, **base)
    if pads is not None:
        raise InputError(f"{path}.pad", pads, f"[[{path}.pad]] tables need geometry = 'arcs'")
    extra = {argument: values[key] for key, argument in kind.arguments.items() if values[key] is not None}
    return under(path, kind.builder, name=name, **base, **extra)


def _speeds(values: dict) -> np.ndarray | None:
    if values["speed"] is not None:
        if any(values[k] is not None for k in ("start", "stop")):
            raise InputError("speeds.speed", values["speed"], "give either speed or start/stop/count")
        return np.array([values["speed"]])
    if values["start"] is None and values["stop"] is None:
        return None
    return parse_speed_range(values["start"], values["stop"], values["count"], "speeds")


def parse_speed_range(start, stop, count, key: str) -> np.ndarray:
    """``count`` speeds from ``start`` to ``stop`` (rad/s), validated."""
    if start is None or stop is None or not 0 < start < stop or not all(map(math.isfinite, (start, stop))):
        raise InputError(f"{key}.start", start, f"need 0 < start < stop (stop = {stop}) rad/s")
    if not isinstance(count, int) or count not in interval(COUNT):
        raise InputError(f"{key}.count", count, f"must be an integer in {COUNT}")
    return np.linspace(start, stop, count)


def parse_bearing(data: dict) -> BearingSpec:
    """Validate a parsed bearing file."""
    values = check_sections(data, SECTIONS)
    if values["model"]["type"] != "bearing":
        raise InputError("model.type", values["model"]["type"], "a bearing file has [model] type = 'bearing'")
    bearing = build_bearing(values["bearing"], values["model"]["name"])
    load = load_vector(values["load"]["force"], "load.force")
    grid = under("grid", Grid, **values["grid"])
    return BearingSpec(bearing, load, _speeds(values["speeds"]), grid, values["pad_motion"], data)


def load_bearing_file(path, overrides=()) -> BearingSpec:
    """Read, override (``KEY=VALUE``), validate and build a bearing file."""
    return parse_bearing(apply_overrides(read_toml(path), list(overrides)))


def parse_speed_option(text: str) -> np.ndarray:
    """``--speeds START:STOP:N`` (each speed rad/s or with a unit) → speeds."""
    parts = text.split(":")
    if len(parts) != 3:
        raise InputError("--speeds", text, "expected START:STOP:N, e.g. 30:1600:50")
    try:
        count = int(parts[2])
    except ValueError:
        raise InputError("--speeds", text, "N must be an integer") from None
    return parse_speed_range(to_speed(parts[0], "--speeds"), to_speed(parts[1], "--speeds"), count, "--speeds")


@dataclass(frozen=True)
class BearingFileReader:
    """Reads the (geometry, grid) of bearing file ``path`` with ``overrides`` when called (once per process), its
    errors placed under ``key``: a model's :class:`~antiresonance.bearings.film_source.FilmSource` reader that
    pickles to a Dask worker."""

    path: str
    overrides: tuple[str, ...] = ()
    key: str = "film"

    def __call__(self):
        return _read_film(self.path, self.overrides, self.key)


@lru_cache(maxsize=32)
def _read_film(path: str, overrides: tuple[str, ...], key: str):
    try:
        spec = load_bearing_file(path, list(overrides))
    except InputError as error:
        raise InputError(key, path, f"{error.key} = {error.value!r}: {error.allowed}") from None
    return spec.bearing, spec.grid


def film_source(path, key: str, overrides=(), pad_amplitude: float = 0.0, pad_phases_deg=()):
    """The :class:`~antiresonance.bearings.film_source.FilmSource` of bearing file ``path`` (with ``overrides``,
    KEY=VALUE), read on first use (:class:`BearingFileReader`)."""
    from ..bearings.film_source import FilmSource

    overrides = tuple(overrides)
    return FilmSource(BearingFileReader(str(path), overrides, key), str(path), overrides, float(pad_amplitude),
                      tuple(pad_phases_deg))
