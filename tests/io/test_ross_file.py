"""Reading ROSS rotor files: structure, the frame mapping of the bearing coefficients, and refused input."""

import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from antiresonance.errors import InputError
from antiresonance.io.model_file import build
from antiresonance.io.ross_file import read_ross_file, shaft_line_data

FIXTURE = Path(__file__).resolve().parents[1] / "validation" / "data" / "ross23_tapered.toml"


@pytest.fixture(scope="module")
def ross_data():
    return read_ross_file(FIXTURE)


def test_structure_and_total_mass(ross_data):
    """12 elements × 4 segments, two disks, two bearings; ROSS's Rotor.m = 107.73482274712012 kg."""
    line = build(shaft_line_data(ross_data, 4)).model
    assert len(line.segments) == 48 and line.n_stations == 49
    assert [a.station for a in line.added_masses] == ["node4", "node8"]
    assert line.total_mass == pytest.approx(107.73482274712012, rel=1e-12)
    assert not line.shear and line.gyroscopic
    taper = np.array([s.outer_diameter for s in line.segments[12:16]])  # ROSS element 3: Ø50 → 70 mm
    ends = 0.05 + 0.02 * np.arange(5) / 4
    np.testing.assert_allclose(taper**2, (ends[:-1]**2 + ends[:-1] * ends[1:] + ends[1:]**2) / 3, rtol=1e-14)
    assert line.segments[0].poisson_ratio == pytest.approx(211e9 / (2 * 81.2e9) - 1, rel=1e-14)


def test_bearing_frame_mapping(ross_data):
    """K_yy = kyy, K_zz = kxx, K_yz = −kyx, K_zy = −kxy (x_ROSS = −z), at each table speed."""
    bearing = build(shaft_line_data(ross_data)).model.bearings[0]
    table = ross_data["BearingElement_Bearing 0"]
    np.testing.assert_array_equal(bearing.speeds, table["frequency"])
    np.testing.assert_array_equal(bearing.stiffness[:, 0, 0], table["kyy"])
    np.testing.assert_array_equal(bearing.stiffness[:, 1, 1], table["kxx"])
    np.testing.assert_array_equal(bearing.stiffness[:, 0, 1], -np.array(table["kyx"]))
    np.testing.assert_array_equal(bearing.stiffness[:, 1, 0], -np.array(table["kxy"]))
    np.testing.assert_array_equal(bearing.damping[:, 1, 0], -np.array(table["cxy"]))


@pytest.mark.parametrize("edit,key", [
    (lambda d: d.__setitem__("PointMass_p", {"n": 2, "m": 1.0}), "ross_file"),
    (lambda d: d["ShaftElement_Shaft Element 3"].__setitem__("n", 2), "ShaftElement.n"),
    (lambda d: d["ShaftElement_Shaft Element 3"].__setitem__("shear_effects", True), "ShaftElement.shear_effects"),
    (lambda d: d["ShaftElement_Shaft Element 0"].__setitem__("rotary_inertia", False),
     "ShaftElement_Shaft Element 0.rotary_inertia"),
    (lambda d: d["ShaftElement_Shaft Element 0"].__setitem__("alpha", 0.1), "ShaftElement_Shaft Element 0.alpha"),
    (lambda d: d["BearingElement_Bearing 0"].__setitem__("mxx", [1.0, 1.0, 1.0]), "BearingElement_Bearing 0.mxx"),
    (lambda d: d["BearingElement_Bearing 0"].__setitem__("n_link", 20), "BearingElement_Bearing 0.n_link"),
    (lambda d: d["BearingElement_Bearing 0"].__setitem__("kxx", [1e7, 2e7]), "BearingElement_Bearing 0.frequency"),
    (lambda d: d["DiskElement_Disk 0"].__setitem__("n", 40), "DiskElement_Disk 0.n"),
    (lambda d: d.__setitem__("alpha", 0.5), "rotor.alpha"),
])
def test_unsupported_content_is_refused_by_name(edit, key):
    data = tomllib.loads(FIXTURE.read_text())
    edit(data)
    with pytest.raises(InputError) as error:
        shaft_line_data(data)
    assert error.value.key == key


def test_not_a_ross_file(tmp_path):
    path = tmp_path / "model.toml"
    path.write_text('[model]\ntype = "jeffcott"\n')
    with pytest.raises(InputError, match="ross_version"):
        read_ross_file(path)


def test_convert_cli_writes_a_model_that_loads(tmp_path):
    out = tmp_path / "converted.toml"
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", "convert", str(FIXTURE), "--out", str(out),
                              "--divisions", "2"], capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", "modes", str(out), "--json"],
                             capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    assert "eigenvalues" in process.stdout


def test_a_converted_speed_table_holds_its_end_values_so_the_model_loads(ross_data, tmp_path):
    """ROSS tables rarely start at rest (the run-up here does) and ``--speed-end`` may pass their last speed: a
    speed-dependent bearing is written with ``extrapolate = "hold"`` (issue 11), a constant one without it."""
    data = tomllib.loads(FIXTURE.read_text())
    for name in ("BearingElement_Bearing 0", "BearingElement_Bearing 1"):
        data[name]["frequency"] = [100.0, 500.0, 1000.0]
    converted = shaft_line_data(data, 2, speed_end=1500.0)
    assert [bearing["extrapolate"] for bearing in converted["bearing"]] == ["hold", "hold"]
    bearing = build(converted).model.bearings[0]
    np.testing.assert_array_equal(bearing.at(0.0)[0], bearing.at(100.0)[0])
    np.testing.assert_array_equal(bearing.at(1500.0)[0], bearing.at(1000.0)[0])
    constant = tomllib.loads(FIXTURE.read_text())
    for name in ("BearingElement_Bearing 0", "BearingElement_Bearing 1"):
        table = constant[name]
        for key in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"):
            table[key] = np.ravel(table[key])[0] if key in table else 0.0
        table.pop("frequency")
    assert all("extrapolate" not in bearing for bearing in shaft_line_data(constant, 2)["bearing"])
    path = tmp_path / "ross.toml"
    path.write_text(tomli_w.dumps(data))
    out = tmp_path / "converted.toml"
    process = subprocess.run([sys.executable, "-m", "antiresonance.cli", "convert", str(path), "--out", str(out),
                              "--divisions", "2", "--speed-end", "1500"], capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    assert tomllib.loads(out.read_text())["bearing"][0]["extrapolate"] == "hold"
