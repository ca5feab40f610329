"""What we ask of a model, in rooms by their mathematics (docs/architecture.md).

==============  =============================================================================================
``linear``      time-invariant: modes, Campbell, stability, steady response, transfer matrices, API 684, peaks
``periodic``    time-periodic at a fixed speed: Floquet (monodromy, Hill), harmonic balance, averaging,
                sidebands, Floquet stability over a speed range
``transient``   time integration: the run-up driver, its steppers (RK4, TTMM), convergence
``methods``     the one table that picks a model type's run-up, steady response and critical speeds
``design``      (Ω_ex, ε) maps, the rule frequencies, the recommended design point and its checks
==============  =============================================================================================

Imports run one way: ``linear`` ← ``periodic`` ← ``transient`` ← ``methods`` ← ``design`` (a room imports only
from those to its left; ``tests/test_architecture.py`` checks it).  The flat modules of 0.1
(``antiresonance.analysis.floquet`` …) still import for one release, with a ``DeprecationWarning`` naming their
new home (:mod:`antiresonance.analysis.moved`).
"""

from .moved import install

install()
