"""[[bearing]] of a shaft-line file: constant, table file, inline rows or Reynolds geometry (cached by content),
the speed-range rule, per-bearing excitation, and errors that name the key."""

import copy
import math
import tomllib

import numpy as np
import pytest
from conftest import ROOT

from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.fluid_film import FluidFilmBearing
from antiresonance.bearings.linear import LinearBearing
from antiresonance.bearings.periodic import BearingExcitations
from antiresonance.bearings.reynolds import Grid
from antiresonance.bearings.speed_table import SpeedTable
from antiresonance.errors import InputError
from antiresonance.io.bearing_cache import cache_dir
from antiresonance.io.bearing_file import load_bearing_file
from antiresonance.io.bearing_table import write_bearing_table
from antiresonance.io.model_file import build, load_model

K = [[5e7, 1e7], [-1e7, 3e7]]
C = [[2e4, 1e3], [1e3, 3e4]]
ROW = [0.0, 5e7, 1e7, -1e7, 3e7, 2e4, 1e3, 1e3, 3e4]
GEOMETRY = {"geometry": "adjustable", "arcs": 2, "arc_deg": 150.0, "first_centre_deg": 180.0, "diameter": 0.18,
            "length": 0.12, "clearance": 180e-6, "viscosity": 0.03}
MODEL = {
    "model": {"type": "shaft_line"},
    "rotor": {"start": "left", "nominal_speed": 300.0},
    "segment": [{"length": 1.0, "outer_diameter": 0.1, "divisions": 4, "end": "mid"},
                {"length": 1.0, "outer_diameter": 0.1, "divisions": 4, "end": "right"}],
    "added_mass": [{"station": "mid", "mass": 50.0}],
    "bearing": [{"station": "left", "stiffness": K, "damping": C},
                {"station": "right", "coefficients": [ROW]}],
    "unbalance": [{"station": "mid", "magnitude": 1e-3}],
    "runup": {"speed_start": 100.0, "speed_end": 600.0, "acceleration": 100.0},
}


@pytest.fixture(autouse=True)
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("ANTIRESONANCE_CACHE", str(tmp_path / "cache"))


def with_bearing(k: int, **bearing) -> dict:
    data = copy.deepcopy(MODEL)
    data["bearing"][k] = {"station": data["bearing"][k]["station"], **bearing}
    return data


def test_constant_coefficients_are_a_linear_bearing_equal_to_a_one_row_table():
    line = build(MODEL).model
    constant, rows = line.bearings
    assert isinstance(constant.bearing, LinearBearing) and isinstance(rows.bearing, SpeedTable)
    for speed in (0.0, 300.0, 5000.0):
        for a, b in zip(constant.at(speed), rows.at(speed)):
            np.testing.assert_array_equal(a, b)


def test_a_table_file_written_by_the_bearing_command_is_a_bearing(tmp_path):
    table = SpeedTable.from_rows([[50.0, *np.ravel(K), *np.ravel(C)], [800.0, *(2 * np.ravel(K)), *np.ravel(C)]],
                                 name="file bearing")
    for name in ("b.nc", "b.csv"):
        write_bearing_table(table, tmp_path / "tables" / name, {"model": {"type": "bearing"}})
        path = tmp_path / "model.toml"
        path.write_text("")  # only its folder matters to the build below
        spec = build(with_bearing(0, table=f"tables/{name}"), tmp_path)
        bearing = spec.model.bearings[0]
        assert bearing.name == "file bearing"
        np.testing.assert_allclose(bearing.at(425.0)[0], 1.5 * np.array(K), rtol=1e-15)
    with pytest.raises(InputError) as error:
        build(with_bearing(0, table="tables/missing.nc"), tmp_path)
    assert error.value.key == "bearing[0].table" and "file not found" in str(error.value)


def test_outside_its_speed_range_a_table_is_an_error_naming_it_when_an_analysis_asks_unless_held():
    """Issue 21 item 9: a table that does not cover the [runup] section loads; the speeds an analysis uses are
    checked (a speed by the table, a run-up's range by the model), so a stability sweep inside the table runs
    while the run-up over the file's range is refused, naming the bearing and both ranges."""
    from antiresonance.analysis.linear.stability import stability_threshold

    rows = [[200.0, *ROW[1:]], [500.0, *ROW[1:]]]
    line = build(with_bearing(1, coefficients=rows, name="aft")).model  # the file's run: 100-600 rad/s
    assert stability_threshold(line, np.linspace(250.0, 450.0, 3), 4).speeds.size == 3
    with pytest.raises(InputError) as error:
        line.system(50.0)
    assert "[200, 500] rad/s of bearing 'aft'" in error.value.allowed
    with pytest.raises(InputError) as error:
        line.require_speeds(100.0, 600.0)
    assert error.value.key == "bearing" and error.value.value == "aft"
    assert "[200, 500] rad/s" in error.value.allowed and "[100, 600] rad/s" in error.value.allowed
    held = build(with_bearing(1, coefficients=rows, extrapolate="hold")).model
    held.require_speeds(100.0, 600.0)
    np.testing.assert_array_equal(held.bearings[1].at(50.0)[0], np.array(ROW[1:5]).reshape(2, 2))


