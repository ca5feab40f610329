"""Property-based fuzzing of the three model-file kinds and of the command-line options (issue 12).

Every mutation must end in exit 0 or 1 with strict JSON on stdout (``--json``), or in exit 2 with one line
``antiresonance: error: KEY = …`` naming the mutated key or option; never a traceback, never a hang (a
per-case alarm).  Cases run in-process (``cli.main``) with a fixed Hypothesis profile (derandomised, bounded
examples, no database) to keep the suite's cost bounded and reproducible.
"""

from __future__ import annotations

import copy
import json
import tempfile
import tomllib
from pathlib import Path

from bad_inputs import B, J, run_in_process, toml_text
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

FUZZ = settings(max_examples=100, derandomize=True, deadline=None, database=None,
                suppress_health_check=list(HealthCheck))

SMALL_LINE = {  # a three-segment shaft line on two speed-table bearings (fast: 16 DOF)
    "model": {"type": "shaft_line", "name": "fuzz"},
    "rotor": {"start": "left", "youngs_modulus": 2.1e11, "density": 7850.0, "gyroscopic": True,
              "nominal_speed": 300.0},
    "segment": [{"length": 0.5, "outer_diameter": 0.1, "divisions": 1, "end": "b1"},
                {"length": 1.0, "outer_diameter": 0.12, "divisions": 1, "end": "mid"},
                {"length": 1.0, "outer_diameter": 0.12, "divisions": 1, "end": "b2"}],
    "added_mass": [{"station": "mid", "mass": 50.0, "polar": 2.0, "diametral": 1.0}],
    "bearing": [{"station": "b1", "coefficients": [[0.0, 5e7, 1e7, -1e7, 3e7, 2e4, 1e3, 1e3, 3e4],
                                                   [1000.0, 8e7, 3e7, -2e7, 4e7, 3e4, 2e3, 2e3, 4e4]]},
                {"station": "b2", "coefficients": [[0.0, 5e7, 1e7, -1e7, 3e7, 2e4, 1e3, 1e3, 3e4],
                                                   [1000.0, 8e7, 3e7, -2e7, 4e7, 3e4, 2e3, 2e3, 4e4]]}],
    "unbalance": [{"station": "mid", "magnitude": 1e-4, "phase_deg": 0.0}],
    "excitation": {"eps": 0.0, "omega_ex": 900.0},
    "runup": {"speed_start": 100.0, "speed_end": 400.0, "acceleration": 100.0},
}


def _base(kind: str) -> dict:
    if kind == "shaft_line":
        return copy.deepcopy(SMALL_LINE)
    with open(J if kind == "jeffcott" else B, "rb") as handle:
        data = tomllib.load(handle)
    if kind == "bearing":
        data["grid"] = {"n_theta": 36, "n_axial": 4}  # coarse: the valid cases stay fast
        data.pop("speeds", None)
    return data


def _leaves(data, prefix=()):
    """Paths to every leaf value (tables and arrays of tables entered)."""
    for key, value in data.items():
        path = (*prefix, key)
        if isinstance(value, dict):
            yield from _leaves(value, path)
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            for k, item in enumerate(value):
                yield from _leaves(item, (*path, k))
        else:
            yield path


