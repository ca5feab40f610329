r"""ROSS interoperability: a rotor file written by ROSS's ``Rotor.save`` as a ``shaft_line`` model, and back.

ROSS (``ross-rotordynamics``, 2.3 and 3.x) saves a rotor as TOML with one table per element, named
``"<Type>_<tag>"``: ``ShaftElement`` (``L``, ``idl``, ``odl``, ``idr``, ``odr``, node ``n``, ``material`` with
``rho``, ``E``, ``G_s``, and the flags ``shear_effects``, ``rotary_inertia``, ``gyroscopic``),
``DiskElement`` (``n``, ``m``, ``Id``, ``Ip``) and ``BearingElement`` (``n``, coefficients ``kxx`` … ``cyy``
as lists over ``frequency``).  :func:`shaft_line_data` turns that into the data of a ``shaft_line`` model
file (the lateral dofs): node k becomes station ``node<k>``; element k joins stations k and k+1 and is split into
``divisions`` uniform segments (a tapered element's segments take the root-mean-square diameters of their own
stretch of the taper, which keeps its mass exactly);
disks become added masses; ν = E / (2 G_s) − 1.

Frames: ROSS has x horizontal, y vertical, z along the shaft; here y is vertical, z horizontal and x along
the shaft, with ROSS's x = −z (a proper rotation, so the sense of rotation and the gyroscopic moments agree).
A bearing's coefficients therefore map as

.. math::

    K_{yy} = k_{yy},\quad K_{zz} = k_{xx},\quad K_{yz} = -k_{yx},\quad K_{zy} = -k_{xy}

(likewise C), the mapping of ``tests/validation/test_bearing_ross.py``.

Bearing tables are interpolated linearly here (ROSS 3.x says ``interpolation = "pchip"``): the coefficients
agree at the table's speeds, and between them where the table is fine enough.  A speed-dependent bearing is
written with ``extrapolate = "hold"``: outside its table's speeds (a run-up from rest below the first, a
``--speed-end`` above the last) it holds the end values instead of refusing the run.

Not converted (an error names the element): proportional damping (``alpha``, ``beta``,
``default_damping_ratio`` ≠ 0), elements other than these three, bearings linked to a support
(``n_link``) or with added mass, shaft elements in parallel, ``rotary_inertia = false`` (the lumped model
always has it), mixed shear or gyroscopic flags, and shear coefficients other than Cowper's.

:func:`to_ross` builds the ROSS rotor of a :class:`~antiresonance.models.shaft_line.ShaftLine` (consistent-
mass elements, one per segment) for a cross-check; it needs ROSS installed.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..models.shaft_line import ShaftLine
from .toml_input import read_input

ELEMENT_TYPES = ("ShaftElement", "DiskElement", "BearingElement")
BEARING_KEYS = ("kyy", "kyz", "kzy", "kzz", "cyy", "cyz", "czy", "czz")  # our row order after the speed
HOLD = "hold"  # a converted speed table holds its end values outside its speeds (the run-up starts from rest)


def read_ross_file(path: str | Path) -> dict:
    """The parsed TOML of a ROSS rotor file, or :class:`InputError` naming the file."""
    try:
        data = tomllib.loads(read_input(path, "ross_file").decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError) as error:
        raise InputError("ross_file", str(path), f"must be a readable TOML file written by ROSS ({error})") from None
    if "ross_version" not in data:
        raise InputError("ross_file", str(path), "has no ross_version: not a file written by ROSS's Rotor.save")
    return data


def _elements(data: dict, kind: str) -> list[tuple[str, dict]]:
    return [(name, table) for name, table in data.items()
            if isinstance(table, dict) and name.split("_", 1)[0] == kind]


def _number(table: dict, key: str, where: str) -> float:
    value = table.get(key)
    if isinstance(value, list) and len(value) == 1:
        value = value[0]
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise InputError(f"{where}.{key}", value, "must be a finite number")
    return float(value)


def _one_flag(shafts: list[tuple[str, dict]], key: str) -> bool:
    values = {bool(table.get(key, True)) for _, table in shafts}
    if len(values) > 1:
        raise InputError(f"ShaftElement.{key}", sorted(values), "must be the same for every shaft element")
    return values.pop()


def _segments(shafts: list[tuple[str, dict]], divisions: int) -> list[dict]:
    """``[[segment]]`` tables of the ROSS shaft elements in node order."""
    ordered = sorted(shafts, key=lambda item: item[1].get("n", -1))
    nodes = [table.get("n") for _, table in ordered]
    if nodes != list(range(len(nodes))):
        raise InputError("ShaftElement.n", nodes, "must be 0, 1, …, N-1, one element per node (no parallel "
                                                  "elements)")
    out = []
    for name, table in ordered:
        if not table.get("rotary_inertia", True):
            raise InputError(f"{name}.rotary_inertia", False, "must be true (the lumped model has rotary inertia)")
        method = table.get("shear_method_calc", "cowper")
        if table.get("shear_effects", True) and method != "cowper":
            raise InputError(f"{name}.shear_method_calc", method, "only 'cowper' is supported")
        material = table.get("material")
        if not isinstance(material, dict):
            raise InputError(f"{name}.material", material, "must be a material table (rho, E, G_s)")
        length = _number(table, "L", name)
        young, shear_modulus = _number(material, "E", f"{name}.material"), _number(material, "G_s", f"{name}.material")
        common = {"youngs_modulus": young, "density": _number(material, "rho", f"{name}.material"),
                  "poisson_ratio": young / (2 * shear_modulus) - 1}
        left = (_number(table, "odl", name), _number(table, "idl", name))
        right = (_number(table, "odr", name), _number(table, "idr", name))
        end = f"node{table['n'] + 1}"
        if left == right:
            out.append({"length": length, "outer_diameter": left[0], "inner_diameter": left[1],
                        "divisions": divisions, **common, "end": end})
            continue
        for k in range(divisions):
            a, b = k / divisions, (k + 1) / divisions
            out.append({"length": length / divisions, "outer_diameter": _rms_diameter(left[0], right[0], a, b),
                        "inner_diameter": _rms_diameter(left[1], right[1], a, b), **common,
                        **({"end": end} if k == divisions - 1 else {})})
    return out


def _rms_diameter(left: float, right: float, a: float, b: float) -> float:
    """The uniform diameter with the mean D² of a linear taper from ``left`` to ``right`` over the fraction
    [a, b] of its length: √((d_a² + d_a d_b + d_b²)/3), so the segments keep the element's mass exactly."""
    d_a, d_b = left + a * (right - left), left + b * (right - left)
    return math.sqrt((d_a * d_a + d_a * d_b + d_b * d_b) / 3)


