"""Time-periodic analyses at a fixed speed: the modulated bearings' Floquet exponents and steady response.

May import: ``analysis.linear``, ``models``, ``bearings``, ``solvers`` and the modules of this room.

====================  =====================================================================================
``system``            Fourier coefficients of the time-periodic system and its Hill block matrix
``floquet``           Floquet exponents by the monodromy matrix (full state or a reduced basis), growth verdict
``hill``              full-state Floquet exponents by Hill's method; reduced bases checked against them
``averaging``         first-order averaging estimate of the modulated decay rates
``harmonic_balance``  steady unbalance response with the excitation on: sidebands, time-domain maximum
``sidebands``         the speeds where Ω ± Ω_ex meets a Campbell line, and the response there
``range_stability``   Floquet stability over a speed range: checked speeds, parametric onset, stability map
====================  =====================================================================================
"""
