"""The catalogue of bad inputs of issue 12: every case must end in exit 2 with ONE line on stderr,
``antiresonance: error: KEY = VALUE: allowed…``, naming the key or option it blames.

Each case is ``(class, argv, key)``: ``argv`` may hold the placeholders of :func:`fixtures` (``{J}``
Jeffcott, ``{T}`` turbine, ``{B}`` bearing file, ``{DIR}`` a directory, ``{FILE}`` a regular file, …), and
``key`` is a text the error line must contain.  Model files mutated beyond what ``--set`` can reach (arrays of
tables) are written by :func:`fixtures` from :data:`MUTANTS`.

``python tests/commands/bad_inputs.py`` runs every case as a subprocess (with a timeout, so that a hang shows)
and prints the outcome per class; the test module ``test_bad_inputs.py`` runs them in-process.
"""

from __future__ import annotations

import copy
import math
import os
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
J, T, B = (ROOT / "examples" / name for name in ("jeffcott.toml", "turbine.toml", "bearing_table2_1.toml"))


def toml_text(data: dict) -> str:
    """A minimal TOML writer (tables, arrays of tables, numbers incl. nan/inf, strings, booleans, lists)."""

    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, float):
            if math.isnan(v):
                return "nan"
            if math.isinf(v):
                return "inf" if v > 0 else "-inf"
            return repr(v)
        if isinstance(v, int):
            return str(v)
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        raise TypeError(v)

    def table(prefix, mapping, lines):
        plain = {k: v for k, v in mapping.items() if not isinstance(v, dict)
                 and not (isinstance(v, list) and v and all(isinstance(x, dict) for x in v))}
        if prefix and (plain or not mapping):
            lines.append(f"[{prefix}]")
        for k, v in plain.items():
            lines.append(f"{k} = {value(v)}")
        for k, v in mapping.items():
            name = f"{prefix}.{k}" if prefix else k
            if isinstance(v, dict):
                table(name, v, lines)
            elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
                for item in v:
                    lines.append(f"[[{name}]]")
                    for ik, iv in item.items():
                        if isinstance(iv, dict):
                            raise TypeError("nested table in an array of tables")
                        lines.append(f"{ik} = {value(iv)}")

    lines: list[str] = []
    table("", data, lines)
    return "\n".join(lines) + "\n"


def _load(path):
    with open(path, "rb") as handle:
        return tomllib.load(handle)


def _turbine(edit):
    data = copy.deepcopy(_load(T))
    edit(data)
    return data


def _set(path, value):
    """An edit setting ``data[a][i][b] = value`` (ints index arrays of tables)."""
    def edit(data):
        node = data
        for part in path[:-1]:
            node = node[part]
        node[path[-1]] = value
    return edit


def _delete(name):
    return lambda data: data.pop(name)


