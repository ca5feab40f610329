"""The canonical form of a model: the same for the same model described again (another process, a field added
with its default, 5000 or 5000.0, last-bit noise), different for a different model, and loud on what it
cannot describe."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from dataclasses import dataclass, field, replace

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT

from antiresonance.bearings.linear import LinearBearing
from antiresonance.io.model_file import load_model
from antiresonance.models.canonical import canonical, canonical_json, digest

# the canonical digest of examples/jeffcott.toml's model: every sweep store of it is keyed by this value, so a
# change here (a new rule of the form) refuses every stored map; bump sweep.store.KEY_FORMAT and read the old form
JEFFCOTT_DIGEST = "68c10ef3d5db20d9"


def test_the_paper_rotor_has_its_documented_form():
    model = load_model(EXAMPLE).model
    assert canonical_json(model) == (
        '{"bearing":{"damping":[[6000000.0,-1900000.0],[-1500000.0,800000.0]],'
        '"stiffness":[[432000000.0,-2880000000.0],[-288000000.0,2016000000.0]]},"disc_mass":5000.0,'
        '"journal_mass":500.0,"shaft_stiffness":288000000.0,"unbalance_eccentricity":1.2406017e-06}')
    assert digest(model)[:16] == JEFFCOTT_DIGEST


def test_the_same_model_in_another_process_has_the_same_digest():
    code = ("from antiresonance.io.model_file import load_model; from antiresonance.models.canonical import digest; "
            f"print(digest(load_model({str(EXAMPLE)!r}).model))")
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env={**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONHASHSEED": "123"})
    assert other.stdout.strip() == digest(load_model(EXAMPLE).model)


@dataclass(frozen=True)
class _Before:
    stiffness: float


@dataclass(frozen=True)
class _After:  # the same thing once a field with a neutral default was added
    stiffness: float
    name: str = ""
    table: tuple = field(default_factory=tuple)


def test_a_field_added_with_its_default_leaves_the_form_unchanged():
    assert canonical(_After(2.0e8)) == canonical(_Before(2.0e8)) == {"stiffness": 2.0e8}
    assert canonical(_After(2.0e8, name="left")) == {"stiffness": 2.0e8, "name": "left"}
    # the bearing seam's case: a LinearBearing named by default is the bearing of before the name existed
    bearing = LinearBearing(np.eye(2) * 4e8, np.eye(2) * 2e4)
    assert set(canonical(bearing)) == {"stiffness", "damping"}


def test_numbers_are_normalised():
    assert canonical(5000) == canonical(5000.0) == canonical(np.float32(5000.0)) == 5000.0
    assert canonical_json(-0.0) == "0.0"
    assert canonical([math.nan, math.inf, -math.inf]) == ["nan", "inf", "-inf"]
    assert canonical(np.array([1 + 2j])) == [[1.0, 2.0]]
    assert canonical((True, None, "disc")) == [True, None, "disc"]
    assert canonical({2: 1}) == {"2": 1.0}


def test_last_bit_noise_does_not_count_and_a_real_change_does():
    model = load_model(EXAMPLE).model
    noisy = replace(model, disc_mass=model.disc_mass * (1 + 4e-16), shaft_stiffness=model.shaft_stiffness + 1e-8)
    assert digest(noisy) == digest(model)
    changed = replace(model, disc_mass=model.disc_mass * (1 + 1e-9))
    assert digest(changed) != digest(model)
    assert canonical(changed)["disc_mass"] == pytest.approx(5000.000005, rel=1e-12)


def test_what_has_no_form_is_refused():
    with pytest.raises(TypeError, match="no canonical form for object"):
        canonical({"bearing": object()})
