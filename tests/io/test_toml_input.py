"""--set KEY=VALUE: dotted keys as before, [n] indices into arrays of tables, one-line errors for bad paths."""

import pytest
from conftest import ROOT

from antiresonance.errors import InputError
from antiresonance.io.model_file import load_model
from antiresonance.io.toml_input import apply_overrides, parse_override, read_toml

TURBINE = ROOT / "examples" / "turbine.toml"
DATA = read_toml(TURBINE)


def test_paths_are_keys_and_indices():
    assert parse_override("excitation.eps=0.8") == (["excitation", "eps"], 0.8)
    assert parse_override("segment[3].outer_diameter=0.41") == (["segment", 3, "outer_diameter"], 0.41)
    assert parse_override('bearing[0].table="b.nc"') == (["bearing", 0, "table"], "b.nc")
    assert parse_override("bearing[1].excitation.eps = 0.0") == (["bearing", 1, "excitation", "eps"], 0.0)
    assert parse_override("runup.speed_end=9000 rpm") == (["runup", "speed_end"], "9000 rpm")


def test_indices_reach_arrays_of_tables_and_tables_are_still_created():
    data = apply_overrides(DATA, ["segment[3].outer_diameter=0.41", "segment[0].divisions=16",
                                  'bearing[1].name="aft"', "solver.step=1e-4", "newsection.key=1"])
    assert data["segment"][3]["outer_diameter"] == 0.41 and data["segment"][0]["divisions"] == 16
    assert data["bearing"][1]["name"] == "aft" and data["solver"]["step"] == 1e-4
    assert data["newsection"] == {"key": 1}
    assert DATA["segment"][3]["outer_diameter"] == 0.426  # the original is not touched
    line = load_model(TURBINE, ["segment[3].outer_diameter=0.41", "segment[0].divisions=16"]).model
    assert line.segments[0].length == pytest.approx(3.5 / 60 / 16)
    assert line.segments[16 + 1 + 1].outer_diameter == 0.41  # 16 + 1 + 1 sub-segments before segment[3]


def test_a_whole_array_element_can_be_replaced(tmp_path):
    table = tmp_path / "b.csv"
    table.write_text("# name = spring\n# method = table\n# load_N = nan, nan\n"
                     "speed_rad_s,eccentricity,attitude_deg,sommerfeld,K_yy,K_yz,K_zy,K_zz,C_yy,C_yz,C_zy,C_zz\n"
                     "0.0,nan,nan,nan,1e9,0,0,1e9,1e5,0,0,1e5\n")
    spec = load_model(TURBINE, [f'bearing[0]={{station = "bearing1", table = "{table}"}}'])
    assert spec.model.bearings[0].name == "spring"
    assert spec.model.bearings[0].at(300.0)[0][0, 0] == 1e9


@pytest.mark.parametrize("override, key, fragment", [
    ("segment[99].divisions=2", "segment[99].divisions", "the file has 60 [[segment]] (indices 0..59)"),
    ("segment.divisions=2", "segment.divisions", "pick one, segment[0].divisions"),
    ("rotor[0].start='x'", "rotor[0].start", "not an array of tables"),
    ("rotor.start.name='x'", "rotor.start.name", "'rotor.start' is not a table"),
    ("unbalance[1].magnitude=1", "unbalance[1].magnitude", "has 1 [[unbalance]] (indices 0..0)"),
    ("added_mass[0]x=1", "--set", "dotted key and [n] indices"),
    ("segment[-1].length=1", "--set", "dotted key and [n] indices"),
    ("no_equals_sign", "--set", "expected KEY=VALUE"),
])
def test_bad_paths_are_one_line_errors_naming_the_key(override, key, fragment):
    with pytest.raises(InputError) as error:
        apply_overrides(DATA, [override])
    assert error.value.key == key and fragment in str(error.value) and "\n" not in str(error.value)


def test_a_bad_key_under_an_index_is_named_by_the_schema():
    with pytest.raises(InputError) as error:
        load_model(TURBINE, ["segment[3].outer_diamter=0.41"])
    assert error.value.key == "segment[3].outer_diamter" and "unknown key" in error.value.allowed
    with pytest.raises(InputError) as error:
        load_model(TURBINE, ["segment[3].outer_diameter=-0.41"])
    assert error.value.key == "segment[3].outer_diameter"