ROW = [32.0, 3.5e9, 4.9e8, 2.3e8, 5.9e7, 2.3e7, 1.4e6, 1.4e6, 2.5e5]
MUTANTS = {  # name → (base file, edit) for mutations of arrays of tables
    "T_seg_length_nan": (T, _set(["segment", 0, "length"], math.nan)),
    "T_seg_length_0": (T, _set(["segment", 0, "length"], 0.0)),
    "T_seg_length_neg": (T, _set(["segment", 0, "length"], -0.3)),
    "T_seg_length_inf": (T, _set(["segment", 0, "length"], math.inf)),
    "T_seg_od_0": (T, _set(["segment", 1, "outer_diameter"], 0.0)),
    "T_seg_od_nan": (T, _set(["segment", 1, "outer_diameter"], math.nan)),
    "T_seg_id_big": (T, _set(["segment", 1, "inner_diameter"], 0.5)),
    "T_seg_id_neg": (T, _set(["segment", 1, "inner_diameter"], -0.01)),
    "T_seg_div_0": (T, _set(["segment", 0, "divisions"], 0)),
    "T_seg_div_neg": (T, _set(["segment", 0, "divisions"], -3)),
    "T_seg_div_float": (T, _set(["segment", 0, "divisions"], 2.5)),
    "T_seg_div_huge": (T, _set(["segment", 0, "divisions"], 1000000)),
    "T_seg_E_0": (T, _set(["segment", 0, "youngs_modulus"], 0.0)),
    "T_seg_E_inf": (T, _set(["segment", 0, "youngs_modulus"], math.inf)),
    "T_seg_rho_neg": (T, _set(["segment", 0, "density"], -7850.0)),
    "T_seg_rho_nan": (T, _set(["segment", 0, "density"], math.nan)),
    "T_seg_unknown": (T, _set(["segment", 0, "lenght"], 0.3)),
    "T_seg_end_dup": (T, _set(["segment", 1, "end"], "bearing1")),
    "T_no_segments": (T, _delete("segment")),
    "T_no_bearings": (T, _delete("bearing")),
    "T_brg_row_short": (T, _set(["bearing", 0, "coefficients"], [ROW[:8]])),
    "T_brg_row_long": (T, _set(["bearing", 0, "coefficients"], [ROW + [1.0]])),
    "T_brg_row_negspeed": (T, _set(["bearing", 0, "coefficients"], [[-32.0] + ROW[1:], ROW])),
    "T_brg_row_nan": (T, _set(["bearing", 0, "coefficients"], [ROW[:4] + [math.nan] + ROW[5:]])),
    "T_brg_row_inf": (T, _set(["bearing", 0, "coefficients"], [ROW[:2] + [math.inf] + ROW[3:]])),
    "T_brg_rows_empty": (T, _set(["bearing", 0, "coefficients"], [])),
    "T_brg_rows_dup": (T, _set(["bearing", 0, "coefficients"], [ROW, ROW])),
    "T_brg_rows_string": (T, _set(["bearing", 0, "coefficients"], "table")),
    "T_brg_station_unknown": (T, _set(["bearing", 0, "station"], "nowhere")),
    "T_brg_unknown_key": (T, _set(["bearing", 0, "stifness"], 1.0)),
    "T_mass_nan": (T, _set(["added_mass", 0, "mass"], math.nan)),
    "T_mass_neg": (T, _set(["added_mass", 0, "mass"], -1.0)),
    "T_mass_inf": (T, _set(["added_mass", 0, "mass"], math.inf)),
    "T_polar_neg": (T, _set(["added_mass", 0, "polar"], -1.0)),
    "T_mass_station": (T, _set(["added_mass", 0, "station"], "nowhere")),
    "T_unb_nan": (T, _set(["unbalance", 0, "magnitude"], math.nan)),
    "T_unb_neg": (T, _set(["unbalance", 0, "magnitude"], -1e-3)),
    "T_unb_phase_inf": (T, _set(["unbalance", 0, "phase_deg"], math.inf)),
    "T_unb_station": (T, _set(["unbalance", 0, "station"], "nowhere")),
    "T_segment_table": (T, _set(["segment"], {"length": 1.0})),
    # issue 21: magnitudes near the float limits, two bearings on one station, a redefined built-in material
    "T_seg_length_tiny": (T, _set(["segment", 0, "length"], 1e-300)),
    "T_seg_length_huge": (T, _set(["segment", 0, "length"], 1e300)),
    "T_seg_od_huge": (T, _set(["segment", 1, "outer_diameter"], 1e300)),
    "T_mass_huge": (T, _set(["added_mass", 0, "mass"], 1e300)),
    "T_polar_huge": (T, _set(["added_mass", 0, "polar"], 1e300)),
    "T_unb_huge": (T, _set(["unbalance", 0, "magnitude"], 1e300)),
    "T_brg_same_station": (T, _set(["bearing", 1, "station"], "bearing1")),
    "T_mat_steel": (T, _set(["materials"], {"steel": {"youngs_modulus": 2.0e11, "density": 7850.0}})),
    "T_mat_steel_nu": (T, _set(["materials"], {"steel": {"youngs_modulus": 2.1e11, "density": 7850.0,
                                                         "poisson_ratio": 0.29}})),
}

# (class, argv, key the one-line error must name)
CASES: list[tuple[str, list[str], str]] = []


def _add(cls, key, *argv):
    CASES.append((cls, list(argv), key))


# --- model keys through --set: non-finite, out of range, wrong type (jeffcott) ---------------------------
JEFFCOTT_BAD = {
    "rotor.disc_mass": ["nan", "inf", "-inf", "0.0", "-1.0", '"heavy"', "true", "[1, 2]"],
    "rotor.journal_mass": ["nan", "inf", "0.0", "-5.0", "1e-300", '"x"'],
    "rotor.omega0": ["nan", "inf", "0.0", "-240.0", '"fast"', '"240 furlongs"', '"inf rpm"', '"nan rad/s"'],
    "rotor.unbalance_eccentricity": ["nan", "inf", "-1e-6", '"x"'],
    "excitation.eps": ["nan", "inf", "-0.1", "1.0", "2.0", '"deep"'],
    "excitation.eps_c": ["nan", "-0.5", "1.5"],
    "excitation.omega_ex": ["nan", "inf", "-1.0", '"fast"', '"-5 rpm"'],
    "excitation.phase_c_deg": ["nan", "inf"],
    "excitation.waveform": ['"cosine"', "3"],
    "runup.speed_start": ["nan", "inf", "-1.0"],
    "runup.speed_end": ["nan", "inf", "-inf", "0.0", "-1.0"],
    "runup.acceleration": ["nan", "inf", "0.0", "-5.0"],
    "solver.points_per_period": ["nan", "inf", "4.0", "-1.0"],
    "solver.stability_factor": ["nan", "inf", "0.0", "3.0"],
    "solver.step": ["nan", "inf", "0.0", "-1e-3"],
    "response.points": ["nan", "2", "10000000", "-1", "1e3"],
    "bearing.clearance": ["nan", "inf", "0.0", "-4e-6", '"tight"'],
}
for key, values in JEFFCOTT_BAD.items():
    for value in values:
        _add("model key (--set, jeffcott)", key, "modes", "{J}", "--set", f"{key}={value}")
