"""What a model file builds: the model object and the analysis settings the file carries."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True, eq=False)
class ModelSpec:
    """A validated model file: the model object (a :class:`~antiresonance.models.protocol.RotorModel`) plus the
    analysis settings it carries; ``kind`` is the file's ``[model] type``, ``source`` the parsed file."""

    kind: str
    model: Any
    excitation: Any
    runup: Any
    control: Any
    response_points: int
    source: dict = field(default_factory=dict)
