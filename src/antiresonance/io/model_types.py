"""The registry of model-file builders: ``[model] type`` → the function building its :class:`ModelSpec`.

Adding a model type to the files is one builder module (``io/<type>_file.py``) and one line here."""

from __future__ import annotations

from typing import Callable

from .jeffcott_file import build_jeffcott
from .model_spec import ModelSpec
from .shaft_line_file import build_shaft_line

# (parsed file, folder its paths are relative to, allow_large= keyword: lift the limit on what loading computes)
BUILDERS: dict[str, Callable[..., ModelSpec]] = {
    "jeffcott": build_jeffcott,
    "shaft_line": build_shaft_line,
}