for key, value in (("bearing.damping", "[[nan, 0.0], [0.0, 1.0]]"), ("bearing.damping", "[[1.0, 2.0]]"),
                   ("bearing.damping", '"x"'), ("bearing.damping", "[[1e400, 0.0], [0.0, 1.0]]"),
                   ("bearing.stiffness_relative", "[[inf, 0.0], [0.0, 1.0]]"),
                   ("bearing.stiffness_relative", "[[1.0, 2.0], [3.0]]"), ("bearing.stiffness_relative", "5")):
    _add("model key (--set, jeffcott)", key, "modes", "{J}", "--set", f"{key}={value}")
_add("model key (--set, jeffcott)", "speed_start = 3000", "modes", "{J}", "--set", "runup.speed_start=3000.0")
_add("model key (--set, jeffcott)", "rotor.shaft_stiffness", "modes", "{J}", "--set", "rotor.shaft_stiffness=1e8")
_add("model key (--set, jeffcott)", "excitation.fourier_cos", "modes", "{J}", "--set", 'excitation.waveform="fourier"',
     "--set", "excitation.fourier_cos=[nan]")
_add("model key (--set, jeffcott)", "excitation.fourier_cos", "modes", "{J}", "--set", 'excitation.waveform="fourier"')
# ε > 0 with no excitation frequency: the modulation would be silently off
_add("model key (--set, jeffcott)", "excitation.omega_ex", "runup", "{J}", "--no-progress", "--set", "excitation.eps=0.5",
     "--set", "excitation.omega_ex=0.0")
_add("model key (--set, jeffcott)", "excitation.omega_ex", "floquet", "{J}", "--speed", "300", "--json",
     "--set", "excitation.omega_ex=0.0")
_add("model key (--set, jeffcott)", "excitation.omega_ex", "floquet", "{J}", "--speed", "300",
     "--set", "excitation.omega_ex=0.0", "--set", "excitation.eps=0.0")
# the disc mass that is blamed on the bearing
_add("model key (--set, jeffcott)", "rotor.disc_mass", "runup", "{J}", "--no-progress", "--set", "rotor.disc_mass=inf")
_add("model key (--set, jeffcott)", "rotor.disc_mass", "modes", "{J}", "--set", "rotor.disc_mass=1e308")

# --- unknown keys, tables, syntax -------------------------------------------------------------------------
for argv, key in ((["--set", "rotor.disk_mass=5.0"], "rotor.disk_mass"),
                  (["--set", "excitation.epsilon=0.1"], "excitation.epsilon"),
                  (["--set", "newsection.x=1"], "newsection"),
                  (["--set", 'model.type="jefcott"'], "model.type"),
                  (["--set", "model.type=3"], "model.type"),
                  (["--set", "rotor"], "--set"),
                  (["--set", "=5"], "--set"),
                  (["--set", "rotor..disc_mass=1"], "--set"),
                  (["--set", "rotor.disc_mass.x=1"], "rotor.disc_mass"),
                  (["--set", "rotor=5"], "rotor"),
                  (["--set", "excitation=[1, 2]"], "excitation")):
    _add("unknown key / --set syntax", key, "modes", "{J}", *argv)

