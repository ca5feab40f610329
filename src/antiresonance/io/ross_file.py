r"""ROSS interoperability: a rotor file written by ROSS's ``Rotor.save`` as a ``shaft_line`` model, and back.

ROSS (``ross-rotordynamics``, 2.3 and 3.x) saves a rotor as TOML with one table per element, named
``"<Type>_<tag>"``: ``ShaftElement`` (``L``, ``idl``, ``odl``, ``idr``, ``odr``, node ``n``, ``material`` with
``rho``, ``E``, ``G_s``, and the flags ``shear_effects``, ``rotary_inertia``, ``gyroscopic``),
``DiskElement`` (``n``, ``m``, ``Id``, ``Ip``), ``BearingElement`` and ``SealElement`` (``n``, coefficients
``kxx`` … ``cyy``, ``mxx`` … ``myy``, as lists over ``speed`` (ROSS 3.x) or ``frequency``), and, from ROSS 3.x,
the rotor's ``[parameters]`` (``alpha``, ``beta``, ``default_damping_ratio``).  :func:`convert` turns that into the
data of a ``shaft_line`` model file (the lateral dofs): node k becomes station ``node<k>``; the element(s) at
node k join stations k and k+1 and are split into ``divisions`` uniform segments (a tapered element's segments take
the root-mean-square diameters of their own stretch of the taper, which keeps its mass exactly); disks become
added masses; ν = E / (2 G_s) − 1.

**Sleeves.**  ROSS puts a sleeve (a shrunk-on impeller hub, a balance drum) on the shaft as a second shaft element
with the same node ``n``; ROSS adds the two elements' matrices.  Here a node's parallel elements (same length)
become one tube with their summed properties per unit length: mass ρA = Σ ρᵢAᵢ, diametral inertia ρI = Σ ρᵢIᵢ
(hence polar ρJ = 2ρI), bending stiffness EI = Σ EᵢIᵢ and shear stiffness κGA = Σ κᵢGᵢAᵢ (κᵢ Cowper's).  The
tube keeps the group's largest outer diameter D and takes the bore d with (D² + d²)/16 = ρI/ρA (d = 0 and
D = 4 √(ρI/ρA) when that has no bore), then ρ = ρA/A, E = EI/I, the stiffest element's ν, and κ = κGA/(GA)
(κ = 1 and ν from G = κGA/A when that exceeds 1).

**Seals** (``SealElement``: labyrinth, hole-pattern) are speed-dependent linear elements like bearings: each is
written as a ``[[seal]]`` named by its tag at its station (beside a bearing there or not), with its added mass
``mxx`` … ``myy`` as the seal's constant ``mass`` (mapped as K below) where it does not change with speed, and
listed in the converted file's header.  Two bearings (or two seals) at one node are written as one table, their
tables summed on the union of their speeds (*Tables*).

Frames: ROSS has x horizontal, y vertical, z along the shaft; here y is vertical, z horizontal and x along
the shaft, with ROSS's x = −z (a proper rotation, so the sense of rotation and the gyroscopic moments agree).
A bearing's coefficients therefore map as

.. math::

    K_{yy} = k_{yy},\quad K_{zz} = k_{xx},\quad K_{yz} = -k_{yx},\quad K_{zy} = -k_{xy}

(likewise C), the mapping of ``tests/validation/test_bearing_ross.py``.

**Tables.**  ROSS 3.x interpolates a table of three or more speeds with PCHIP (``interpolation = "pchip"``,
SciPy's ``PchipInterpolator``) and extrapolates linearly from the end slopes; a converted table does the same
(``interpolation = "pchip"``, ``extrapolate = "linear"``: :class:`~antiresonance.bearings.speed_table.SpeedTable`),
on ROSS's own rows.  Only two tables summed at one node cannot be: each is resampled (each interval between
ROSS's speeds cut in 2, 4, …, 64 until the linear interpolant is within :data:`PCHIP_TOLERANCE` of the PCHIP
curve at every cut's midpoint, relative to the table's largest stiffness or damping entry), a row with ROSS's
linear extrapolation added where the run's speed range [speed_start, speed_end] goes past it, and the sum is
linear, its end values held beyond the run's range.  What was done is stated in the converted file's header and
in ``convert --json`` (:attr:`Conversion.tables`).  A ROSS 3.x ``frequency`` axis (the whirl frequency) is read
synchronously, frequency = speed, as ROSS's ``run_modal`` and ``run_critical_speed`` evaluate it by default; a
2-D (speed, frequency) table is refused.  A ROSS 2.3 file does not record its interpolation: its tables are
read as linear (:data:`ROSS23_INTERPOLATION`).

**Nothing dropped.**  Every field is converted, cosmetic (``tag``, ``color``, ``scale_factor``, a material's
``name`` and ``color``), at a value that changes nothing (``axial_force = 0``, ``kzz = 0``, …), or listed in
:attr:`Conversion.lost`; :func:`shaft_line_data` refuses a loss with an :class:`InputError` naming the first
field and counting the rest (``convert --allow-loss`` converts without them and lists them).  Refused whatever
the option (an error names the key and value): rotor-level or element proportional or modal damping (``alpha``,
``beta``, ``default_damping_ratio``, ``modal_damping_ratio`` ≠ 0), element types other than these four,
bearings linked to a support (``n_link``), parallel shaft elements of different lengths, ``rotary_inertia =
false`` (the lumped model always has it), mixed shear or gyroscopic flags, and shear coefficients other than
Cowper's.

:func:`to_ross` builds the ROSS rotor of a :class:`~antiresonance.models.shaft_line.ShaftLine` (consistent-
mass elements, one per segment) for a cross-check; it needs ROSS installed.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..models.shaft_line import ShaftLine
from .toml_input import read_input

ELEMENT_TYPES = ("ShaftElement", "DiskElement", "BearingElement", "SealElement")
LINEAR_ELEMENTS = ("BearingElement", "SealElement")
BEARING_KEYS = ("kyy", "kyz", "kzy", "kzz", "cyy", "cyz", "czy", "czz")  # our row order after the speed
ROSS_COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
HOLD = "hold"  # a converted speed table holds its end values outside its speeds (the run-up starts from rest)
PCHIP_TOLERANCE = 1e-4  # resampled PCHIP tables: linear interpolant within this fraction of the largest entry
PCHIP_MAX_CUTS = 64  # at most this many sub-intervals per interval of ROSS's table
ROSS23_INTERPOLATION = "linear"  # ROSS 2.3 files carry no interpolation key
# segments per ROSS element: the fewest (a power of two) at which the compressor's 10 lowest modes move by less than
# 0.05 % when doubled (tests/validation/test_ross_convert.py: 0.017 % at 4 → 8, 0.070 % at 2 → 4; order 2)
DEFAULT_DIVISIONS = 4
DAMPING_KEYS = ("alpha", "beta", "default_damping_ratio", "modal_damping_ratio")
COSMETIC = {"tag", "color", "scale_factor"}  # no physics: not converted, not a loss
# keys converted (or checked) per element type; any other key is a loss unless at a value that changes nothing
CONVERTED = {
    "ShaftElement": {"L", "idl", "odl", "idr", "odr", "n", "material", "shear_effects", "rotary_inertia",
                     "gyroscopic", "shear_method_calc", "alpha", "beta"},
    "DiskElement": {"n", "m", "Id", "Ip"},
    "BearingElement": {"n", "n_link", "speed", "frequency", "interpolation", *ROSS_COEFFICIENTS},
}
CONVERTED["SealElement"] = CONVERTED["BearingElement"]
NEUTRAL = {  # keys whose value here changes nothing in the lateral model
    "ShaftElement": {"axial_force": 0.0, "torque": 0.0},
    "BearingElement": {"kzz": 0.0, "czz": 0.0, "mzz": 0.0, "mxx": 0.0, "mxy": 0.0, "myx": 0.0, "myy": 0.0,
                       "radial_clearance": None},
}
NEUTRAL["SealElement"] = NEUTRAL["BearingElement"]
MATERIAL_KEYS = {"rho", "E", "G_s"}
SEAL_MASS = ("mxx", "mxy", "myx", "myy")  # converted for a seal when constant over speed
AXIAL = {"kzz", "czz", "mzz"}


@dataclass(frozen=True)
class Conversion:
    """What :func:`convert` made of a ROSS file.

    model : the ``shaft_line`` model-file data (a dict, as ``tomli_w`` writes it)
    lost : ``"<element>.<key> = <value>: <why>"`` for each ROSS field not converted (empty: nothing lost)
    tables : what the converted speed tables do against ROSS's (``interpolation``, ``extrapolation``,
        ``axis``, ``resampled_max_deviation``, ``summed``), for the file's header and ``--json``
    seals : (name, station) of each ROSS ``SealElement``, converted as a ``[[seal]]``
    sleeves : number of nodes whose parallel shaft elements were combined into one tube
    """

    model: dict
    lost: list = field(default_factory=list)
    tables: dict = field(default_factory=dict)
    seals: list = field(default_factory=list)
    sleeves: int = 0


def read_ross_file(path: str | Path) -> dict:
    """The parsed TOML of a ROSS rotor file, or :class:`InputError` naming the file."""
    try:
        data = tomllib.loads(read_input(path, "ross_file").decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError) as error:
        raise InputError("ross_file", str(path), f"must be a readable TOML file written by ROSS ({error})") from None
    if "ross_version" not in data:
        raise InputError("ross_file", str(path), "has no ross_version: not a file written by ROSS's Rotor.save")
    return data


def _kind(name: str) -> str:
    return name.split("_", 1)[0]


def _elements(data: dict, *kinds: str) -> list[tuple[str, dict]]:
    return [(name, table) for name, table in data.items() if isinstance(table, dict) and _kind(name) in kinds]


def _number(table: dict, key: str, where: str) -> float:
    value = table.get(key)
    if isinstance(value, list) and len(value) == 1:
        value = value[0]
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise InputError(f"{where}.{key}", value, "must be a finite number")
    return float(value)


def _is_neutral(value, neutral) -> bool:
    if neutral is None:
        return value is None
    try:
        return bool(np.all(np.asarray(value, dtype=float) == neutral))
    except (TypeError, ValueError):
        return False


def _losses(data: dict) -> list[str]:
    """Every field of ``data`` that :func:`convert` does not carry over (module docstring)."""
    lost = []
    for key, value in data.items():
        if key == "ross_version" or key == "parameters":
            continue
        if not isinstance(value, dict):
            lost.append(f"{key} = {value!r}: a top-level ROSS field, not converted")
    parameters = data.get("parameters")
    if isinstance(parameters, dict):
        for key, value in parameters.items():
            if key not in DAMPING_KEYS and value is not None:
                lost.append(f"parameters.{key} = {value!r}: a rotor parameter, not converted")
    for name, table in _elements(data, *ELEMENT_TYPES):
        kind = _kind(name)
        for key, value in table.items():
            if key in COSMETIC or key in CONVERTED[kind]:
                continue
            neutral = NEUTRAL.get(kind, {})
            if key in neutral and _is_neutral(value, neutral[key]):
                continue
            if kind == "SealElement" and key in SEAL_MASS and _constant(value) is not None:
                continue  # converted: the seal's constant mass
            why = ("axial coefficient (the model has lateral dofs only)" if key in AXIAL else
                   "added mass of a bearing is not supported (a seal's is)" if key in SEAL_MASS and
                   kind == "BearingElement" else
                   "a seal's added mass must not change with speed (a constant one is converted)" if key in SEAL_MASS
                   else "not converted")
            lost.append(f"{name}.{key} = {_short(value)}: {why}")
        material = table.get("material") if kind == "ShaftElement" else None
        if isinstance(material, dict):
            lost += [f"{name}.material.{key} = {_short(value)}: not converted"
                     for key, value in material.items() if key not in MATERIAL_KEYS | {"name", "color"}]
    return lost


def _constant(value) -> float | None:
    """The one value of a number or a list of equal finite numbers, else None."""
    try:
        values = np.atleast_1d(np.asarray(value, dtype=float))
    except (TypeError, ValueError):
        return None
    if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)) or np.any(values != values[0]):
        return None
    return float(values[0])


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _one_flag(shafts: list[tuple[str, dict]], key: str) -> bool:
    values = {bool(table.get(key, True)) for _, table in shafts}
    if len(values) > 1:
        raise InputError(f"ShaftElement.{key}", sorted(values), "must be the same for every shaft element")
    return values.pop()


def _cowper(nu: float, inner: float, outer: float) -> float:
    """Cowper's shear coefficient of a hollow circle (as ``models.shaft_line``)."""
    m2 = (inner / outer) ** 2
    return 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)


