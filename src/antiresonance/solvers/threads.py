"""BLAS threads sized to the work.

The linear algebra inside this package's loops is small to medium: per-speed eigensolutions and factorisations of
at most a few thousand unknowns, ARPACK's dense Rayleigh-Ritz steps, 2×2 to 8×8 bearing algebra.  On such
problems BLAS's threads cost more than they give, and on a shared machine they spin against each other and
against every other process.  On the 2-core development machine ``campbell examples/turbine.toml --speeds
0:1600:50`` took 5.84 s with one thread and 14.96 s with two beside one busy process, and 4.67 s against 4.37 s on
a quiet machine (``benchmarks/blas_threads.py --busy``): one thread gives up 7 % when the machine is idle and
saves a factor 2.6 when it is shared.  A command therefore runs with :data:`DEFAULT` BLAS threads, or with
``ANTIRESONANCE_BLAS_THREADS`` (a positive integer) where it is set; the Dask workers a command starts inherit
the setting (``distributed``'s nanny also sets one thread in every worker it spawns).
"""

from __future__ import annotations

import os
from contextlib import contextmanager

DEFAULT = 1
VARIABLE = "ANTIRESONANCE_BLAS_THREADS"


def blas_thread_count() -> int:
    """``ANTIRESONANCE_BLAS_THREADS`` when it is a positive integer, else :data:`DEFAULT`."""
    from ..errors import InputError

    text = os.environ.get(VARIABLE, "").strip()
    if not text:
        return DEFAULT
    if not text.isdigit() or int(text) < 1:
        raise InputError(VARIABLE, text, "must be a positive integer (BLAS threads of a command)")
    return int(text)


LIBRARIES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")  # read when a BLAS library loads


@contextmanager
def blas_threads(count: int | None = None):
    """Run the block with ``count`` BLAS threads (default :func:`blas_thread_count`), restored afterwards.

    The BLAS libraries already loaded are limited by ``threadpoolctl``; those the block loads later (the
    commands import NumPy and SciPy lazily, each wheel with its own OpenBLAS) read the :data:`LIBRARIES`
    variables, set for the block."""
    from threadpoolctl import threadpool_limits

    count = blas_thread_count() if count is None else count
    saved = {name: os.environ.get(name) for name in LIBRARIES}
    os.environ.update({name: str(count) for name in LIBRARIES})
    try:
        with threadpool_limits(limits=count, user_api="blas"):
            yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