# --- shaft-line files (mutated arrays of tables and --set) -------------------------------------------------
MUTANT_KEYS = {
    "T_seg_length_nan": "segment[0].length", "T_seg_length_0": "segment[0].length",
    "T_seg_length_neg": "segment[0].length", "T_seg_length_inf": "segment[0].length",
    "T_seg_od_0": "segment[1].outer_diameter", "T_seg_od_nan": "segment[1].outer_diameter",
    "T_seg_id_big": "segment[1].inner_diameter", "T_seg_id_neg": "segment[1].inner_diameter",
    "T_seg_div_0": "segment[0].divisions", "T_seg_div_neg": "segment[0].divisions",
    "T_seg_div_float": "segment[0].divisions", "T_seg_div_huge": "divisions",
    "T_seg_E_0": "segment[0].youngs_modulus", "T_seg_E_inf": "segment[0].youngs_modulus",
    "T_seg_rho_neg": "segment[0].density", "T_seg_rho_nan": "segment[0].density",
    "T_seg_unknown": "segment[0].lenght", "T_seg_end_dup": "segment", "T_no_segments": "segment",
    "T_no_bearings": "bearing", "T_brg_row_short": "bearing[0].coefficients",
    "T_brg_row_long": "bearing[0].coefficients", "T_brg_row_negspeed": "bearing[0].coefficients",
    "T_brg_row_nan": "bearing[0].coefficients", "T_brg_row_inf": "bearing[0].coefficients",
    "T_brg_rows_empty": "bearing[0].coefficients", "T_brg_rows_dup": "bearing[0]",
    "T_brg_rows_string": "bearing[0].coefficients", "T_brg_station_unknown": "bearing[0].station",
    "T_brg_unknown_key": "bearing[0].stifness", "T_mass_nan": "added_mass[0].mass", "T_mass_neg": "added_mass[0].mass",
    "T_mass_inf": "added_mass[0].mass", "T_polar_neg": "added_mass[0].polar", "T_mass_station": "added_mass[0].station",
    "T_unb_nan": "unbalance[0].magnitude", "T_unb_neg": "unbalance[0].magnitude",
    "T_unb_phase_inf": "unbalance[0].phase", "T_unb_station": "unbalance[0].station", "T_segment_table": "segment",
    "T_seg_length_tiny": "segment[0].length = 1e-300: far outside the plausible range",
    "T_seg_length_huge": "segment[0].length = 1e+300: far outside the plausible range",
    "T_seg_od_huge": "segment[1].outer_diameter = 1e+300: far outside", "T_mass_huge": "added_mass[0].mass = 1e+300",
    "T_polar_huge": "added_mass[0].polar = 1e+300", "T_unb_huge": "unbalance[0].magnitude = 1e+300",
    "T_brg_same_station": "bearing[1].station = 'bearing1'", "T_mat_steel": "materials.steel",
    "T_mat_steel_nu": "materials.steel",
}
for name, key in MUTANT_KEYS.items():
    _add("shaft-line file", key, "modes" if name != "T_no_bearings" else "runup", "{%s}" % name, "--no-progress"
         if name == "T_no_bearings" else "--json")
for key, values in {"rotor.density": ["nan", "-1.0", "inf"], "rotor.youngs_modulus": ["0.0", "nan", "inf"],
                    "rotor.gravity": ["nan", "-9.81"], "rotor.nominal_speed": ["nan", "-1.0", "inf"],
                    "rotor.gyroscopic": ["3"], "rotor.poisson_ratio": ["0.5", "-1.0", "nan"]}.items():
    for value in values:
        _add("shaft-line file", key, "modes", "{T}", "--set", f"{key}={value}")
# speeds beyond the bearing tables (tabulated to 1600 rad/s; the example file says extrapolate = "hold", so these
# cases ask for "error" and the refusal names the bearing)
NO_HOLD = ["--set", 'bearing[0].extrapolate="error"', "--set", 'bearing[1].extrapolate="error"']
_add("shaft-line file", "bearing", "runup", "{T}", "--no-progress", "--set", "runup.speed_end=3000.0", *NO_HOLD)
_add("shaft-line file", "bearing", "response", "{T}", "--speeds", "0:5000:50", *NO_HOLD)
_add("shaft-line file", "bearing", "floquet", "{T}", "--speed", "4000", "--set", "excitation.eps=0.1", *NO_HOLD)

# --- bearing files ----------------------------------------------------------------------------------------
BEARING_BAD = {
    "bearing.diameter": ["nan", "inf", "0.0", "-0.18"], "bearing.length": ["nan", "inf", "0.0", "-1.0"],
    "bearing.clearance": ["nan", "inf", "0.0", "-1e-4"], "bearing.viscosity": ["nan", "inf", "0.0", "-0.03"],
    "bearing.geometry": ['"round"'], "bearing.arcs": ["0", "9", "2.5"],
    "bearing.arc_deg": ["0.0", "360.0", "nan", "200.0"], "bearing.preload": ["1.0", "-0.1", "nan"],
    "bearing.displacement": ["nan", "inf"], "load.force": ["[nan, 0.0]", "[1.0]", '"x"', "[inf, 0.0]"],
    "speeds.start": ["nan", "-1.0", "inf"], "speeds.stop": ["nan"], "speeds.count": ["1", "100000", "2.5"],
    "grid.n_theta": ["4", "-1", "2.5", "1000000"], "grid.n_axial": ["1e9", "1000000000", "0"],
    "grid.tol": ["1e-300", "0.0", "nan", "1.0"],
}
for key, values in BEARING_BAD.items():
    for value in values:
        _add("bearing file", key, "bearing", "{B}", "--no-progress", "--set", f"{key}={value}")
for key, value in (("pad_motion.amplitudes", "[1.5]"), ("pad_motion.amplitudes", "[nan]"),
                   ("pad_motion.omega_ex", "[-1.0]"), ("pad_motion.phases", "2"), ("pad_motion.phases", "100000"),
                   ("pad_motion.sommerfeld", "0.0"), ("pad_motion.sommerfeld", "nan"),
                   ("pad_motion.omega_ex", "[inf]")):
    _add("bearing file", key, "bearing", "{B}", "--no-progress", "--pad-motion", "--set", "pad_motion.omega_ex=[500.0]",
         "--set", f"{key}={value}")