def _part(name: str, table: dict) -> dict:
    """Checked material and end diameters of one ROSS shaft element."""
    if not table.get("rotary_inertia", True):
        raise InputError(f"{name}.rotary_inertia", False, "must be true (the lumped model has rotary inertia)")
    method = table.get("shear_method_calc", "cowper")
    if table.get("shear_effects", True) and method != "cowper":
        raise InputError(f"{name}.shear_method_calc", method, "only 'cowper' is supported")
    material = table.get("material")
    if not isinstance(material, dict):
        raise InputError(f"{name}.material", material, "must be a material table (rho, E, G_s)")
    where = f"{name}.material"
    young, shear_modulus = _number(material, "E", where), _number(material, "G_s", where)
    return {"name": name, "length": _number(table, "L", name), "E": young, "G": shear_modulus,
            "rho": _number(material, "rho", where), "nu": young / (2 * shear_modulus) - 1,
            "left": (_number(table, "odl", name), _number(table, "idl", name)),
            "right": (_number(table, "odr", name), _number(table, "idr", name))}


def _tube(parts: list[tuple[dict, float, float]], shear: bool) -> dict:
    """Segment keys of the one tube with the summed ρA, ρI, EI and κGA of parallel (part, outer, inner)
    sections (module docstring, *Sleeves*)."""
    area = lambda d_o, d_i: math.pi / 4 * (d_o**2 - d_i**2)  # noqa: E731
    second = lambda d_o, d_i: math.pi / 64 * (d_o**4 - d_i**4)  # noqa: E731
    mass = sum(p["rho"] * area(o, i) for p, o, i in parts)
    inertia = sum(p["rho"] * second(o, i) for p, o, i in parts)
    bending = sum(p["E"] * second(o, i) for p, o, i in parts)
    shearing = sum(_cowper(p["nu"], i, o) * p["G"] * area(o, i) for p, o, i in parts)
    outer = max(o for _, o, _ in parts)
    bore2 = 16 * inertia / mass - outer**2  # a solid shaft in a sleeve of its density: 0
    if bore2 < -1e-9 * outer**2:
        outer, bore2 = 4 * math.sqrt(inertia / mass), 0.0
    inner = math.sqrt(bore2) if bore2 > 1e-8 * outer**2 else 0.0  # a bore under 1e-4 D: rounding, solid
    a, i = area(outer, inner), second(outer, inner)
    young = bending / i
    nu = max(parts, key=lambda item: item[0]["E"] * second(item[1], item[2]))[0]["nu"]
    kappa = shearing / (young / (2 * (1 + nu)) * a)
    if kappa > 1.0:
        kappa, nu = 1.0, young * a / (2 * shearing) - 1
        if shear and not -1 < nu < 0.5:
            raise InputError(f"{parts[0][0]['name']}.material", None, "the parallel shaft elements have no "
                             "equivalent tube (shear stiffness too high for their bending stiffness)")
    out = {"outer_diameter": outer, "inner_diameter": inner, "youngs_modulus": young, "density": mass / a,
           "poisson_ratio": nu}
    return {**out, "shear_coefficient": kappa} if shear else out


