"""Anti-resonance design: maps over (Ω_ex, ε), the paper's rule, the recommended point and its whole-range checks.

May import every other room of ``analysis`` (``linear``, ``periodic``, ``transient``) and ``analysis.methods``.

==================  ===========================================================================================
``maps``            the design problem, the Floquet and run-up map kinds, the (Ω_ex, ε) map
``rules``           the rule frequencies (ω_j ∓ ω_i)/n, 2ω_k/n and the instability bands of a map
``recommendation``  the anti-resonance scan and the recommended point inside the actuator's limits
``constraints``     target mode, sideband flags, the whole-range checks of a design point, ``design --json``
``pad_motion``      the design in pad motion (d0, Ω_ex, phases), searched linear, verified on the nonlinear film
==================  ===========================================================================================

The names of the former module ``analysis.design`` (now ``recommendation``) still resolve here for one release,
with a ``DeprecationWarning`` (:mod:`antiresonance.analysis.moved`).
"""


def __getattr__(name: str):
    from ..moved import moved_attribute

    return moved_attribute("design", name)
