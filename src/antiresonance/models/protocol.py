r"""The one interface every model type offers to the analyses.

A model is what a model file builds (:class:`~antiresonance.models.jeffcott.JeffcottRotor`,
:class:`~antiresonance.models.shaft_line.ShaftLine`); an assembled
:class:`~antiresonance.models.system.RotorSystem` is its own model, fixed at the speed it was assembled for.
Which integrator, steady-response method and critical-speed method each type gets is decided once, in
:mod:`antiresonance.analysis.methods`; nothing else asks what type a model is.  Every model is a frozen
dataclass of numbers, strings, arrays and other such dataclasses, so that it has a canonical form
(:mod:`antiresonance.models.canonical`) that identifies it across processes and code versions.

=====================  =====================================================================================
``system(speed)``      the assembled :class:`RotorSystem` at ``speed`` rad/s (None: the model's nominal speed);
                       a model whose matrices do not depend on speed ignores it
``n_dof``              the number of generalised displacements of ``system(speed)``
``stations``           the output stations (names and their y, z indices into q)
``dof_names``          ``<station>_<y|z|r>``, the output names of every result
``speed_range``        (low, high) rad/s over which the model's speed-dependent data are given (its bearing
                       tables); outside they are held.  (0, ∞) when nothing depends on speed
``speed_dependent``    True when ``system(speed)`` changes with speed (bearing tables, gyroscopics): analyses
                       that sweep speed re-assemble it at each speed only then
``reference_speed``    a speed scale for figures and tables (the Jeffcott rotor's Ω0), or None
``parameters(speed)``  a flat dict describing the model (provenance of every result); a RotorSystem carries
                       this dict as its ``parameters`` field
=====================  =====================================================================================
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from .system import RotorSystem, Station


@runtime_checkable
class RotorModel(Protocol):
    """What an analysis may ask of any model (module docstring)."""

    @property
    def n_dof(self) -> int: ...

    @property
    def stations(self) -> tuple[Station, ...]: ...

    @property
    def dof_names(self) -> list[str]: ...

    @property
    def speed_range(self) -> tuple[float, float]: ...

    @property
    def speed_dependent(self) -> bool: ...

    @property
    def reference_speed(self) -> float | None: ...

    def system(self, speed: float | None = None) -> RotorSystem: ...
