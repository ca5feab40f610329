"""What a machine is.

=================  ==========================================================================================
``protocol``       the one model interface every analysis relies on: ``system(speed)``, ``stations``,
                   ``dof_names``, ``speed_range``, ``reference_speed``, ``parameters(speed)``
``system``         the assembled linear rotor-bearing system (M, K, C, bearing K_b, C_b, unbalance, stations)
``jeffcott``       the paper's Jeffcott rotor on two identical linear bearings (section 3)
``shaft_line``     a multi-station lumped-mass shaft line: segments, added masses, speed-table bearings,
                   unbalances, gyroscopic moments
``canonical``      a model's canonical form (plain JSON: its fields' numbers, rounded; no class names) and
                   digest, the same for the same model described again (a sweep store's resume key)
=================  ==========================================================================================
"""
