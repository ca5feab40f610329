"""Reading ROSS rotor files: structure, the frame mapping of the bearing coefficients, and refused input."""

import json
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from antiresonance.errors import InputError
from antiresonance.io.model_file import build
from antiresonance.io.ross_file import convert, read_ross_file, shaft_line_data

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
    (lambda d: d.__setitem__("parameters", {"alpha": 0.5}), "parameters.alpha"),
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


def test_a_converted_speed_table_extrapolates_linearly_as_ross_so_the_model_loads(ross_data, tmp_path):
    """ROSS tables rarely start at rest (the run-up here does) and ``--speed-end`` may pass their last speed: a
    speed-dependent bearing is written with ROSS's own linear extrapolation from the end intervals, ``extrapolate =
    "linear"`` (issue 23; it was a row at the run's end and hold beyond), a constant one without it."""
    data = tomllib.loads(FIXTURE.read_text())
    for name in ("BearingElement_Bearing 0", "BearingElement_Bearing 1"):
        data[name]["frequency"] = [100.0, 500.0, 1000.0]
    converted = shaft_line_data(data, 2, speed_end=1500.0)
    assert [bearing["extrapolate"] for bearing in converted["bearing"]] == ["linear", "linear"]
    assert [row[0] for row in converted["bearing"][0]["coefficients"]] == [100.0, 500.0, 1000.0]  # ROSS's rows
    bearing = build(converted).model.bearings[0]
    kxx = data["BearingElement_Bearing 0"]["kxx"]  # [1e7, 1.4e7, 2e7]: K_zz
    assert bearing.at(0.0)[0][1, 1] == pytest.approx(kxx[0] - 100.0 * (kxx[1] - kxx[0]) / 400.0, rel=1e-12)
    assert bearing.at(1500.0)[0][1, 1] == pytest.approx(kxx[2] + 500.0 * (kxx[2] - kxx[1]) / 500.0, rel=1e-12)
    assert bearing.at(2000.0)[0][1, 1] == pytest.approx(kxx[2] + 1000.0 * (kxx[2] - kxx[1]) / 500.0, rel=1e-12)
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
    assert tomllib.loads(out.read_text())["bearing"][0]["extrapolate"] == "linear"


# ---- ROSS 3.x files: speed tables, rotor damping, losses, PCHIP tables, seals, sleeves (issue 23) ----------------

DATA = FIXTURE.parent
COMPRESSOR = DATA / "ross31_compressor.toml"  # ross.compressor_example() saved by ROSS 3.1.0 (Rotor.save)


def _ross31(name="ross31_tapered.toml"):
    return tomllib.loads((DATA / name).read_text())


def _elements(data):
    return [(name, table) for name, table in data.items() if name.startswith("ShaftElement_")]


def _as_speed_table(data):
    """The tapered fixture's bearings as ROSS 3.x writes a speed-dependent bearing: ``speed =``, not
    ``frequency =``."""
    for name in ("BearingElement_Bearing 0", "BearingElement_Bearing 1"):
        data[name]["speed"] = data[name].pop("frequency")
    return data


def test_a_ross3_speed_table_reads_like_a_frequency_table():
    by_frequency = build(shaft_line_data(_ross31(), 2)).model.bearings[0]
    by_speed = build(shaft_line_data(_as_speed_table(_ross31()), 2)).model.bearings[0]
    np.testing.assert_array_equal(by_speed.speeds, by_frequency.speeds)
    np.testing.assert_array_equal(by_speed.stiffness, by_frequency.stiffness)
    np.testing.assert_array_equal(by_speed.damping, by_frequency.damping)


def test_a_table_error_names_the_key_the_file_uses():
    data = _as_speed_table(_ross31())
    data["BearingElement_Bearing 0"]["kxx"] = [1e7, 2e7]
    with pytest.raises(InputError) as error:
        shaft_line_data(data)
    assert error.value.key == "BearingElement_Bearing 0.speed"
    assert error.value.value == [0.0, 500.0, 1000.0]
    both = _as_speed_table(_ross31())
    both["BearingElement_Bearing 0"]["frequency"] = [0.0, 100.0, 200.0]  # a 2-D (speed, whirl frequency) table
    with pytest.raises(InputError, match="2-D") as error:
        shaft_line_data(both)
    assert error.value.key == "BearingElement_Bearing 0.frequency"


