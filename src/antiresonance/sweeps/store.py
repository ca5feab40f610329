r"""The on-disk state of a sweep: one NetCDF file holding every result variable on the grid, a ``done`` flag
and a ``computed_at`` POSIX time stamp (s) per point, and the sweep's ``sweep_key``.

* **Atomic and durable.**  The file is rewritten atomically (:func:`antiresonance.io.results.write_netcdf`:
  temporary file, fsync, rename) as points finish, so a reader, or a run killed at any moment, sees either
  the previous or the new file, never half of one.
* **Resumable.**  Rerunning the same sweep (same ``sweep_key``: model, modulation, grid and settings) loads it
  and computes only the points not done.  The key hashes the canonical form of its settings
  (:mod:`antiresonance.models.canonical`: numbers rounded to 12 digits, sorted keys, no class names), so the
  same model described again, in another process or by a later version of the code, gives the same key
  (``sweep_key_format`` = :data:`KEY_FORMAT`; ``model_digest`` is the model's own part).  A file with another
  key is refused rather than overwritten, and the refusal names the settings that differ
  (``sweep_settings_json`` keeps them, dotted: ``model.bearing.stiffness``, ``runup.speed_end``).
* **Older stores.**  A store without ``sweep_key_format`` was keyed by the pickled model, bytes no later code
  reproduces (a field added to a bearing changes them).  It is resumed when everything it records matches:
  kind, speed, excitation, the model's ``param_*`` and ``model_file_json``, and, where it has them, the
  settings and matrix digests of its ``sweep_settings_json``; the differing ones are named otherwise.  One
  without ``sweep_settings_json`` does not record the map options (``--mode``, ``--output`` …): a note says
  they were taken on trust.  One that records no model is refused, saying so.  Resumed, it is written in the
  current form at its next write.
* **Checked.**  ``store_digest`` is the SHA-256 of every variable's bytes at the last write; a store whose
  values were edited (or corrupted) since is refused, as is a file that is not a readable sweep store
  (empty, truncated, garbage, another program's NetCDF).
* **Exclusive.**  One run at a time holds an ``flock`` on ``.NAME.lock`` beside the store (released when the
  run ends, even by a kill); a second run on the same store is refused.

Rewriting the whole file costs milliseconds for the grids of :data:`~antiresonance.commands.guards.LIMITS`
(≤ 1e5 points × a dozen variables), so a region-writing format (zarr) would buy nothing here.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import math
import os
import time
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..io.results import write_netcdf
from ..models.canonical import canonical, digest

KEY_FORMAT = 2  # the form of sweep_key: 2 canonical settings; 1 (no sweep_key_format) hashed the pickled model

# what a store of key format 1 records of its sweep besides its key, compared with the current run's attributes
RECORDED = ("analysis", "speed_rad_s", "excitation_", "param_", "model_file_json")
KEY_ATTRS = ("model_digest",)  # attributes of the run that describe its key: written into a resumed format-1 store


def sweep_key(settings: dict, arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of the canonical JSON (:func:`~antiresonance.models.canonical.canonical_json`) of the settings
    (nested dicts, dataclasses and numbers: the model among them) and the arrays (grids, model matrices)."""
    return digest({"format": KEY_FORMAT, "settings": settings, "arrays": arrays})


def sweep_settings(settings: dict, arrays: dict[str, np.ndarray]) -> dict[str, str]:
    """What the key is made of, readable: every setting by its dotted name (``model.bearing.stiffness``,
    ``segments[2].length``) as canonical JSON (a long value as its size and digest), each array as its shape
    and digest."""
    out = {}
    for name, value in settings.items():
        _flatten(canonical(value), name, out)
    for name, array in arrays.items():
        out[name] = f"array {np.shape(array)} sha256 {digest(array)[:16]}"
    return out


def legacy_settings(settings: dict, arrays: dict[str, np.ndarray]) -> dict[str, str]:
    """:func:`sweep_settings` as key format 1 wrote it (JSON of each setting, raw bytes of each array), to
    compare with a store of that format."""
    out = {name: json.dumps(value, sort_keys=True, default=str) for name, value in settings.items()}
    for name, array in arrays.items():
        array = np.ascontiguousarray(array)
        out[name] = f"array {array.shape} sha256 {hashlib.sha256(array.tobytes()).hexdigest()[:16]}"
    return out


def _flatten(form, name: str, out: dict[str, str]) -> None:
    if isinstance(form, dict) and form:
        for key in sorted(form):
            _flatten(form[key], f"{name}.{key}", out)
    elif isinstance(form, list) and form and all(isinstance(item, dict) for item in form):
        for k, item in enumerate(form):
            _flatten(item, f"{name}[{k}]", out)
    else:
        text = json.dumps(form, sort_keys=True, separators=(",", ":"))
        out[name] = text if len(text) <= 160 else f"{len(text)} characters sha256 {digest(form)[:16]}"


