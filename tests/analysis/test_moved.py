"""The flat ``analysis`` modules of 0.1 still import for one release (``analysis/moved.py``), with a warning.

Each old path must give the names it gave before the split into rooms, from their new homes, and say where
they went; a name that never existed there is still an AttributeError.
"""

import importlib
import sys

import pytest

from antiresonance.analysis.moved import MOVED

EXAMPLES = {  # old module → names users imported from it
    "modes": ["modes", "critical_speeds"], "runup": ["run_up", "RunUp", "StepControl", "excitation_attrs"],
    "stepper": ["RunUp", "StepControl", "step_rule", "Stepper"], "floquet": ["floquet", "floquet_growth"],
    "stability": ["stability_threshold", "parametric_stability", "REQUIRED_LOG_DEC"],
    "design_constraints": ["verify_design", "stability_speeds", "stability_map"],
    "transient": ["integrate", "RunUpResult", "excitation_attrs"], "design": ["recommend", "Constraints"],
    "steady_peaks": ["refined_peaks"], "peaks": ["peaks_near"], "floquet_hill": ["hill_exponent"],
    "periodic_system": ["periodic_system"], "maps": ["DesignProblem"], "campbell": ["campbell"],
}


@pytest.mark.parametrize("old", sorted(MOVED))
def test_an_old_path_imports_with_a_warning_naming_its_new_home(old):
    sys.modules.pop(f"antiresonance.analysis.{old}", None)
    with pytest.warns(DeprecationWarning, match=f"antiresonance.analysis.{old} moved to antiresonance"):
        module = importlib.import_module(f"antiresonance.analysis.{old}")
        for name in EXAMPLES.get(old, []):
            assert getattr(module, name) is not None
    with pytest.raises(AttributeError):
        module.no_such_name  # noqa: B018


def test_the_old_stability_threshold_still_takes_an_excitation():
    from antiresonance.analysis.periodic.range_stability import modulated_stability_threshold

    sys.modules.pop("antiresonance.analysis.stability", None)
    with pytest.warns(DeprecationWarning):
        from antiresonance.analysis.stability import stability_threshold
    assert stability_threshold is modulated_stability_threshold


def test_the_new_paths_do_not_warn(recwarn):
    for module in ("antiresonance.analysis.linear.modes", "antiresonance.analysis.transient.runup",
                   "antiresonance.analysis.design.recommendation", "antiresonance.analysis.methods"):
        importlib.import_module(module)
    from antiresonance.analysis.transient import driver, runup  # submodules of the room, not moved names

    assert driver.integrate and runup.run_up

    assert not [w for w in recwarn if issubclass(w.category, DeprecationWarning) and "moved" in str(w.message)]
