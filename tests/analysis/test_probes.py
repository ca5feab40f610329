"""Probes (station and orientation, as ROSS's ``Probe(node, angle)``) and the API 684 rows per probe (issue 21
item 5): the orbit's major semi-axis merged a split critical that the horizontal probe reads as its own peak."""

from pathlib import Path

import numpy as np
import pytest

from antiresonance.analysis.linear.api684 import probe_assessment
from antiresonance.analysis.linear.probes import Probe, default_probes, parse_probes, probe_curves
from antiresonance.analysis.methods import station_response, steady_response
from antiresonance.errors import InputError

FLUID_FILM = Path(__file__).resolve().parents[2] / "examples" / "ross_tutorial_fluid_film.toml"


def test_probe_readings_are_projections_of_the_orbit():
    """A probe at θ reads |ŷ cos θ + ẑ sin θ|; 0° and 90° are |ŷ| and |ẑ|; the major semi-axis bounds them all."""
    rng = np.random.default_rng(7)
    phasors = rng.normal(size=(5, 2, 2)) + 1j * rng.normal(size=(5, 2, 2))
    names = ("a", "b")
    curves = probe_curves([Probe("b", 0.0), Probe("b", 90.0), Probe("b", 30.0), Probe("b", None)], names, phasors)
    assert curves["b_y"] == pytest.approx(np.abs(phasors[:, 1, 0]))
    assert curves["b_z"] == pytest.approx(np.abs(phasors[:, 1, 1]))
    theta = np.radians(30.0)
    assert curves["b_30deg"] == pytest.approx(np.abs(phasors[:, 1, 0] * np.cos(theta) + phasors[:, 1, 1] * np.sin(theta)))
    angles = np.radians(np.linspace(0.0, 180.0, 3601))
    swept = np.abs(phasors[:, 1, :1] * np.cos(angles) + phasors[:, 1, 1:] * np.sin(angles)).max(axis=1)
    assert curves["b_r"] == pytest.approx(swept, rel=1e-6)


def test_parse_probes():
    names = ["disk1", "bearing1"]
    assert parse_probes("disk1", names) == default_probes(["disk1"])
    assert [p.name for p in parse_probes("disk1:vertical, bearing1:horizontal,disk1:major,disk1:45deg", names)] == \
        ["disk1_y", "bearing1_z", "disk1_r", "disk1_45deg"]
    assert parse_probes("disk1:270", names) == [Probe("disk1", 90.0)]  # a probe reads the same at θ + 180°
    for bad in ("disk9", "disk1:sideways", "disk1:1e400", "disk1:nan"):
        with pytest.raises(InputError, match="--probes"):
            parse_probes(bad, names)


def test_a_split_critical_gets_a_row_per_direction():
    """The ROSS tutorial rotor on plain bearings: the disc's horizontal (z) reading peaks at 109.0 rad/s and
    again at 111.1 rad/s; its orbit major semi-axis has one peak (111.0 rad/s).  The rows per probe keep both
    z peaks; each row's amplitude is the probe reading's maximum (searched here on a 0.001 rad/s grid)."""
    from antiresonance.io.model_file import load_model

    line = load_model(FLUID_FILM).model
    speeds = np.linspace(100.0, 120.0, 201)
    result = steady_response(line, speeds)
    rows = probe_assessment(result, lambda at: station_response(line, at), (150.0, 200.0),
                            parse_probes("disk1", [s.name for s in line.stations]))
    by_probe = {}
    for row in rows:
        by_probe.setdefault(row["dof"], []).append(row)
    assert [round(r["speed_rad_s"], 1) for r in by_probe["disk1_z"]] == [109.0, 111.1]
    assert [round(r["speed_rad_s"], 1) for r in by_probe["disk1_r"]] == [111.0]
    assert by_probe["disk1_y"][0]["probe"] == {"station": "disk1", "orientation": 0.0}
    assert by_probe["disk1_r"][0]["probe"] == {"station": "disk1", "orientation": "major"}
    names = [s.name for s in line.stations]
    fine = np.arange(108.0, 112.0, 0.001)
    z = probe_curves([Probe("disk1", 90.0)], names, station_response(line, fine))["disk1_z"]
    low = fine < 110.0
    assert by_probe["disk1_z"][0]["amplitude_m"] == pytest.approx(z[low].max(), rel=1e-6)
    assert by_probe["disk1_z"][1]["amplitude_m"] == pytest.approx(z[~low].max(), rel=1e-6)
    assert all(r["amplification_factor"] > 2.5 for r in by_probe["disk1_z"])  # both lightly damped criticals