# --- command-line options -----------------------------------------------------------------------------------
for argv in (["pump"], ["Jeffcott"], [], ["--out", "{DIR}", "jeffcott"]):
    _add("option value", "--out" if "--out" in argv else "KIND", "schema", *argv)
_add("bearing file", "stop = 4.0", "bearing", "{B}", "--no-progress", "--set", "speeds.stop=4.0")
for value in ("nan", "inf", "-1", "critical0", "critical99", "fast", "100 furlongs", "-inf rpm"):
    _add("option value", "--speed", "floquet", "{J}", "--speed", value, "--set", "excitation.eps=0.3")
for value in ("0", "-1", "1000"):
    _add("option value", "--modes", "floquet", "{J}", "--speed", "300", "--modes", value, "--set", "excitation.eps=0.3")
for value in ("0", "99", "x"):
    _add("option value", "--mode", "floquet", "{J}", "--speed", "300", "--mode", value, "--set", "excitation.eps=0.3")
_add("option value", "--basis", "floquet", "{J}", "--speed", "300", "--basis", "eigen", "--set", "excitation.eps=0.3")
_add("option value", "--speed", "floquet", "{J}", "--set", "excitation.eps=0.3")  # required option missing
for value in ("nan", "inf", "-1", "0", "x", "1e-12"):
    _add("option value", "--history", "runup", "{J}", "--no-progress", "--history", value)
for value in ("0:inf:10", "nan:10:5", "10:5:5", "0:10:1", "0:10:x", "-5:10:3", "0:10", "0:10:1000000000"):
    _add("option value", "--speeds", "response", "{J}", "--speeds", value)
for value in ("nan", "-5", "0", "inf", "0:inf:10"):
    _add("option value", "--speed", "bearing", "{B}", "--no-progress", "--speed", value)
for value in ("0:inf:10", "nan:10:5", "10:5:5", "0:10:1", "a:b"):
    _add("option value", "--speeds", "bearing", "{B}", "--no-progress", "--speeds", value)
for value in ("nan", "0", "-1", "inf"):
    _add("option value", "--reference-speed", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2",
         "--reference-speed", value, "--figure", "{NEW}.png")
for value in ("-2", "nan", "1.5", "inf"):
    _add("option value", "--band-eps", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2", "--band-eps", value,
         "--figure", "{NEW}.png")
_add("option value", "--figure", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2", "--band-eps", "0.3")
_add("option value", "--reference-speed", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2",
     "--reference-speed", "300")
MAP = ["map", "{J}", "--no-progress", "--out", "{NEW}.nc"]
for value in ("0", "-1"):
    _add("option value", "--workers", *MAP, "--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--workers", value)
for argv, key in ((["--omega-ex", "0:10:5", "--eps", "0.1:0.5:3"], "--omega-ex"),
                  (["--omega-ex", "nan:1:3", "--eps", "0.1:0.5:3"], "--omega-ex"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0:1:5"], "--eps"),
                  (["--omega-ex", "1000:1400:3", "--eps", "-0.1:0.5:3"], "--eps"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--kind", "x"], "--kind"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--kind", "runup", "--output", "bogus"],
                   "--output"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--kind", "runup", "--operating-max", "-5"],
                   "--operating-max"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--kind", "runup", "--operating-max", "nan"],
                   "--operating-max"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--scheduler", "tcp://127.0.0.1:9"],
                   "--scheduler"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--scheduler", "nonsense://x"], "--scheduler"),
                  *((["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--scheduler", address], "--scheduler")
                    for address in ("", "x", "tcp://host", "tcp://:", "tcp://h:0")),
                  (["--omega-ex", "1000:1400:100000", "--eps", "0.1:0.5:10000"], "--allow-large"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--modes", "0"], "--modes"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--mode", "9"], "--mode"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--speed", "nan"], "--speed"),
                  (["--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--figure", "{DIR}"], "--figure")):
    _add("option value", key, *MAP, *argv)
_add("option value", "--out", "map", "{J}", "--no-progress", "--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3")
DESIGN = ["design", "{J}", "--no-progress", "--speed", "critical1"]
for argv, key in ((["--omega-ex-range", "5:1", "--eps-max", "0.5"], "--omega-ex-range"),
                  (["--omega-ex-range", "nan:10", "--eps-max", "0.5"], "--omega-ex-range"),
                  (["--omega-ex-range", "1:2:3", "--eps-max", "0.5"], "--omega-ex-range"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "-1"], "--eps-max"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "1.5"], "--eps-max"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "nan"], "--eps-max"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--grid", "2x8"], "--grid"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--grid", "axb"], "--grid"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--grid", "100000x10000"], "--allow-large"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--operating-max", "-5"], "--operating-max"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--operating-max", "inf"], "--operating-max"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--output", "bogus"], "--output"),
                  (["--omega-ex-range", "1000:1500", "--eps-max", "0.5", "--modes", "0"], "--modes")):
    _add("option value", key, *DESIGN, *argv)
