"""Dask sweeps: a real LocalCluster (2 workers), incremental store, resume without recomputation."""

import os
import re
import signal
from dataclasses import replace

import numpy as np
import pytest
import xarray as xr

from antiresonance.analysis.design.maps import FLOQUET_MAP, RUNUP_MAP, DesignProblem, floquet_map
from antiresonance.analysis.transient.runup import RunUp
from antiresonance.errors import InputError
from antiresonance.io.model_file import load_model
from antiresonance.sweeps.cluster import dask_client
from antiresonance.sweeps.maps import run_map

OMEGA0 = 240.0


@pytest.fixture(scope="module")
def client():
    with dask_client(workers=2) as client:
        yield client


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return DesignProblem(spec.model.system(), spec.excitation)


def test_floquet_map_on_local_cluster(client, jeffcott, tmp_path):
    problem = jeffcott
    omega_ex = np.linspace(4.0, 7.0, 4) * OMEGA0
    eps = np.array([0.2, 0.5, 0.8])
    path = tmp_path / "map.nc"
    seen = []
    result, computed = run_map(FLOQUET_MAP, problem, omega_ex, eps, path, client=client,
                               progress=lambda done, total: seen.append((done, total)))
    assert len(client.scheduler_info()["workers"]) == 2
    assert computed == 12 and seen[-1] == (12, 12)
    local = floquet_map(problem, omega_ex, eps)
    assert np.allclose(result.values["decay_rate"], local.values["decay_rate"], rtol=1e-12)
    stored = xr.open_dataset(path)
    assert stored["done"].values.all() and np.isfinite(stored["computed_at"].values).all()
    assert np.allclose(stored["decay_rate"].values, local.values["decay_rate"], rtol=1e-12)
    stored.close()
    # the same command again computes nothing
    again, computed = run_map(FLOQUET_MAP, problem, omega_ex, eps, path, client=client)
    assert computed == 0 and np.array_equal(again.values["decay_rate"], result.values["decay_rate"])
    with pytest.raises(InputError, match="other settings"):
        run_map(FLOQUET_MAP, problem, omega_ex, eps + 0.01, path, client=client)


def test_interrupted_runup_map_resumes_without_recomputation(client, jeffcott, tmp_path):
    problem = replace(jeffcott, runup=RunUp(200.0, 270.0, 50.0))
    excitation = problem.excitation
    omega_ex = np.array([5.0, 5.5, 6.0]) * OMEGA0
    eps = np.array([0.4, 0.8])
    path = tmp_path / "runup.nc"

    def interrupt(done, total):
        if done >= 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_map(RUNUP_MAP, problem, omega_ex, eps, path, client=client, progress=interrupt)
    with xr.open_dataset(path) as partial:
        done_before = partial["done"].values.astype(bool)
        stamps_before = partial["computed_at"].values.copy()
        peaks_before = partial["peak_first_critical"].values.copy()
    assert 2 <= done_before.sum() < 6
    result, computed = run_map(RUNUP_MAP, problem, omega_ex, eps, path, client=client)
    assert computed == 6 - done_before.sum()
    with xr.open_dataset(path) as final:
        assert final["done"].values.all()
        assert np.array_equal(final["computed_at"].values[done_before], stamps_before[done_before])
        assert np.array_equal(final["peak_first_critical"].values[done_before], peaks_before[done_before])
    # the anti-resonance: ε = 0.8 at 5.5 Ω0 lowers the 1st-critical peak more than ε = 0.4
    peaks = result.values["peak_first_critical"]
    assert peaks[1, 1] < peaks[1, 0]
    assert np.all(result.values["stable"] == 1)
    assert replace(excitation).eps == excitation.eps  # the template is left alone