def _segments(shafts: list[tuple[str, dict]], divisions: int, shear: bool) -> tuple[list[dict], int]:
    """``[[segment]]`` tables of the ROSS shaft elements in node order, and the number of nodes whose parallel
    elements (sleeves) were combined."""
    groups: dict[int, list[tuple[str, dict]]] = {}
    for name, table in shafts:
        groups.setdefault(table.get("n"), []).append((name, table))
    nodes = sorted(groups, key=lambda n: (not isinstance(n, int), n if isinstance(n, int) else 0))
    if nodes != list(range(len(nodes))):
        raise InputError("ShaftElement.n", nodes, "must be 0, 1, …, N-1 (parallel elements share a node)")
    out, sleeves = [], 0
    for node in nodes:
        parts = [_part(name, table) for name, table in groups[node]]
        length = parts[0]["length"]
        for part in parts[1:]:
            if not math.isclose(part["length"], length, rel_tol=1e-9):
                raise InputError(f"{part['name']}.L", part["length"], f"a parallel element at node {node} must "
                                 f"have the length of {parts[0]['name']} ({length})")
        end = f"node{node + 1}"
        if len(parts) == 1:
            part = parts[0]
            common = {"youngs_modulus": part["E"], "density": part["rho"], "poisson_ratio": part["nu"]}
            if part["left"] == part["right"]:
                out.append({"length": length, "outer_diameter": part["left"][0], "inner_diameter": part["left"][1],
                            "divisions": divisions, **common, "end": end})
                continue
            for k in range(divisions):
                a, b = k / divisions, (k + 1) / divisions
                out.append({"length": length / divisions,
                            "outer_diameter": _rms_diameter(part["left"][0], part["right"][0], a, b),
                            "inner_diameter": _rms_diameter(part["left"][1], part["right"][1], a, b), **common,
                            **({"end": end} if k == divisions - 1 else {})})
            continue
        sleeves += 1
        if all(part["left"] == part["right"] for part in parts):
            tube = _tube([(part, *part["left"]) for part in parts], shear)
            out.append({"length": length, **tube, "divisions": divisions, "end": end})
            continue
        for k in range(divisions):
            a, b = k / divisions, (k + 1) / divisions
            tube = _tube([(part, _rms_diameter(part["left"][0], part["right"][0], a, b),
                           _rms_diameter(part["left"][1], part["right"][1], a, b)) for part in parts], shear)
            out.append({"length": length / divisions, **tube, **({"end": end} if k == divisions - 1 else {})})
    return out, sleeves


