"""Every model type offers the one model interface (models/protocol.py) the analyses rely on."""

import math

import numpy as np
import pytest
from builders import make_rotor, two_dof

from antiresonance.models.protocol import RotorModel


def models(jeffcott_rotor):
    return {"jeffcott": jeffcott_rotor, "shaft_line": make_rotor(), "system": two_dof()}


@pytest.fixture
def jeffcott_rotor(paper_spec):
    return paper_spec.model


@pytest.mark.parametrize("name", ["jeffcott", "shaft_line", "system"])
def test_every_model_type_answers_the_protocol(name, jeffcott_rotor):
    model = models(jeffcott_rotor)[name]
    assert isinstance(model, RotorModel)
    system = model.system(300.0)
    assert model.dof_names == system.dof_names  # the outputs of every result name the same dofs
    assert [s.name for s in model.stations] == [s.name for s in system.stations]
    low, high = model.speed_range
    assert 0 <= low <= high
    if name != "system":
        assert model.parameters(300.0) == system.parameters  # the provenance a result carries


def test_speed_dependence_follows_the_model(jeffcott_rotor):
    """The Jeffcott rotor's linear bearings do not depend on speed (its range is every speed, Ω0 its scale);
    a shaft line's bearing table spans 0-1000 rad/s and its gyroscopic matrix scales with Ω."""
    assert jeffcott_rotor.speed_range == (0.0, math.inf)
    assert jeffcott_rotor.reference_speed == pytest.approx(240.0)  # examples/jeffcott.toml: omega0 = 240
    np.testing.assert_array_equal(jeffcott_rotor.system(0.0).stiffness, jeffcott_rotor.system(500.0).stiffness)
    line = make_rotor()
    assert line.speed_range == (0.0, 1000.0) and line.reference_speed is None
    assert make_rotor(speed_dependent=False).speed_range == (0.0, 0.0)
    np.testing.assert_allclose(line.system(200.0).damping, 2 * line.system(100.0).damping)  # Ω G, no rotor C
    assert line.parameters(200.0)["speed_rad_s"] == 200.0
