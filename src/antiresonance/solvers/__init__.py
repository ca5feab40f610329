"""How we integrate: compiled (Numba) kernels on float64 arrays, their plain references, and the step rule.

Nothing here knows a model type: the rooms of ``analysis`` hand the kernels arrays and read arrays back.

====================  ====================================================================================
``step_rule``         the fixed step of every time integration (``StepControl``, ``step_rule``)
``rk4``               fixed-step RK4 run-up of a linear time-periodic rotor (assembled matrices)
``ttmm``              Transient Transfer Matrix Method: Newmark steps swept station by station
``envelope``          what every run-up records after each step (envelope, history, ring, limits, status)
``monodromy``         RK4 propagation of a block of solutions over one period (Floquet monodromy matrix)
``magnus``            monodromy matrix by exact exponentials over sub-intervals (commutator-free Magnus order 4, midpoint)
``sparse``            row-compressed matrices of one pattern, A(θ) = A0 + Σ g_j(θ) A_j
``waveform``          the packed periodic waveforms (sin, square, triangle, Fourier) and their coefficients (NumPy)
``waveform_kernels``  their compiled evaluation, inlined by the kernels
``reynolds_kernels``  the finite-length Reynolds film (projected SOR), private to ``bearings.reynolds``
====================  ====================================================================================
"""
