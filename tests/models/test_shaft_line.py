"""Shaft line: lumped-mass model, transfer matrices against the assembled matrices and closed-form beams."""

import math

import numpy as np
import pytest
from builders import RHO, E, bearing, make_rotor

from antiresonance.analysis.linear import transfer_matrix as tm
from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.linear.response import unbalance_response as assembled_response
from antiresonance.errors import InputError
from antiresonance.io.model_file import build
from antiresonance.models.shaft_line import AddedMass, Segment, ShaftLine, StationBearing, discretise


def assembled_in_region(line, speed, omega_max):
    lam = modes(line.system(speed)).eigenvalues
    lo, hi = tm.region(omega_max)
    inside = lam[(lam.real > lo.real) & (lam.real < hi.real) & (lam.imag > lo.imag) & (lam.imag < hi.imag)]
    return inside[np.argsort(inside.imag)]


@pytest.mark.parametrize("speed", [0.0, 300.0, 900.0])
def test_transfer_matrix_roots_match_assembled_eigenvalues(speed):
    line = make_rotor()
    found, count = tm.roots(line, speed, 3000.0)
    reference = assembled_in_region(line, speed, 3000.0)
    assert count == found.size == reference.size >= 6
    for root in found:
        assert np.min(np.abs(reference - root)) / abs(root) < 1e-6
    assert len(np.unique(np.round(found, 6))) == found.size  # no duplicates


def test_gyroscopic_forward_whirl_stiffens():
    """A heavy disc (I_p = 2 I_d) at mid-span splits the tilting pair: the mode whose tilt whirls with the
    spin (θz = −iθy: y → z, the sense in which the unbalance force turns) rises, the backward one falls."""
    segments, names = discretise([Segment(0.6, 0.08)] * 2, ["left", "mid", "right"], [3, 3])
    line = ShaftLine(segments, names, (AddedMass("mid", 80.0, 4.0, 2.0),),
                     (bearing("left", cross=0.0, speed_dependent=False),
                      bearing("right", cross=0.0, speed_dependent=False)))
    still = tm.transfer_modes(line, 0.0, 3000.0)
    fast = tm.transfer_modes(line, 1500.0, 3000.0)
    mid = line.index("mid")
    tilt = [abs(s[mid, 2]) + abs(s[mid, 3]) for s in fast.shapes]
    pair = np.argsort(tilt)[-2:]  # the two modes with the largest disc tilt
    low, high = sorted(pair, key=lambda k: fast.frequencies[k])
    rest = still.frequencies[[np.argmax([abs(s[mid, 2]) for s in still.shapes])]][0]
    for k, rising in ((low, False), (high, True)):
        theta_y, theta_z = fast.shapes[k][mid, 2], fast.shapes[k][mid, 3]
        forward = abs(theta_z + 1j * theta_y) < abs(theta_z - 1j * theta_y)
        assert forward == rising
        assert (fast.frequencies[k] > 1.1 * rest) == rising


def rayleigh_pinned(n, length, diameter):
    """Pinned-pinned Rayleigh beam: ω² = (EI/ρA)(nπ/L)⁴ / (1 + (I/A)(nπ/L)²)."""
    k = n * math.pi / length
    area, inertia = math.pi * diameter**2 / 4, math.pi * diameter**4 / 64
    return math.sqrt(E * inertia / (RHO * area) * k**4 / (1 + inertia / area * k**2))


def pinned_beam(segments, length=1.0, diameter=0.05):
    pieces, names = discretise([Segment(length, diameter, youngs_modulus=E, density=RHO)], ["a", "b"], [segments])
    stiff = [[0.0, 1e14, 0, 0, 1e14, 0, 0, 0, 0]]
    return ShaftLine(pieces, names, (), (StationBearing.from_rows("a", stiff),
                                         StationBearing.from_rows("b", stiff)), gyroscopic=False)


def test_pinned_pinned_beam_converges_to_rayleigh_closed_form():
    """Lumped masses converge as 1/N² to the Rayleigh beam (rotary inertia included, no shear)."""
    exact = [rayleigh_pinned(n, 1.0, 0.05) for n in (1, 2)]
    errors = []
    for segments in (8, 16, 32):
        freqs = tm.transfer_modes(pinned_beam(segments), 0.0, 1.2 * exact[1]).frequencies
        first, second = freqs[0], freqs[-1]  # y and z are identical: take the lowest and the highest pair
        errors.append([abs(first - exact[0]) / exact[0], abs(second - exact[1]) / exact[1]])
    errors = np.array(errors)
    assert errors[-1, 0] < 1e-5 and errors[-1, 1] < 1e-4
    orders = np.log2(errors[:-1] / errors[1:])
    assert np.all(orders > 1.8)  # measured ≈ 4 (8 → 16 → 32 segments): lumped masses on pinned ends


