"""The file formats from one source (issue 11): the JSON Schema and docs/model-files.md are generated from the key
tables the readers validate against, the shipped files pass the schema, and what a reader refuses for a bad key
or an out-of-range value the schema refuses too, at the same key."""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path

import jsonschema  # the test extra
import pytest
from conftest import ROOT

from antiresonance.errors import InputError
from antiresonance.io.bearing_file import parse_bearing
from antiresonance.io.json_schema import COMMAND, LAYOUTS, json_schema, markdown
from antiresonance.io.model_file import build
from antiresonance.io.schema import Key, interval

SHIPPED = sorted([*ROOT.glob("examples/*.toml"), *(ROOT / "src" / "antiresonance" / "data").glob("*.toml")])
EXAMPLES = {"jeffcott": ROOT / "examples" / "jeffcott.toml", "shaft_line": ROOT / "examples" / "turbine.toml",
            "bearing": ROOT / "examples" / "bearing_table2_1.toml"}


def load(path: Path) -> dict:
    with open(path, "rb") as handle:
        return tomllib.load(handle)


def validator(kind: str):
    schema = json_schema(kind)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def schema_errors(kind: str, data: dict) -> list[str]:
    """The dotted key paths (``segment[0].length``) that the schema blames in ``data``."""
    out = []
    for error in validator(kind).iter_errors(data):
        path = ""
        for part in error.absolute_path:
            path += f"[{part}]" if isinstance(part, int) else (f".{part}" if path else part)
        if error.validator == "additionalProperties":  # the unknown key is in the message, not the path
            extra = error.message.split("'")[1]
            path = f"{path}.{extra}" if path else extra
        elif error.validator == "required":
            missing = error.message.split("'")[1]
            path = f"{path}.{missing}" if path else missing
        out.append(path)
    return out


def reader(kind: str, data: dict) -> None:
    """The reader of ``kind`` (building the model: files it names are relative to examples/)."""
    if kind == "bearing":
        parse_bearing(data)
    else:
        build(data, ROOT / "examples")


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_file_passes_the_schema_of_its_kind(path):
    data = load(path)
    kind = data["model"]["type"]
    assert schema_errors(kind, data) == []


def test_the_schema_is_the_readers_key_tables():
    """Every key of every table the readers check is a property with its unit, default, bounds and choices; no
    property is anything else; unknown keys are refused at every level."""
    def walk(keys: dict[str, Key], schema: dict, where: str, inherited: bool = False):
        assert schema["additionalProperties"] is False, where
        assert set(schema["properties"]) == set(keys), where
        for name, key in keys.items():
            prop = schema["properties"][name]
            assert key.help in prop["description"], f"{where}.{name}"
            assert prop.get("x-unit") == key.si_unit, f"{where}.{name}"
            if key.default is not None and key.kind not in ("section", "tables", "named"):
                assert prop.get("default") == (None if inherited else key.default), f"{where}.{name}"
            if key.choices:
                assert prop["enum"] == list(key.choices), f"{where}.{name}"
            if key.required:
                assert name in schema["required"], f"{where}.{name}"
            nested = {"section": lambda p: p, "tables": lambda p: p["items"], "named": lambda p: p["additionalProperties"],
                      "geometry": lambda p: p["anyOf"][1]}.get(key.kind)
            if nested is not None:
                walk(key.keys, nested(prop), f"{where}.{name}", key.defaults_from is not None)

    for kind, layout in LAYOUTS.items():
        schema = json_schema(kind)
        assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
        walk(layout, schema, kind)
        assert schema["properties"]["model"]["properties"]["type"]["const"] == kind


def test_bounds_become_json_schema_limits():
    schema = json_schema("jeffcott")["properties"]
    eps = schema["excitation"]["properties"]["eps"]
    assert (eps["minimum"], eps["exclusiveMaximum"]) == (0, 1) and "maximum" not in eps
    factor = schema["solver"]["properties"]["stability_factor"]
    assert (factor["exclusiveMinimum"], factor["maximum"]) == (0, 2.5)
    points = schema["response"]["properties"]["points"]
    assert (points["type"], points["minimum"], points["maximum"]) == ("integer", 3, 1000000)
    mass = schema["rotor"]["properties"]["disc_mass"]
    assert mass["x-unit"] == "kg" and mass["anyOf"][0] == {"type": "number", "exclusiveMinimum": 0}
    assert schema["rotor"]["required"] == ["disc_mass", "journal_mass"]
    assert interval("[1e-15, 1e-3)") == interval("[1e-15,0.001)")
    with pytest.raises(ValueError):
        Key("number", "x", bounds="between 0 and 1")


def test_quantity_strings_pass_where_a_key_has_a_unit_and_nowhere_else():
    data = load(EXAMPLES["shaft_line"])
    data["segment"][0]["length"] = "300 mm"
    data["rotor"]["nominal_speed"] = "6685 rpm"
    data["bearing"][0]["stiffness"] = [["1 GN/m", 0.0], [0.0, "1e9"]]
    data["bearing"][0]["damping"] = [[1e6, 0.0], [0.0, 1e6]]
    data["bearing"][0].pop("coefficients")
    data["bearing"][0].pop("extrapolate", None)
    assert schema_errors("shaft_line", data) == []
    reader("shaft_line", data)
    data["segment"][0]["divisions"] = "3"  # no unit: an integer only
    assert schema_errors("shaft_line", data) == ["segment[0].divisions"]


def _set(data: dict, path: str, value):
    out = copy.deepcopy(data)
    node, parts = out, path.replace("]", "").replace("[", ".").split(".")
    for part in parts[:-1]:
        node = node[int(part)] if part.isdigit() else node.setdefault(part, {})
    if value is DELETE:
        node.pop(parts[-1])
    else:
        node[parts[-1]] = value
    return out