def _rms_diameter(left: float, right: float, a: float, b: float) -> float:
    """The uniform diameter with the mean D² of a linear taper from ``left`` to ``right`` over the fraction
    [a, b] of its length: √((d_a² + d_a d_b + d_b²)/3), so the segments keep the element's mass exactly."""
    d_a, d_b = left + a * (right - left), left + b * (right - left)
    return math.sqrt((d_a * d_a + d_a * d_b + d_b * d_b) / 3)


@dataclass
class _Table:
    """One converted linear element before writing: our-frame rows over speed, and how they were made."""

    name: str
    node: int
    speeds: np.ndarray  # (n,)
    values: np.ndarray  # (n, 8) in BEARING_KEYS order
    seal: bool
    axis: str | None  # the ROSS key of the speeds (None: constant)
    interpolation: str  # "constant", "linear" or "pchip"
    deviation: float = 0.0  # resampling: max |linear − PCHIP| / largest entry
    extended: tuple = ()  # speeds added by ROSS's linear extrapolation
    mass: tuple = ()  # a seal's constant added mass in our frame, [[m_yy, m_yz], [m_zy, m_zz]] (empty: none)


def _linear_element(name: str, table: dict, n_nodes: int, version: str) -> _Table:
    node = table.get("n")
    if not isinstance(node, int) or isinstance(node, bool) or not 0 <= node < n_nodes:
        raise InputError(f"{name}.n", node, f"must be a shaft node, 0..{n_nodes - 1}")
    if table.get("n_link") is not None:
        raise InputError(f"{name}.n_link", table["n_link"], "elements linked to a support are not supported")
    axes = [key for key in ("speed", "frequency") if table.get(key) is not None]
    if len(axes) > 1:
        raise InputError(f"{name}.frequency", table["frequency"], "a 2-D (speed, whirl frequency) table is not "
                                                                   "supported: give the synchronous table over speed")
    axis = axes[0] if axes else None
    ross = {}
    for key in ROSS_COEFFICIENTS:
        values = np.asarray(table.get(key, 0.0), dtype=float)
        if values.ndim > 1:
            raise InputError(f"{name}.{key}", values.tolist(), "a 2-D (speed, frequency) table is not supported")
        values = np.atleast_1d(values)
        if not np.all(np.isfinite(values)):
            raise InputError(f"{name}.{key}", values.tolist(), "must be finite")
        ross[key] = values
    count = max(v.size for v in ross.values())
    given = None if axis is None else np.atleast_1d(np.asarray(table[axis], dtype=float))
    speeds = np.zeros(1) if given is None else given
    if speeds.size != count or any(v.size not in (1, count) for v in ross.values()):
        raise InputError(f"{name}.{axis or 'speed'}", None if given is None else given.tolist(),
                         f"needs one speed per coefficient ({count})")
    if count > 1 and np.any(np.diff(speeds) <= 0):
        raise InputError(f"{name}.{axis}", speeds.tolist(), "must be strictly increasing")
    ross = {key: np.broadcast_to(v, (count,)) for key, v in ross.items()}
    ours = np.column_stack([ross["kyy"], -ross["kyx"], -ross["kxy"], ross["kxx"],
                            ross["cyy"], -ross["cyx"], -ross["cxy"], ross["cxx"]])
    interpolation = table.get("interpolation", ROSS23_INTERPOLATION if version.startswith("2.") else "pchip")
    if interpolation not in ("pchip", "linear"):
        raise InputError(f"{name}.interpolation", interpolation, "must be 'pchip' or 'linear'")
    interpolation = "constant" if count == 1 else "linear" if count == 2 else interpolation
    seal = _kind(name) == "SealElement"
    m = {key: _constant(table.get(key, 0.0)) for key in SEAL_MASS} if seal else {}
    mass = ((m["myy"], 0.0 - m["myx"]), (0.0 - m["mxy"], m["mxx"])) if seal and None not in m.values() else ()
    mass = mass if any(v != 0.0 for row in mass for v in row) else ()  # a speed-dependent one is a loss
    return _Table(str(table.get("tag", name)), node, speeds, ours, seal, axis, interpolation, mass=mass)


