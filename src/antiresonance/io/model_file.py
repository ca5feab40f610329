"""Model files (TOML) in, model objects out.

A model file has a ``[model]`` table whose ``type`` picks the builder (:data:`~antiresonance.io.model_types.
BUILDERS`); the other tables are the builder's.  Conventions: SI units; speeds are numbers in rad/s, or strings with a unit
(``"7200 rpm"``); angles carry ``_deg`` in their key.  ``--set KEY=VALUE`` on the command line overrides any
key before validation (:mod:`antiresonance.io.toml_input`).  Every error is an :class:`~antiresonance.errors.InputError`
naming the key path.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from .common_sections import MODEL
from .model_spec import ModelSpec
from .model_types import BUILDERS
from .schema import check_section
from .toml_input import apply_overrides, read_toml


def build(data: dict, base: str | Path = ".", allow_large: bool = False) -> ModelSpec:
    """Validate a parsed model file and build its model; files it names are relative to ``base``;
    ``allow_large`` lifts the limit on what loading computes (a geometry bearing's film cells)."""
    model = check_section(data.get("model"), MODEL, "model")
    kind = model["type"]
    if kind not in BUILDERS:
        raise InputError("model.type", kind, f"must be one of {', '.join(sorted(BUILDERS))}")
    return BUILDERS[kind](data, Path(base), allow_large=allow_large)


def load_model(path: str | Path, overrides: list[str] = (), allow_large: bool = False) -> ModelSpec:
    """Read, override, validate and build a model file (files it names are relative to its folder;
    ``allow_large``: :func:`build`)."""
    return build(apply_overrides(read_toml(path), list(overrides)), Path(path).parent, allow_large)