@pytest.mark.parametrize("bearing, key, fragment", [
    ({"stiffness": K}, "bearing[0].damping", "required"),
    ({"stiffness": K, "damping": C, "coefficients": [ROW]}, "bearing[0].stiffness", "also has coefficients"),
    ({"table": "a.nc", "geometry": "b.toml"}, "bearing[0].geometry", "exactly one of"),
    ({"coefficients": [ROW], "load": [-1e3, 0.0]}, "bearing[0].load", "only for a geometry"),
    ({"coefficients": [ROW], "extrapolate": "cubic"}, "bearing[0].extrapolate", "error, hold, linear"),
    ({"coefficients": [ROW], "interpolation": "spline"}, "bearing[0].interpolation", "linear, pchip"),
    ({"stiffness": K, "damping": C, "interpolation": "pchip"}, "bearing[0].interpolation", "every speed"),
    ({"stiffness": K, "damping": C, "extrapolate": "hold"}, "bearing[0].extrapolate", "every speed"),
    ({"table": "b.txt"}, "bearing[0].table", ".nc or .csv"),
    ({"geometry": {**GEOMETRY, "clearance": -1.0}, "load": [-26e3, 0.0]}, "bearing[0].geometry.clearance", "> 0"),
    ({"geometry": "nowhere.toml"}, "bearing[0].geometry", "file not found"),
    ({"stiffness": K, "damping": C, "stifness": K}, "bearing[0].stifness", "unknown key"),
    ({"stiffness": K, "damping": C, "excitation": {"eps": 1.5}}, "bearing[0].excitation.eps", "[0, 1)"),
])
def test_bad_bearings_name_their_key(bearing, key, fragment):
    with pytest.raises(InputError) as error:
        build(with_bearing(0, **bearing), ROOT / "examples")
    assert error.value.key == key and fragment in str(error.value)


def test_a_geometry_is_solved_over_the_run_speeds_and_cached_by_content():
    """Inline and file geometry give the Reynolds table of the bearing file at the run's speeds (50 from
    speed_start to speed_end by default); the second load reads the cache; a changed clearance is a new key."""
    spec = load_bearing_file(ROOT / "examples" / "bearing_table2_1.toml")
    grid = {"n_theta": 48, "n_axial": 6}
    speeds = {"count": 4}
    inline = with_bearing(0, geometry=GEOMETRY, load=[-26000.0, 0.0], grid=grid, speeds=speeds)
    by_file = with_bearing(0, geometry="bearing_table2_1.toml", grid=grid, speeds=speeds)
    first = build(inline, ROOT / "examples").model.bearings[0].bearing
    cached = sorted(cache_dir().glob("*.csv"))
    assert len(cached) == 1
    again = build(by_file, ROOT / "examples").model.bearings[0].bearing
    assert sorted(cache_dir().glob("*.csv")) == cached  # same content, same key: read, not solved
    np.testing.assert_array_equal(first.speeds, np.linspace(100.0, 600.0, 4))
    reference = FluidFilmBearing(spec.bearing, spec.load, Grid(48, 6)).table(first.speeds)
    for table in (first, again):
        np.testing.assert_array_equal(table.stiffness, reference.stiffness)
        np.testing.assert_array_equal(table.damping, reference.damping)
        np.testing.assert_array_equal(table.eccentricity, reference.eccentricity)
    assert first.extrapolate == "hold"  # a geometry's table holds its ends (the film needs speed)
    wider = copy.deepcopy(inline)
    wider["bearing"][0]["geometry"]["clearance"] = 200e-6
    build(wider, ROOT / "examples")
    assert len(list(cache_dir().glob("*.csv"))) == 2