def _pchip(table: _Table):
    from ..bearings.pchip import Pchip

    return Pchip(table.speeds, table.values)


def _scale(values: np.ndarray) -> np.ndarray:
    """Per-column scale of a (n, 8) table: the largest stiffness entry for K, damping entry for C."""
    k, c = np.max(np.abs(values[:, :4])), np.max(np.abs(values[:, 4:]))
    return np.repeat([k if k > 0 else 1.0, c if c > 0 else 1.0], 4)


def _resample(table: _Table, tolerance: float) -> _Table:
    """The table on speeds fine enough that its linear interpolant follows ROSS's PCHIP within ``tolerance``
    (module docstring, *Tables*)."""
    if table.interpolation != "pchip":
        return table
    curve, scale = _pchip(table), _scale(table.values)
    speeds, worst = [table.speeds[:1]], 0.0
    for a, b in zip(table.speeds[:-1], table.speeds[1:]):
        cuts = 2
        while True:
            grid = np.linspace(a, b, cuts + 1)
            middle = 0.5 * (grid[:-1] + grid[1:])
            values = curve(grid)
            error = np.max(np.abs(curve(middle) - 0.5 * (values[:-1] + values[1:])) / scale)
            if error <= tolerance or cuts >= PCHIP_MAX_CUTS:
                break
            cuts *= 2
        worst = max(worst, float(error))
        speeds.append(grid[1:])
    speeds = np.concatenate(speeds)
    values = curve(speeds)
    values[[0, -1]] = table.values[[0, -1]]
    return replace(table, speeds=speeds, values=values, deviation=worst)