def test_rotor_damping_as_ross31_writes_it_is_refused_by_key_and_value():
    """ROSS 3.1 writes a rotor's α M + β K under ``[parameters]`` (benchmarks/ross_compressor.py saved this file);
    it used to convert with exit 0 and the damping dropped."""
    data = read_ross_file(DATA / "ross31_damped.toml")
    assert data["parameters"]["alpha"] == 1.5
    with pytest.raises(InputError) as error:
        shaft_line_data(data)
    assert (error.value.key, error.value.value) == ("parameters.alpha", 1.5)
    for key, value in (("beta", 2e-5), ("default_damping_ratio", 0.01), ("modal_damping_ratio", [0.01, 0.02])):
        data = _ross31()
        data["parameters"][key] = value
        with pytest.raises(InputError) as error:
            convert(data)  # refused whatever --allow-loss says
        assert (error.value.key, error.value.value) == (f"parameters.{key}", value)
    data = _ross31()
    data["parameters"].update(alpha=0.0, beta=0.0, default_damping_ratio=0.0, modal_damping_ratio=None)
    assert convert(data).lost == []


def test_every_field_not_converted_is_listed_and_refused_unless_allowed():
    data = _ross31()
    data["BearingElement_Bearing 0"]["mxx"] = [1.0, 1.0, 1.0]
    data["BearingElement_Bearing 1"]["kzz"] = [5e6, 5e6, 5e6]
    data["ShaftElement_Shaft Element 2"]["axial_force"] = 1000.0
    data["DiskElement_Disk 0"]["unknown_key"] = 3
    lost = convert(data).lost
    assert [item.split(" = ")[0] for item in lost] == [
        "ShaftElement_Shaft Element 2.axial_force", "DiskElement_Disk 0.unknown_key",
        "BearingElement_Bearing 0.mxx", "BearingElement_Bearing 1.kzz"]
    with pytest.raises(InputError, match="and 3 more field") as error:
        shaft_line_data(data)
    assert error.value.key == "ShaftElement_Shaft Element 2.axial_force"
    assert build(shaft_line_data(data, 2, allow_loss=True)).model.n_stations == 25
    assert convert(_ross31()).lost == [] and convert(read_ross_file(COMPRESSOR)).lost == []


