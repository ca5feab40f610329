"""Fourth-order Magnus propagator against the compiled RK4 monodromy matrix (Jeffcott rotor, stiff overdamped
journal root at −12770 1/s): the error falls as h⁴ and reaches 1e-8 with 512 sub-intervals."""

from dataclasses import replace

import numpy as np
import pytest

from antiresonance.analysis.periodic.floquet import first_order_terms, monodromy
from antiresonance.io.model_file import load_model
from antiresonance.solvers.magnus import magnus_monodromy


@pytest.fixture(scope="module")
def jeffcott_terms():
    spec = load_model("examples/jeffcott.toml")
    system = spec.model.system()
    law = replace(spec.excitation, eps=0.8, eps_c=0.5, phase_c=0.7)
    return system, law, first_order_terms(system, law)


def test_order_four_and_agreement_with_rk4(jeffcott_terms):
    system, law, (a0, terms, waves) = jeffcott_terms
    reference = monodromy(system, law, 5120)  # RK4 error ~1e-15 at this step
    errors = {n: np.linalg.norm(magnus_monodromy(a0, terms, waves, law.omega_ex, n) - reference)
              / np.linalg.norm(reference) for n in (64, 128, 512)}
    assert 14 <= errors[64] / errors[128] <= 18  # measured 15.5: order 4
    assert errors[512] <= 1e-8