def _end_slopes(table: _Table) -> tuple[np.ndarray, np.ndarray]:
    """d(coefficients)/d(speed) at the first and last speed of ROSS's own table, from which ROSS extrapolates
    linearly: PCHIP's derivative, or the end interval's slope (zero for a one-speed table)."""
    if table.speeds.size == 1:
        return np.zeros(8), np.zeros(8)
    if table.interpolation == "pchip":
        slopes = _pchip(table).slopes
        return slopes[0], slopes[-1]
    s, v = table.speeds, table.values
    return (v[1] - v[0]) / (s[1] - s[0]), (v[-1] - v[-2]) / (s[-1] - s[-2])


def _extend(table: _Table, slopes: tuple, low: float, high: float) -> _Table:
    """Rows at ``low`` and ``high`` (the run's range) where it goes past the table, with ROSS's linear
    extrapolation from the end ``slopes`` (:func:`_end_slopes` of ROSS's table)."""
    if table.speeds.size == 1:
        return table
    speeds, values, added = [table.speeds], [table.values], []
    if low < table.speeds[0]:
        speeds.insert(0, [low])
        values.insert(0, [table.values[0] + (low - table.speeds[0]) * slopes[0]])
        added.append(low)
    if high > table.speeds[-1]:
        speeds.append([high])
        values.append([table.values[-1] + (high - table.speeds[-1]) * slopes[1]])
        added.append(high)
    return replace(table, speeds=np.concatenate(speeds), values=np.concatenate(values), extended=tuple(added))


def _element_rows(tables: list[_Table], tolerance: float, end: float) -> dict:
    """One ``[[bearing]]`` (or ``[[seal]]``) of the elements of one kind at one node: a lone table on ROSS's own
    rows with ROSS's interpolation and linear extrapolation; several summed on the union of their resampled
    speeds, each carried to the run's range [0, ``end``] and the sum held beyond (module docstring, *Tables*); a
    seal's constant added mass (summed)."""
    out = {"station": f"node{tables[0].node}", "name": " + ".join(table.name for table in tables)}
    if len(tables) == 1:
        speeds, values = tables[0].speeds, tables[0].values
        extrapolate = "linear"
        if tables[0].interpolation == "pchip":
            out["interpolation"] = "pchip"
    else:
        tables = [_extend(_resample(table, tolerance), _end_slopes(table), 0.0, end) for table in tables]
        speeds = np.unique(np.concatenate([table.speeds for table in tables]))
        values = sum(np.column_stack([np.interp(speeds, table.speeds, table.values[:, j]) for j in range(8)])
                     for table in tables)
        extrapolate = HOLD
    out["coefficients"] = [[float(speed)] + [float(v) for v in row] for speed, row in zip(speeds, values)]
    if len(speeds) > 1:
        out["extrapolate"] = extrapolate
    masses = [np.array(table.mass, dtype=float) for table in tables if table.mass]
    if masses:
        out["mass"] = sum(masses).tolist()
    return out


def _no_proportional_damping(data: dict) -> None:
    """Rotor-level damping (ROSS 3.x ``[parameters]``, or top-level keys) and ROSS 2.3 shaft elements' α M + β K
    are not converted: refused, naming the key and value, unless zero."""
    places = [("parameters", data.get("parameters")), ("rotor", data)]
    places += [(name, table) for name, table in _elements(data, "ShaftElement")]
    for where, table in places:
        if not isinstance(table, dict):
            continue
        for key in DAMPING_KEYS:
            value = table.get(key, 0.0)
            if value is None or (not isinstance(value, dict) and _is_neutral(value, 0.0)):
                continue
            raise InputError(f"{where}.{key}", value, "rotor damping (proportional α M + β K, or modal) is not "
                                                       "converted: must be 0 (add the damping to the bearings)")