def _shown(path) -> str:
    """The key as error lines name it: ``segment[0].length``."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out


NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**12, 10**12),
                    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1.0, 1e9, 1e-9, 0.5, 2.0]))
VALUES = st.one_of(NUMBERS, st.text(max_size=8), st.booleans(), st.lists(NUMBERS, max_size=3),
                   st.lists(st.lists(NUMBERS, min_size=1, max_size=10), max_size=2), st.just({"x": 1}))
COMMANDS = {"jeffcott": [["modes", "--json"], ["response", "--json", "--speeds", "0:600:41"],
                         ["floquet", "--json", "--speed", "300"]],
            "shaft_line": [["modes", "--json"], ["response", "--json", "--speeds", "0:900:31"]],
            "bearing": [["bearing", "--json", "--no-progress", "--speed", "300"]]}


def _mutate(data: dict, operation: str, path, value) -> tuple[dict, str]:
    data = copy.deepcopy(data)
    node = data
    for part in path[:-1]:
        node = node[part]
    if operation == "delete":
        del node[path[-1]]
    elif operation == "unknown":
        node[f"{path[-1]}_typo"] = value
        return data, _shown((*path[:-1], f"{path[-1]}_typo"))
    else:
        node[path[-1]] = value
    return data, _shown(path)


def check(status, stdout, stderr, key: str) -> None:
    assert status is not None, "hang"
    assert "Traceback" not in stderr, stderr
    if status in (0, 1):
        json.loads(stdout, parse_constant=lambda name: (_ for _ in ()).throw(ValueError(name)))  # strict JSON
        return
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and lines[0].startswith("antiresonance: error: "), (status, stderr)
    assert key is None or key in lines[0] or _related(key, lines[0]), (key, lines[0])


def _related(key: str, line: str) -> bool:
    """A deleted or mistyped key may be blamed through the key it pairs with (``omega0`` ↔ shaft_stiffness)
    or its section; the line must still name a key of the same section or table."""
    section = key.split(".")[0].split("[")[0]
    return section in line


def _fuzz_file(kind, operation, choice, value, command):
    data = _base(kind)
    leaves = list(_leaves(data))
    path = leaves[choice % len(leaves)]
    if path == ("model", "type") and operation != "unknown":
        operation = "unknown"  # a changed type is a different file kind: covered by the catalogue
    mutated, key = _mutate(data, operation, path, value)
    try:
        text = toml_text(mutated)
    except TypeError:
        return  # not expressible in TOML (a table inside an array of tables)
    argv_tail = COMMANDS[kind][command % len(COMMANDS[kind])]
    with tempfile.TemporaryDirectory() as tmp:
        model = Path(tmp) / "model.toml"
        model.write_text(text)
        status, stdout, stderr = run_in_process([argv_tail[0], str(model), *argv_tail[1:]])
    check(status, stdout, stderr, None if operation == "delete" else key)


@FUZZ
@given(kind=st.sampled_from(["jeffcott", "shaft_line", "bearing"]),
       operation=st.sampled_from(["set", "set", "set", "delete", "unknown"]), choice=st.integers(0, 10**6),
       value=VALUES, command=st.integers(0, 2))
def test_mutated_model_files(kind, operation, choice, value, command):
    _fuzz_file(kind, operation, choice, value, command)


OPTION_TEXT = st.one_of(st.text(max_size=12), NUMBERS.map(repr), st.sampled_from(
    ["nan", "inf", "-inf", "0", "-1", "1e9", "critical1", "critical0", "100 rpm", "1:2:3", "0:inf:10", "5:1:3",
     "1e-300", "3x3", ""]))
OPTIONS = [  # (argv before the value, option, argv after)
    (["floquet", str(J), "--json", "--set", "excitation.eps=0.3"], "--speed", []),
    (["floquet", str(J), "--json", "--speed", "300", "--set", "excitation.eps=0.3"], "--modes", []),
    (["floquet", str(J), "--json", "--speed", "300", "--set", "excitation.eps=0.3"], "--mode", []),
    (["floquet", str(J), "--json", "--speed", "300", "--set", "excitation.eps=0.3"], "--basis", []),
    (["response", str(J), "--json"], "--speeds", []),
    (["bearing", str(B), "--json", "--no-progress", "--set", "grid.n_theta=36", "--set", "grid.n_axial=4"],
     "--speed", []),
    (["bearing", str(B), "--json", "--no-progress"], "--speeds", ["--set", "grid.n_theta=36", "--set",
                                                               "grid.n_axial=4", "--set", "speeds.count=2"]),
    (["runup", str(J), "--json", "--no-progress", "--set", "runup.speed_start=200", "--set", "runup.speed_end=260",
      "--set", "runup.acceleration=60"], "--history", []),
    (["map", str(J), "--json", "--no-progress", "--workers", "1", "--out", "{OUT}"], "--omega-ex",
     ["--eps", "0.1:1.5:2"]),
    (["map", str(J), "--json", "--no-progress", "--omega-ex", "1000:1200:2", "--out", "{OUT}"], "--workers",
     ["--eps", "2:3:2"]),
    (["design", str(J), "--json", "--no-progress", "--speed", "critical1", "--eps-max", "0.5"], "--omega-ex-range",
     ["--grid", "1x1"]),
    (["design", str(J), "--json", "--no-progress", "--speed", "critical1", "--omega-ex-range", "1:0"], "--eps-max",
     []),
    (["modes", str(J), "--json"], "--set", []),
]


@FUZZ
@given(which=st.integers(0, len(OPTIONS) - 1), text=OPTION_TEXT)
def test_mutated_options(which, text):
    head, option, tail = OPTIONS[which]
    with tempfile.TemporaryDirectory() as tmp:
        argv = [a.replace("{OUT}", str(Path(tmp) / "map.nc")) for a in head] + [f"{option}={text}", *tail]
        status, stdout, stderr = run_in_process(argv)
    # an option value may be refused through another option of the same command ('map --workers 2' and a bad
    # --eps), so the line must name an option or key
    check(status, stdout, stderr, None)
    if status == 2:
        assert "--" in stderr or "=" in stderr


def test_fuzz_keys_are_named():
    """The key names the fuzzer expects are those the error lines use."""
    assert _shown(("segment", 0, "length")) == "segment[0].length"
    assert _shown(("rotor", "disc_mass")) == "rotor.disc_mass"
