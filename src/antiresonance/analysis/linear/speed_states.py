"""The lowest damped modes of a model at a speed (and other per-speed states), solved once per command and shared
by every analysis.

A command runs several analyses over the same speeds: ``response`` takes a Campbell pass, the least log dec and
the response's own stability flag, ``report`` adds API 684 and the design checks, each of which asked
:func:`~antiresonance.analysis.linear.eigen.damped_modes` for the same model and speed again (on ROSS's
1768-state compressor, 0.12 s a solve).  Inside :func:`shared_speed_states` (the CLI runs every command in
one) :func:`modes_at` keeps each solution, keyed by the model object and the speed, and serves a request for
``count`` modes from a kept solution of at least ``count`` (its lowest ``count`` by damped frequency: the
shift-invert solve of more modes contains them).  :func:`kept` does the same for any other state of a model at a
speed (the Floquet checks' Ritz basis, built again by every design candidate at the same grid speeds).  Outside
it every call solves, as before.

The model is held with its solutions, so the key's ``id`` is never reused for another model while the store
lives; models are frozen, so a kept solution cannot go stale.  At most :data:`LIMIT` solutions are kept
(least recently used dropped first): a 1768-state model's 20 modes are about 0.6 MB.  The module imports only
the standard library until a solve is asked: the CLI enters the block for every command (``convert`` and
``schema`` need no eigensolver).
"""

from __future__ import annotations

from collections import OrderedDict
from contextlib import contextmanager
from contextvars import ContextVar
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

    from .eigen import DampedModes

LIMIT = 512

_STORE: ContextVar["_Store | None"] = ContextVar("speed_states", default=None)


class _Store:
    def __init__(self) -> None:
        self.solutions: OrderedDict = OrderedDict()  # (what, id(model), speed, ...) -> (model, value)

    def get(self, key: tuple):
        entry = self.solutions.get(key)
        if entry is None:
            return None
        self.solutions.move_to_end(key)
        return entry[1]

    def put(self, key: tuple, model, value) -> None:
        self.solutions[key] = (model, value)
        self.solutions.move_to_end(key)
        while len(self.solutions) > LIMIT:
            self.solutions.popitem(last=False)


@contextmanager
def shared_speed_states():
    """Within this block :func:`modes_at` keeps and shares its solutions (a new, empty store; nested blocks
    have their own)."""
    token = _STORE.set(_Store())
    try:
        yield
    finally:
        _STORE.reset(token)


def modes_at(model, speed: float, count: int, start: np.ndarray | None = None) -> DampedModes:
    """:func:`~antiresonance.analysis.linear.eigen.damped_modes` of ``model.system(speed)``, the lowest
    ``count`` oscillatory modes (``start``: the warm start of a solve, unused when a kept solution serves)."""
    from .eigen import damped_modes

    speed = float(speed)
    store = _STORE.get()
    key = ("modes", id(model), speed)
    found = None if store is None else store.get(key)
    if found is not None and found.eigenvalues.size >= count:
        return lowest(found, count)
    found = damped_modes(model.system(speed), count, start=start)
    if store is not None:
        store.put(key, model, found)
    return found


def kept(what: str, model, speed: float, compute, *details):
    """``compute()``, kept within :func:`shared_speed_states` under (``what``, ``model``, ``speed``,
    ``details``): a state of ``model`` at ``speed`` that ``details`` (hashable) fix."""
    store = _STORE.get()
    if store is None:
        return compute()
    key = (what, id(model), float(speed), *details)
    found = store.get(key)
    if found is None:
        found = compute()
        store.put(key, model, found)
    return found


def lowest(modes: DampedModes, count: int) -> DampedModes:
    """The lowest ``count`` modes of ``modes`` (ascending in damped frequency already)."""
    from .eigen import DampedModes

    if modes.eigenvalues.size <= count:
        return modes
    return DampedModes(modes.eigenvalues[:count], modes.shapes[:, :count], modes.whirl[:count],
                       modes.kappa[:, :count], modes.basis)