@pytest.mark.parametrize("signum, word", [(signal.SIGTERM, "terminated"), (signal.SIGINT, "interrupted")])
def test_a_signal_stops_the_map_between_tasks_keeping_every_finished_point(client, jeffcott, tmp_path, signum,
                                                                           word):
    """A signal during a map is held until the point being recorded is on disk; the tasks already finished are
    recorded too, the rest cancelled, and then :class:`Interrupted` says how many points the store kept.  The
    handlers of before the map are back."""
    from antiresonance.errors import Interrupted

    problem = replace(jeffcott, runup=RunUp(0.0, 2400.0, 50.0))  # about 0.1 s a run-up
    # twelve points: after the second is on disk ten are left, ≥ 0.5 s of work on two workers, so the signal
    # (handled within 50 ms) always arrives before the map ends
    omega_ex, eps = np.array([5.0, 5.5, 6.0, 6.5]) * OMEGA0, np.array([0.4, 0.6, 0.8])
    path = tmp_path / "map.nc"
    before = signal.getsignal(signum)

    def signalled(done, total):
        if done == 2:  # two run-ups on disk, two running, two waiting: the signal arrives while the loop runs
            os.kill(os.getpid(), signum)

    with pytest.raises(Interrupted) as stop:
        run_map(RUNUP_MAP, problem, omega_ex, eps, path, client=client, progress=signalled)
    with xr.open_dataset(path) as stored:
        kept = int(stored["done"].values.sum())
    assert 2 <= kept < 12
    assert stop.value.signum == signum
    assert stop.value.message == f"{word}; {kept} of 12 points kept in {path}, rerun the same command to resume"
    assert signal.getsignal(signum) is before
    result, computed = run_map(RUNUP_MAP, problem, omega_ex, eps, path, client=client)
    assert computed == 12 - kept and np.isfinite(result.values["peak_first_critical"]).all()


def test_existing_scheduler_by_address(client, jeffcott, tmp_path):
    """``scheduler=ADDRESS`` connects to a running cluster instead of starting one."""
    problem = jeffcott
    address = client.scheduler.address
    result, computed = run_map(FLOQUET_MAP, problem, [1300.0, 1400.0], [0.4, 0.8], tmp_path / "m.nc",
                               scheduler=address)
    assert computed == 4
    local = floquet_map(problem, [1300.0, 1400.0], [0.4, 0.8])
    assert np.allclose(result.values["decay_rate"], local.values["decay_rate"], rtol=1e-12)
    assert result.to_dict()["values"]["decay_rate"][0][1] == pytest.approx(local.values["decay_rate"][0, 1])


@pytest.mark.parametrize("address", ["tls://127.0.0.1:9", "inproc://x", "nonsense://x"])
def test_an_address_no_client_can_use_ends_in_one_line(address, tmp_path):
    # A Client whose construction fails (a tls address without a TLS configuration, an inproc one without its
    # scheme's parts, an unknown scheme) used to close itself when collected, 10 s later, printing a
    # TimeoutError traceback after the one-line error.
    import subprocess
    import sys

    from conftest import ROOT

    model = str(ROOT / "examples" / "jeffcott.toml")
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", "map", model,
                              "--omega-ex", "1000:1400:3", "--eps", "0.1:0.5:3", "--no-progress",
                              "--out", str(tmp_path / "m.nc"), "--scheduler", address],
                             capture_output=True, text=True, timeout=120)
    assert process.returncode == 2
    assert len(process.stderr.strip().splitlines()) == 1 and "Traceback" not in process.stderr
    assert process.stderr.startswith(f"antiresonance: error: --scheduler = '{address}'")


LEGACY_MAP = ["map", "examples/jeffcott.toml", "--omega-ex", "1300:1400:2", "--eps", "0.4:0.8:2", "--speed",
              "critical1", "--no-progress", "--json"]
LEGACY_RUNUP = ["--kind", "runup", "--output", "disc_y", "--operating-max", "260", "--set", "runup.speed_start=200.0",
                "--set", "runup.speed_end=270.0", "--set", "runup.acceleration=50.0"]


def _legacy_copy(store, tmp_path):
    import shutil

    from conftest import ROOT

    path = tmp_path / store
    shutil.copy(ROOT / "tests" / "data" / store, path)
    with xr.open_dataset(path) as before:
        return path, before.load()


