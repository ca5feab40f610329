"""A small declarative schema for model files: every key known, typed and documented.

Each section of a model file is a mapping of key → :class:`Key`; a file's layout is a mapping of section name →
:class:`Key` of kind ``section`` (a table), ``tables`` (an array of tables ``[[…]]``) or ``named`` (tables by
name, ``[materials.NAME]``).  :func:`check_section` rejects unknown keys, wrong types, missing ``required``
keys and values outside a key's ``bounds`` with an :class:`~antiresonance.errors.InputError` naming the full
key path; what couples several keys is checked where the values are used, by the model dataclasses, whose
errors the loader places under the section's name.  A key with a ``unit`` takes a number in that SI unit or a
quantity string (``"50 mm"``, :func:`antiresonance.units.quantity`); a value outside its ``plausible`` range is
accepted with an :class:`ImplausibleValue` warning naming the key (``youngs_modulus = 211`` is 211 Pa, not
211 GPa), one more than :data:`~antiresonance.units.FAR` (10⁹) times beyond it is an error naming the key, the
value and the range (``disc_mass = 1e300``, ``length = 1e-300``: no unit slip, and they overflow the physics).
Every speed key's plausible range is :data:`~antiresonance.units.SPEED_PLAUSIBLE`.  The same declarations give the JSON Schema and the reference of the files
(:mod:`antiresonance.io.json_schema`).
"""

from __future__ import annotations

import math
import re
import warnings
from dataclasses import KW_ONLY, dataclass
from typing import Any, Callable

from ..errors import InputError, InputWarning
from ..units import EXAMPLES, SPEED_PLAUSIBLE, quantity, refuse_far, speed


class ImplausibleValue(InputWarning):
    """A value that is valid but unlikely to be meant (a unit slip): the message names the key."""


@dataclass(frozen=True)
class Interval:
    """The allowed values of a number: ``low`` < or ≤ value < or ≤ ``high`` (either end may be absent)."""

    low: float | None
    high: float | None
    low_open: bool
    high_open: bool

    def __contains__(self, value: float) -> bool:
        return ((self.low is None or (value > self.low if self.low_open else value >= self.low))
                and (self.high is None or (value < self.high if self.high_open else value <= self.high)))


_BRACKETS = re.compile(r"([\[(])\s*([^,\s]+)\s*,\s*([^\])\s]+)\s*([\])])")
_SIDE = re.compile(r"(>=|<=|>|<|≥|≤)\s*(\S+)")


def interval(text: str) -> Interval:
    """``"[0, 1)"``, ``"(0, 2.5]"``, ``"> 0"``, ``"≥ 8"`` or ``"< 360"`` as an :class:`Interval`."""
    match = _BRACKETS.fullmatch(text.strip())
    if match:
        return Interval(float(match[2]), float(match[3]), match[1] == "(", match[4] == ")")
    match = _SIDE.fullmatch(text.strip())
    if not match:
        raise ValueError(f"not an interval: {text!r}")
    value, sign = float(match[2]), match[1]
    if sign in (">", ">=", "≥"):
        return Interval(value, None, sign == ">", True)
    return Interval(None, value, True, sign == "<")


SUPERSCRIPTS = {"**2": "²", "**3": "³", "*": "·"}


def unit_text(unit: str | None) -> str:
    """A pint unit expression as a reader writes it: ``kg/m**3`` → ``kg/m³``, ``N*s/m`` → ``N·s/m``."""
    text = unit or ""
    for pint_form, shown in SUPERSCRIPTS.items():
        text = text.replace(pint_form, shown)
    return text


