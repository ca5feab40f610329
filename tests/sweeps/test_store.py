"""The sweep store on its own: exclusive lock, integrity digest, unreadable files and refused resumes."""

from __future__ import annotations

import multiprocessing
from dataclasses import replace

import numpy as np
import pytest
import xarray as xr

from antiresonance.errors import InputError
from antiresonance.sweeps.store import SweepStore, sweep_key, sweep_settings

COORDS = {"omega_ex": np.array([1.0, 2.0, 3.0]), "eps": np.array([0.1, 0.2])}
FIELDS = {"decay_rate": ("1/s", "decay rate")}


def store(path, settings=None):
    settings = settings or {"kind": "floquet", "speed": 300.0}
    arrays = {"omega_ex": COORDS["omega_ex"], "eps": COORDS["eps"]}
    return SweepStore(path, COORDS, FIELDS, sweep_key(settings, arrays), {}, sweep_settings(settings, arrays))


def written(path) -> None:
    with store(path) as s:
        s.record((0, slice(None)), {"decay_rate": np.array([-1.0, -2.0])})
        s.flush()


def test_round_trip_and_resume(tmp_path):
    path = tmp_path / "map.nc"
    written(path)
    with store(path) as again:
        assert again.done.tolist() == [[True, True], [False, False], [False, False]]
        assert again.dataset["decay_rate"].values[0].tolist() == [-1.0, -2.0]


def test_nothing_written_when_no_point_finished(tmp_path):
    with store(tmp_path / "map.nc") as s:
        s.flush()
    assert not (tmp_path / "map.nc").exists()


def _hold(path, ready, release):
    with store(path):
        ready.set()
        release.wait(30)


def test_second_run_on_the_same_store_is_refused(tmp_path):
    path = tmp_path / "map.nc"
    context = multiprocessing.get_context("fork")
    ready, release = context.Event(), context.Event()
    holder = context.Process(target=_hold, args=(path, ready, release))
    holder.start()
    try:
        assert ready.wait(30)
        with pytest.raises(InputError, match=f"in use by another run \\(pid {holder.pid}\\)"):
            store(path)
    finally:
        release.set()
        holder.join(30)
    with store(path):  # released when the holder ends
        pass


def test_edited_store_is_refused(tmp_path):
    path = tmp_path / "map.nc"
    written(path)
    with xr.open_dataset(path) as data:
        edited = data.load()
    edited["decay_rate"].values[0, 0] = 5.0  # a value changed behind the store's back
    edited.to_netcdf(path, engine="netcdf4")
    with pytest.raises(InputError, match="edited or corrupted"):
        store(path)


@pytest.mark.parametrize("content", [b"", b"\x89HDF\r\n\x1a\n" + bytes(range(64)), b"garbage" * 100])
def test_unreadable_store_is_refused(tmp_path, content):
    path = tmp_path / "map.nc"
    path.write_bytes(content)
    with pytest.raises(InputError, match="not a readable sweep store"):
        store(path)


def test_truncated_store_is_refused(tmp_path):
    path = tmp_path / "map.nc"
    written(path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(InputError, match="not a readable sweep store|edited or corrupted"):
        store(path)


def test_refused_resume_names_the_setting(tmp_path):
    path = tmp_path / "map.nc"
    written(path)
    with pytest.raises(InputError, match=r"other settings \(speed: stored 300.0, now 350.0\)"):
        store(path, {"kind": "floquet", "speed": 350.0})


def test_the_same_model_built_again_resumes_and_a_changed_one_is_named(tmp_path):
    """The key hashes the model's canonical form (not its pickle): a rotor built anew resumes the store, one
    with another disc mass is refused naming that field."""
    from antiresonance.bearings.linear import LinearBearing
    from antiresonance.models.jeffcott import JeffcottRotor

    def rotor(disc_mass=5000.0):
        return JeffcottRotor(disc_mass, 500.0, 2.88e8, LinearBearing(np.diag([4e8, 5e8]), np.diag([2e4, 3e4])))

    path = tmp_path / "map.nc"
    with store(path, {"kind": "floquet", "model": rotor()}) as s:
        s.record((0, slice(None)), {"decay_rate": np.array([-1.0, -2.0])})
        s.flush()
    with store(path, {"kind": "floquet", "model": rotor()}) as again:
        assert again.done.sum() == 2 and again.notes == []
        assert again.dataset.attrs["sweep_key_format"] == 2
    with pytest.raises(InputError, match=r"other settings \(model\.disc_mass: stored 5000\.0, now 5100\.0\)"):
        store(path, {"kind": "floquet", "model": rotor(5100.0)})
    with pytest.raises(InputError, match=r"other settings \(model\.bearing\.damping: stored "
                                         r"\[\[20000\.0,0\.0\],\[0\.0,30000\.0\]\], now "):
        store(path, {"kind": "floquet", "model": replace(rotor(), bearing=LinearBearing(np.diag([4e8, 5e8]),
                                                                                         np.diag([2e4, 4e4])))})


def test_a_store_of_the_pickle_key_without_legacy_check_is_refused(tmp_path):
    path = tmp_path / "map.nc"
    written(path)
    with xr.open_dataset(path) as data:
        older = data.load()
    del older.attrs["sweep_key_format"]
    older.attrs["sweep_key"] = "0" * 64
    older.to_netcdf(path, engine="netcdf4")
    with pytest.raises(InputError, match="older antiresonance whose resume key hashed the pickled model, which "
                                         "cannot be checked here"):
        store(path)
