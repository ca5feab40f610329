"""The file formats described from the readers' own key tables: a JSON Schema per file kind, and the Markdown
reference ``docs/model-files.md``.

There is no second list of keys: :data:`LAYOUTS` names the layout each reader validates against
(:func:`~antiresonance.io.schema.check_sections`), and every :class:`~antiresonance.io.schema.Key` of it
becomes one property (type, ``x-unit``, default, bounds, enum, required) and one table row.  A key with a unit
takes a number in SI or a quantity string; the schema checks a string's form, the reader its unit and range.
What couples several keys (exactly one of ``stiffness`` / ``stiffness_relative``, ``speed_end`` >
``speed_start``, a bearing's speed range covering the run) is said in the descriptions and checked by the
readers only.

==================  =======================================================================================
:func:`json_schema`  the JSON Schema (draft 2020-12) of a ``jeffcott``, ``shaft_line`` or ``bearing`` file
:func:`markdown`     the reference of the files: a table per section (key, unit, default, allowed, meaning)
==================  =======================================================================================
"""

from __future__ import annotations

import math

from ..units import FAR, far_range
from . import bearing_file, jeffcott_file, shaft_line_file
from .schema import Key, unit_text

LAYOUTS: dict[str, dict[str, Key]] = {"jeffcott": jeffcott_file.SECTIONS, "shaft_line": shaft_line_file.SECTIONS,
                                      "bearing": bearing_file.SECTIONS}
TITLES = {"jeffcott": "a Jeffcott rotor model file (`[model] type = \"jeffcott\"`)",
          "shaft_line": "a shaft-line model file (`[model] type = \"shaft_line\"`)",
          "bearing": "a bearing file (`[model] type = \"bearing\"`, `antiresonance bearing`)"}
DIALECT = "https://json-schema.org/draft/2020-12/schema"
QUANTITY = r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\s*\S.*)?$"  # a number, then optionally its unit
COMMAND = "antiresonance schema --markdown --out docs/model-files.md"


def json_schema(kind: str) -> dict:
    """The JSON Schema (draft 2020-12) of a file of ``kind`` (a key of :data:`LAYOUTS`), for the file as TOML
    parses it; keys' units under ``x-unit`` (pint expressions), plausible ranges under ``x-plausible``."""
    layout = LAYOUTS[kind]
    schema = {"$schema": DIALECT, "title": f"antiresonance {kind} file",
              "description": f"The keys of {TITLES[kind]}. SI units; a key with an x-unit also takes a quantity "
                             "string ('50 mm', '7200 rpm'). Generated from the readers' key tables.",
              **_table(layout)}
    schema["properties"]["model"]["properties"]["type"]["const"] = kind
    return schema


def _table(keys: dict[str, Key]) -> dict:
    out = {"type": "object", "properties": {name: _property(key) for name, key in keys.items()},
           "additionalProperties": False}
    required = [name for name, key in keys.items() if _required(key)]
    return {**out, "required": required} if required else out


def _required(key: Key) -> bool:
    """A key the file must have: required itself, or a table holding a required key."""
    return key.required or key.kind == "section" and any(k.required for k in key.keys.values())


def _bounds(key: Key) -> dict:
    interval = key.interval
    if interval is None:
        return {}
    out = {}
    if interval.low is not None:
        out["exclusiveMinimum" if interval.low_open else "minimum"] = _plain(interval.low)
    if interval.high is not None:
        out["exclusiveMaximum" if interval.high_open else "maximum"] = _plain(interval.high)
    return out


def _plain(value: float):
    """An integral float as an int (``3`` rather than ``3.0``) for a readable schema."""
    return int(value) if float(value).is_integer() and abs(value) < 2**53 else value


def _number(key: Key, bounded: bool = True) -> dict:
    """One number of ``key`` (in its SI unit), or a quantity string where the key has a unit."""
    number = {"type": "integer" if key.kind == "integer" else "number", **(_bounds(key) if bounded else {})}
    if key.si_unit is None:
        return number
    example = "'7200 rpm', '120 Hz'" if key.kind == "speed" else f"'1 {unit_text(key.unit)}'"
    return {"anyOf": [number, {"type": "string", "pattern": QUANTITY,
                               "description": f"a quantity with a unit of {unit_text(key.si_unit)}, e.g. {example}"}]}