@dataclass(frozen=True)
class Key:
    """One key of a section.

    ``kind``: ``number``, ``speed`` (rad/s or a string with a unit), ``integer``, ``string``, ``names`` (a list
    of strings), ``boolean``, ``list`` (of numbers), ``matrix`` (2×2), ``rows`` (a list of rows of ``size`` numbers, ``bounds`` on the first
    column), ``geometry`` (a file name or an inline table of ``keys``), or a table of ``keys``: ``section``,
    ``tables`` (an array of tables), ``named`` (tables by name); the last four are handed to the reader as
    written.  ``help`` names its meaning; ``unit`` (SI, a pint expression) lets a number, or each entry of a list
    or matrix, be a quantity string; ``plausible`` = (low, high) in that unit warns outside and refuses more than
    :data:`~antiresonance.units.FAR` × outside (a speed's default: :data:`~antiresonance.units.SPEED_PLAUSIBLE`
    rad/s); ``bounds`` (an
    :func:`interval`, SI) is what the reader accepts, of a number or of each entry of a list; ``choices`` the
    strings allowed; ``required`` a key without which the section is refused (a ``tables`` key: at least one
    table); ``size`` the number of entries of a list; ``defaults_from`` the section whose values a ``section``
    key's keys default to."""

    kind: str
    help: str
    default: Any = None
    unit: str | None = None
    plausible: tuple[float, float] | None = None
    _: KW_ONLY
    bounds: str | None = None
    choices: tuple[str, ...] | None = None
    required: bool = False
    keys: dict[str, "Key"] | None = None
    size: int | None = None
    defaults_from: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown key kind {self.kind!r}")
        if self.kind == "speed" and self.plausible is None:
            object.__setattr__(self, "plausible", SPEED_PLAUSIBLE)
        self.interval  # a malformed interval fails where it is declared

    @property
    def interval(self) -> Interval | None:
        return None if self.bounds is None else interval(self.bounds)

    @property
    def si_unit(self) -> str | None:
        """The unit of the key's numbers: its ``unit``, rad/s for a speed."""
        return "rad/s" if self.kind == "speed" else self.unit


def section(help: str, keys: dict[str, Key], **options) -> Key:
    """A table ``[name]`` of ``keys``."""
    return Key("section", help, keys=keys, **options)


def tables(help: str, keys: dict[str, Key], **options) -> Key:
    """An array of tables ``[[name]]`` of ``keys`` (``required``: at least one)."""
    return Key("tables", help, keys=keys, **options)


def _number(value, path, unit=None):
    if unit is not None and isinstance(value, str):
        return quantity(value, unit, path)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(path, value, "must be a number" + (f" in {unit} or a quantity string" if unit else ""))
    if not math.isfinite(value):
        raise InputError(path, value, "must be a finite number")
    return float(value)


def _integer(value, path, key):
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(path, value, "must be an integer")
    return value


def _string(value, path, key):
    if not isinstance(value, str):
        raise InputError(path, value, "must be a string")
    if key.choices is not None and value not in key.choices:
        raise InputError(path, value, f"must be one of {', '.join(key.choices)}")
    return value


def _names(value, path, key):
    if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
        raise InputError(path, value, "must be a non-empty list of names")
    return tuple(value)


def _of_type(types, allowed: str) -> Callable:
    """A converter that takes a value of ``types`` as it is and refuses anything else with ``allowed``."""
    def convert(value, path, key):
        if not isinstance(value, types):
            raise InputError(path, value, allowed)
        return value
    return convert


def _real(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _list(value, path, key):
    unit = key.unit
    if not isinstance(value, list) or not all(_real(v) or unit is not None and isinstance(v, str) for v in value):
        raise InputError(path, value, "must be a list of numbers")
    if key.size is not None and len(value) != key.size:
        raise InputError(path, value, f"must be a list of {key.size} numbers")
    return [_number(v, path, unit) for v in value]


def _speed(value, path, key):
    return speed(value, path)


def _matrix(value, path, key):
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(row, list) and len(row) == 2 for row in value)):
        raise InputError(path, value, "must be a 2×2 matrix [[yy, yz], [zy, zz]]")
    return [[_number(v, path, key.unit) for v in row] for row in value]


def _rows(value, path, key):
    if (not isinstance(value, list) or not value
            or not all(isinstance(r, list) and all(_real(v) and math.isfinite(v) for v in r) for r in value)):
        raise InputError(path, value, "must be one or more rows of finite numbers: " + key.help)
    for row in value:
        if key.size is not None and len(row) != key.size:
            raise InputError(path, row, f"every row must have {key.size} numbers: {key.help}")
        if key.interval is not None and row[0] not in key.interval:
            raise InputError(path, row, f"the first number of a row must be {_allowed(key)}")
    return value


def _tables(value, path, key):
    if not isinstance(value, list) or not all(isinstance(item, dict) for item in value):
        raise InputError(path, value, f"must be an array of tables [[{path}]]")
    return value


def _named(value, path, key):
    if not isinstance(value, dict) or not all(isinstance(v, dict) for v in value.values()):
        raise InputError(path, value, f"must be tables [{path}.NAME] with the keys {', '.join(key.keys or ())}")
    return value


