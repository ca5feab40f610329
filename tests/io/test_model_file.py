"""Model files: every validation error names the key path, the value and the allowed range; --set works."""

from __future__ import annotations

import pytest
from conftest import EXAMPLE

from antiresonance.errors import InputError
from antiresonance.io.model_file import apply_overrides, build, load_model, read_toml
from antiresonance.units import speed

BASE = read_toml(EXAMPLE)

CASES = [
    # (override, key in the message, fragment of the allowed range)
    ("rotor.disc_mass=-5.0", "rotor.disc_mass", "> 0"),
    ("rotor.journal_mass=0.0", "rotor.journal_mass", "> 0"),
    ("rotor.disk_mass=1.0", "rotor.disk_mass", "unknown key"),
    ("rotor.disc_mass='heavy'", "rotor.disc_mass", "must be a number"),
    ("rotor.unbalance_eccentricity=-1e-6", "rotor.unbalance_eccentricity", "≥ 0"),
    ("rotor.shaft_stiffness=1e8", "rotor.shaft_stiffness", "exactly one of"),
    ("bearing.stiffness_relative=[[1.0, nan], [0.0, 1.0]]", "bearing.stiffness_relative", "finite"),
    ("bearing.damping=[[1.0, 2.0]]", "bearing.damping", "2×2"),
    ("bearing.stiffness=[[1.0, 0.0], [0.0, 1.0]]", "bearing.stiffness", "exactly one of"),
    ("excitation.eps=1.0", "excitation.eps", "[0, 1)"),
    ("excitation.eps=-0.1", "excitation.eps", "[0, 1)"),
    ("excitation.eps_c=1.5", "excitation.eps_c", "[0, 1)"),
    ("excitation.omega_ex=-3.0", "excitation.omega_ex", "≥ 0"),
    ("excitation.waveform='sawtooth'", "excitation.waveform", "sin, square, triangle, fourier"),
    ("excitation.fourier_sin=[1.0]", "excitation.fourier_cos", "waveform = 'fourier'"),
    ("runup.acceleration=0.0", "runup.acceleration", "> 0"),
    ("runup.speed_end=0.0", "runup.speed_end", "> speed_start"),
    ("runup.speed_start='fast'", "runup.speed_start", "rpm"),
    ("solver.stability_factor=3.0", "solver.stability_factor", "(0, 2.5]"),
    ("response.points=1", "response.points", "[3, 1000000]"),
    ("extra.key=1", "extra", "unknown section"),
    ("model.type='pump'", "model.type", "must be one of"),
]


@pytest.mark.parametrize("override, key, allowed", CASES)
def test_validation_errors_name_key_value_and_range(override, key, allowed):
    with pytest.raises(InputError) as caught:
        build(apply_overrides(BASE, [override]))
    message = str(caught.value)
    assert message.startswith(key), message
    assert allowed in message, message


def test_shaft_stiffness_alternatives_agree():
    # k = m_d Ω0² (Table 1) versus k = 48EI/L³ with the same value and versus k given directly
    from_omega = load_model(EXAMPLE).model.shaft_stiffness
    assert from_omega == pytest.approx(5000.0 * 240.0**2)
    data = apply_overrides(BASE, [])
    del data["rotor"]["omega0"]
    data["rotor"]["shaft_stiffness"] = from_omega
    assert build(data).model.shaft_stiffness == from_omega
    del data["rotor"]["shaft_stiffness"]
    data["rotor"].update(youngs_modulus=210e9, length=3.5, diameter=0.4)
    import math
    expected = 48 * 210e9 * math.pi * 0.4**4 / 64 / 3.5**3
    assert build(data).model.shaft_stiffness == pytest.approx(expected, rel=1e-12)


def test_overrides_and_speed_units():
    spec = build(apply_overrides(BASE, ["excitation.eps=0.8", "excitation.omega_ex=1338.2",
                                        "runup.speed_end='9000 rpm'"]))
    assert spec.excitation.eps == 0.8 and spec.excitation.eps_damping == 0.8
    assert spec.excitation.omega_ex == 1338.2
    assert spec.runup.speed_end == pytest.approx(9000 * 2 * 3.141592653589793 / 60)
    assert speed("240 rad/s") == 240.0 and speed("1 Hz") == pytest.approx(2 * 3.141592653589793)
    with pytest.raises(InputError):
        apply_overrides(BASE, ["no_equals_sign"])


def test_table1_matrices_exactly_as_printed():
    model = load_model(EXAMPLE).model
    k = model.shaft_stiffness
    assert model.bearing.stiffness.tolist() == [[1.5 * k, -10 * k], [-1 * k, 7 * k]]
    assert model.bearing.damping.tolist() == [[6.0e6, -1.9e6], [-1.5e6, 8.0e5]]


def test_rotor_outputs_choose_the_recorded_stations(tmp_path):
    """[rotor] outputs: the turbine names every station (each carries blading) and records five probes; the run's
    envelope and the steady response have those stations only; an unknown name is refused naming the key."""
    from pathlib import Path

    from antiresonance.analysis.linear.transfer_matrix import unbalance_response
    from antiresonance.errors import InputError

    turbine = Path(__file__).resolve().parents[2] / "examples" / "turbine.toml"
    line = load_model(turbine).model
    assert [s.name for s in line.outputs()] == ["bearing1", "s15", "midspan", "s45", "bearing2"]
    assert sum(1 for name in line.station_names if name) == 61
    response = unbalance_response(line, [300.0, 320.0], criticals=[])
    assert response.station_names == ("bearing1", "s15", "midspan", "s45", "bearing2")
    text = turbine.read_text().replace('outputs = ["bearing1"', 'outputs = ["nowhere", "bearing1"')
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(InputError, match="rotor.outputs") as error:
        load_model(bad)
    assert "nowhere" in str(error.value)
