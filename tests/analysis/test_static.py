"""Static reactions and deflection under gravity (issue 20 item 2, ``antiresonance static``) against beam closed
forms (Roark's Formulas for Stress and Strain, 7th ed., table 8.1: simply supported and two-span continuous
beams under a uniform load) and the Jeffcott rotor's own statics."""

import json
import math

import numpy as np
import pytest
from conftest import EXAMPLE

from antiresonance.analysis.linear.static import STANDARD_GRAVITY, static_reactions
from antiresonance.analysis.methods import static_equilibrium
from antiresonance.cli import main
from antiresonance.errors import InputError
from antiresonance.models.shaft_line import Segment, ShaftLine, StationBearing, discretise

G = 9.81


def uniform_line(spans: int, bearings: tuple[str, ...], divisions: int = 40, length: float = 1.0) -> ShaftLine:
    names = ["s0"] + [f"s{k + 1}" for k in range(spans)]
    segments, stations = discretise([Segment(length, 0.05)] * spans, names, [divisions] * spans)
    rows = [[0.0, 1e8, 0.0, 0.0, 1e8, 0.0, 0.0, 0.0, 0.0]]
    return ShaftLine(segments, stations, bearings=tuple(StationBearing.from_rows(b, rows) for b in bearings))


def test_simply_supported_beam_reactions_and_midspan_deflection():
    """Two equal reactions w L/2; midspan deflection 5 w L⁴ / (384 E I) (the lumped masses: within 0.1 %)."""
    line = uniform_line(2, ("s0", "s2"))
    result = static_equilibrium(line, G)
    segment = line.segments[0]
    w = segment.mass / segment.length * G
    length = 2.0
    assert [row["reaction_N"][0] for row in result.bearings] == pytest.approx([w * length / 2] * 2, rel=1e-8)
    assert result.weight == pytest.approx(w * length, rel=1e-12)  # the rounding of K's solve: 1e-10
    inertia = math.pi * 0.05**4 / 64
    midspan = next(d for d in result.deflection if d["station"] == "s1")
    assert midspan["y_m"] == pytest.approx(-5 * w * length**4 / (384 * segment.youngs_modulus * inertia), rel=1e-3)
    assert all(row["load_N"] == [-row["reaction_N"][0], -0.0] for row in result.bearings)


def test_two_span_continuous_beam_is_statically_indeterminate():
    """Three supports under a uniform load w over two spans L: 3wL/8, 5wL/4, 3wL/8 (Roark table 8.1)."""
    line = uniform_line(2, ("s0", "s1", "s2"))
    result = static_equilibrium(line, G)
    w = line.segments[0].mass / line.segments[0].length * G
    reactions = {row["station"]: row["reaction_N"][0] for row in result.bearings}
    assert reactions["s0"] == pytest.approx(3 * w / 8, rel=2e-3)
    assert reactions["s1"] == pytest.approx(5 * w / 4, rel=2e-3)
    assert reactions["s2"] == pytest.approx(reactions["s0"], rel=1e-9)
    assert sum(reactions.values()) == pytest.approx(2 * w, rel=1e-8)  # equilibrium, whatever the mesh


def test_jeffcott_rotor_shares_its_weight_between_its_two_bearings(paper_spec):
    jeffcott = paper_spec.model
    result = static_equilibrium(jeffcott, STANDARD_GRAVITY)
    (row,) = result.bearings
    weight = (jeffcott.disc_mass + 2 * jeffcott.journal_mass) * STANDARD_GRAVITY
    assert row["count"] == 2 and row["reaction_N"][0] == pytest.approx(weight / 2, rel=1e-12)
    disc = next(d for d in result.deflection if d["station"] == "disc")
    assert disc["y_m"] == pytest.approx(-jeffcott.disc_mass * STANDARD_GRAVITY / jeffcott.shaft_stiffness, rel=1e-12)


def test_a_shaft_the_bearings_do_not_hold_is_refused():
    with pytest.raises(InputError, match="do not hold the shaft"):
        static_equilibrium(uniform_line(2, ("s1",)), G)
    line = uniform_line(1, ())
    with pytest.raises(InputError, match="at least one bearing"):
        static_reactions(line.system(0.0), np.zeros(line.n_dof))


def test_static_command_json(capsys, tmp_path):
    assert main(["static", str(EXAMPLE), "--json", "--out", str(tmp_path / "s.nc")]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["gravity_m_s2"] == STANDARD_GRAVITY
    assert set(data["bearings"][0]) >= {"station", "reaction_N", "load_N"}
    assert (tmp_path / "s.nc").exists()
    assert main(["static", str(EXAMPLE), "--gravity", "1.62", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["gravity_m_s2"] == 1.62