_add("option value", "COMMAND", "frobnicate", "{J}")
for argv, key in ((["--divisions", "0"], "--divisions"), (["--acceleration", "nan"], "--acceleration"),
                  (["--out", "{DIR}"], "--out")):
    _add("option value", key, "convert", "{J}", *(["--out", "{NEW}.toml"] if "--out" not in argv else []), *argv)
_add("option value", "--jsn", "modes", "{J}", "--jsn")
for count in ("0", "-3", "x"):
    _add("option value", "--count", "modes", "{J}", "--count", count)

# --- resource guards (work and memory estimated before work starts) ----------------------------------------
for argv in (["runup", "{J}", "--no-progress", "--set", "solver.step=1e-12"],
             ["runup", "{J}", "--no-progress", "--set", "runup.speed_end=1e6"],
             ["runup", "{J}", "--no-progress", "--set", "runup.acceleration=1e-9"],
             ["runup", "{J}", "--no-progress", "--set", "excitation.omega_ex=1e6", "--set", "excitation.eps=0.2"],
             ["runup", "{T}", "--no-progress", "--set", "solver.step=1e-12"],
             ["runup", "{T}", "--no-progress", "--set", "runup.acceleration=1e-9"],
             ["floquet", "{J}", "--speed", "300", "--set", "excitation.omega_ex=1e-3", "--set", "excitation.eps=0.2"],
             ["bearing", "{B}", "--no-progress", "--speed", "300", "--set", "grid.n_theta=1000000"],
             ["bearing", "{B}", "--no-progress", "--speed", "300", "--set", "grid.n_theta=100000",
              "--set", "grid.n_axial=100000"],
             ["response", "{J}", "--speeds", "0:10:100000000"],
             ["modes", "{T_seg_div_huge}"]):
    key = next((a.split("=")[0] for a in argv if "=" in a), "--speeds" if "--speeds" in argv else "divisions")
    _add("resource guard", key, *argv)

# --- issue 21: quantities parsed, never evaluated; dimensionless units for dimensioned keys; repeats -------------
for value in ('"9**9**9 kg"', '"1/0 kg"', '"10**400 kg"', '"1e400 kg"', '"5000 %"', '"2*3 kg"', '"(1+1) kg"',
              '"1e308 Gg"', '"kg"', '"5 kg kg kg kg kg kg kg kg kg kg kg kg kg kg"'):
    _add("quantity string", "rotor.disc_mass", "modes", "{J}", "--set", f"rotor.disc_mass={value}")
for value in ('"240 rad"', '"240 %"', '"9**9 rpm"', '"1e999 rpm"'):
    _add("quantity string", "rotor.omega0", "modes", "{J}", "--set", f"rotor.omega0={value}")
for command in (["stability", "{J}", "--speeds", "0:10:3", "--speeds", "0:20:3"],
                ["response", "{J}", "--operating-range", "1:2", "--operating-range", "3:4"],
                ["runup", "{J}", "--history", "0.1", "--history", "0.2"],
                ["modes", "{J}", "--out", "{NEW}.nc", "--out", "{NEW}2.nc"]):
    _add("option given twice", next(a for a in command if a.startswith("--")), *command)

# --- issue 21: magnitudes far beyond a key's plausible range (more than 1e9 ×: no unit slip) are refused naming the
# key and the range, in a file and on the command line (speeds: 0.001 to 1e6 rad/s) ----------------------------
FAR = "far outside the plausible range"


def _far(key: str, value: str) -> str:
    """The start of the error line refusing ``key = value``: the key, the value as read, the words."""
    shown = repr(value.strip('"')) if value.startswith('"') else repr(float(value))
    return f"{key} = {shown}: {FAR}"


for key, value in (("rotor.disc_mass", "1e300"), ("rotor.journal_mass", "1e300"), ("rotor.omega0", "1e300"),
                   ("rotor.omega0", "1e-300"), ("rotor.omega0", '"1e300 rpm"'), ("rotor.unbalance_eccentricity", "1e300"),
                   ("bearing.clearance", "1e-300"), ("bearing.clearance", "1e300"), ("runup.speed_end", "1e300"),
                   ("excitation.omega_ex", "1e300"), ("operating.speed_max", "1e300")):
    extra = ["--set", "operating.speed_min=0.0"] if key.startswith("operating") else []
    _add("magnitude", _far(key, value), "modes", "{J}", "--set", f"{key}={value}", *extra)
_add("magnitude", _far("runup.amplitude_limit", "1e-300"), "runup", "{J}", "--no-progress", "--set",
     "runup.amplitude_limit=1e-300")
for key, value in (("bearing.diameter", "1e300"), ("bearing.length", "1e-300"), ("bearing.viscosity", "1e300"),
                   ("speeds.stop", "1e300"), ("pad_motion.speed", "1e300")):
    _add("magnitude", _far(key, value), "bearing", "{B}", "--no-progress", "--set", f"{key}={value}")