def convert(data: dict, divisions: int = DEFAULT_DIVISIONS, speed_end: float | None = None,
            acceleration: float = 10.0, tolerance: float = PCHIP_TOLERANCE) -> Conversion:
    """The ``shaft_line`` model-file data of a parsed ROSS rotor file, and what was not carried over (module
    docstring).

    ``divisions``: uniform segments per ROSS element (the lumped model converges as 1/N², ROSS's consistent
    elements faster).  ``speed_end`` (rad/s; default the highest bearing or seal table speed, or 1000) and
    ``acceleration`` (rad/s²) fill the ``[runup]`` section, which ROSS files do not have.  ``tolerance``: of the
    resampled PCHIP tables (of two tables summed at one node)."""
    if not isinstance(divisions, int) or not 1 <= divisions <= 1000:
        raise InputError("divisions", divisions, "must be an integer in [1, 1000]")
    unknown = sorted(name for name, table in data.items()
                     if isinstance(table, dict) and name != "parameters" and _kind(name) not in ELEMENT_TYPES)
    if unknown:
        raise InputError("ross_file", unknown[0], f"element type not supported (supported: {', '.join(ELEMENT_TYPES)})")
    _no_proportional_damping(data)
    shafts = _elements(data, "ShaftElement")
    if not shafts:
        raise InputError("ShaftElement", None, "the ROSS file has no shaft elements")
    shear = _one_flag(shafts, "shear_effects")
    segments, sleeves = _segments(shafts, divisions, shear)
    n_nodes = len({table.get("n") for _, table in shafts}) + 1
    version = str(data.get("ross_version", ""))
    added = []
    for name, table in _elements(data, "DiskElement"):
        node = table.get("n")
        if not isinstance(node, int) or not 0 <= node < n_nodes:
            raise InputError(f"{name}.n", node, f"must be a shaft node, 0..{n_nodes - 1}")
        added.append({"station": f"node{node}", "mass": _number(table, "m", name),
                      "polar": _number(table, "Ip", name), "diametral": _number(table, "Id", name)})
    tables = [_linear_element(name, table, n_nodes, version) for name, table in _elements(data, *LINEAR_ELEMENTS)]
    table_speeds = [speed for table in tables for speed in table.speeds]
    end = speed_end if speed_end is not None else (max(table_speeds) if max(table_speeds, default=0.0) > 0
                                                   else 1000.0)
    out = {"model": {"type": "shaft_line", "name": f"converted from ROSS {data['ross_version']}"},
           "rotor": {"start": "node0", "shear_deformation": shear, "gyroscopic": _one_flag(shafts, "gyroscopic")},
           "runup": {"speed_start": 0.0, "speed_end": float(end), "acceleration": float(acceleration)},
           "segment": segments}
    groups: dict[tuple[bool, int], list[_Table]] = {}
    for table in tables:
        groups.setdefault((table.seal, table.node), []).append(table)
    rows = {kind: [_element_rows(groups[key], tolerance, float(end)) for key in sorted(groups) if key[0] == seal]
            for kind, seal in (("bearing", False), ("seal", True))}
    for key, items in (("added_mass", added), ("bearing", rows["bearing"]), ("seal", rows["seal"])):
        if items:
            out[key] = items
    summed = [group for group in groups.values() if len(group) > 1]
    return Conversion(out, _losses(data), _table_summary(tables, summed, tolerance, float(end)),
                      [(table.name, f"node{table.node}") for table in tables if table.seal], sleeves)


def _table_summary(tables: list[_Table], summed: list[list[_Table]], tolerance: float, end: float) -> dict:
    """What the converted tables do against ROSS's (module docstring, *Tables*)."""
    if not any(table.speeds.size > 1 for table in tables):
        return {}
    methods = sorted({table.interpolation for table in tables})
    axes = sorted({table.axis for table in tables if table.axis})
    resampled = [_resample(table, tolerance) for group in summed for table in group]
    out = {"ross_interpolation": ", ".join(methods),
           "interpolation": "ROSS's, on ROSS's rows (interpolation = \"pchip\" where ROSS's is PCHIP)",
           "resampled_max_deviation": max((table.deviation for table in resampled), default=0.0),
           "ross_extrapolation": "linear from the end slopes",
           "extrapolation": "ROSS's, linear from the end slopes (extrapolate = \"linear\")",
           "axis": ", ".join(axes), "summed": [" + ".join(table.name for table in group) for group in summed]}
    if summed:
        out["interpolation"] += (f"; the tables summed at one node ({', '.join(out['summed'])}) linear between "
                                 f"ROSS's PCHIP resampled (each interval cut in up to {PCHIP_MAX_CUTS}, to within "
                                 f"{tolerance:g} of the largest entry)")
        out["extrapolation"] += (f"; the summed tables carry it to the run's range [0, {end:g}] rad/s and hold "
                                 "their end values beyond")
    if "frequency" in axes:
        out["axis"] += " (a frequency table is read synchronously, frequency = speed)"
    return out


