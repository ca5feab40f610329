"""``response`` with the excitation on: the harmonic-balance keys beside the analytic ones, equal to the API."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import xarray as xr
from conftest import EXAMPLE

from antiresonance.analysis.periodic.harmonic_balance import harmonic_balance
from antiresonance.io.model_file import load_model


def test_response_with_excitation_adds_harmonic_balance(tmp_path):
    out = tmp_path / "response.nc"
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", "response", str(EXAMPLE), "--json",
                              "--set", "excitation.eps=0.6", "--speeds", "150:350:101", "--out", str(out)],
                             capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    data = json.loads(process.stdout)
    assert {"peaks", "stable", "speed_range_rad_s", "n_speeds", "parameters"} <= set(data)  # the existing keys
    balance = data["harmonic_balance"]
    assert balance["status"] == "ok" and balance["convergence"]["converged"]
    spec = load_model(EXAMPLE)
    expected = harmonic_balance(spec.model, replace(spec.excitation, eps=0.6), np.linspace(150, 350, 101))
    assert balance["harmonics"] == expected.convergence["harmonics"]
    assert balance["maximum_m"]["disc_r"] == pytest.approx(float(np.max(expected.curves()["disc_r"])), rel=1e-12)
    unmodulated = max(p["amplitude_m"] for p in data["peaks"] if p["dof"] == "disc_r")
    assert balance["maximum_m"]["disc_r"] < unmodulated  # the paper's anti-resonance lowers the 1st critical
    with xr.open_dataset(out) as dataset:
        assert {"amplitude", "maximum", "harmonic_real", "sideband"} <= set(dataset.data_vars)
        assert dataset.sizes["order"] == 2 * balance["harmonics"] + 1
