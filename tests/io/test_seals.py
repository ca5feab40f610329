"""[[seal]] of a shaft-line file: a seal with only K and C is the same table as a [[bearing]] in the linear
analyses, its added mass acts as a point mass would (closed form on a rigid rotor), it is no support, the
TTMM run-up carries it unmodulated, and bad input names the field."""

import copy
import math

import numpy as np
import pytest

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.linear.transfer_matrix import steady_amplitudes
from antiresonance.analysis.methods import static_equilibrium
from antiresonance.analysis.transient.ttmm import bearing_tables, transfer_operands
from antiresonance.bearings.excitation import Excitation
from antiresonance.errors import InputError
from antiresonance.io.model_file import build

K = 1e6  # N/m, each bearing: far below the shaft's 48 EI/L³ ≈ 4e8 N/m, so the rotor is rigid on them
ROWS = [[100.0, 2e5, 4e5, -4e5, 2e5, 800.0, 40.0, -40.0, 800.0],
        [600.0, 3e5, 6e5, -6e5, 3e5, 900.0, 30.0, -30.0, 900.0],
        [900.0, 3.2e5, 7e5, -7e5, 3.2e5, 850.0, 20.0, -20.0, 850.0]]
MODEL = {
    "model": {"type": "shaft_line"},
    "rotor": {"start": "left", "gyroscopic": False},
    "segment": [{"length": 0.25, "outer_diameter": 0.1, "divisions": 2, "end": "mid"},
                {"length": 0.25, "outer_diameter": 0.1, "divisions": 2, "end": "right"}],
    "bearing": [{"station": "left", "stiffness": [[K, 0.0], [0.0, K]], "damping": [[50.0, 0.0], [0.0, 50.0]]},
                {"station": "right", "stiffness": [[K, 0.0], [0.0, K]], "damping": [[50.0, 0.0], [0.0, 50.0]]}],
    "runup": {"speed_start": 100.0, "speed_end": 900.0, "acceleration": 100.0},
}


def model(**sections) -> dict:
    data = copy.deepcopy(MODEL)
    for key, value in sections.items():
        data[key] = data.get(key, []) + value
    return data


def frequencies(line, speed=0.0) -> np.ndarray:
    lam = modes(line.system(speed)).eigenvalues
    return np.sort(lam[lam.imag > 0].imag)


def test_a_seal_with_k_and_c_is_the_same_table_as_a_bearing_in_every_linear_analysis():
    """The same cross-coupled PCHIP table at midspan, as a [[seal]] and as a [[bearing]] (named "seal 1", the
    form ``convert`` used to write, which still loads): the same eigenvalues at three speeds and the same
    transfer-matrix unbalance response."""
    table = {"station": "mid", "coefficients": ROWS, "interpolation": "pchip", "extrapolate": "linear"}
    as_seal = build(model(seal=[table], unbalance=[{"station": "mid", "magnitude": 1e-4}])).model
    as_bearing = build(model(bearing=[{**table, "name": "seal 1"}],
                             unbalance=[{"station": "mid", "magnitude": 1e-4}])).model
    assert len(as_seal.seals) == 1 and len(as_seal.bearings) == 2 and as_bearing.bearings[2].name == "seal 1"
    for speed in (150.0, 450.0, 1200.0):  # 1200: past the table, extrapolated linearly
        a, b = modes(as_seal.system(speed)).eigenvalues, modes(as_bearing.system(speed)).eigenvalues
        np.testing.assert_allclose(np.sort_complex(a), np.sort_complex(b), rtol=1e-12)
    speeds = np.linspace(150.0, 900.0, 7)
    np.testing.assert_allclose(steady_amplitudes(as_seal, speeds), steady_amplitudes(as_bearing, speeds),
                               rtol=1e-10)


def test_a_seals_added_mass_lowers_the_bounce_as_a_point_mass_does():
    """A rigid rotor of mass m_r on two bearings k: bounce at ω² = 2k/(m_r + m) with a mass m at midspan.  A seal
    there with added mass m (isotropic) gives the eigenvalues of an [[added_mass]] m there, to rounding, and the
    closed form within the shaft's flexibility (0.3 %); an m_yy-only seal lowers the vertical bounce alone."""
    m = 20.0
    plain = build(model()).model
    seal = build(model(seal=[{"station": "mid", "stiffness": [[0.0, 0.0], [0.0, 0.0]],
                              "damping": [[0.0, 0.0], [0.0, 0.0]], "mass": [[m, 0.0], [0.0, m]]}])).model
    point = build(model(added_mass=[{"station": "mid", "mass": m}])).model
    np.testing.assert_allclose(frequencies(seal), frequencies(point), rtol=1e-10)
    rotor = plain.total_mass
    assert seal.total_mass == rotor  # a fluid mass, no weight
    bounce = math.sqrt(2 * K / (rotor + m))
    assert frequencies(seal)[0] == pytest.approx(bounce, rel=3e-3)
    assert frequencies(plain)[0] == pytest.approx(math.sqrt(2 * K / rotor), rel=3e-3)
    vertical = build(model(seal=[{"station": "mid", "stiffness": [[0.0, 0.0], [0.0, 0.0]],
                                  "damping": [[0.0, 0.0], [0.0, 0.0]], "mass": [[m, 0.0], [0.0, 0.0]]}])).model
    low = frequencies(vertical)[:2]
    assert low[0] == pytest.approx(frequencies(seal)[0], rel=1e-9)  # y bounce with the seal's mass
    assert low[1] == pytest.approx(frequencies(plain)[0], rel=1e-9)  # z bounce without it


