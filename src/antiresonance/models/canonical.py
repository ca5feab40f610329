r"""The canonical form of a model (and of any settings made of the same pieces): plain JSON that is the same
for the same model described again, in another process or by another version of the code, and its digest.

A pickle is not such a form: it names classes and modules and carries every field, so adding a field to a
bearing (or moving a class) changes the bytes of an unchanged model.  The canonical form carries numbers
and names only:

======================  =================================================================================
a frozen dataclass      ``{field: form}`` over its ``init`` fields, *leaving out fields that hold their
                        default*: a field added later whose default keeps the old behaviour leaves the
                        form of every older model unchanged; class and module names are not part of it;
                        a field whose metadata has ``canonical=False`` (how to read a datum, e.g. a
                        file reader, not the datum) is left out
a mapping               ``{str(key): form}`` (written with sorted keys)
list, tuple, ndarray    a list of forms (an array by rows: its shape is the nesting)
a real number           a float rounded to :data:`SIGNIFICANT` significant digits, written by Python's
                        shortest repr; integers become floats (``5000`` and ``5000.0`` are one value),
                        −0 becomes 0, NaN and ±∞ the strings ``"nan"``, ``"inf"``, ``"-inf"``
a complex number        ``[real, imaginary]``
bool, str, None         themselves
======================  =================================================================================

Anything else raises :class:`TypeError` rather than being left out.  :func:`canonical_json` writes the form
with sorted keys and no spaces; :func:`digest` is the SHA-256 of that text (the sweep store's resume key
hashes a model this way, :mod:`antiresonance.sweeps.store`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import numbers
from collections.abc import Mapping

import numpy as np

SIGNIFICANT = 12  # significant digits kept of every real number: last-bit differences do not count


def canonical(value):
    """The canonical form of ``value`` (module docstring): JSON-ready dicts, lists, floats, str, bool, None."""
    if value is None or isinstance(value, (bool, np.bool_, str)):
        return value.item() if isinstance(value, np.bool_) else value
    if isinstance(value, numbers.Real):
        return _real(float(value))
    if isinstance(value, numbers.Complex):
        return [_real(value.real), _real(value.imag)]
    if isinstance(value, np.ndarray):
        return canonical(value.tolist())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: canonical(getattr(value, f.name)) for f in dataclasses.fields(value)
                if f.init and f.metadata.get("canonical", True) and not _holds_default(value, f)}
    if isinstance(value, Mapping):
        return {str(key): canonical(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [canonical(item) for item in value]
    raise TypeError(f"no canonical form for {type(value).__name__} (a model holds dataclasses, arrays, numbers "
                    "and strings)")


def canonical_json(value) -> str:
    """The canonical form of ``value`` as JSON text: sorted keys, no spaces."""
    return json.dumps(canonical(value), sort_keys=True, separators=(",", ":"), allow_nan=False)


def digest(value) -> str:
    """SHA-256 (hex) of :func:`canonical_json` of ``value``."""
    return hashlib.sha256(canonical_json(value).encode()).hexdigest()


def _real(x: float):
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return float(f"{x:.{SIGNIFICANT}g}") + 0.0  # + 0.0 turns −0 into 0


def _holds_default(value, field: dataclasses.Field) -> bool:
    if field.default is not dataclasses.MISSING:
        default = field.default
    elif field.default_factory is not dataclasses.MISSING:
        default = field.default_factory()
    else:
        return False
    return canonical(getattr(value, field.name)) == canonical(default)
