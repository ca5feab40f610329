"""Units in model files: every dimensional key takes a quantity string (pint), bare numbers stay SI, and
implausible values (a unit slip) warn naming the key."""

import math
import warnings

import pytest
from conftest import EXAMPLE, ROOT

from antiresonance.errors import InputError
from antiresonance.io.bearing_file import load_bearing_file
from antiresonance.io.model_file import load_model
from antiresonance.io.schema import ImplausibleValue
from antiresonance.units import quantity, speed

TURBINE = ROOT / "examples" / "turbine.toml"
TABLE2_1 = ROOT / "examples" / "bearing_table2_1.toml"


@pytest.mark.parametrize("text, unit, si", [
    ("50 mm", "m", 0.05), ("211 GPa", "Pa", 211e9), ("0.03 Pa*s", "Pa*s", 0.03), ("26 kN", "N", 26e3),
    ("7.85 g/cm^3", "kg/m**3", 7850.0), ("1.2e6 N/mm", "N/m", 1.2e9), ("3 kN*s/mm", "N*s/m", 3e6),
    ("0.5", "m", 0.5), (0.25, "m", 0.25)])
def test_quantities_convert_to_si(text, unit, si):
    assert quantity(text, unit, "key") == pytest.approx(si, rel=1e-12)


def test_speeds_keep_their_units():
    assert speed("9000 rpm") == pytest.approx(9000 * 2 * math.pi / 60, rel=1e-12)
    assert speed("1.2 Hz") == pytest.approx(2 * math.pi * 1.2, rel=1e-12)  # hertz: revolutions per second
    assert speed("754 rad/s") == 754.0 and speed("3000 RPM") == pytest.approx(100 * math.pi, rel=1e-12)
    assert speed(700) == 700.0


@pytest.mark.parametrize("text, unit, fragment", [("5 kg", "m", "units of kg, not of m"),
                                                  ("fifty mm", "m", "quantity like '50 mm'"),
                                                  (True, "m", "quantity like")])
def test_bad_quantities_name_the_key(text, unit, fragment):
    with pytest.raises(InputError) as error:
        quantity(text, unit, "segment[0].length")
    assert error.value.key == "segment[0].length" and fragment in error.value.allowed


def test_a_model_file_in_units_is_the_same_model_as_in_si():
    si = load_model(TURBINE)
    units = load_model(TURBINE, ['rotor.youngs_modulus="210 GPa"', 'rotor.density="7.85 g/cm^3"',
                                 'segment[0].length="%r mm"' % (1e3 * si.source["segment"][0]["length"]),
                                 'segment[0].outer_diameter="%r cm"' % (1e2 * si.source["segment"][0]["outer_diameter"]),
                                 'added_mass[0].mass="%r kg"' % si.source["added_mass"][0]["mass"],
                                 'unbalance[0].magnitude="%r g*m"' % (1e3 * si.source["unbalance"][0]["magnitude"]),
                                 'runup.acceleration="10 rad/s^2"', 'rotor.nominal_speed="%r rad/s"' % 700.0])
    assert units.model.segments[0].length == pytest.approx(si.model.segments[0].length, rel=1e-12)
    assert units.model.total_mass == pytest.approx(si.model.total_mass, rel=1e-12)
    assert units.model.unbalances[0].magnitude == pytest.approx(si.model.unbalances[0].magnitude, rel=1e-12)
    assert units.runup.acceleration == 10.0


def test_bearing_files_and_jeffcott_files_take_units():
    si = load_bearing_file(TABLE2_1)
    units = load_bearing_file(TABLE2_1, ['bearing.diameter="180 mm"', 'bearing.clearance="180 um"',
                                         'bearing.viscosity="30 mPa*s"', 'load.force=["-26 kN", 0.0]'])
    for key in ("diameter", "length", "clearance", "viscosity"):
        assert getattr(units.bearing, key) == pytest.approx(getattr(si.bearing, key), rel=1e-14)
    assert list(units.load) == list(si.load)
    jeffcott = load_model(EXAMPLE, ['rotor.disc_mass="5 t"'])
    assert jeffcott.model.disc_mass == pytest.approx(5000.0)


@pytest.mark.parametrize("override, key", [
    ("rotor.youngs_modulus=211", "rotor.youngs_modulus"),
    ("segment[2].density=7.85", "segment[2].density"),
    ("segment[1].outer_diameter=180", "segment[1].outer_diameter"),
])
def test_implausible_values_warn_naming_the_key(override, key):
    with pytest.warns(ImplausibleValue, match=key.replace("[", r"\[").replace("]", r"\]")):
        load_model(TURBINE, [override])


def test_implausible_clearance_ratio_warns_and_plausible_files_are_quiet():
    with pytest.warns(ImplausibleValue, match=r"bearing.clearance .* clearance/radius = 1e-05"):
        load_bearing_file(TABLE2_1, ["bearing.clearance=0.9e-6"])
    with warnings.catch_warnings():
        warnings.simplefilter("error", ImplausibleValue)
        load_model(TURBINE)
        load_model(EXAMPLE)
        load_bearing_file(TABLE2_1)


@pytest.mark.parametrize("text, unit, fragment", [
    ("9**9**9 kg", "kg", "quantity like"), ("1/0 kg", "kg", "quantity like"), ("10**400 kg", "kg", "quantity like"),
    ("2*3 kg", "kg", "quantity like"), ("1e400 kg", "kg", "must be finite"), ("1e308 GPa", "Pa", "not finite"),
    ("5000 %", "kg", "units of %, not of kg"), ("240 rad", "rad/s", "not of rad/s"), ("kg", "kg", "quantity like")])
def test_quantity_strings_are_parsed_never_evaluated(text, unit, fragment):
    """Issue 21: a quantity is a decimal number and a unit expression; pint evaluated the whole string, so
    '9**9**9 kg' hung, '1/0 kg' and '10**400 kg' raised, and a dimensionless '5000 %' became a mass of 50 kg."""
    with pytest.raises(InputError) as error:
        quantity(text, unit, "rotor.disc_mass")
    assert fragment in error.value.allowed