def _recorded_differences(existing, attrs: dict) -> list[str]:
    """The :data:`RECORDED` attributes of a format-1 store that differ from the current run's ``attrs``, the
    model file by its dotted keys (``model_file_json.runup.speed_end``)."""
    stored, now = {}, {}
    for name in existing.attrs:
        if name.startswith(RECORDED):
            _flatten(_parsed(existing.attrs[name]), name, stored)
            if name in attrs:
                _flatten(_parsed(attrs[name]), name, now)
    return _differences(stored, now, limit=None)


def _parsed(value):
    """The canonical form of a setting as a store writes it (JSON text; a string that is no JSON as itself)."""
    if isinstance(value, str):
        try:
            return canonical(json.loads(value))
        except ValueError:
            return value
    return canonical(value)


def _short(value) -> str:
    text = json.dumps(canonical(value), separators=(",", ":"))
    return text if len(text) <= 80 else text[:77] + "..."


def _differences(stored: dict, current: dict, limit: int | None = 3):
    """``name: stored …, now …`` of every setting that differs: joined (the first ``limit``) or, for
    ``limit=None``, the list of rows."""
    rows = []
    for name in sorted(set(stored) | set(current)):  # as canonical forms: last-bit differences do not count
        if _parsed(stored.get(name)) != _parsed(current.get(name)):
            rows.append(f"{name}: stored {stored.get(name, '(none)')}, now {current.get(name, '(none)')}")
    return rows if limit is None else _listed(rows, limit)


def _listed(rows: list[str], limit: int = 3) -> str:
    return "; ".join(rows[:limit]) + (f"; and {len(rows) - limit} more" if len(rows) > limit else "")


def _in_brackets(text: str) -> str:
    return f" ({text})" if text else ""


def _stored_settings(existing) -> dict:
    try:
        stored = json.loads(existing.attrs.get("sweep_settings_json", "{}"))
    except ValueError:
        return {}
    return stored if isinstance(stored, dict) else {}


def _digest(dataset) -> str:
    hashed = hashlib.sha256()
    for name in sorted(dataset.variables):
        hashed.update(name.encode())
        hashed.update(np.ascontiguousarray(dataset[name].values).tobytes())
    return hashed.hexdigest()


