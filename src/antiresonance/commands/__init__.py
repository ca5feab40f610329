"""CLI subcommands, one module each, with ``register(subparsers)`` and ``run(args) -> int``.

=============  ===============================================================================================
``modes``      eigenvalues and anti-resonance candidates
``response``   steady unbalance response vs speed
``runup``      transient run-up (the model's own integrator)
``reproduce``  the paper's studies with figures and a comparison table
``bearing``    Reynolds bearing coefficients over speed, and pad motion
``floquet``    Floquet exponents at one speed
``map``        (Ω_ex, ε) maps on Dask, resumable
``design``     the best anti-resonance point inside constraints, verified
``convert``    a rotor file saved by ROSS into a shaft_line model file
``static``     the bearings' static reactions and the shaft's deflection under gravity
``schema``     the JSON Schema of a file kind, and the Markdown reference of the files (docs/model-files.md)
``common``     the model-file arguments, output (JSON, NetCDF with provenance) and progress bars
``options``    the speed / mode / basis options floquet, map and design share, and the design problem
=============  ===============================================================================================

Modules import their heavy dependencies inside ``run`` so that ``antiresonance --help`` stays fast.
"""

COMMANDS = ["modes", "response", "runup", "reproduce", "bearing", "floquet", "map", "design", "convert", "campbell",
            "stability", "report", "schema", "static"]