@pytest.mark.parametrize("store, arguments", [
    ("map_floquet_v1.nc", ["--mode", "2"]),
    ("map_runup_v1.nc", LEGACY_RUNUP),
    ("map_floquet_df472ca.nc", ["--mode", "2"]),
])
def test_stores_written_before_the_map_kinds_resume(store, arguments, tmp_path, capsys):
    """Stores keyed by the pickled model (key format 1) are resumed when what they record matches: nothing
    recomputed, the stored values read back, the file left as it was.  ``*_v1``: written by the string-kind
    ``run_map`` (the CLI of commit c143e2b with these arguments), which records no map options, so a note
    says they were taken on trust; ``map_floquet_df472ca.nc``: by the map-kind CLI of commit df472ca, whose
    ``sweep_settings_json`` lets every option be checked (no such note)."""
    import json

    from antiresonance.cli import main

    path, before = _legacy_copy(store, tmp_path)
    written = path.read_bytes()
    code = main([*LEGACY_MAP, "--out", str(path), *arguments])
    assert code == 0
    out, err = capsys.readouterr()
    summary = json.loads(out)
    assert summary["computed_now"] == 0 and summary["points"] == 4
    field = "decay_rate" if summary["kind"] == "floquet" else "peak_first_critical"
    assert summary["best"][field] == pytest.approx(float(np.nanmax(before[field].values)) if field == "decay_rate"
                                                   else float(np.nanmin(before[field].values)), rel=1e-12)
    note = (f"{path} was written by an older antiresonance whose resume key hashed the pickled model; resumed, as "
            "its kind, grid, speed, excitation and model match")
    assert note in err
    trusted = "the options (--mode, --modes, --basis, --output, --operating-max, the run-up steps) it does not " \
              "record are taken to be today's"
    assert (trusted in err) == store.endswith("_v1.nc")
    assert path.read_bytes() == written  # nothing computed, nothing rewritten


@pytest.mark.parametrize("store, arguments, named", [
    ("map_floquet_v1.nc", ["--mode", "2", "--set", "rotor.disc_mass=5100"],
     r"param_disc_mass_kg: stored 5000\.0, now 5100\.0"),
    ("map_floquet_v1.nc", ["--mode", "2", "--speed", "230"], r"speed_rad_s: stored 232\.94295202\d*, now 230\.0"),
    ("map_runup_v1.nc", [*LEGACY_RUNUP, "--set", "runup.speed_end=280.0"],
     r"model_file_json\.runup\.speed_end: stored 270\.0, now 280\.0"),
    ("map_floquet_df472ca.nc", ["--mode", "1"], r"mode: stored 2, now 1"),
    ("map_floquet_df472ca.nc", ["--mode", "2", "--basis", "modal"],
     r'floquet_control: stored \{"basis": "ritz".*now \{"basis": "modal"'),
])
def test_older_stores_with_other_settings_are_refused_naming_them(store, arguments, named, tmp_path, capsys):
    from antiresonance.cli import main

    path, _ = _legacy_copy(store, tmp_path)
    written = path.read_bytes()
    command = list(LEGACY_MAP)
    if "--speed" in arguments:  # an option is given once: this case's speed replaces the map's
        del command[command.index("--speed"):command.index("--speed") + 2]
    assert main([*command, "--out", str(path), *arguments]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith(f"antiresonance: error: --out = '{path}': holds a sweep "
                                                         "with other settings (")
    assert re.search(named, err), err
    assert path.read_bytes() == written


def test_an_older_store_recording_no_model_is_refused(tmp_path, capsys):
    """A format-1 store written through the API without provenance records nothing its model could be checked
    against: refused, saying why."""
    from antiresonance.cli import main

    path, before = _legacy_copy("map_floquet_v1.nc", tmp_path)
    for name in [name for name in before.attrs if name.startswith("param_") or name == "model_file_json"]:
        del before.attrs[name]
    before.to_netcdf(path, engine="netcdf4")
    assert main([*LEGACY_MAP, "--out", str(path), "--mode", "2"]) == 2
    assert "older antiresonance whose resume key hashed the pickled model and records no model (param_* or " \
           "model_file_json) to check it against: delete it to recompute the map" in capsys.readouterr().err
