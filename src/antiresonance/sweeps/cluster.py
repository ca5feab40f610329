"""The Dask client a sweep runs on."""

from __future__ import annotations

import logging
import os
from contextlib import contextmanager

from ..errors import InputError, require

CONNECT_TIMEOUT = 5.0  # s to wait for a running scheduler to answer before giving up
CLOSE_TIMEOUT = 5.0  # s to wait for a LocalCluster's client, then the cluster, to close


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None):
    """A ``distributed.Client``: connected to ``scheduler`` (``tcp://host:8786``) when given, waiting at most
    :data:`CONNECT_TIMEOUT` s for it to answer, otherwise to a LocalCluster started in this process with
    ``workers`` ≥ 1 worker processes (default one per core), one thread each (the kernels are single-threaded
    Numba), without the workers' statistical profiler (it samples every task's stack every 10 ms, CPU the
    sweep's own tasks need when there is one worker per core), Dask's logs below errors silenced here (the
    scheduler's below critical: :func:`_quiet_logs`) and below critical in the workers (a task cancelled by a stop is no warning, a worker's heartbeat to the scheduler a
    stop has closed no traceback: :func:`_quiet_worker_logs`).  Closed on exit, within :data:`CLOSE_TIMEOUT` s per step.  Never the
    process's default client: the tasks are submitted to it explicitly, and a default client (even one whose
    connection failed) would make every later NetCDF write of the process take a lock from that scheduler."""
    require(workers is None or (isinstance(workers, int) and workers >= 1), "--workers", workers,
            "must be an integer ≥ 1 (worker processes)")
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        check_address(scheduler)
        with dask.config.set({"distributed.comm.timeouts.connect": f"{CONNECT_TIMEOUT}s"}):
            try:
                client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT}s", set_as_default=False)
            except (OSError, TimeoutError) as error:
                _close_unfinished(error, Client)
                raise InputError("--scheduler", scheduler, f"no Dask scheduler answered within {CONNECT_TIMEOUT:g} s "
                                                           f"({type(error).__name__}): start one or check the "
                                                           "address (tcp://host:8786)") from None
            except (ValueError, TypeError) as error:
                _close_unfinished(error, Client)
                raise InputError("--scheduler", scheduler, f"not a scheduler address ({error}): expected "
                                                           "tcp://host:port") from None
        with client:
            yield client
        return
    count = workers or os.cpu_count() or 1
    with dask.config.set({"distributed.worker.profile.enabled": False}), _quiet_logs():
        cluster = client = None
        try:  # a SIGINT that came while the workers started is raised as the block lifts: the cluster is closed
            with _sigint_blocked():  # inherited by the worker processes started here
                cluster = LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.ERROR)
            client = Client(cluster, set_as_default=False)
            client.run(_quiet_worker_logs)
            yield client
        finally:
            if cluster is not None:
                _close(client, cluster)


def _close_unfinished(error: BaseException, client_type) -> None:
    """Close the half-made Client whose construction raised ``error`` (found in the traceback's frames): left
    alone, it closes itself when collected, waiting 10 s and printing a traceback (a ``tls://`` address without
    a TLS configuration, an unknown scheme)."""
    frame = error.__traceback__
    while frame is not None:
        client = frame.tb_frame.f_locals.get("self")
        if isinstance(client, client_type):
            try:
                client.close(timeout=CLOSE_TIMEOUT)
            except Exception:  # noqa: BLE001 - it never connected: nothing of it is worth a second error
                pass
        frame = frame.tb_next


def check_address(scheduler: str) -> None:
    """Refuse a scheduler address that is not ``scheme://host:port`` of a Dask comm backend, before anything
    runs (``map`` checks it even when every point is already done); ``inproc://`` addresses need no port."""
    from distributed.comm import parse_address
    from distributed.comm.addressing import parse_host_port
    from distributed.comm.registry import get_backend

    try:
        scheme, location = parse_address(scheduler, strict=True)
        get_backend(scheme)
        if scheme != "inproc":
            host, port = parse_host_port(location)
            if not host or not 0 < int(port) < 65536:
                raise ValueError(f"host {host!r}, port {port}")
    except (ValueError, TypeError) as error:
        raise InputError("--scheduler", scheduler, f"not a scheduler address ({error}): expected "
                                                   "tcp://host:port") from None


def _close(client, cluster) -> None:
    """Close ``client`` and ``cluster``, each within :data:`CLOSE_TIMEOUT` s; worker processes still alive
    after a close that failed or timed out are killed (they hold nothing: the sweep's results are the
    caller's, written by this process)."""
    import signal

    pids = [nanny.pid for nanny in list(cluster.workers.values()) if getattr(nanny, "pid", None)]
    try:
        if client is not None:
            client.close(timeout=CLOSE_TIMEOUT)
        cluster.close(timeout=CLOSE_TIMEOUT)
    except Exception:  # a close that timed out or tripped on a worker still starting: end them
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass


@contextmanager
def _sigint_blocked():
    """SIGINT blocked in this thread while the worker processes start: the threads and processes started
    meanwhile inherit the mask, so Ctrl-C (sent to the whole process group) reaches only this process, which
    stops the sweep and closes them, instead of a traceback from every worker.  A SIGINT arriving meanwhile
    waits, pending, and is delivered here when the block is lifted (ignoring it instead would lose it)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    from multiprocessing import resource_tracker

    resource_tracker.ensure_running()  # its first start unblocks SIGINT in the starting thread: done before
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


LOGGERS = ("distributed", "distributed.nanny", "distributed.worker", "distributed.scheduler", "distributed.core")


def _quiet_worker_logs() -> None:
    """Run in each worker process as the cluster starts: Dask's loggers there below critical silenced.  A worker
    still running a task when the sweep stops (Ctrl-C) and closes the cluster finds the scheduler gone at its
    next heartbeat and logged a ``CommClosedError`` traceback before the one "interrupted" line (``silence_logs``
    reaches only the nanny's logger there).  What goes wrong in a worker reaches the sweep anyway: a task's error
    as its exception, a worker lost through the scheduler and nanny of this process."""
    for name in LOGGERS:
        logging.getLogger(name).setLevel(logging.CRITICAL)


@contextmanager
def _quiet_logs():
    """Dask's warnings about workers and connections closing (a sweep interrupted or ended) and about its
    dashboard port being taken (another cluster on this machine) silenced; the in-process scheduler's errors
    too.  A sweep stopped by Ctrl-C cancels its tasks while the client may still be fetching a finished one's
    result, and the scheduler logged ``Couldn't gather keys`` before the one "interrupted" line (one run in
    five of ``tests/sweeps/test_interrupt_quiet.py``).  What fails in the scheduler while the sweep runs
    reaches it anyway, as the exception of the task's future."""
    import warnings

    loggers = [logging.getLogger(name) for name in LOGGERS]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL if logger.name == "distributed.scheduler" else logging.ERROR)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="Port .* is already in use", category=UserWarning)
            yield
    finally:
        for logger, level in zip(loggers, levels):
            logger.setLevel(level)