def shaft_line_data(data: dict, divisions: int = DEFAULT_DIVISIONS, speed_end: float | None = None,
                    acceleration: float = 10.0, allow_loss: bool = False) -> dict:
    """The ``shaft_line`` model-file data of :func:`convert`, refusing a loss (a ROSS field not converted) with an
    :class:`InputError` naming the first field and counting the rest, unless ``allow_loss``."""
    conversion = convert(data, divisions, speed_end, acceleration)
    if conversion.lost and not allow_loss:
        raise_loss(conversion.lost)
    return conversion.model


def raise_loss(lost: list[str]) -> None:
    """:class:`InputError` naming the first lost field and counting the others."""
    field_name, _, rest = lost[0].partition(" = ")
    value, _, why = rest.partition(": ")
    more = f"; and {len(lost) - 1} more field(s) not converted" if len(lost) > 1 else ""
    raise InputError(field_name, value, f"{why}{more} (convert --allow-loss converts without them and lists "
                                        "them in the file's header and in --json's \"lost\")")


def to_ross(line: ShaftLine):
    """The ROSS ``Rotor`` of ``line``: one shaft element per segment, disks for the added masses, bearings with
    the coefficient tables mapped to ROSS's frame (module docstring).  Unbalances are not part of a ROSS
    rotor.  Needs ``ross`` (``pip install 'antiresonance[ross]'``)."""
    import ross as rs

    materials = {}
    shaft = []
    for segment in line.segments:
        key = (segment.density, segment.youngs_modulus, segment.shear_modulus)
        if key not in materials:
            materials[key] = rs.Material(name=f"antiresonance_{len(materials)}", rho=key[0], E=key[1], G_s=key[2])
        shaft.append(rs.ShaftElement(segment.length, idl=segment.inner_diameter, odl=segment.outer_diameter,
                                     material=materials[key], shear_effects=line.shear, rotary_inertia=True,
                                     gyroscopic=line.gyroscopic, shear_method_calc="cowper"))
    disks = [rs.DiskElement(n=line.index(added.station), m=added.mass, Id=added.diametral, Ip=added.polar)
             for added in line.added_masses]
    bearings = []
    for bearing in line.bearings:
        k, c = bearing.stiffness, bearing.damping
        values = {"kxx": k[:, 1, 1], "kyy": k[:, 0, 0], "kxy": -k[:, 1, 0], "kyx": -k[:, 0, 1],
                  "cxx": c[:, 1, 1], "cyy": c[:, 0, 0], "cxy": -c[:, 1, 0], "cyx": -c[:, 0, 1]}
        if bearing.speeds.size == 1:
            values = {key: float(v[0]) for key, v in values.items()}
        else:
            values = {key: v.tolist() for key, v in values.items()} | {"frequency": bearing.speeds.tolist()}
        bearings.append(rs.BearingElement(n=line.index(bearing.station), **values))
    for seal in line.seals:
        values = _ross_coefficients(seal.table())
        m = seal.mass
        if np.any(m != 0):
            values |= {"mxx": float(m[1, 1]), "myy": float(m[0, 0]), "mxy": -float(m[1, 0]), "myx": -float(m[0, 1])}
        bearings.append(rs.SealElement(n=line.index(seal.station), **values))
    return rs.Rotor(shaft, disks, bearings)


def _ross_coefficients(rows: np.ndarray) -> dict:
    """ROSS's ``kxx`` … ``cyy`` (and ``frequency``) of (n, 9) rows [speed, K, C] in our frame (module docstring)."""
    k, c = rows[:, 1:5].reshape(-1, 2, 2), rows[:, 5:9].reshape(-1, 2, 2)
    values = {"kxx": k[:, 1, 1], "kyy": k[:, 0, 0], "kxy": -k[:, 1, 0], "kyx": -k[:, 0, 1],
              "cxx": c[:, 1, 1], "cyy": c[:, 0, 0], "cxy": -c[:, 1, 0], "cyx": -c[:, 0, 1]}
    if rows.shape[0] == 1:
        return {key: float(v[0]) for key, v in values.items()}
    return {key: v.tolist() for key, v in values.items()} | {"frequency": rows[:, 0].tolist()}
