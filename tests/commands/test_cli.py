"""The command line: JSON contract, exit statuses, NetCDF output and its round trip."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
from conftest import EXAMPLE

DOFS = {"disc_y", "disc_z", "disc_r", "journal_y", "journal_z", "journal_r"}


def cli(*args, check=True):
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", *args], capture_output=True, text=True)
    if check:
        assert process.returncode == 0, process.stderr
    return process


def test_modes_json_contract():
    data = json.loads(cli("modes", str(EXAMPLE), "--json").stdout)
    rows = data["eigenvalues"]
    assert len(rows) == 8
    for row in rows:
        assert {"real", "imag", "frequency_rad_s", "damping_ratio"} <= set(row)
        assert row["frequency_rad_s"] == pytest.approx(abs(row["imag"]))
    assert any(c["kind"] == "difference" for c in data["candidates"])


def test_response_json_contract_and_netcdf_round_trip(tmp_path):
    out = tmp_path / "response.nc"
    data = json.loads(cli("response", str(EXAMPLE), "--json", "--out", str(out), "--speeds", "0:600:1201").stdout)
    assert data["stable"] is True
    assert {p["dof"] for p in data["peaks"]} == DOFS
    for p in data["peaks"]:
        assert {"dof", "speed_rad_s", "amplitude_m"} <= set(p)
    disc = next(p for p in data["peaks"] if p["dof"] == "disc_y" and p["near"] == "mode 1")
    assert disc["amplitude_m"] == pytest.approx(90e-6, rel=2e-3)  # δ calibration (examples/jeffcott.toml)
    with xr.open_dataset(out) as ds:
        assert ds["speed"].attrs["units"] == "rad/s"
        assert ds["amplitude"].attrs["units"] == "m"
        assert ds.attrs["param_disc_mass_kg"] == 5000.0
        assert json.loads(ds.attrs["model_file_json"])["rotor"]["disc_mass"] == 5000.0
        amplitude = ds["amplitude"].sel(station="disc", component="y").values
        # the JSON peak is refined at the parabola vertex between grid points
        assert np.max(amplitude) == pytest.approx(disc["amplitude_m"], rel=1e-3)
        assert ds.sizes["speed"] == 1201


def test_runup_json_contract_netcdf_and_convergence(tmp_path):
    out = tmp_path / "runup.nc"
    process = cli("runup", str(EXAMPLE), "--json", "--no-progress", "--out", str(out), "--check-convergence",
                  "--set", "runup.speed_start=150", "--set", "runup.speed_end=330", "--set", "runup.acceleration=30",
                  "--set", "excitation.eps=0.8", "--set", "excitation.omega_ex=1338.2", "--history", "0.01")
    data = json.loads(process.stdout)
    assert data["stable"] is True and data["message"] == "stable"
    assert {p["dof"] for p in data["peaks"]} == DOFS
    assert data["excitation"]["eps"] == 0.8 and data["excitation"]["omega_ex_rad_s"] == 1338.2
    assert data["convergence"]["max_relative_change"] < 1e-4
    with xr.open_dataset(out) as ds:
        env = ds["envelope"].sel(station="disc", component="r").values
        peak = max(p["amplitude_m"] for p in data["peaks"] if p["dof"] == "disc_r")
        assert np.max(env[(ds["speed"].values > 150 * 0.8)]) >= peak
        assert ds.attrs["excitation_eps"] == 0.8
        assert ds["history"].dims == ("history_time", "dof")


def test_bad_input_exits_2_with_one_line(tmp_path):
    process = cli("runup", str(EXAMPLE), "--set", "excitation.eps=1.2", check=False)
    assert process.returncode == 2
    assert "Traceback" not in process.stderr
    assert "excitation.eps = 1.2: must be in [0, 1)" in process.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text(EXAMPLE.read_text().replace("disc_mass = 5000.0", "disc_mass = -5000.0"))
    process = cli("modes", str(bad), check=False)
    assert process.returncode == 2 and "rotor.disc_mass = -5000.0" in process.stderr
    process = cli("modes", str(tmp_path / "missing.toml"), check=False)
    assert process.returncode == 2 and "file not found" in process.stderr


def test_an_implausible_value_is_one_warning_line_and_the_run_goes_on():
    """Issue 11: an :class:`ImplausibleValue` prints as ``antiresonance: warning: KEY = VALUE: …`` on one line of
    stderr (not a Python ``warnings`` line with its file, line number and source), once per key."""
    turbine = EXAMPLE.parent / "turbine.toml"
    process = cli("modes", str(turbine), "--set", "rotor.density=100.0", "--set", "segment[0].length=300.0",
                  "--json", "--count", "all")
    assert process.stderr.splitlines() == [
        "antiresonance: warning: rotor.density = 100.0: outside the plausible range 500 to 25000 kg/m³ (SI units; "
        "give a unit as a string, e.g. '7.85 g/cm^3')",
        "antiresonance: warning: segment[0].length = 300.0: outside the plausible range 0.0001 to 100 m (SI units; "
        "give a unit as a string, e.g. '50 mm')"]
    assert json.loads(process.stdout)["eigenvalues"]


def test_unstable_runup_exits_1_with_message():
    process = cli("runup", str(EXAMPLE), "--json", "--no-progress",
                  "--set", "bearing.stiffness_relative=[[1.5, 6.0], [-6.0, 1.5]]",
                  "--set", "bearing.damping=[[2.0e4, 0.0], [0.0, 2.0e4]]", "--set", "runup.speed_end=300",
                  check=False)
    assert process.returncode == 1
    data = json.loads(process.stdout)
    assert data["stable"] is False and data["message"].startswith("unstable: amplitude grew ×")


def test_help_is_fast_to_import():
    # `antiresonance --help` must not import the numerical stack
    code = ("import sys; import antiresonance.cli as c; c.parser(); "
            "print(any(m in sys.modules for m in ('numba', 'xarray', 'matplotlib', 'scipy')))")
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout.strip() == "False"


def test_api_example_runs():
    from conftest import ROOT

    process = subprocess.run([sys.executable, str(ROOT / "examples" / "jeffcott_api.py"), "300"],
                             capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    assert "ε = 0.8: disc vertical 1st-critical peak" in process.stdout
