"""Oil whip of the ROSS tutorial rotor on plain fluid-film bearings (examples/ross_tutorial_fluid_film.toml, the
case of issue 12): the run-up, the response and the stability analysis agree that it goes unstable.

References: the eigenvalues of the same model (the frozen-coefficient verdict, independent of the run-up): the
onset speed where the least log dec crosses 0, and the real part and frequency of the unstable mode; and the
onset on the closed-form short (Ocvirk) bearing's coefficients instead of the Reynolds solver's.  A plain
journal bearing's whip is a forward whirl at about half the running speed at its onset (whirl frequency ratio
≈ 0.5, e.g. Childs, *Turbomachinery Rotordynamics*, 1993, §3.6), and the run-up must stop on it, not call it
stable.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.linear.stability import stability_threshold
from antiresonance.io.model_file import load_model

ROTOR = ROOT / "examples" / "ross_tutorial_fluid_film.toml"


def cli(*args):
    return subprocess.run([sys.executable, "-m", "antiresonance.cli", *args, str(ROTOR), "--json"],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def spec():
    return load_model(ROTOR)


@pytest.fixture(scope="module")
def onset(spec):
    result = stability_threshold(spec.model, np.linspace(5.0, 400.0, 80), 8)
    assert not result.stable and result.onset_speed is not None
    assert 0.40 < result.whirl_frequency_ratio < 0.6
    return result.onset_speed


def unstable_mode(spec, speed: float) -> complex:
    lam = modes(spec.model.system(speed)).eigenvalues
    return lam[np.argmax(lam.real)]


def test_the_eigenvalues_give_an_oil_whip_onset(spec, onset):
    assert 150.0 < onset < 300.0
    assert unstable_mode(spec, 0.98 * onset).real < 0 < unstable_mode(spec, 1.02 * onset).real


def test_the_short_bearing_closed_form_puts_the_onset_within_3_percent(spec, onset):
    # The same rotor on Ocvirk short-bearing coefficients (closed form, bearings/short_bearing.py; L/D = 0.5)
    # instead of the Reynolds solution: measured 208.1 against 211.1 rad/s, whirl frequency ratio 0.534 / 0.526.
    from dataclasses import replace

    from antiresonance.bearings.geometry import JournalBearing
    from antiresonance.bearings.short_bearing import short_bearing_table

    speeds = np.linspace(5.0, 400.0, 80)
    table = short_bearing_table(JournalBearing(0.05, 0.025, 40e-6, 0.0277), (-432.5, 0.0), speeds)
    line = replace(spec.model, bearings=tuple(replace(b, bearing=table) for b in spec.model.bearings))
    short = stability_threshold(line, speeds, 8)
    assert short.onset_speed == pytest.approx(onset, rel=0.03)
    assert 0.45 < short.whirl_frequency_ratio < 0.56


def test_runup_past_the_onset_stops_on_the_growing_subsynchronous_whirl(spec, onset, tmp_path):
    process = cli("runup", "--no-progress", "--out", str(tmp_path / "whip.nc"))
    assert process.returncode == 1, process.stderr
    data = json.loads(process.stdout)
    assert data["verdict"] == "unstable" and data["stable"] is False
    growth = data["growth"]
    assert 0.95 * onset < growth["speed_begin_rad_s"] < growth["speed_end_rad_s"] < 400.0
    end = unstable_mode(spec, growth["speed_end_rad_s"])
    assert growth["frequency_rad_s"] == pytest.approx(abs(end.imag), rel=0.05)  # forward: positive
    assert growth["frequency_rad_s"] < 0.6 * growth["speed_end_rad_s"]  # subsynchronous
    assert 0 < growth["growth_rate_per_s"] < 1.5 * end.real
    assert growth["max_real_per_s"] == pytest.approx(end.real, rel=1e-6) and growth["max_real_of"] == "eigenvalues"
    assert "forward whirl" in data["message"]
    # this run stops on a revolution's end: its envelope ends with that revolution, not an empty one (a drop to 0)
    import xarray as xr

    with xr.open_dataset(tmp_path / "whip.nc") as saved:
        assert np.all(np.diff(saved["time"].values) > 0) and np.all(saved["envelope"].values[-1, :, 2] > 0)


def test_the_whip_frequency_is_the_one_in_the_runs_own_history(tmp_path):
    """Issue 21 item 2: the whirl the verdict names is where the spectrum of the run's saved history has its
    largest subsynchronous peak (the last 1.5 s before the stop, Hann window), within 3 %."""
    import xarray as xr

    process = cli("runup", "--no-progress", "--history", "0.002", "--out", str(tmp_path / "whip.nc"))
    assert process.returncode == 1, process.stderr
    growth = json.loads(process.stdout)["growth"]
    with xr.open_dataset(tmp_path / "whip.nc") as saved:
        t = saved["history_time"].values
        dofs = list(saved["dof"].values)
        y = saved["history"].values[:, dofs.index(f"{growth['station']}_y")]
        z = saved["history"].values[:, dofs.index(f"{growth['station']}_z")]
    last = t > t[-1] - 1.5
    w = (y + 1j * z)[last]
    spectrum = np.abs(np.fft.fft((w - w.mean()) * np.hanning(w.size), 16 * w.size))
    frequencies = 2 * np.pi * np.fft.fftfreq(16 * w.size, t[1] - t[0])
    below = np.abs(frequencies) < 0.8 * growth["speed_end_rad_s"]  # the unbalance response is at ±Ω
    peak = frequencies[below][np.argmax(spectrum[below])]
    assert growth["frequency_rad_s"] == pytest.approx(peak, rel=0.03)


def test_a_sweep_that_misses_the_operating_range_is_not_its_verdict(onset):
    """Issue 21 item 1: the stability verdict is for the operating range, checked there whatever sweep is asked
    for.  A sweep of 100-180 rad/s (below the 211 rad/s onset) with an operating range of 220-300 rad/s (past
    it) was "stable: True", its least log dec taken on the sweep and labelled as the operating range's.  Both
    commands exit 1 on the unstable verdict (one exit status per verdict: ``response`` exited 0)."""
    for command in ("response", "stability"):
        process = cli(command, "--speeds", "100:180:5", "--operating-range", "220:300")
        assert process.returncode == 1, process.stderr
        data = json.loads(process.stdout)
        level = (data["stability"] if command == "response" else data)["level1"]
        assert data["stable"] is False and level["verdict"] == "unstable"
        assert level["range_rad_s"] == [220.0, 300.0] and 220.0 <= level["at_speed_rad_s"] <= 300.0
        onset_speed = (data["stability"] if command == "response" else data)["onset_speed_rad_s"]
        assert onset_speed == pytest.approx(onset, rel=1e-3)


def test_response_and_stability_say_unstable_on_the_same_range(onset):
    response = cli("response")
    assert response.returncode == 0, response.stderr
    data = json.loads(response.stdout)
    assert data["stable"] is False
    assert data["stability"]["onset_speed_rad_s"] == pytest.approx(onset, rel=0.02)
    # the file's operating range (150-200 rad/s) lies below the onset: a marginal Level I verdict, the onset named
    stability = cli("stability", "--speeds", "5:400:80")
    assert stability.returncode == 0, stability.stderr
    data = json.loads(stability.stdout)
    assert data["onset_speed_rad_s"] == pytest.approx(onset, rel=1e-3) and data["stable"] is False
    assert data["level1"]["verdict"] == "marginal" and "onset of instability at" in data["message"]
    # an operating range reaching past the onset is unstable: exit 1
    beyond = cli("stability", "--speeds", "5:400:80", "--operating-range", "150:300")
    assert beyond.returncode == 1 and json.loads(beyond.stdout)["level1"]["verdict"] == "unstable"