def test_a_run_from_rest_starts_the_geometry_table_at_a_two_hundredth_of_its_end():
    data = with_bearing(0, geometry=GEOMETRY, load=[-26000.0, 0.0], grid={"n_theta": 48, "n_axial": 6},
                        speeds={"count": 3})
    data["runup"]["speed_start"] = 0.0
    table = build(data).model.bearings[0].bearing
    assert table.table_range == pytest.approx((3.0, 600.0))


def test_per_bearing_excitation_takes_the_models_keys_it_does_not_give():
    data = with_bearing(1, coefficients=[ROW], excitation={"eps": 0.0})
    data["excitation"] = {"eps": 0.3, "omega_ex": 800.0, "waveform": "square"}
    spec = build(data)
    assert isinstance(spec.excitation, BearingExcitations)
    own, default = spec.model.bearings[1].excitation, Excitation(0.3, 800.0, waveform="square")
    assert own == Excitation(0.0, 800.0, waveform="square")
    assert spec.excitation.laws == (default, own)
    assert spec.excitation.omega_ex == 800.0 and spec.excitation.eps == 0.3
    data["bearing"][1]["excitation"] = {"omega_ex": 900.0}
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == "bearing[1].excitation.omega_ex" and "same Ω_ex" in error.value.allowed
    assert build(MODEL).excitation == Excitation()  # no own excitation: the model's law, as before


def test_example_files_load_on_every_kind_of_bearing():
    text = (ROOT / "examples" / "turbine.toml").read_text()
    data = tomllib.loads(text)
    assert all(b["extrapolate"] == "hold" for b in data["bearing"])
    spec = load_model(ROOT / "examples" / "turbine.toml")
    assert spec.model.bearings[0].bearing.table_range == pytest.approx((32.0, 1600.0))
    assert math.isclose(spec.runup.speed_end, 5 * 319.4)


def test_a_geometry_grid_above_the_film_cell_limit_is_refused_at_load(monkeypatch):
    """Issue 21: a geometry bearing's grid was solved at load whatever its size (it hung); it is held to the
    film-cell limit first, naming the grid key, and ``allow_large`` lifts the limit."""
    from antiresonance.io import shaft_line_bearings
    from antiresonance.io.limits import FILM_CELLS
    from antiresonance.io.model_file import build as build_model

    example = ROOT / "examples" / "ross_tutorial_fluid_film.toml"
    data = tomllib.loads(example.read_text())
    data["bearing"][0]["grid"] = {"n_theta": 100000, "n_axial": 100}

    def solved(*args, **kwargs):
        raise RuntimeError("solved")

    monkeypatch.setattr(shaft_line_bearings, "cached_table", solved)
    with pytest.raises(InputError) as error:
        build_model(data, example.parent)
    assert error.value.key == "bearing[0].grid.n_theta" and f"limit of {FILM_CELLS:.3g}" in error.value.allowed
    with pytest.raises(RuntimeError, match="solved"):  # lifted: the table would be computed
        build_model(data, example.parent, allow_large=True)


def test_a_geometry_bearing_without_a_load_carries_its_static_reaction(tmp_path):
    """Issue 20 item 2: a geometry bearing with no ``load`` takes its station's static reaction under gravity
    (``antiresonance static``; was: "bearing[0].load = None: required with an inline geometry").  The ROSS
    tutorial rotor on plain bearings without its typed loads equals the same file with the two reactions
    written in as loads."""
    import re

    from antiresonance.analysis.linear.static import STANDARD_GRAVITY
    from antiresonance.analysis.methods import static_equilibrium
    from antiresonance.io.model_file import load_model

    source = (ROOT / "examples" / "ross_tutorial_fluid_film.toml").read_text()
    bare = re.sub(r"^load = .*\n", "", source, flags=re.M)
    assert "load =" not in bare
    (tmp_path / "bare.toml").write_text(bare)
    line = load_model(tmp_path / "bare.toml").model
    reactions = {row["station"]: row["load_N"] for row in static_equilibrium(line, STANDARD_GRAVITY).bearings}
    assert sum(load[0] for load in reactions.values()) == pytest.approx(-line.total_mass * STANDARD_GRAVITY)
    written = bare
    for station, load in reactions.items():
        written = written.replace(f'station = "{station}"\n', f'station = "{station}"\nload = [{load[0]!r}, 0.0]\n')
    (tmp_path / "written.toml").write_text(written)
    explicit = load_model(tmp_path / "written.toml").model
    for a, b in zip(line.bearings, explicit.bearings):
        np.testing.assert_allclose(a.bearing.coefficients(150.0)[0], b.bearing.coefficients(150.0)[0], rtol=1e-12)