def _property(key: Key) -> dict:
    kind = key.kind
    if kind in ("number", "speed", "integer"):
        out = _number(key)
    elif kind == "string":
        out = {"type": "string", **({"enum": list(key.choices)} if key.choices else {})}
    elif kind == "names":
        out = {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1}
    elif kind == "boolean":
        out = {"type": "boolean"}
    elif kind == "list":
        out = {"type": "array", "items": _number(key)}
        if key.size is not None:
            out.update(minItems=key.size, maxItems=key.size)
    elif kind == "matrix":
        row = {"type": "array", "items": _number(key), "minItems": 2, "maxItems": 2}
        out = {"type": "array", "items": row, "minItems": 2, "maxItems": 2}
    elif kind == "rows":
        row = {"type": "array", "prefixItems": [{"type": "number", **_bounds(key)}], "items": {"type": "number"}}
        if key.size is not None:
            row.update(minItems=key.size, maxItems=key.size)
        out = {"type": "array", "items": row, "minItems": 1}
    elif kind == "section":
        out = _table(key.keys if key.defaults_from is None else
                     {name: _without_default(k) for name, k in key.keys.items()})
    elif kind == "tables":
        out = {"type": "array", "items": _table(key.keys), **({"minItems": 1} if key.required else {})}
    elif kind == "named":
        out = {"type": "object", "additionalProperties": _table(key.keys)}
    elif kind == "geometry":
        out = {"anyOf": [{"type": "string", "description": "a file name, relative to this file"}, _table(key.keys)]}
    else:
        raise ValueError(f"no JSON Schema for a key of kind {kind!r}")
    out = {"description": _description(key), **out}
    if key.si_unit is not None:
        out["x-unit"] = key.si_unit
    if key.plausible is not None:
        out["x-plausible"] = list(key.plausible)
    if key.defaults_from is not None:
        out["x-defaults-from"] = key.defaults_from
    if key.default is not None and kind not in ("section", "tables", "named"):
        out["default"] = key.default
    return out


def _without_default(key: Key) -> Key:
    from dataclasses import replace

    return replace(key, default=None)


def _description(key: Key) -> str:
    unit = unit_text(key.si_unit)
    text = key.help + (f" [{unit}]" if unit else "")
    if key.defaults_from is not None:
        text += f"; each key not given is taken from [{key.defaults_from}]"
    if key.plausible is not None:
        low, high = far_range(key.plausible)
        text += (f"; plausible {key.plausible[0]:g} to {key.plausible[1]:g} {unit} (outside: a warning; beyond "
                 f"{low:g} to {high:g} {unit}: an error)").replace("  ", " ").replace(" )", ")")
    return text


# --- the Markdown reference ----------------------------------------------------------------------------------

def markdown(kinds=tuple(LAYOUTS)) -> str:
    """The Markdown reference of the files of ``kinds``: the sections that every model kind among them shares,
    then each kind's own, one table per section (nested tables and arrays of tables after their parent); a
    nested table whose keys are a top-level section's is a pointer to that section."""
    lines = [f"<!-- generated by `{COMMAND}` from the readers' key tables; do not edit by hand -->",
             "# Model files", "",
             f"Generated by `{COMMAND}` from the key tables that the readers validate against "
             "(`src/antiresonance/io`), so it cannot drift from them; `antiresonance schema KIND` prints the same "
             "as a JSON Schema (draft 2020-12).", "",
             "Conventions: SI units. A key with a unit also takes a quantity string (`\"50 mm\"`, `\"211 GPa\"`, "
             "`\"0.03 Pa*s\"`); a speed is a number in rad/s or a string with a unit (`\"7200 rpm\"`, `\"120 Hz\"`: "
             "revolutions per second); angles carry `_deg`. Unknown keys and sections are errors; a value outside "
             "*allowed* is an error naming the key, one outside its plausible range a warning, one more than "
             f"{_short(FAR)}× beyond it an error naming the key and the range. "
             "`--set KEY=VALUE` overrides any key before validation. What couples keys (exactly one of two, "
             "one speed above another) is said under *meaning* and checked when the file is read.", ""]
    models = [kind for kind in kinds if kind != "bearing"]
    shared = {name: key for name, key in LAYOUTS[models[0]].items()
              if len(models) > 1 and all(LAYOUTS[kind].get(name) is key for kind in models)} if models else {}
    groups = ([(f"Sections of every model file ({', '.join(f'`{kind}`' for kind in models)})", shared, models)]
              if shared else [])
    groups += [(f"`{kind}`: {TITLES[kind]}", {name: key for name, key in LAYOUTS[kind].items() if name not in shared},
                [kind]) for kind in kinds]
    owners = {}  # id of a table of keys → where it is documented in full (its first top-level section)
    for _, layout, group_kinds in groups:
        for name, key in layout.items():
            owners.setdefault(id(key.keys), (_header(name, key), group_kinds))
    for title, layout, group_kinds in groups:
        lines += [f"## {title}", ""]
        for name, key in layout.items():
            lines += _section(name, key, _header(name, key), owners, group_kinds)
    return "\n".join(lines).rstrip() + "\n"


