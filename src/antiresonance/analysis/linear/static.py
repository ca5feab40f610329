r"""Static equilibrium under gravity: the bearings' reactions and the shaft's deflection (as ROSS's
``run_static``).

The bearings are rigid point supports in y and z at their stations (the rotations free), the journals level:
with :math:`u` the unit rigid translation in +y (:attr:`~antiresonance.analysis.methods.Methods.vertical`), the
weight is :math:`f = -g\,M u` and, with the supported dofs :math:`c` held at zero and the others :math:`r` free,

.. math::

    K_{rr}\,q_r = f_r, \qquad R_c = K_{cr}\,q_r - f_c,

:math:`K` the shaft's stiffness without the bearings, :math:`R_c` the force each support exerts on the shaft
(a statically indeterminate shaft on three or more bearings included).  The load a bearing carries, in the
convention of a bearing's ``load`` key (:mod:`antiresonance.bearings.frames`: the external force on the journal
that the film carries), is :math:`W = -R`; the bearings at one support share its reaction equally (a slot that
stands for ``count`` identical bearings, the Jeffcott rotor's two, counts ``count`` times), each row being one
bearing's.  Rigid supports give the loads a fluid-film bearing's coefficients are
computed for; the deflection on the films themselves needs those coefficients and is not this function's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import InputError

STANDARD_GRAVITY = 9.80665  # m/s², ISO 80000-3


@dataclass(frozen=True)
class StaticResult:
    """Reactions per bearing (``bearings``: station, name, reaction_N (y, z), load_N = −reaction) and the
    deflection (y, z) of the output stations, m, under ``gravity`` m/s²."""

    gravity: float
    weight: float
    bearings: list[dict]
    deflection: list[dict]

    def to_dict(self) -> dict:
        return {"gravity_m_s2": self.gravity, "weight_N": self.weight, "bearings": self.bearings,
                "deflection": self.deflection,
                "supports": "rigid point supports at the bearing stations (y, z held; rotations free)"}

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {"reaction": (("bearing", "direction"), [row["reaction_N"] for row in self.bearings],
                          {"units": "N", "long_name": "force of the support on the shaft"}),
             "deflection": (("station", "direction"), [[d["y_m"], d["z_m"]] for d in self.deflection],
                            {"units": "m"})},
            coords={"bearing": [row["name"] for row in self.bearings],
                    "station": [d["station"] for d in self.deflection], "direction": ["y", "z"]},
            attrs={"analysis": "static", "gravity_m_s2": self.gravity, "weight_N": self.weight})


def static_reactions(system, vertical: np.ndarray, gravity: float = STANDARD_GRAVITY) -> StaticResult:
    """The static equilibrium of the module docstring for the assembled ``system`` (its shaft ``stiffness``,
    ``mass`` and ``bearing_slots``) with ``vertical`` the unit rigid translation in +y of its dofs."""
    if not system.bearing_slots:
        raise InputError("bearing", None, "the static reactions need at least one bearing")
    force = -gravity * system.mass @ vertical
    held = sorted({dof for slot in system.bearing_slots for dof in (slot.iy, slot.iz)})
    free = np.setdiff1d(np.arange(system.n_dof), held)
    stiffness = system.stiffness
    block = stiffness[np.ix_(free, free)]
    if np.linalg.matrix_rank(block) < free.size:
        raise InputError("bearing", [slot.name for slot in system.bearing_slots],
                         "the bearings do not hold the shaft statically (a rigid-body motion is left free: give "
                         "two bearing stations, or one with a moment support)")
    q = np.zeros(system.n_dof)
    q[free] = np.linalg.solve(block, force[free])
    reaction = stiffness @ q - force
    slots_at = {}
    for slot in system.bearing_slots:
        slots_at.setdefault((slot.iy, slot.iz), []).append(slot)
    rows = []
    for (iy, iz), slots in slots_at.items():
        bearings = sum(slot.count for slot in slots)  # identical bearings sharing the support's reaction
        for slot in slots:
            r = [float(reaction[iy] / bearings), float(reaction[iz] / bearings)]
            rows.append({"name": slot.name, "station": _station_of(system, iy), "count": slot.count,
                         "reaction_N": r, "load_N": [-r[0], -r[1]]})
    deflection = [{"station": s.name, "y_m": float(q[s.iy]), "z_m": float(q[s.iz])} for s in system.stations]
    weight = float(-force @ vertical)
    return StaticResult(gravity, weight, rows, deflection)


def _station_of(system, dof: int) -> str | None:
    """The name of the output station whose y dof is ``dof`` (None for an unnamed one)."""
    return next((s.name for s in system.stations if s.iy == dof), None)