def test_convert_cli_refuses_a_loss_and_lists_it_with_allow_loss(tmp_path):
    data = _ross31()
    data["BearingElement_Bearing 0"]["mxx"] = [1.0, 1.0, 1.0]
    path, out = tmp_path / "ross.toml", tmp_path / "converted.toml"
    path.write_text(tomli_w.dumps(data))
    command = [sys.executable, "-m", "antiresonance.cli", "convert", str(path), "--out", str(out), "--divisions", "2"]
    process = subprocess.run(command, capture_output=True, text=True)
    assert process.returncode == 2 and "BearingElement_Bearing 0.mxx" in process.stderr and not out.exists()
    process = subprocess.run(command + ["--allow-loss", "--json"], capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    summary = json.loads(process.stdout)
    assert summary["lost"] == ["BearingElement_Bearing 0.mxx = [1.0, 1.0, 1.0]: added mass of a bearing is not "
                               "supported (a seal's is)"]
    assert summary["tables"]["ross_interpolation"] == "pchip"
    text = out.read_text()
    assert "# NOT CONVERTED (1 ROSS fields, --allow-loss):\n#   BearingElement_Bearing 0.mxx" in text
    assert "# speed tables: ROSS pchip" in text


def test_pchip_tables_are_converted_as_pchip_and_extrapolated_as_ross():
    """ROSS 3.x: SciPy PCHIP through the table, linear from the end slopes outside it.  The converted table is
    ROSS's rows with ``interpolation = "pchip"`` and ``extrapolate = "linear"``: the same curve everywhere (it was
    resampled to within PCHIP_TOLERANCE and held beyond the run's range)."""
    from scipy.interpolate import PchipInterpolator

    data = _as_speed_table(_ross31())
    table = data["BearingElement_Bearing 0"]
    table["speed"] = [100.0, 300.0, 600.0, 1000.0]
    table["kxx"], table["kxy"] = [1e7, 1.2e7, 1.9e7, 2e7], [1e6, 3e6, 3.5e6, 5e6]
    for key in ("kyx", "kyy", "cxx", "cxy", "cyx", "cyy"):
        table[key] = table[key] + [table[key][-1] * 1.1]
    written = shaft_line_data(data, 2, speed_end=1500.0)["bearing"][0]
    assert (written["interpolation"], written["extrapolate"]) == ("pchip", "linear")
    assert [row[0] for row in written["coefficients"]] == table["speed"]
    bearing = build(shaft_line_data(data, 2, speed_end=1500.0)).model.bearings[0]
    s = np.array(table["speed"])
    kxx, kxy = PchipInterpolator(s, table["kxx"]), PchipInterpolator(s, table["kxy"])
    speeds = np.linspace(100.0, 1000.0, 401)
    k = np.array([bearing.at(w)[0] for w in speeds])
    np.testing.assert_allclose(k[:, 1, 1], kxx(speeds), rtol=1e-13)
    np.testing.assert_allclose(-k[:, 1, 0], kxy(speeds), rtol=1e-13)
    slope_low, slope_high = kxx.derivative()(100.0), kxx.derivative()(1000.0)
    assert bearing.at(0.0)[0][1, 1] == pytest.approx(1e7 - 100.0 * slope_low, rel=1e-12)
    assert bearing.at(50.0)[0][1, 1] == pytest.approx(1e7 - 50.0 * slope_low, rel=1e-12)
    assert bearing.at(1500.0)[0][1, 1] == pytest.approx(2e7 + 500.0 * slope_high, rel=1e-12)
    assert bearing.at(2000.0)[0][1, 1] == pytest.approx(2e7 + 1000.0 * slope_high, rel=1e-12)  # ROSS's, not held
    linear = _as_speed_table(_ross31())
    linear["BearingElement_Bearing 0"]["interpolation"] = "linear"
    rows = shaft_line_data(linear, 2, speed_end=1000.0)["bearing"][0]
    assert [row[0] for row in rows["coefficients"]] == [0.0, 500.0, 1000.0] and "interpolation" not in rows


def test_seals_are_converted_as_seals_beside_a_bearing_and_two_at_a_node_summed():
    """A ROSS SealElement is a [[seal]] named by its tag, also at a bearing's node; its constant mass
    coefficients are the seal's mass (ROSS frame mapped as K); two seals at one node are one [[seal]], their
    tables summed on the union of their speeds."""
    data = _as_speed_table(_ross31())
    seal = {key: value for key, value in data["BearingElement_Bearing 1"].items()}
    seal.update(n=6, tag="Seal 1", color="#77ACA2", scale_factor=0.5)
    seal.update(mxx=[2.0] * 3, myy=[3.0] * 3, mxy=[0.5] * 3, myx=[-0.25] * 3, mzz=[0.0] * 3)
    data["SealElement_Seal 1"] = seal
    conversion = convert(data, 2)
    assert conversion.seals == [("Seal 1", "node6")] and conversion.lost == []
    assert [row["name"] for row in conversion.model["bearing"]] == ["Bearing 0", "Bearing 1"]
    (written,) = conversion.model["seal"]
    assert (written["name"], written["station"]) == ("Seal 1", "node6")
    assert written["mass"] == [[3.0, 0.25], [-0.5, 2.0]]  # [[myy, -myx], [-mxy, mxx]]
    line = build(conversion.model).model
    np.testing.assert_array_equal(line.seals[0].at(250.0)[0], line.bearings[1].at(250.0)[0])
    data["SealElement_Seal 1"]["n"] = 12  # at Bearing 1's node: beside it
    line = build(convert(data, 2).model).model
    assert [s.station for s in line.seals] == ["node12"] and len(line.bearings) == 2
    data["SealElement_Seal 1"]["myy"] = [3.0, 3.1, 3.2]  # a speed-dependent mass: listed, not converted
    assert convert(data, 2).lost == ["SealElement_Seal 1.myy = [3.0, 3.1, 3.2]: a seal's added mass must not "
                                     "change with speed (a constant one is converted)"]
    data["SealElement_Seal 1"]["myy"] = [3.0] * 3
    data["SealElement_Seal 2"] = {**data["SealElement_Seal 1"], "tag": "Seal 2", "speed": [0.0, 250.0, 1000.0]}
    data["SealElement_Seal 1"]["interpolation"] = data["SealElement_Seal 2"]["interpolation"] = "linear"
    conversion = convert(data, 2)
    (summed,) = conversion.model["seal"]
    assert summed["name"] == "Seal 1 + Seal 2" and conversion.tables["summed"] == ["Seal 1 + Seal 2"]
    assert summed["mass"] == [[6.0, 0.5], [-1.0, 4.0]]
    table = build(conversion.model).model.seals[0]
    np.testing.assert_array_equal(table.speeds[:4], [0.0, 250.0, 500.0, 1000.0])
    s1 = data["SealElement_Seal 1"]
    expected = np.interp(250.0, s1["speed"], s1["kxx"]) + data["SealElement_Seal 2"]["kxx"][1]
    assert table.at(250.0)[0][1, 1] == pytest.approx(expected, rel=1e-12)


def test_sleeves_add_their_mass_and_stiffness_to_the_shaft():
    """Two parallel elements at a node (ROSS's sleeves): one tube with ρA = Σ ρᵢAᵢ, ρI = Σ ρᵢIᵢ, EI = Σ EᵢIᵢ
    and κGA = Σ κᵢGᵢAᵢ, against the hand computation for a Ø50 mm steel shaft in a Ø50-80 mm aluminium sleeve."""
    data = _ross31()
    for name, table in _elements(data):
        table["shear_effects"] = True
    shaft = data["ShaftElement_Shaft Element 1"]
    sleeve = {**shaft, "idl": 0.05, "odl": 0.08, "idr": 0.05, "odr": 0.08, "tag": "sleeve",
              "material": {"name": "aluminium", "rho": 2700.0, "E": 70e9, "G_s": 26e9}}
    data["ShaftElement_sleeve"] = sleeve
    conversion = convert(data, 1)
    assert conversion.sleeves == 1
    line = build(conversion.model).model
    segment = line.segments[1]
    area = lambda do, di: np.pi / 4 * (do**2 - di**2)  # noqa: E731
    second = lambda do, di: np.pi / 64 * (do**4 - di**4)  # noqa: E731
    assert segment.density * segment.area == pytest.approx(7810 * area(0.05, 0) + 2700 * area(0.08, 0.05), rel=1e-12)
    assert segment.density * segment.second_moment == pytest.approx(
        7810 * second(0.05, 0) + 2700 * second(0.08, 0.05), rel=1e-12)
    assert segment.youngs_modulus * segment.second_moment == pytest.approx(
        211e9 * second(0.05, 0) + 70e9 * second(0.08, 0.05), rel=1e-12)
    # the steel core outweighs the sleeve: (D² + d²)/16 = ρI/ρA needs no bore, so d = 0 and D = 4 √(ρI/ρA)
    assert segment.inner_diameter == 0.0 and segment.outer_diameter == pytest.approx(
        4 * np.sqrt(segment.second_moment / segment.area), rel=1e-14)
    cowper = lambda nu, m2: 6 * (1 + nu) * (1 + m2)**2 / ((7 + 6 * nu) * (1 + m2)**2 + (20 + 12 * nu) * m2)  # noqa
    kga = (cowper(211 / 162.4 - 1, 0) * 81.2e9 * area(0.05, 0)
           + cowper(70 / 52 - 1, (0.05 / 0.08)**2) * 26e9 * area(0.08, 0.05))
    assert segment.timoshenko_coefficient * segment.shear_modulus * segment.area == pytest.approx(kga, rel=1e-12)
    plain = build(shaft_line_data(_ross31(), 1)).model
    sleeve_mass = 2700 * area(0.08, 0.05) * shaft["L"]
    assert line.total_mass == pytest.approx(plain.total_mass + sleeve_mass, rel=1e-12)
    data["ShaftElement_sleeve"]["L"] = 0.05
    with pytest.raises(InputError) as error:
        convert(data, 1)
    assert error.value.key == "ShaftElement_sleeve.L"


def test_the_compressor_converts_with_its_seals_and_sleeves():
    """ross.compressor_example() (ROSS 3.1.0): 91 shaft elements on 55 nodes (36 sleeved), 7 disks, 2 bearings,
    12 seals; the same mass as ROSS's Rotor.m and 1768 states at the default 4 divisions."""
    conversion = convert(read_ross_file(COMPRESSOR))
    assert conversion.lost == [] and conversion.sleeves == 36 and len(conversion.seals) == 12
    line = build(conversion.model).model
    assert line.total_mass == pytest.approx(246.87036435603625, rel=1e-12)
    assert line.n_stations == 221 and len(line.bearings) == 2 and len(line.seals) == 12
    assert conversion.tables["axis"] == "speed" and conversion.tables["summed"] == []
    assert {s.coefficients.interpolation for s in line.seals} == {"pchip"}
