"""antiresonance: rotor-bearing systems on time-periodic (adjustable) journal bearings.

==============  ==============================================================================
``models``      what a machine is: the model interface, Jeffcott rotor, shaft line, assembled linear system
``bearings``    what a bearing does: linear and speed-table coefficients, excitation laws, Reynolds film
``analysis``    what we ask of a model, in rooms: linear, periodic, transient, design (methods by model type)
``solvers``     how we integrate: compiled (Numba) kernels, their waveforms, the step rule
``io``          TOML model files in, NetCDF / JSON results out
``sweeps``      parallel (Ω_ex, ε) maps on Dask, stored and resumable
``plots``       figures (Matplotlib), one function per figure family, each taking ``ax=``
``reproduce``   the paper's studies, end to end
``commands``    one module per CLI subcommand
``cli``         the command line, thin over the API
==============  ==============================================================================

Importing the package imports nothing heavy; import the sub-modules you use.
"""

__version__ = "0.2.0"
