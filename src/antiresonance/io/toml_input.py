"""Model files in: TOML text to a dict, and the ``--set KEY=VALUE`` overrides applied to it before validation.

A KEY is a path of dotted parts, each a key optionally followed by ``[n]`` to pick the n-th table (from 0) of an
array of tables::

    --set excitation.eps=0.8                 # a key of a table (tables are created as needed)
    --set 'segment[3].outer_diameter=0.41'   # a key of the 4th [[segment]]
    --set 'bearing[0].table="b.nc"'          # a key of the 1st [[bearing]]
    --set 'bearing[1].excitation.eps=0.0'    # a table inside an array element

The VALUE is read as a TOML value (``0.8``, ``[[1, 0], [0, 1]]``, ``"b.nc"``, ``true``), else taken as a string.
A bad path is an :class:`~antiresonance.errors.InputError` on one line naming the key and what the file has; a
bad key or value is found by the schema, which names its path (``segment[3].outer_diamter``).
"""

from __future__ import annotations

import copy
import re
import tomllib
from pathlib import Path
from typing import Any

from ..errors import InputError

PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_-]*)((?:\[\d+\])*)$")
EXAMPLE = "e.g. excitation.eps=0.8 or segment[3].outer_diameter=0.41"


MAX_INPUT_BYTES = 64 * 2**20  # an input file larger than this is no model, bearing or table file


def read_input(path: str | Path, what: str) -> bytes:
    """The bytes of the input file ``path`` (``what`` names it in errors): a regular file of at most
    :data:`MAX_INPUT_BYTES`, checked before it is opened (a FIFO would block, ``/dev/zero`` never ends)."""
    import stat

    path = Path(path)
    try:
        info = path.stat()
    except FileNotFoundError:
        raise InputError(what, str(path), "file not found") from None
    except OSError as error:
        raise InputError(what, str(path), f"cannot be read: {error.strerror or error}") from None
    if stat.S_ISDIR(info.st_mode):
        raise InputError(what, str(path), "is a directory: give a file") from None
    if not stat.S_ISREG(info.st_mode):
        raise InputError(what, str(path), "is not a regular file (a device, FIFO or socket): give a file")
    if info.st_size > MAX_INPUT_BYTES:
        raise InputError(what, str(path), f"is {info.st_size / 2**20:.0f} MiB: larger than any input file "
                                          f"({MAX_INPUT_BYTES // 2**20} MiB at most)")
    try:
        return path.read_bytes()
    except OSError as error:
        raise InputError(what, str(path), f"cannot be read: {error.strerror or error}") from None


def read_toml(path: str | Path, what: str = "model file") -> dict:
    data = read_input(path, what)
    try:
        return tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as error:
        raise InputError(what, str(path), f"not UTF-8 text (byte {error.start}): give a TOML file") from None
    except tomllib.TOMLDecodeError as error:
        raise InputError(what, str(path), f"not valid TOML: {error}") from None
    except RecursionError:
        raise InputError(what, str(path), "nests tables or arrays too deeply to be a model file") from None


def parse_override(text: str) -> tuple[list[str | int], Any]:
    """``"segment[3].divisions=16"`` → (["segment", 3, "divisions"], 16): keys and array indices in order; the
    value is read as TOML, else as a string."""
    if "=" not in text:
        raise InputError("--set", text, f"expected KEY=VALUE, {EXAMPLE}")
    key, raw = text.split("=", 1)
    path: list[str | int] = []
    for part in key.strip().split("."):
        match = PART.match(part.strip())
        if not match:
            raise InputError("--set", text, f"expected KEY=VALUE with a dotted key and [n] indices, {EXAMPLE}")
        path.append(match.group(1))
        path += [int(index) for index in re.findall(r"\[(\d+)\]", match.group(2))]
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return path, value


def _name(path: list[str | int]) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out


def _step(node, part: str | int, path: list[str | int], k: int, value, last: bool):
    """The child ``part`` of ``node`` (created when it is a missing table key and not the last part)."""
    here = _name(path[:k + 1])
    if isinstance(part, int):
        if not isinstance(node, list):
            raise InputError(_name(path), value, f"'{_name(path[:k])}' is not an array of tables [[…]]: no index "
                                                 f"[{part}]")
        if part >= len(node):
            raise InputError(_name(path), value, f"no {here}: the file has {len(node)} [[{_name(path[:k])}]] "
                                                 f"(indices 0..{len(node) - 1})" if node else
                             f"no {here}: the file has no [[{_name(path[:k])}]]")
        return node[part] if not last else None
    if isinstance(node, list):
        raise InputError(_name(path), value, f"'{_name(path[:k])}' is an array of tables: pick one, "
                                             f"{_name(path[:k])}[0].{part}")
    if not isinstance(node, dict):
        raise InputError(_name(path), value, f"'{_name(path[:k])}' is not a table")
    return None if last else node.setdefault(part, {})


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """A copy of ``data`` with each ``KEY=VALUE`` override set (module docstring)."""
    data = copy.deepcopy(data)
    for text in overrides:
        path, value = parse_override(text)
        node = data
        for k, part in enumerate(path[:-1]):
            node = _step(node, part, path, k, value, False)
        _step(node, path[-1], path, len(path) - 1, value, True)
        node[path[-1]] = value
    return data