_CONVERTERS: dict[str, Callable] = {
    "number": lambda value, path, key: _number(value, path, key.unit), "speed": _speed, "integer": _integer,
    "string": _string, "names": _names, "matrix": _matrix, "list": _list, "boolean": _of_type(bool, "must be true or false"),
    "rows": _rows, "section": _of_type(dict, "must be a table of keys"), "tables": _tables, "named": _named,
    "geometry": _of_type((str, dict), "must be a file name or an inline table of keys")}
KINDS = tuple(_CONVERTERS)
STRUCTURED = ("rows", "section", "tables", "named", "geometry")  # handed to the reader as written


def _allowed(key: Key) -> str:
    """``"in [0, 1)"``, ``"> 0 kg"``: the words of a key's bounds."""
    unit = unit_text(key.si_unit)
    text = key.bounds.strip()
    return (f"in {text}" if text[0] in "[(" else text) + (f" {unit}" if unit else "")


def _check_bounds(value, path: str, key: Key) -> None:
    if key.interval is None or key.kind not in ("number", "speed", "integer", "list"):
        return
    for entry in value if isinstance(value, list) else [value]:
        if entry not in key.interval:
            raise InputError(path, value, f"must be {_allowed(key)}" if key.kind != "list"
                             else f"every entry must be {_allowed(key)}")


def check_section(data: Any, keys: dict[str, Key], path: str) -> dict[str, Any]:
    """Typed values of one section (defaults filled in) or an :class:`InputError` naming ``path.key``: unknown
    keys, wrong types, missing required keys and values outside their bounds are refused; tables, arrays of
    tables, rows and geometries (:data:`STRUCTURED`) are returned as written for the reader."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise InputError(path, data, "must be a table of keys")
    unknown = sorted(set(data) - set(keys))
    if unknown:
        raise InputError(f"{path}.{unknown[0]}", data[unknown[0]],
                         f"unknown key; allowed keys in [{path}]: {', '.join(sorted(keys))}")
    out = {}
    for name, key in keys.items():
        where = f"{path}.{name}"
        if name in data:
            out[name] = _CONVERTERS[key.kind](data[name], where, key)
            _check_bounds(out[name], where, key)
            check_plausible(out[name], key, where)
        elif key.required:
            raise InputError(where, None, "required: " + key.help)
        else:
            out[name] = key.default
    return out


def check_plausible(value, key: Key, path: str) -> None:
    """Refuse ``value`` (a number, or any entry's magnitude) more than :data:`~antiresonance.units.FAR` times
    beyond ``key.plausible`` (:func:`~antiresonance.units.refuse_far`), and warn (:class:`ImplausibleValue`) when
    it is outside it."""
    if key.plausible is None or isinstance(value, bool) or not isinstance(value, (int, float, list)):
        return
    low, high = key.plausible
    unit = unit_text(key.si_unit)
    rows = value if isinstance(value, list) else [value]
    entries = [v for row in rows for v in (row if isinstance(row, list) else [row])]
    outside = [refuse_far(v, key.plausible, path, value, unit) for v in entries]
    if any(outside):
        example = EXAMPLES.get(key.si_unit, repr("1 " + unit))
        warnings.warn(f"{path} = {value!r}: outside the plausible range {low:g} to {high:g} {unit} (SI units; "
                      f"give a unit as a string, e.g. {example})".replace("  ", " "), ImplausibleValue, stacklevel=2)


def check_sections(data: dict, layout: dict[str, Key]) -> dict[str, Any]:
    """All sections of a file laid out as ``layout`` (section name → ``section``, ``tables`` or ``named``
    :class:`Key`): each ``section`` checked (:func:`check_section`), arrays of tables and named tables handed
    over as written; an unknown top-level table is an error too."""
    if not isinstance(data, dict):
        raise InputError("model file", data, "must be a table of sections")
    unknown = sorted(set(data) - set(layout))
    if unknown:
        raise InputError(unknown[0], data[unknown[0]],
                         f"unknown section; allowed sections: {', '.join(sorted(layout))}")
    out = {}
    for name, key in layout.items():
        if key.kind == "section":
            out[name] = check_section(data.get(name), key.keys, name)
            continue
        out[name] = _CONVERTERS[key.kind](data[name], name, key) if name in data else key.default
        if key.required and not out[name]:
            raise InputError(name, data.get(name), f"required: at least one [[{name}]], {key.help}")
    return out


def under(section: str, constructor, **kwargs):
    """Call a model constructor, placing any :class:`InputError` under ``section``."""
    try:
        return constructor(**kwargs)
    except InputError as error:
        raise error.under(section) from None
