"""Time integration: run-ups at constant angular acceleration through the critical speeds.

May import: ``analysis.linear``, ``analysis.periodic`` (the Floquet verdict of a growing motion), ``models``,
``bearings``, ``solvers`` and the modules of this room.

===============  ==========================================================================================
``runup``        the entry points: ``run_up`` of an assembled system, peaks, step-halving convergence
``stepper``      what a run-up is (``RunUp``), the contract of a stepper, the steady reference it offers
``driver``       the one run-up driver: guards, envelope, verdict (growing whirl, clearance, numerical), result
``rk4_stepper``  stepper: RK4 on the assembled matrices of a ``RotorSystem``
``ttmm``         stepper: Newmark steps swept over a shaft line's stations (Transient Transfer Matrix Method)
``film_stepper`` stepper: RK4 with the nonlinear Reynolds film of moving pads at the bearings (``film_run_up``)
===============  ==========================================================================================

The names of the former module ``analysis.transient`` (now ``driver``) still resolve here for one release, with
a ``DeprecationWarning`` (:mod:`antiresonance.analysis.moved`).
"""


def __getattr__(name: str):
    from ..moved import moved_attribute

    return moved_attribute("transient", name)