def test_a_seal_is_no_support_and_has_no_weight_in_the_static_reactions():
    plain = build(model()).model
    sealed = build(model(seal=[{"station": "mid", "coefficients": ROWS[:1], "mass": [[5.0, 0.0], [0.0, 5.0]]}])).model
    a, b = static_equilibrium(plain, 9.81), static_equilibrium(sealed, 9.81)
    assert [row["name"] for row in b.bearings] == ["left", "right"]
    assert b.weight == pytest.approx(a.weight, rel=1e-14)
    np.testing.assert_allclose([r["load_N"] for r in b.bearings], [r["load_N"] for r in a.bearings], rtol=1e-12)


def test_the_ttmm_run_up_carries_a_seal_unmodulated_and_refuses_one_it_would_modulate():
    """A seal at a station of its own is a table of its own after the bearings' with a still waveform; its
    linear extrapolation carried over the run's range; beside a moving bearing it is refused by name."""
    line = build(model(seal=[{"station": "mid", "coefficients": ROWS, "extrapolate": "linear",
                              "name": "eye seal"}])).model
    bearing_of, grid, table = bearing_tables(line, (0.0, 1500.0))
    station = line.index("mid")
    assert table.shape[0] == 3 and bearing_of[station] == 2 and grid[-1] == 1500.0
    k, c = line.seals[0].at(1500.0)
    np.testing.assert_allclose(table[2, -1], [*k.ravel(), *c.ravel()], rtol=1e-13)
    moving = Excitation(eps=0.3, omega_ex=200.0)
    operands = transfer_operands(line, moving, (100.0, 900.0))
    assert np.all(operands.waves[operands.wave_row[2], 1] == 0.0)  # zero amplitude: not modulated
    beside = build(model(seal=[{"station": "right", "coefficients": ROWS, "name": "eye seal"}])).model
    with pytest.raises(InputError) as error:
        transfer_operands(beside, moving)
    assert (error.value.key, error.value.value) == ("seal", "eye seal")
    transfer_operands(beside, Excitation())  # still bearings: the seal is summed into the bearing's table


@pytest.mark.parametrize("seal,key,fragment", [
    ({"station": "mid", "coefficients": ROWS, "mass": [[-1.0, 0.0], [0.0, 1.0]]}, "seal[0].mass", "≥ 0"),
    ({"station": "nowhere", "coefficients": ROWS}, "seal[0].station", "named station"),
    ({"station": "mid"}, "seal[0].coefficients", "exactly one of"),
    ({"station": "mid", "coefficients": ROWS, "stiffness": [[1.0, 0.0], [0.0, 1.0]]}, "seal[0].stiffness",
     "exactly one of"),
    ({"station": "mid", "coefficients": ROWS, "interpolation": "spline"}, "seal[0].interpolation", "pchip"),
    ({"station": "mid", "coefficients": ROWS, "geometry": "bearing.toml"}, "seal[0].geometry", "unknown key"),
    ({"station": "mid", "coefficients": [[0.0, 1.0]]}, "seal[0].coefficients", "9 numbers"),
])
def test_bad_seals_name_the_field_value_and_what_is_allowed(seal, key, fragment):
    with pytest.raises(InputError) as error:
        build(model(seal=[seal]))
    assert error.value.key == key and fragment in error.value.allowed


def test_two_seals_at_one_station_are_refused_naming_the_second():
    with pytest.raises(InputError) as error:
        build(model(seal=[{"station": "mid", "coefficients": ROWS}, {"station": "mid", "coefficients": ROWS}]))
    assert (error.value.key, error.value.value) == ("seal[1].station", "mid")


def test_a_ttmm_run_up_with_a_seal_is_the_run_up_with_the_same_table_as_a_bearing():
    """Bearings still: the seal's own unmodulated table and a bearing's give the same run-up (0.7 s)."""
    from antiresonance.analysis.transient.stepper import RunUp
    from antiresonance.analysis.transient.ttmm import ttmm_run_up

    table = {"station": "mid", "coefficients": ROWS, "interpolation": "pchip", "extrapolate": "linear"}
    unbalance = [{"station": "mid", "magnitude": 1e-4}]
    run = RunUp(speed_start=100.0, speed_end=400.0, acceleration=300.0)
    sealed = ttmm_run_up(build(model(seal=[table], unbalance=unbalance)).model, Excitation(), run).curves()
    borne = ttmm_run_up(build(model(bearing=[table], unbalance=unbalance)).model, Excitation(), run).curves()
    for name, curve in borne.items():
        np.testing.assert_allclose(sealed[name], curve, rtol=1e-9, atol=1e-12 * np.max(np.abs(curve)))