def _bearing(name: str, table: dict, n_nodes: int) -> dict:
    node = table.get("n")
    if not isinstance(node, int) or not 0 <= node < n_nodes:
        raise InputError(f"{name}.n", node, f"must be a shaft node, 0..{n_nodes - 1}")
    if table.get("n_link") is not None:
        raise InputError(f"{name}.n_link", table["n_link"], "bearings linked to a support are not supported")
    masses = [v for key in ("mxx", "mxy", "myx", "myy") for v in np.ravel(table.get(key, 0.0))]
    if any(float(v) != 0.0 for v in masses):
        raise InputError(f"{name}.mxx", masses, "bearing added mass is not supported")
    frequency = table.get("frequency")
    ross = {}
    for key in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"):
        values = np.atleast_1d(np.asarray(table.get(key, 0.0), dtype=float))
        if not np.all(np.isfinite(values)):
            raise InputError(f"{name}.{key}", values.tolist(), "must be finite")
        ross[key] = values
    count = max(v.size for v in ross.values())
    speeds = np.zeros(1) if frequency is None else np.atleast_1d(np.asarray(frequency, dtype=float))
    if speeds.size != count or any(v.size not in (1, count) for v in ross.values()):
        raise InputError(f"{name}.frequency", None if frequency is None else speeds.tolist(),
                         f"needs one speed per coefficient ({count})")
    ross = {key: np.broadcast_to(v, (count,)) for key, v in ross.items()}
    ours = {"kyy": ross["kyy"], "kyz": -ross["kyx"], "kzy": -ross["kxy"], "kzz": ross["kxx"],
            "cyy": ross["cyy"], "cyz": -ross["cyx"], "czy": -ross["cxy"], "czz": ross["cxx"]}
    rows = [[float(speeds[j])] + [float(ours[key][j]) for key in BEARING_KEYS] for j in range(count)]
    out = {"station": f"node{node}", "name": str(table.get("tag", name)), "coefficients": rows}
    return {**out, "extrapolate": HOLD} if count > 1 else out


