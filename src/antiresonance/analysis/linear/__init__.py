"""Linear, time-invariant analyses of a rotor at each speed: eigenvalues, Campbell, stability, response, API 684.

May import: ``models``, ``bearings``, ``solvers`` and the modules of this room; nothing else of ``analysis``.

===================  ======================================================================================
``modes``            state-space eigenvalues, damping ratios, mode shapes, anti-resonance candidates
``eigen``            the lowest damped modes (dense, or ARPACK shift-invert on the sparse pencil), whirl, MAC
``speed_states``     the lowest modes at each speed, solved once per command and shared by its analyses
``campbell``         modes tracked over speed (MAC), critical speeds as refined 1×, 2×… crossings
``stability``        least log dec over speed, onset of instability, whirl frequency ratio, Level I verdict
``response``         analytic steady unbalance response vs speed (orbit ellipses)
``transfer_matrix``  transfer matrices of a shaft line (Riccati form): roots, Campbell, steady response
``api684``           amplification factors and separation margins (API 684 / API 617)
``peaks``            peaks of amplitude-vs-speed curves, near a critical or refined on an analytic response
``probes``           what a probe (station and orientation) reads of the steady orbit
``static``           static equilibrium under gravity: bearing reactions, shaft deflection
===================  ======================================================================================
"""
