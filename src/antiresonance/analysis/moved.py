"""The modules that moved when ``analysis/`` was split into rooms (0.2.0), and their new homes.

For one release the old paths keep working: ``import antiresonance.analysis.floquet`` (or ``from
antiresonance.analysis.runup import run_up``) warns with a ``DeprecationWarning`` that names the new home and
gives a module whose names are those of its new home(s), in the order below (a few names left their module:
``StepControl`` went to ``solvers.step_rule``, the Floquet range check to ``periodic.range_stability``).  The
two old modules whose names are now rooms (``transient``, ``design``) answer their old names from the room's
``__getattr__``.  Nothing inside the package uses these paths (``tests/test_architecture.py``).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

PACKAGE = "antiresonance.analysis"
MOVED = {  # old module of antiresonance.analysis → its new home(s), relative to antiresonance
    "modes": ("analysis.linear.modes",),
    "eigen": ("analysis.linear.eigen",),
    "campbell": ("analysis.linear.campbell",),
    "stability": ("analysis.linear.stability", "analysis.periodic.range_stability"),
    "api684": ("analysis.linear.api684",),
    "response": ("analysis.linear.response",),
    "steady_peaks": ("analysis.linear.peaks",),
    "peaks": ("analysis.linear.peaks",),
    "transfer_matrix": ("analysis.linear.transfer_matrix",),
    "periodic_system": ("analysis.periodic.system",),
    "floquet": ("analysis.periodic.floquet",),
    "floquet_hill": ("analysis.periodic.hill",),
    "averaging": ("analysis.periodic.averaging",),
    "harmonic_balance": ("analysis.periodic.harmonic_balance",),
    "sidebands": ("analysis.periodic.sidebands",),
    "stepper": ("analysis.transient.stepper", "solvers.step_rule"),
    "transient": ("analysis.transient.driver", "bearings.excitation"),
    "rk4_stepper": ("analysis.transient.rk4_stepper",),
    "ttmm": ("analysis.transient.ttmm",),
    "runup": ("analysis.transient.runup", "bearings.excitation"),
    "maps": ("analysis.design.maps",),
    "rules": ("analysis.design.rules",),
    "design": ("analysis.design.recommendation",),
    "design_constraints": ("analysis.design.constraints", "analysis.periodic.range_stability"),
}
RENAMED = {  # (old module, name) → (new home, name) where the name itself changed
    ("stability", "stability_threshold"): ("analysis.periodic.range_stability", "modulated_stability_threshold"),
}


def _warn(old: str, stacklevel: int) -> None:
    homes = " and ".join(f"antiresonance.{home}" for home in MOVED[old])
    warnings.warn(f"{PACKAGE}.{old} moved to {homes} in antiresonance 0.2.0; the old path goes in 0.3.0",
                  DeprecationWarning, stacklevel=stacklevel)


def resolve(old: str, name: str):
    """``name`` as the old module ``antiresonance.analysis.<old>`` offered it (module docstring)."""
    home, name = RENAMED.get((old, name), (None, name))
    for module in ([home] if home else MOVED[old]):
        module = importlib.import_module(f"antiresonance.{module}")
        if hasattr(module, name):
            return getattr(module, name)
    raise AttributeError(f"module '{PACKAGE}.{old}' has no attribute '{name}'")


def moved_attribute(room: str, name: str):
    """An old module's name asked of the room that took its path (``transient``, ``design``)."""
    if name.startswith("__"):
        raise AttributeError(name)
    value = resolve(room, name)
    _warn(room, 4)  # the caller of the room's __getattr__
    return value


class _Loader(importlib.abc.Loader):
    def create_module(self, spec):
        return None

    def exec_module(self, module) -> None:
        old = module.__name__.rsplit(".", 1)[1]
        module.__getattr__ = lambda name: resolve(old, name)
        module.__all__ = sorted({n for home in MOVED[old] for n in dir(importlib.import_module(f"antiresonance.{home}"))
                                 if not n.startswith("_")})
        _warn(old, 2)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path, target=None):
        package, _, old = fullname.rpartition(".")
        if package == PACKAGE and old in MOVED and old not in ("transient", "design"):
            return importlib.util.spec_from_loader(fullname, _Loader())
        return None


def install() -> None:
    """Let the old module paths import (once per process)."""
    if not any(isinstance(finder, _Finder) for finder in sys.meta_path):
        sys.meta_path.append(_Finder())