class SweepStore:
    """Results of a sweep on the grid ``coords`` (ordered name → values), backed by ``path``.

    ``settings``: the readable form of the key (:func:`sweep_settings`), stored so that a refused resume can
    say what differs.  ``legacy``: what a store of key format 1 must match to be resumed (module docstring):
    the current settings in that format's readable form (:func:`legacy_settings`) and, for a store that
    does not record them, the words naming the settings taken on trust, the ``(settings, unchecked)`` pair;
    None refuses such a store.  ``notes``: one-line notes on how the store was opened (a format-1 store
    resumed).  The store holds the lock of ``path`` until :meth:`close`."""

    def __init__(self, path: str | Path, coords: dict[str, np.ndarray], fields: dict[str, tuple[str, str]],
                 key: str, attrs: dict, settings: dict[str, str] | None = None,
                 legacy: tuple[dict[str, str], str] | None = None):
        self.path = Path(path)
        self.dims = tuple(coords)
        self._dirty = False
        self.notes: list[str] = []
        self._lock = self._acquire()
        try:
            self.dataset = self._open(coords, fields, key, attrs, settings or {}, legacy)
        except BaseException:
            self.close()
            raise

    def _acquire(self) -> int:
        lock = self.path.with_name(f".{self.path.name}.lock")
        handle = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(handle, 32, 0).decode(errors="replace").strip() or "another process"
            os.close(handle)
            raise InputError("--out", str(self.path), f"is in use by another run (pid {holder}): wait for it to "
                                                      "finish or choose another file") from None
        os.ftruncate(handle, 0)
        os.pwrite(handle, str(os.getpid()).encode(), 0)
        return handle

    def close(self) -> None:
        """Release the store's lock."""
        if self._lock is not None:
            os.close(self._lock)  # closing the descriptor releases the flock
            self._lock = None

    def __enter__(self) -> "SweepStore":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _open(self, coords, fields, key, attrs, settings, legacy):
        import xarray as xr

        shape = tuple(len(v) for v in coords.values())
        if self.path.exists():
            existing = self._read()
            stored_key = existing.attrs.get("sweep_key")
            if stored_key is None or "done" not in existing:
                raise InputError("--out", str(self.path), "is not a sweep store of antiresonance: choose another "
                                                          "file or delete it")
            # stores written before the digest existed carry none: nothing to check them against
            if "store_digest" in existing.attrs and existing.attrs["store_digest"] != _digest(existing):
                raise InputError("--out", str(self.path), "was edited or corrupted after it was written (its "
                                                          "values do not match store_digest): delete it to "
                                                          "recompute the map")
            if "sweep_key_format" not in existing.attrs and stored_key != key:
                self._resume_format_1(existing, coords, attrs, legacy)
                existing.attrs.update({"sweep_key": key, "sweep_settings_json": json.dumps(settings),
                                       "sweep_key_format": KEY_FORMAT,
                                       **{name: attrs[name] for name in KEY_ATTRS if name in attrs}})
            if existing.attrs.get("sweep_key") != key:
                raise InputError("--out", str(self.path), "holds a sweep with other settings"
                                 + _in_brackets(_differences(_stored_settings(existing), settings) if settings
                                                else "") + ": choose another file or delete it")
            return existing
        data = {name: (self.dims, np.full(shape, math.nan), {"units": units, "long_name": meaning})
                for name, (units, meaning) in fields.items()}
        data["done"] = (self.dims, np.zeros(shape, dtype=np.int8), {"long_name": "1 when the point is computed"})
        data["computed_at"] = (self.dims, np.full(shape, math.nan), {
            "units": "s", "long_name": "when the point was computed, POSIX seconds (since 1970-01-01 UTC)"})
        return xr.Dataset(data, coords={k: (k, np.asarray(v)) for k, v in coords.items()},
                          attrs={**attrs, "sweep_key": key, "sweep_settings_json": json.dumps(settings),
                                 "sweep_key_format": KEY_FORMAT})

    def _resume_format_1(self, existing, coords: dict, attrs: dict, legacy) -> None:
        """Check a store of key format 1 against what it records (module docstring); InputError naming what
        differs, or why it cannot be checked."""
        older = "was written by an older antiresonance whose resume key hashed the pickled model"
        if legacy is None:
            raise InputError("--out", str(self.path), f"{older}, which cannot be checked here: delete it to "
                                                      "recompute the map")
        if not any(name.startswith(("param_", "model_file_json")) for name in existing.attrs):
            raise InputError("--out", str(self.path), f"{older} and records no model (param_* or "
                                                      "model_file_json) to check it against: delete it to "
                                                      "recompute the map")
        current, unchecked = legacy
        rows = [f"{name}: stored {_short(existing[name].values)}, now {_short(values)}"
                for name, values in coords.items()
                if name not in existing.coords or canonical(existing[name].values) != canonical(values)]
        rows += _recorded_differences(existing, attrs)
        stored = _stored_settings(existing)
        if stored:
            stored.pop("model", None)  # the pickled model: checked by the recorded parameters instead
            rows += _differences(stored, {k: v for k, v in current.items() if k != "model"}, limit=None)
        if rows:
            raise InputError("--out", str(self.path), f"holds a sweep with other settings ({_listed(rows)}): "
                                                      "choose another file or delete it")
        self.notes.append(f"{self.path} {older}; resumed, as its kind, grid, speed, excitation and model match"
                          + ("" if stored else f"; {unchecked} it does not record are taken to be today's"))

    def _read(self):
        import xarray as xr

        try:
            with xr.open_dataset(self.path, engine="netcdf4") as existing:
                return existing.load()
        except IsADirectoryError:
            raise InputError("--out", str(self.path), "is a directory: give a file name") from None
        except (OSError, ValueError, KeyError, RuntimeError) as error:
            reason = str(error).splitlines()[0][:120] if str(error) else type(error).__name__
            raise InputError("--out", str(self.path), f"is not a readable sweep store ({reason}): delete it or "
                                                      "choose another file") from None

    @property
    def done(self) -> np.ndarray:
        return self.dataset["done"].values.astype(bool)

    @property
    def dirty(self) -> bool:
        """Points were recorded since the last write."""
        return self._dirty

    def record(self, index: tuple, values: dict[str, np.ndarray]) -> None:
        """Store the values of the points at ``index`` (a tuple of indices or slices into the grid)."""
        for name, value in values.items():
            self.dataset[name].values[index] = value
        self.dataset["done"].values[index] = 1
        self.dataset["computed_at"].values[index] = time.time()
        self._dirty = True

    def flush(self, force: bool = False) -> None:
        """Write the store if points were recorded since the last write (or ``force``)."""
        if not (self._dirty or force):
            return
        self.dataset.attrs["points_done"] = int(self.done.sum())
        self.dataset.attrs["store_digest"] = _digest(self.dataset)
        write_netcdf(self.dataset, self.path)
        self._dirty = False