def test_free_free_beam_against_euler_bernoulli():
    """Free-free slender beam: (βL) = 4.7300, 7.8532; rotary inertia of a D/L = 1/100 beam shifts ω by < 1e-4,
    so the error is the lumping's, O(1/N²) (measured 2.1e-3 and 3.6e-3 at 40 segments)."""
    length, diameter = 2.0, 0.02
    area, inertia = math.pi * diameter**2 / 4, math.pi * diameter**4 / 64
    exact = [(b / length) ** 2 * math.sqrt(E * inertia / (RHO * area)) for b in (4.730040745, 7.853204624)]
    previous = None
    for segments in (20, 40):
        pieces, names = discretise([Segment(length, diameter, youngs_modulus=E, density=RHO)], ["a", "b"], [segments])
        line = ShaftLine(pieces, names, gyroscopic=False)
        freqs = tm.transfer_modes(line, 0.0, 1.1 * exact[1], decay_max=1.0).frequencies
        error = abs(np.array([freqs[0], freqs[-1]]) - exact) / exact
        if previous is not None:
            assert np.all(error < previous / 3)
        previous = error
    assert np.all(previous < 4e-3)


def test_steady_response_matches_assembled_solve():
    """Constant coefficients, no gyroscopics: the TM sweep at λ = iΩ equals (K − Ω²M + iΩC)⁻¹ u Ω²."""
    line = make_rotor(gyroscopic=False, speed_dependent=False, cross=0.0)
    speeds = np.linspace(50.0, 1500.0, 30)
    ours = tm.unbalance_response(line, speeds)
    theirs = assembled_response(line.system(0.0), speeds)
    assert np.max(np.abs(ours.complex_response - theirs.complex_response)) < 1e-9 * np.max(
        np.abs(theirs.complex_response))


def test_campbell_critical_speeds_are_synchronous_crossings():
    line = make_rotor(cross=0.0)
    result = tm.campbell(line, np.linspace(0.0, 1500.0, 11), 2000.0)
    crit = result.critical_speeds()
    assert crit, "at least one critical speed in range"
    for row in crit[:2]:
        lam = tm.roots(line, row["speed_rad_s"], 2000.0)[0]
        assert np.min(np.abs(lam.imag - row["speed_rad_s"])) / row["speed_rad_s"] < 0.02


TOML = {
    "model": {"type": "shaft_line"},
    "rotor": {"start": "left", "nominal_speed": "3000 rpm"},
    "segment": [{"length": 1.0, "outer_diameter": 0.1, "divisions": 4, "end": "mid"},
                {"length": 1.0, "outer_diameter": 0.1, "divisions": 4, "end": "right"}],
    "added_mass": [{"station": "mid", "mass": 50.0, "polar": 2.0, "diametral": 1.0}],
    "bearing": [{"station": "left", "coefficients": [[0.0, 5e7, 0, 0, 3e7, 2e4, 0, 0, 3e4]]},
                {"station": "right", "coefficients": [[0.0, 5e7, 0, 0, 3e7, 2e4, 0, 0, 3e4]]}],
    "unbalance": [{"station": "mid", "magnitude": 1e-3}],
    "runup": {"speed_end": 1000.0, "acceleration": 100.0},
}


def test_model_file_builds_and_names_outputs():
    spec = build(TOML)
    assert spec.kind == "shaft_line"
    line = spec.model
    assert line.n_stations == 9 and math.isclose(line.nominal_speed, 100 * math.pi)
    assert line.system().dof_names == ["left_y", "left_z", "left_r", "mid_y", "mid_z", "mid_r",
                                       "right_y", "right_z", "right_r"]
    mass = 50.0 + RHO * math.pi / 4 * 0.01 * 2.0
    assert math.isclose(line.total_mass, mass, rel_tol=1e-12)


@pytest.mark.parametrize("change, key", [
    (lambda d: d["segment"][0].update(lenght=1.0), "segment[0].lenght"),
    (lambda d: d["bearing"][0].update(station="nowhere"), "bearing[0].station"),
    (lambda d: d["segment"][1].update(inner_diameter=0.2), "segment[1].inner_diameter"),
    (lambda d: d["bearing"][1].update(coefficients=[[0.0, 1.0]]), "bearing[1].coefficients"),
    (lambda d: d.update(rotr={}), "rotr"),
])
def test_model_file_errors_name_the_key(change, key):
    import copy

    data = copy.deepcopy(TOML)
    change(data)
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == key