def _header(path: str, key: Key) -> str:
    return {"tables": f"[[{path}]]", "named": f"[{path}.NAME]"}.get(key.kind, f"[{path}]")


def _section(path: str, key: Key, title: str, owners: dict, kinds: list[str]) -> list[str]:
    """The table of ``key``'s keys under ``title`` (``[path]``, ``[[path]]``, ``[path.NAME]``), then those of
    its nested tables; a table whose keys a top-level section documents points there."""
    owner, owner_kinds = owners[id(key.keys)]
    if owner != title:
        where = f"`{owner}`" + (" above" if set(kinds) <= set(owner_kinds) else f" of a {' or '.join(owner_kinds)} file")
        return [f"### `{title}`", "", f"{_sentence(key.help)} The keys of {where}"
                + (f", each not given taken from `[{key.defaults_from}]`" if key.defaults_from else "") + ".", ""]
    lines = [f"### `{title}`", "", _sentence(key.help), "",
             "| key | unit | default | allowed | meaning |", "| --- | --- | --- | --- | --- |"]
    nested = []
    for name, child in key.keys.items():
        allowed = (" \\| ".join(f'`"{kind}"`' for kind in kinds) if (path, name) == ("model", "type")
                   else _allowed(child))
        lines.append(f"| `{name}` | {unit_text(child.si_unit)} | {_default(child, key)} | {allowed} | "
                     f"{_meaning(child)} |")
        if child.keys is not None:
            nested.append((name, child))
    lines.append("")
    for name, child in nested:
        inner = f"{path}.{name}"
        owners.setdefault(id(child.keys), (_header(inner, child), kinds))
        lines += _section(inner, child, _header(inner, child), owners, kinds)
    return lines


def _sentence(text: str) -> str:
    text = _cell(text)
    return text[:1].upper() + text[1:] + ("" if text.endswith(".") else ".") if text else ""


def _default(key: Key, parent: Key) -> str:
    if key.required:
        return "required"
    if parent.defaults_from is not None:
        return f"`[{parent.defaults_from}]`'s"
    if key.default is None or key.kind in ("tables", "named", "section"):
        return "—"
    return f"`{_toml(key.default)}`"


def _toml(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, float) and math.isfinite(value):
        return _short(value)
    return str(value)


def _short(value: float) -> str:
    """``2.1e11`` rather than ``2.1e+11`` or ``210000000000.0``; exact (a TOML float that reads back equal)."""
    text = f"{value:g}" if float(f"{value:g}") == value else repr(value)
    return text.replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


KIND_WORDS = {"number": "number", "speed": "speed", "integer": "integer", "string": "string", "names": "list of names",
              "boolean": "true or false", "list": "list of numbers", "matrix": "2×2 matrix", "rows": "rows",
              "section": "table", "tables": "array of tables", "named": "named tables",
              "geometry": "file name or table"}


def _allowed(key: Key) -> str:
    words = KIND_WORDS[key.kind]
    if key.choices:
        return " \\| ".join(f'`"{choice}"`' for choice in key.choices)
    if key.kind == "list" and key.size is not None:
        words = f"list of {key.size} numbers"
    if key.kind == "rows":
        words = f"rows of {key.size} numbers" if key.size else words
        return words + (f", first {key.bounds}" if key.bounds else "")
    if key.bounds is None:
        return words
    bounds = key.bounds if key.bounds[0] in "[(" else key.bounds
    return f"{words}, {'each ' if key.kind == 'list' else ''}{'in ' if bounds[0] in '[(' else ''}{bounds}"


def _meaning(key: Key) -> str:
    text = _cell(key.help)
    if key.plausible is not None:
        low, high = far_range(key.plausible)
        unit = unit_text(key.si_unit)
        text += (f" (plausible {_short(key.plausible[0])} to {_short(key.plausible[1])} {unit}: outside, a warning; "
                 f"beyond {_short(low)} to {_short(high)} {unit}, an error)").replace(" :", ":").replace(" ,", ",")
    return text


def _cell(text: str) -> str:
    """``text`` safe in a Markdown table cell."""
    return text.replace("|", "\\|").replace("\n", " ")
