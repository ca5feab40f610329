"""Parallel maps over design parameters on Dask distributed.

=============  ==============================================================================
``cluster``    the Dask client: an in-process LocalCluster (one worker process per core) or a
               running scheduler given by its address
``store``      the sweep's NetCDF file, written atomically as points finish;
               a rerun with the same settings resumes it
``maps``       (Ω_ex, ε) maps of a map kind (Floquet damping, run-up peaks) as independent tasks
``interrupt``  SIGINT and SIGTERM held off while a map runs, so that it stops between two steps
=============  ==============================================================================
"""