def _no_proportional_damping(data: dict) -> None:
    """ROSS 3.x rotors (and 2.3 shaft elements) may carry proportional damping α M + β K; not converted."""
    places = [("rotor", data)] + [(name, table) for name, table in _elements(data, "ShaftElement")]
    for where, table in places:
        for key in ("alpha", "beta", "default_damping_ratio"):
            value = table.get(key, 0.0)
            if value not in (0, 0.0, None):
                raise InputError(f"{where}.{key}", value, "proportional damping is not supported (must be 0)")


def shaft_line_data(data: dict, divisions: int = 4, speed_end: float | None = None,
                    acceleration: float = 10.0) -> dict:
    """The ``shaft_line`` model-file data of a parsed ROSS rotor file (module docstring).

    ``divisions``: uniform segments per ROSS element (the lumped model converges as 1/N², ROSS's consistent
    elements faster).  ``speed_end`` (rad/s; default the highest bearing-table speed, or 1000) and
    ``acceleration`` (rad/s²) fill the ``[runup]`` section, which ROSS files do not have."""
    if not isinstance(divisions, int) or not 1 <= divisions <= 1000:
        raise InputError("divisions", divisions, "must be an integer in [1, 1000]")
    unknown = sorted(name for name, table in data.items()
                     if isinstance(table, dict) and name != "parameters" and name.split("_", 1)[0] not in ELEMENT_TYPES)
    if unknown:
        raise InputError("ross_file", unknown[0], f"element type not supported (supported: {', '.join(ELEMENT_TYPES)})")
    _no_proportional_damping(data)
    shafts = _elements(data, "ShaftElement")
    if not shafts:
        raise InputError("ShaftElement", None, "the ROSS file has no shaft elements")
    n_nodes = len(shafts) + 1
    added = []
    for name, table in _elements(data, "DiskElement"):
        node = table.get("n")
        if not isinstance(node, int) or not 0 <= node < n_nodes:
            raise InputError(f"{name}.n", node, f"must be a shaft node, 0..{n_nodes - 1}")
        added.append({"station": f"node{node}", "mass": _number(table, "m", name),
                      "polar": _number(table, "Ip", name), "diametral": _number(table, "Id", name)})
    bearings = [_bearing(name, table, n_nodes) for name, table in _elements(data, "BearingElement")]
    table_speeds = [row[0] for bearing in bearings for row in bearing["coefficients"]]
    end = speed_end if speed_end is not None else (max(table_speeds) if max(table_speeds, default=0.0) > 0
                                                   else 1000.0)
    out = {"model": {"type": "shaft_line", "name": f"converted from ROSS {data['ross_version']}"},
           "rotor": {"start": "node0", "shear_deformation": _one_flag(shafts, "shear_effects"),
                     "gyroscopic": _one_flag(shafts, "gyroscopic")},
           "runup": {"speed_start": 0.0, "speed_end": float(end), "acceleration": float(acceleration)},
           "segment": _segments(shafts, divisions)}
    for key, rows in (("added_mass", added), ("bearing", bearings)):
        if rows:
            out[key] = rows
    return out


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
    return rs.Rotor(shaft, disks, bearings)