for argv, key in ((["response", "{J}", "--speeds", "0:1e300:10"], "--speeds"),
                  (["stability", "{J}", "--speeds", "0:1e300:5"], "--speeds"),
                  (["response", "{J}", "--speeds", "0:600:11", "--operating-range", "0:1e300"], "--operating-range"),
                  (["floquet", "{J}", "--speed", "1e300", "--set", "excitation.eps=0.1"], "--speed"),
                  (["floquet", "{J}", "--speed", "1e300 rpm", "--set", "excitation.eps=0.1"], "--speed"),
                  (["bearing", "{B}", "--no-progress", "--speed", "1e300"], "--speed"),
                  (["bearing", "{B}", "--no-progress", "--speeds", "100:1e300:3"], "--speeds"),
                  (["map", "{J}", "--no-progress", "--out", "{NEW}.nc", "--omega-ex", "1000:1400:3", "--eps",
                    "0.1:0.5:3", "--speed", "1e300"], "--speed")):
    _add("magnitude", key, *argv)

# --- issue 21: a geometry bearing's Reynolds grid is held to the film-cell limit when the model is loaded, before
# any film is solved (it hung past the limit) --------------------------------------------------------------------
FF = str(ROOT / "examples" / "ross_tutorial_fluid_film.toml")
for grid, key in (("n_theta=100000, n_axial=100", "bearing[0].grid.n_theta = 100000: asks for 1e+07 film cells"),
                  ("n_theta=72, n_axial=1000000", "bearing[0].grid.n_axial = 1000000"),
                  ("n_theta=30000", "bearing[0].grid.n_theta = 30000")):  # braces doubled: argv is formatted
    _add("resource guard", key, "modes", FF, "--set", f"bearing[0].grid={{{{{grid}}}}}")
_add("resource guard", "bearing[1].grid.n_theta", "stability", FF, "--set", "bearing[1].grid.n_theta=100000")

# --- files: model path, outputs -------------------------------------------------------------------------------
for path, key in (("{DIR}", "model file"), ("{BIN}", "model file"), ("{NEW}.toml", "model file"),
                  ("{EMPTY}", "model.type"), ("{GARBAGE_TOML}", "model file"), ("{FILE}/x.toml", "model file"),
                  ("/dev/zero", "model file"), ("{FIFO}", "model file"), ("{DEEP}", "model file")):
    _add("file", key, "modes", path)
    _add("file", key, "bearing", path, "--no-progress")
for command in (["modes", "{J}"], ["response", "{J}", "--speeds", "0:600:11"]):
    for out in ("{DIR}", "{FILE}/x.nc", "/proc/x.nc"):
        _add("file", "--out", *command, "--out", out)
for out in ("{FILE}", "{FILE}/sub", "/proc/x"):
    _add("file", "--out", "reproduce", "jeffcott", "--no-progress", "--out", out)