DELETE = object()
REFUSED = [  # (kind, key path, bad value) that the reader refuses naming the key path
    ("jeffcott", "rotor.disk_mass", 5000.0),  # unknown key
    ("jeffcott", "rotor.disc_mass", -5.0),
    ("jeffcott", "rotor.disc_mass", DELETE),  # required
    ("jeffcott", "excitation.eps", 1.0),
    ("jeffcott", "excitation.waveform", "sawtooth"),
    ("jeffcott", "solver.stability_factor", 3.0),
    ("jeffcott", "response.points", 2),
    ("jeffcott", "runup.acceleration", 0.0),
    ("jeffcott", "bearing.damping", [[1.0, 2.0]]),
    ("jeffcott", "extra", {"x": 1}),  # unknown section
    ("shaft_line", "segment[0].length", 0.0),
    ("shaft_line", "segment[0].lenght", 0.3),
    ("shaft_line", "segment[0].divisions", 0),
    ("shaft_line", "rotor.poisson_ratio", 0.5),
    ("shaft_line", "added_mass[0].mass", -1.0),
    ("shaft_line", "bearing[0].stifness", 1.0),
    ("shaft_line", "bearing[0].extrapolate", "cubic"),
    ("shaft_line", "bearing[0].interpolation", "spline"),
    ("shaft_line", "bearing[0].coefficients", [[-32.0] + [1.0] * 8]),
    ("shaft_line", "bearing[0].coefficients", [[32.0] + [1.0] * 7]),
    ("shaft_line", "unbalance[0].station", DELETE),
    ("bearing", "bearing.clearance", -1e-4),
    ("bearing", "bearing.geometry", "elliptic"),
    ("bearing", "bearing.arcs", 9),
    ("bearing", "grid.n_theta", 10),
    ("bearing", "grid.tol", 1e-2),
    ("bearing", "load.force", [1.0, 2.0, 3.0]),
    ("bearing", "pad_motion.amplitudes", [0.5, 1.0]),
    ("bearing", "speeds.count", 1),
]


@pytest.mark.parametrize("kind, key, value", REFUSED, ids=[f"{k}-{p}" for k, p, _ in REFUSED])
def test_what_a_reader_refuses_the_schema_refuses_at_the_same_key(kind, key, value):
    data = _set(load(EXAMPLES[kind]), key, value)
    with pytest.raises(InputError) as error:
        reader(kind, data)
    assert error.value.key.startswith(key), error.value
    assert any(path.startswith(key) for path in schema_errors(kind, data)), schema_errors(kind, data)


def _bounded_keys():
    """(kind, section, key name, Key) of every bounded number of a top-level section of the three layouts."""
    return [(kind, name, key_name, key) for kind, layout in LAYOUTS.items() for name, section in layout.items()
            if section.kind == "section" for key_name, key in section.keys.items()
            if key.interval is not None and key.kind in ("number", "integer", "speed")]


def _outside(key: Key) -> list:
    """Values just outside ``key``'s bounds, at each end it has."""
    bounds, out = key.interval, []
    for end, inwards in ((bounds.low, -1), (bounds.high, 1)):
        if end is not None:
            step = 1 if key.kind == "integer" else max(abs(end), 1.0) * 1e-9
            is_open = bounds.low_open if inwards < 0 else bounds.high_open
            value = end if is_open else end + inwards * step
            out.append(int(value) if key.kind == "integer" else float(value))
    return out


@pytest.mark.parametrize("kind, section, name, key", _bounded_keys(),
                         ids=[f"{k}-{s}.{n}" for k, s, n, _ in _bounded_keys()])
def test_every_bound_refuses_alike_in_reader_and_schema(kind, section, name, key):
    """For every bounded key of a top-level section: just outside each end is refused by the reader and by the
    schema, naming that key; so the documented range is the one enforced."""
    for value in _outside(key):
        data = _set(load(EXAMPLES[kind]), f"{section}.{name}", value)
        if (section, name) == ("speeds", "speed"):  # speed excludes start/stop
            data["speeds"] = {"speed": value}
        with pytest.raises(InputError) as error:
            reader(kind, data)
        assert error.value.key == f"{section}.{name}", (value, error.value)
        assert f"{section}.{name}" in schema_errors(kind, data), value
        assert math.isfinite(value)


def test_the_committed_reference_is_the_generated_one():
    """docs/model-files.md cannot drift from the key tables: regenerate it with the command it names."""
    committed = (ROOT / "docs" / "model-files.md").read_text(encoding="utf-8")
    assert committed == markdown(), f"docs/model-files.md is stale: run `{COMMAND}`"
    assert COMMAND in committed.splitlines()[0]


def test_the_reference_has_a_row_for_every_key_with_its_unit_default_and_range():
    text = markdown()
    assert "| `eps` |  | `0` | number, in [0, 1) | stiffness modulation depth ε_K |" in text
    assert "| `youngs_modulus` | Pa | `2.1e11` | number, > 0 |" in text
    assert ("| `disc_mass` | kg | required | number, > 0 | disc mass m_d (plausible 0.001 to 1e6 kg: outside, a warning; "
            "beyond 1e-12 to 1e15 kg, an error) |") in text
    assert '| `extrapolate` |  | — | `"error"` \\| `"hold"` \\| `"linear"` |' in text
    assert '| `interpolation` |  | — | `"linear"` \\| `"pchip"` |' in text
    assert "### `[[bearing.pad]]`" in text and "### `[materials.NAME]`" in text
    assert text.count("### `[excitation]`") == 1  # shared sections once, for both model kinds
    for kind, layout in LAYOUTS.items():
        for name in layout:
            assert f"[{name}" in text, (kind, name)
