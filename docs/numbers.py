"""The numbers the docs quote, where each comes from, and how it is written (``make docs``).

A number that a computation produces is written into the Markdown between two markers::

    <!-- numbers: BLOCK -->
    … text written by this script …
    <!-- /numbers -->

Each block is rendered from a *source*: the outputs of a reproduction (``results/<study>/…`` of ``make run``:
its summary tables, written by the study's own code) or the JSON of one CLI command (a small script).  What a
source gave last is kept in ``docs/numbers/<source>.json`` (committed), so the docs can be checked without
recomputing them:

    python docs/numbers.py write             # rewrite every block from the snapshots
    python docs/numbers.py refresh [SOURCE]  # recompute the sources (reproductions read results/: make run first)
    python docs/numbers.py check             # exit 1 when a block is not what its snapshot renders

``make docs`` runs the reproductions, refreshes every source and writes the blocks.  ``tests/test_docs.py``
checks every block against its snapshot (exactly), recomputes the command sources and compares them with
their snapshots (:data:`TOLERANCE`), and compares the reproduction snapshots with ``results/`` where
``make run`` has written them.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parents[1]
SNAPSHOTS = ROOT / "docs" / "numbers"
DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
BLOCK = re.compile(r"(<!-- numbers: (?P<name>[\w.-]+) -->\n)(?P<body>.*?)(<!-- /numbers -->)", re.S)
TOLERANCE = {"rel": 1e-6, "abs": 1e-12}  # recomputed command outputs against their snapshot (same code, any machine)
SNAPSHOT_DIGITS = 7  # significant digits a snapshot keeps: ARPACK's random start moves the 9th (the docs show ≤ 5)


@dataclass(frozen=True)
class Source:
    """Where a block's numbers come from: ``files`` of a reproduction's output folder, or one CLI command."""

    study: str | None = None
    files: tuple[str, ...] = ()
    command: tuple[str, ...] = ()
    keep: tuple[str, ...] = ()  # the keys of the command's JSON that the blocks quote
    drop: tuple[str, ...] = ()  # keys left out wherever they appear below those (what no block quotes)


    def compute(self) -> dict:
        if self.study:
            folder = ROOT / "results" / self.study
            missing = [name for name in self.files if not (folder / name).is_file()]
            if missing:
                raise SystemExit(f"docs/numbers.py: {folder}/{missing[0]} missing: run `make run` first")
            return {name: (folder / name).read_text() for name in self.files}
        done = subprocess.run([sys.executable, "-m", "antiresonance.cli", *self.command], cwd=ROOT,
                              capture_output=True, text=True)
        if done.returncode not in (0, 1):
            raise SystemExit(f"docs/numbers.py: `antiresonance {' '.join(self.command)}` failed:\n{done.stderr}")
        result = json.loads(done.stdout)
        return {"command": "antiresonance " + " ".join(self.command),
                "json": _without({k: result[k] for k in self.keep}, self.drop)}


CAMPBELL, STABILITY, RESPONSE = ("critical_speeds",), ("level1", "onset_speed_rad_s"), ("api684",)
SOURCES = {
    "jeffcott": Source("jeffcott", ("summary.md",)),
    "bearings": Source("bearings", ("summary.md",)),
    "turbine": Source("turbine", ("summary.md", "variants.md")),
    "mechanism": Source("mechanism", ("summary.md",)),
    "jeffcott_modes": Source(command=("modes", "examples/jeffcott.toml", "--json"), keep=("eigenvalues", "parameters")),
    "turbine_floquet": Source(command=("floquet", "examples/turbine.toml", "--speed", "critical3", "--mode", "critical",
                                       "--set", "excitation.eps=0.8", "--json"),
                              keep=("speed_rad_s", "basis", "steps_per_period", "truncation", "target_mode",
                                    "least_damped_mode", "decay_rate_per_s", "stable", "excitation")),
    "ross_tutorial_campbell": Source(command=("campbell", "examples/ross_tutorial.toml", "--speeds", "0:1200:50",
                                              "--json"), keep=CAMPBELL),
    # the whirl of a mode at rest (no gyroscopic split) is the sign of an arbitrary eigenvector phase: left out
    "ross_tutorial_modes": Source(command=("campbell", "examples/ross_tutorial.toml", "--speeds", "0:1200:4",
                                           "--json"), keep=("speeds_rad_s", "modes"),
                                  drop=("whirl", "mac_with_previous")),
    "ross_tutorial_stability": Source(command=("stability", "examples/ross_tutorial.toml", "--speeds", "0:1200:40",
                                               "--json"), keep=STABILITY),
    "ross_tutorial_response": Source(command=("response", "examples/ross_tutorial.toml", "--json"), keep=RESPONSE),
    "turbine_campbell": Source(command=("campbell", "examples/turbine.toml", "--speeds", "0:1600:50", "--json"),
                               keep=CAMPBELL),
    "turbine_response": Source(command=("response", "examples/turbine.toml", "--operating-range", "630:770",
                                        "--json"), keep=RESPONSE),
    "turbine_shear": Source(command=("campbell", "examples/turbine.toml", "--speeds", "0:1600:50",
                                     "--set", "rotor.shear_deformation=true", "--json"), keep=CAMPBELL),
    "turbine_stability": Source(command=("stability", "examples/turbine.toml", "--speeds", "0:1597:40",
                                         "--operating-range", "630:770", "--json"), keep=STABILITY),
}


# ---- reading what a source gave ---------------------------------------------------------------------------

def snapshot(source: str) -> dict:
    path = SNAPSHOTS / f"{source}.json"
    if not path.is_file():
        raise SystemExit(f"docs/numbers.py: no snapshot {path}: run `python docs/numbers.py refresh {source}`")
    return json.loads(path.read_text())


def table(markdown: str, index: int = 0) -> list[str]:
    """The lines of the ``index``-th Markdown table of ``markdown``."""
    tables, current = [], []
    for line in markdown.splitlines() + [""]:
        if line.startswith("|"):
            current.append(line)
        elif current:
            tables.append(current)
            current = []
    return tables[index]


def rows(markdown: str, prefixes, index: int = 0, columns=None) -> str:
    """Header and the rows of a table whose first cell starts with one of ``prefixes`` (in their order),
    keeping ``columns`` (indices; all by default)."""
    lines = table(markdown, index)
    chosen = lines[:2] + [next(line for line in lines[2:] if _cells(line)[0].startswith(p)) for p in prefixes]
    keep = list(range(len(_cells(lines[0]))) if columns is None else columns)
    out = ["| " + " | ".join(_escaped(_cells(line)[k]) for k in keep) + " |" for line in chosen[:1] + chosen[2:]]
    return "\n".join(out[:1] + ["|" + "---|" * len(keep)] + out[1:]) + "\n"


def _cells(line: str) -> list[str]:
    """The cells of a table row, split at pipes with a space on each side (a reproduction's summary writes
    ``|y|`` inside a cell unescaped), escapes undone."""
    inner = line.strip()[1:-1]
    return [cell.strip().replace("\\|", "|") for cell in re.split(r"(?<=\s)\|(?=\s)", f" {inner} ")]


def _escaped(cell: str) -> str:
    return cell.replace("|", "\\|")


def lines_starting(markdown: str, prefix: str) -> str:
    """The lines of ``markdown`` that start with ``prefix``, each a paragraph."""
    return "".join(line + "\n\n" for line in markdown.splitlines() if line.startswith(prefix))


# ---- the blocks --------------------------------------------------------------------------------------------

def _criticals(values: dict, unit: float = 1.0) -> str:
    rows_ = values["json"]["critical_speeds"]
    return ", ".join(f"{row['speed_rad_s'] / unit:.2f} {row['whirl']} (δ {row['log_dec']:.3f})" for row in rows_)


def _api684(values: dict) -> str:
    """One row per critical speed: the output whose peak there is largest."""
    out = ["| dof | near | peak rad/s | µm | AF | SM % | required % | pass |", "|---|---|---|---|---|---|---|---|"]
    largest = {}
    for row in values["json"]["api684"]:
        if row["near"] not in largest or row["amplitude_m"] > largest[row["near"]]["amplitude_m"]:
            largest[row["near"]] = row
    for row in sorted(largest.values(), key=lambda r: r["speed_rad_s"]):
        af = "n/d" if row["amplification_factor"] is None else f"{row['amplification_factor']:.2f}"
        out.append(f"| {row['dof']} | {row['near']} | {row['speed_rad_s']:.1f} | {row['amplitude_m'] * 1e6:.2f} | "
                   f"{af} | {row['separation_margin_pct']:.1f} | {row['required_separation_margin_pct']:.1f} | "
                   f"{'yes' if row['pass'] else 'no'} |")
    notes = [f"* {row['dof']} at {row['speed_rad_s']:.1f} rad/s: AF {row['amplification_factor_status']}"
             for row in sorted(largest.values(), key=lambda r: r["speed_rad_s"]) if row["amplification_factor"] is None]
    return "\n".join(out + ([""] + notes if notes else [])) + "\n"


# ROSS 2.3.0's damped frequencies (rad/s) and log decs of the tutorial rotor, as recorded for its validation test
ROSS_TUTORIAL = ROOT / "tests" / "validation" / "data" / "ross23_tutorial_modes.json"
ROSS_SPEEDS = (0.0, 400.0, 1200.0)  # the speeds quoted, lowest four lateral modes each


def _ross_modes(values: dict) -> str:
    speeds, modes = values["json"]["speeds_rad_s"], values["json"]["modes"][:4]

    def joined(numbers, digits):
        return ", ".join(f"{x:.{digits}f}" for x in numbers)

    out = ["| speed rad/s | ROSS ω_d (rad/s) modes 1-4 | ours | ROSS log dec 1-4 | ours |", "|---|---|---|---|---|"]
    recorded = json.loads(ROSS_TUTORIAL.read_text())["speeds_rad_s"]
    for speed in ROSS_SPEEDS:
        frequencies, log_decs = (recorded[f"{speed:g}"][key][:4] for key in ("wd_rad_s", "log_dec"))
        k = speeds.index(speed)
        out.append(f"| {speed:.0f} | {joined(frequencies, 3)} | {joined([m['frequency_rad_s'][k] for m in modes], 3)} | "
                   f"{joined(log_decs, 4)} | {joined([m['log_dec'][k] for m in modes], 4)} |")
    return "\n".join(out) + f"\n\n(ours: `{values['command']}`)\n"


def _level1(values: dict) -> str:
    level = values["json"]["level1"]
    low, high = level["range_rad_s"]
    onset = values["json"]["onset_speed_rad_s"]
    return (f"least log dec {level['least_log_dec']:.3f} at {level['at_speed_rad_s']:.0f} rad/s over the "
            f"assessed range {low:.0f}-{high:.0f} rad/s: **{level['verdict']}**; "
            + ("no onset of instability in the range" if onset is None else f"onset of instability at {onset:.1f} rad/s")
            + f" (`{values['command']}`).\n")


def _shear_table(values: dict) -> str:
    """The 1× critical speeds of examples/turbine.toml with shear off ("turbine_campbell") and on ("turbine_shear"),
    paired by whirl and the nearest speed (within 10 %)."""
    off_source = snapshot("turbine_campbell")
    off, on = off_source["json"]["critical_speeds"], list(values["json"]["critical_speeds"])
    out = [f"Shear off: `{off_source['command']}`; shear on: `{values['command']}`.", "",
           "| 1× critical, whirl | shear off: rad/s (ζ) | shear on: rad/s (ζ) | change |", "|---|---|---|---|"]
    for a in off:
        near = [b for b in on if b["whirl"] == a["whirl"]
                and abs(b["speed_rad_s"] / a["speed_rad_s"] - 1) <= 0.1]
        b = min(near, key=lambda r: abs(r["speed_rad_s"] - a["speed_rad_s"])) if near else None
        if b is not None:
            on.remove(b)
        cell_on = "—" if b is None else f"{b['speed_rad_s']:.1f} ({b['damping_ratio']:.3f})"
        change = "—" if b is None else f"{(b['speed_rad_s'] / a['speed_rad_s'] - 1) * 100:+.2f} %"
        out.append(f"| {a['whirl']} | {a['speed_rad_s']:.1f} ({a['damping_ratio']:.3f}) | {cell_on} | {change} |")
    for b in on:  # a crossing that only the shear run has
        out.append(f"| {b['whirl']} | — | {b['speed_rad_s']:.1f} ({b['damping_ratio']:.3f}) | — |")
    return "\n".join(out) + "\n"


def _signed(value: float, spec: str) -> str:
    return format(value, spec).replace("-", "−")


def _jeffcott_eigenvalues(values: dict) -> str:
    """The ε = 0 eigenvalues of the Jeffcott rotor, numbered as ``floquet`` numbers its modes (oscillatory pairs
    1, 2, … by ascending damped frequency; overdamped roots last, fastest first)."""
    omega0 = values["json"]["parameters"]["omega0_rad_s"]
    roots = values["json"]["eigenvalues"]
    real = sorted((r for r in roots if r["frequency_rad_s"] == 0.0), key=lambda r: r["real"])
    pairs = sorted((r for r in roots if r["imag"] > 0.0), key=lambda r: r["imag"])
    out = [f"`{values['command']}` (the Jeffcott matrices do not depend on the speed):", "",
           "| mode | λ at ε = 0 (1/s) | ω / Ω0 | ζ | largest motion at |", "|---|---|---|---|---|"]
    for number, root in enumerate(pairs, 1):
        out.append(f"| {number} | {_signed(root['real'], '.5g')} ± {root['imag']:.2f}i | {root['imag'] / omega0:.4f} | "
                   f"{root['damping_ratio']:.4g} | {root['dominant_dof']} |")
    for root in real:
        out.append(f"| overdamped | {_signed(root['real'], '.5g')} | — | 1 | {root['dominant_dof']} |")
    return "\n".join(out) + "\n"


def _turbine_floquet(values: dict) -> str:
    """One ``floquet`` point of the turbine at its 1st bending critical (reduced basis, target mode)."""
    result = values["json"]
    basis, check, target, law = result["basis"], result["truncation"], result["target_mode"], result["excitation"]
    shapes = basis["states"] // 2 - basis["modes_kept"]
    return "\n".join([
        f"`{values['command']}` (Ω_ex = {law['omega_ex_rad_s']:.2f} rad/s from the file, ε_K = {law['eps']:g}, "
        f"ε_C = {law['eps'] if law['eps_c'] is None else law['eps_c']:g}):",
        "",
        "| quantity | value |", "|---|---|",
        f"| speed (`critical3`) | {result['speed_rad_s']:.1f} rad/s |",
        f"| basis (`--basis ritz`, the default) | {basis['modes_kept']} undamped modes + {shapes} static shapes at the "
        f"bearings: {basis['states']} states; {result['steps_per_period']} RK4 steps per period |",
        f"| target mode (`--mode critical`) | mode {target['mode']}: σ = {target['decay_rate_per_s']:.2f} 1/s, "
        f"ζ_eq = {target['effective_damping']:.3f} |",
        f"| truncation check on {check['check_modes']} modes ({check['check_states']} states) | σ of mode {check['mode']} "
        f"= {check['decay_rate_check_per_s']:.2f} 1/s, change {100 * check['relative_change']:.2f} % |",
        f"| least-damped mode | mode {result['least_damped_mode']}: σ = {result['decay_rate_per_s']:.2f} 1/s |",
        f"| stable | {'yes' if result['stable'] else 'no'} |",
    ]) + "\n"


BLOCKS: dict[str, tuple[str, Callable[[dict], str]]] = {
    "readme-jeffcott": ("jeffcott", lambda v: rows(v["summary.md"], [
        "λ1 / Ω0", "λ2 / Ω0", "(λ2 − λ1) / Ω0", "disc vertical peak, analytic", "journal vertical peak, analytic",
        "journal orbit major semi-axis", "disc vertical 1st-critical peak, run-up ε = 0",
        "reduction of the disc 1st-critical peak, ε = 0.4", "reduction of the disc 1st-critical peak, ε = 0.8",
        "journal vertical peak near Ω = Ω_ex, ε = 0.8", "Floquet optimum", "ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = 0.0",
        "ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = 0.8"])),
    "readme-jeffcott-notes": ("jeffcott", lambda v: (lines_starting(v["summary.md"], "Eigenvalues")
                                                     + lines_starting(v["summary.md"], "Convergence")).rstrip() + "\n"),
    "bearings-summary": ("bearings", lambda v: "\n".join(table(v["summary.md"])) + "\n"),
    "turbine-variants": ("turbine", lambda v: "\n".join(table(v["variants.md"])) + "\n"),
    "turbine-reproduction": ("turbine", lambda v: rows(v["summary.md"], [
        "Ω0: 1st vertical critical", "2nd horizontal critical / Ω0", "1st critical mid-span |y| peak, steady",
        "1st critical mid-span |y| peak, run-up ε = 0", "reduction of that peak, ε = 0.4",
        "reduction of that peak, ε = 0.6", "reduction of that peak, ε = 0.8", "stable up to 5 Ω0"], columns=(0, 1, 2, 4))),
    "turbine-convergence": ("turbine", lambda v: lines_starting(v["summary.md"], "Convergence")),
    "turbine-pad-motion": ("turbine", lambda v: rows(v["summary.md"], [
        f"1st critical mid-span |y| peak, ε_yy = {eps}, {law}" for eps in ("0.4", "0.8")
        for law in ("idealised", "pad motion (Reynolds", "pad motion + induced")], columns=(0, 2, 4))
        + "\n" + lines_starting(v["summary.md"], "Pad motion for")),
    "turbine-sidebands": ("turbine", lambda v: lines_starting(v["summary.md"], "Sideband resonances excited at ε = 0.8")),
    "turbine-shear": ("turbine_shear", _shear_table),
    "mechanism": ("mechanism", lambda v: "\n".join(table(v["summary.md"])) + "\n"),
    "floquet-jeffcott-eigenvalues": ("jeffcott_modes", _jeffcott_eigenvalues),
    "floquet-jeffcott-antiresonance": ("jeffcott", lambda v: rows(v["summary.md"], [
        "λ1 / Ω0", "(λ2 − λ1) / Ω0", "Floquet optimum", "first-order averaging optimum",
        "ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = 0.0",
        "ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = 0.4",
        "ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = 0.8",
        "Ω_ex / Ω0 in 0.5..15 unstable", "reduction of the disc 1st-critical peak, ε = 0.4",
        "reduction of the disc 1st-critical peak, ε = 0.8"])),
    "floquet-turbine-point": ("turbine_floquet", _turbine_floquet),
    "floquet-turbine-runup-verdicts": ("turbine", lambda v: lines_starting(v["summary.md"], "Every run-up")),
    "workflow-ross-modes": ("ross_tutorial_modes", _ross_modes),
    "workflow-ross-criticals": ("ross_tutorial_campbell", lambda v: (
        f"1× critical speeds (`{v['command']}`), rad/s: {_criticals(v)}.\n")),
    "workflow-ross-stability": ("ross_tutorial_stability", _level1),
    "workflow-ross-api684": ("ross_tutorial_response", lambda v: (
        f"`{v['command']}` (operating range from the file):\n\n" + _api684(v))),
    "workflow-turbine-criticals": ("turbine_campbell", lambda v: (
        f"1× critical speeds (`{v['command']}`), rad/s: {_criticals(v)}.\n")),
    "workflow-turbine-api684": ("turbine_response", lambda v: f"`{v['command']}`:\n\n" + _api684(v)),
    "workflow-turbine-stability": ("turbine_stability", _level1),
}


# ---- writing and checking ----------------------------------------------------------------------------------

def render(name: str) -> str:
    source, function = BLOCKS[name]
    return function(snapshot(source))


def blocks_in(text: str) -> list[tuple[str, str]]:
    return [(m.group("name"), m.group("body")) for m in BLOCK.finditer(text)]


def write() -> list[str]:
    """Rewrite every block of the documents; the documents changed."""
    changed = []
    for path in DOCUMENTS:
        text = path.read_text()
        new = BLOCK.sub(lambda m: (m.group(1) + render(m.group("name")) + m.group(4) if m.group("name") in BLOCKS
                                   else m.group(0)), text)  # an unknown block is left for `check` to report
        if new != text:
            path.write_text(new)
            changed.append(str(path.relative_to(ROOT)))
    return changed


def stale() -> list[str]:
    """Blocks whose text is not what their snapshot renders, and blocks named nowhere or twice."""
    found, out = {}, []
    for path in DOCUMENTS:
        for name, body in blocks_in(path.read_text()):
            where = f"{path.relative_to(ROOT)}: {name}"
            if name not in BLOCKS:
                out.append(f"{where}: no such block in docs/numbers.py")
                continue
            found[name] = found.get(name, 0) + 1
            if body != render(name):
                out.append(f"{where}: not what docs/numbers/{BLOCKS[name][0]}.json renders (python docs/numbers.py write)")
    out += [f"{name}: written in {count} places" for name, count in found.items() if count > 1]
    out += [f"{name}: in no document" for name in BLOCKS if name not in found]
    return out


def refresh(names) -> None:
    SNAPSHOTS.mkdir(exist_ok=True)
    for name in names:
        print(f"docs/numbers.py: {name}", file=sys.stderr)
        (SNAPSHOTS / f"{name}.json").write_text(json.dumps(_rounded(SOURCES[name].compute()), indent=1,
                                                           ensure_ascii=False, sort_keys=True) + "\n")


def _without(value, keys):
    """``value`` with the dict entries named ``keys`` left out at every depth."""
    if isinstance(value, dict):
        return {k: _without(v, keys) for k, v in value.items() if k not in keys}
    if isinstance(value, list):
        return [_without(item, keys) for item in value]
    return value


def _rounded(value):
    """``value`` with every float to :data:`SNAPSHOT_DIGITS` significant digits."""
    if isinstance(value, float):
        return float(f"{value:.{SNAPSHOT_DIGITS}g}") if math.isfinite(value) else value
    if isinstance(value, dict):
        return {key: _rounded(item) for key, item in value.items()}
    if isinstance(value, list):
        return [_rounded(item) for item in value]
    return value


def differences(expected, actual, path: str = "") -> list[str]:
    """Where ``actual`` differs from ``expected`` beyond :data:`TOLERANCE` (numbers) or at all (the rest)."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        keys = sorted(set(expected) | set(actual))
        return [d for k in keys for d in differences(expected.get(k), actual.get(k), f"{path}.{k}")]
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            return [f"{path}: {len(actual)} items, snapshot {len(expected)}"]
        return [d for k, (a, b) in enumerate(zip(expected, actual)) for d in differences(a, b, f"{path}[{k}]")]
    numbers = (int, float)
    if isinstance(expected, numbers) and isinstance(actual, numbers) and not isinstance(expected, bool):
        if math.isclose(expected, actual, rel_tol=TOLERANCE["rel"], abs_tol=TOLERANCE["abs"]):
            return []
        return [f"{path}: {actual!r}, snapshot {expected!r}"]
    return [] if expected == actual else [f"{path}: {actual!r}, snapshot {expected!r}"]


def main(argv) -> int:
    command, names = (argv[0] if argv else "check"), argv[1:]
    if command == "refresh":
        refresh(names or list(SOURCES))
        command = "write"
    if command == "write":
        for path in write():
            print(f"docs/numbers.py: wrote {path}")
        return 0
    if command == "check":
        problems = stale()
        for problem in problems:
            print(problem)
        return 1 if problems else 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
