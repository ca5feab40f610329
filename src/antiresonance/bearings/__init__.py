"""What a bearing does.

=================  ==========================================================================================
``protocol``       the Bearing a rotor sees: name, speed_range, coefficients(speed), breakpoints()
``linear``         constant K, C of one bearing (paper eq. 2)
``excitation``     the (1 + ε w(Ω_ex t)) law of the adjustable bearing (paper eqs. 3-4)
``periodic``       K(t), C(t) per bearing slot: a Fourier table (pad motion), or one Excitation per bearing
``frames``         y/z and load frames, sign conventions
``geometry``       bore, clearance, lubricant, pads (plain, two-axial-groove, lobed, partial arc, adjustable)
``grid``           the Reynolds film's grid and projected-SOR settings (no compiled code: model files read it)
``reynolds``       finite-length Reynolds film (compiled projected SOR in ``solvers/reynolds_kernels``)
``film_source``    a model's nonlinear film: its bearing file, read when a nonlinear run asks, and pad motion
``film_table``     the nonlinear film force from a table of dimensionless pad forces (run-up kernels)
``equilibrium``    static equilibrium (Newton + bracketing) and per-speed coefficients
``coefficients``   8 linear coefficients by perturbation; dimensionless load-frame values
``speed_table``    coefficients over speed, interpolated; error or hold outside; xarray/CSV forms
``pchip``          the shape-preserving cubic (PCHIP) of a speed table, in NumPy
``fluid_film``     a Reynolds geometry under a load as a bearing, and its speed table
``pad_motion``     K(τ), C(τ) and the induced force for d(t) = d0 sin Ω_ex t (paper figure 2)
``short_bearing``  the closed-form short (Ocvirk) plain bearing
=================  ==========================================================================================
"""
