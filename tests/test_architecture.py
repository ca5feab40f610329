"""The package's import graph: no circles, no upward imports, no private names used across modules.

Run as a script to print the counts and every offending edge::

    python tests/test_architecture.py

Every ``import`` statement counts, including those inside functions (an import moved into a function to
dodge a circle is still a circle).  Layers, lowest first: a module may import from its own layer or below.
Inside ``analysis`` the same holds for its rooms (``ROOMS``, lowest first: the old-path table ``moved``, then
``linear`` ← ``periodic`` ← ``transient`` ← ``methods`` ← ``design``); every room's ``__init__`` names each of
its modules, and every import names a module that exists (nothing inside uses the deprecated old paths).
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "antiresonance"
LAYERS = ["errors", "units", "solvers", "bearings", "models", "analysis", "io", "sweeps", "plots",
          "reproduce", "commands", "cli"]
# the top-level package (``antiresonance/__init__``) and its ``data`` folder are below everything
BOTTOM = {"antiresonance", "data"}
ANALYSIS = "antiresonance.analysis"
DEPRECATED_PATHS_TEST = "tests/analysis/test_moved.py"  # the one file that imports the old paths on purpose
ROOMS = ["moved", "linear", "periodic", "transient", "methods", "design"]  # the face (analysis/__init__) is above


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def layer(module: str) -> int:
    parts = module.split(".")
    top = parts[1] if len(parts) > 1 else "antiresonance"
    return -1 if top in BOTTOM else LAYERS.index(top)


def room(module: str) -> int | None:
    """Index of ``module``'s room of ``analysis`` in ``ROOMS`` (len(ROOMS) for the face), None outside it."""
    if module == ANALYSIS:
        return len(ROOMS)
    if not module.startswith(ANALYSIS + "."):
        return None
    top = module.split(".")[2]
    return ROOMS.index(top) if top in ROOMS else None


def _imports(path: Path, modules: set[str]):
    """(target module, imported name or None) for every antiresonance import of the file at ``path``."""
    if PACKAGE in path.parents:
        name = module_name(path)
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    else:
        package = ""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "antiresonance":
                continue
            for alias in node.names:
                full = f"{target}.{alias.name}"
                yield (full, None) if full in modules else (target, alias.name)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "antiresonance":
                    yield alias.name, None


def private(name: str | None) -> bool:
    return name is not None and name.startswith("_") and not name.startswith("__")


def analyse() -> dict[str, list]:
    """Violations of each rule, as sorted lists of readable strings."""
    files = {module_name(p): p for p in PACKAGE.rglob("*.py")}
    modules = set(files)
    graph: dict[str, set[str]] = defaultdict(set)
    upward, private_uses, rooms, missing = [], [], [], []  # missing: imports of no module (a deprecated path)
    for name, path in files.items():
        for target, imported in _imports(path, modules):
            if target == name:
                continue
            if target not in modules or (imported and target == ANALYSIS):
                missing.append(f"{name} imports {target}" + (f".{imported}" if imported else ""))
            graph[name].add(target)
            if layer(target) > layer(name):
                upward.append(f"{name} -> {target}")
            if room(name) is not None and room(target) is not None and room(target) > room(name):
                rooms.append(f"{name} -> {target}")
            if private(imported):
                private_uses.append(f"{name} uses {target}.{imported}")
    for folder in ("tests", "benchmarks", "examples", "docs"):
        for path in (ROOT / folder).rglob("*.py"):
            where = f"{folder}/{path.relative_to(ROOT / folder)}"
            if where == DEPRECATED_PATHS_TEST:
                continue
            for target, imported in _imports(path, modules):
                if private(imported):
                    private_uses.append(f"{where} uses {target}.{imported}")
                if target not in modules or (imported and target == ANALYSIS):
                    missing.append(f"{where} imports {target}" + (f".{imported}" if imported else ""))
    unlisted = [f"{package}.{module}" for package, module in _room_modules(files)
                if f"``{module}``" not in (ast.get_docstring(ast.parse(files[package].read_text())) or "")]
    return {"circles": sorted(_cycles(graph)), "upward": sorted(set(upward)),
            "private": sorted(set(private_uses)), "rooms": sorted(set(rooms)),
            "missing modules": sorted(set(missing)), "unlisted in their room": sorted(unlisted)}


def _room_modules(files: dict[str, Path]):
    """(room package, module name) for every module of a room of ``analysis`` (and the rooms of the face)."""
    for name in files:
        package, _, module = name.rpartition(".")
        if package.startswith(ANALYSIS) and package in files and module != "moved":
            yield package, module


def _cycles(graph: dict[str, set[str]]) -> list[str]:
    """The strongly connected components with more than one module (Tarjan), each as ``a <-> b <-> …``."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    sys.setrecursionlimit(10000)

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(" <-> ".join(sorted(component)))

    for v in list(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_circles():
    assert analyse()["circles"] == []


def test_no_upward_imports():
    assert analyse()["upward"] == []


def test_no_private_names_across_modules():
    assert analyse()["private"] == []


def test_analysis_rooms_import_one_way():
    assert analyse()["rooms"] == []


def test_every_import_names_a_module():
    assert analyse()["missing modules"] == []


def test_every_room_names_its_modules():
    assert analyse()["unlisted in their room"] == []


if __name__ == "__main__":
    for rule, rows in analyse().items():
        print(f"{rule}: {len(rows)}")
        for row in rows:
            print(f"    {row}")