for out in ("{DIR}", "{FILE}/x.nc", "/proc/x.nc"):
    _add("file", "--out", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2", "--out", out)
for out in ("{DIR}", "{FILE}/x.png"):
    _add("file", "--figure", "bearing", "{B}", "--no-progress", "--speeds", "100:200:2", "--out", "{NEW}.nc",
         "--figure", out)
for out in ("{DIR}", "{FILE}/x.nc", "{EMPTY_NC}", "{TRUNC_NC}", "{GARBAGE_NC}", "{FOREIGN_NC}"):
    _add("file", "--out", "map", "{J}", "--no-progress", "--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3",
         "--out", out)


def fixtures(directory: Path) -> dict[str, str]:
    """Write the files the cases refer to under ``directory``; placeholder → path."""
    directory.mkdir(parents=True, exist_ok=True)
    paths = {"J": str(J), "T": str(T), "B": str(B)}
    (directory / "dir").mkdir(exist_ok=True)
    paths["DIR"] = str(directory / "dir")
    (directory / "file").write_text("a regular file\n")
    paths["FILE"] = str(directory / "file")
    (directory / "binary.toml").write_bytes(bytes(range(256)) * 4)
    paths["BIN"] = str(directory / "binary.toml")
    (directory / "empty.toml").write_text("")
    paths["EMPTY"] = str(directory / "empty.toml")
    (directory / "garbage.toml").write_text("[model\ntype = \n")
    if not (directory / "fifo.toml").exists():  # a FIFO nobody writes: reading it would block for ever
        os.mkfifo(directory / "fifo.toml")
    paths["FIFO"] = str(directory / "fifo.toml")
    (directory / "deep.toml").write_text("a = " + "[" * 5000 + "]" * 5000 + "\n")  # RecursionError in tomllib
    paths["DEEP"] = str(directory / "deep.toml")
    paths["GARBAGE_TOML"] = str(directory / "garbage.toml")
    (directory / "empty.nc").write_bytes(b"")
    paths["EMPTY_NC"] = str(directory / "empty.nc")
    (directory / "garbage.nc").write_bytes(b"\x89HDF\r\n\x1a\n" + os.urandom(64))
    paths["GARBAGE_NC"] = str(directory / "garbage.nc")
    source = ROOT / "tests" / "commands" / "data" / "truncated_store.nc"
    truncated = directory / "truncated.nc"
    if source.exists():
        truncated.write_bytes(source.read_bytes())
    else:  # a NetCDF file cut in half
        import numpy as np
        import xarray as xr

        xr.Dataset({"x": ("i", np.arange(1000.0))}).to_netcdf(directory / "whole.nc", engine="netcdf4")
        data = (directory / "whole.nc").read_bytes()
        truncated.write_bytes(data[: len(data) // 2])
    paths["TRUNC_NC"] = str(truncated)
    import numpy as np
    import xarray as xr

    foreign = directory / "foreign.nc"
    if not foreign.exists():
        xr.Dataset({"x": ("i", np.arange(3.0))}).to_netcdf(foreign, engine="netcdf4")
    paths["FOREIGN_NC"] = str(foreign)
    for name, (base, edit) in MUTANTS.items():
        data = copy.deepcopy(_load(base))
        edit(data)
        path = directory / f"{name}.toml"
        path.write_text(toml_text(data))
        paths[name] = str(path)
    return paths


def expand(argv: list[str], paths: dict[str, str], fresh: str) -> list[str]:
    """``argv`` with its placeholders replaced (``{NEW}``: a path that does not exist yet)."""
    return [a.format(**paths, NEW=fresh) if "{" in a else a for a in argv]


def outcome(returncode: int | None, stdout: str, stderr: str, key: str) -> str:
    """``clear``: exit 2 and one line naming the key; else ``traceback``, ``hang``, ``exit N`` or ``unclear``."""
    if returncode is None:
        return "hang"
    lines = [line for line in stderr.splitlines() if line.strip()]
    if "Traceback" in stderr:
        return "traceback"
    if returncode != 2:
        return f"exit {returncode}"
    if len(lines) == 1 and lines[0].startswith("antiresonance: error: ") and key in lines[0]:
        return "clear"
    return "unclear"


TIMEOUT_S = 60  # per case; every case is refused before any work, in well under a second when warm


class Hang(Exception):
    pass


def run_in_process(argv: list[str], timeout: float = TIMEOUT_S) -> tuple[int | None, str, str]:
    """(exit status or None on a hang, stdout, stderr) of ``antiresonance ARGV``; a traceback is kept in stderr."""
    import contextlib
    import io
    import signal

    from antiresonance import cli

    out, err = io.StringIO(), io.StringIO()

    def alarm(signum, frame):
        raise Hang()

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = cli.main(argv)
            except SystemExit as exit_:
                status = exit_.code if isinstance(exit_.code, int) else 2
    except Hang:
        return None, out.getvalue(), err.getvalue()
    except Exception as error:  # noqa: BLE001 - a traceback is the defect we are testing for
        import traceback

        return 99, out.getvalue(), err.getvalue() + "Traceback\n" + "".join(traceback.format_exception(error))
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return status, out.getvalue(), err.getvalue()


def main() -> None:  # pragma: no cover - the report's table
    import argparse
    import collections
    import subprocess
    import sys
    import tempfile
    from concurrent.futures import ThreadPoolExecutor

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=20.0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--verbose", action="store_true")
    parser.add_argument("--in-process", action="store_true", help="run each case by cli.main (with an alarm)")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        paths = fixtures(Path(tmp))

        def run(item):
            k, (cls, argv, key) = item
            fresh = str(Path(tmp) / f"new{k}")
            if options.in_process:
                status, stdout, stderr = run_in_process(expand(argv, paths, fresh), options.timeout)
                return cls, argv, key, outcome(status, stdout, stderr, key), stderr
            command = [sys.executable, "-m", "antiresonance.cli", *expand(argv, paths, fresh)]
            try:
                process = subprocess.run(command, capture_output=True, text=True, timeout=options.timeout,
                                         cwd=ROOT, stdin=subprocess.DEVNULL)
                return cls, argv, key, outcome(process.returncode, process.stdout, process.stderr, key), process.stderr
            except subprocess.TimeoutExpired:
                return cls, argv, key, "hang", ""

        with ThreadPoolExecutor(1 if options.in_process else options.jobs) as pool:
            results = list(pool.map(run, enumerate(CASES)))
    table = collections.defaultdict(collections.Counter)
    for cls, argv, key, result, stderr in results:
        table[cls][result] += 1
        if options.verbose and result != "clear":
            tail = stderr.strip().splitlines()[-1:] or [""]
            print(f"{result:10} {' '.join(argv)} [{key}] :: {tail[0][:160]}")
    print(f"{len(CASES)} cases")
    for cls, counts in table.items():
        print(f"{cls:32} {sum(counts.values()):4}  " + ", ".join(f"{k}: {v}" for k, v in counts.most_common()))


if __name__ == "__main__":
    main()
