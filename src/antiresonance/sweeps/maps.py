r"""(Ω_ex, ε) maps as independent Dask tasks, stored incrementally and resumable.

What a point is, and which tasks compute it, is the map kind's (:mod:`antiresonance.analysis.design.maps`):
``FLOQUET_MAP`` runs one task per Ω_ex (every ε by one continuation), milliseconds per point; ``RUNUP_MAP`` one
task per (Ω_ex, ε) point, a full run-up of the problem's model by its own integrator.

Tasks are submitted together and recorded as they finish; the store (:mod:`antiresonance.sweeps.store`) is
rewritten as tasks finish, once for all those finished by then (a write of a 1000-point store takes 15-110 ms
with its fsync, a Floquet line 20-30 ms, a run-up point seconds), and on the way out; progress counts only points on
disk.  A worker lost mid-map costs only the tasks it was running: they run again on the others.  Rerun with the
same arguments, the sweep computes only the points not yet done; one run at a time holds the store.

SIGINT (Ctrl-C) and SIGTERM are held off while the map runs (:mod:`antiresonance.sweeps.interrupt`): the
sweep records the tasks already finished, writes the store, closes its cluster within a bounded time and only
then raises :class:`~antiresonance.errors.Interrupted`, whose message counts the points kept.
"""

from __future__ import annotations

import signal
from pathlib import Path

import numpy as np

from ..analysis.design.maps import DesignMap, DesignProblem, MapKind
from ..bearings.excitation import excitation_attrs
from ..errors import Interrupted, require
from ..models.canonical import canonical, digest
from .cluster import dask_client
from .interrupt import Held, signals_held
from .store import SweepStore, legacy_settings, sweep_key, sweep_settings

# the map options a store keyed by the pickled model does not record (named when it is resumed on trust)
LEGACY_UNRECORDED = "the options (--mode, --modes, --basis, --output, --operating-max, the run-up steps)"


def run_map(kind: MapKind, problem: DesignProblem, omega_ex_values, eps_values, path: str | Path, *, client=None,
            scheduler: str | None = None, workers: int | None = None, progress=None,
            attrs: dict | None = None, announce=None) -> tuple[DesignMap, int]:
    """Compute (or resume) the map of ``kind`` for ``problem`` and return it with the number of points computed
    by this call.

    ``path`` is the NetCDF store; an existing store with the same settings (the kind's
    :meth:`~antiresonance.analysis.design.maps.MapKind.settings`, the model's canonical form
    (:mod:`antiresonance.models.canonical`; its digest is the store's ``model_digest``), the grids and the
    matrices of the model at the problem's speed) is resumed, as is a store of an older key format whose
    records match (:mod:`antiresonance.sweeps.store`).  ``client``: a ``distributed.Client`` to use;
    otherwise one is started by :func:`~antiresonance.sweeps.cluster.dask_client` (``scheduler`` address or a
    LocalCluster of ``workers`` processes).  ``progress``: callable ``(points_done, points_total)``, called after every
    finished task.  ``attrs``: provenance written into the store.  ``announce``: callable taking a one-line
    note on how the store was opened (an older store resumed, what could not be checked).
    """
    omega_ex_values = np.asarray(omega_ex_values, dtype=float)
    eps_values = np.asarray(eps_values, dtype=float)
    require(np.all(np.diff(eps_values) > 0) and eps_values[0] >= 0, "eps", eps_values.tolist(),
            "must be ascending values ≥ 0")
    settings = kind.settings(problem)
    system = problem.system
    arrays = {"omega_ex": omega_ex_values, "eps": eps_values, "mass": system.mass, "stiffness": system.stiffness,
              "damping": system.damping, "bearing_stiffness": system.bearing_stiffness,
              "bearing_damping": system.bearing_damping, "unbalance": system.unbalance}
    model = canonical(problem.model)
    speed = kind.map_speed(problem)
    meta = {"analysis": f"map_{kind.name}", "speed_rad_s": np.nan if speed is None else speed,
            **{f"excitation_{k}": v for k, v in excitation_attrs(problem.excitation).items()}, **(attrs or {}),
            "model_digest": digest(model)}
    # a store keyed by the pickled model (key format 1) is checked against these, the model left out
    legacy = (legacy_settings(settings, arrays), LEGACY_UNRECORDED)
    with signals_held() as held, SweepStore(path, {"omega_ex": omega_ex_values, "eps": eps_values}, kind.fields,
                                            sweep_key({**settings, "model": model}, arrays), meta,
                                            sweep_settings({**settings, "model": model}, arrays), legacy) as store:
        for note in store.notes if announce else ():
            announce(note)
        tasks = kind.tasks(problem, omega_ex_values, eps_values, store.done)
        computed = 0
        if tasks:
            if client is None:
                with dask_client(scheduler, workers) as own:
                    computed = _gather(own, tasks, store, progress, held)
            else:
                computed = _gather(client, tasks, store, progress, held)
        elif not store.path.exists():
            store.flush(force=True)
        dataset = store.dataset
    if held.received:  # every finished point is on disk and the cluster closed: now stop
        done = int(dataset["done"].values.sum())
        raise Interrupted(held.signum, f"{'interrupted' if held.signum == signal.SIGINT else 'terminated'}; "
                                       f"{done} of {dataset['done'].size} points kept in {store.path}, rerun "
                                       "the same command to resume")
    return DesignMap(kind, omega_ex_values, eps_values, {name: dataset[name].values for name in kind.fields},
                     speed, dict(dataset.attrs)), computed


POLL = 0.05  # s between two looks for finished tasks (a signal wakes the loop at once)


def _gather(client, tasks, store: SweepStore, progress, held: Held) -> int:
    """Record the tasks as they finish and write the store before going on (atomically, so a kill at any
    moment leaves the previous or the new file; the tasks that finished together in one write), and always on
    the way out (end, error, signal).  On a signal (``held``) the tasks already finished are recorded too, the
    rest cancelled.  ``progress`` is told only of points already on disk: a point reported finished is never
    lost.

    A task's future is released as soon as the sweep has its result: the client holds only the tasks still to
    come, so a worker lost mid-map (killed, its machine gone) costs only the tasks it was running, which the
    scheduler runs again on the others (up to ``distributed.scheduler.allowed-failures`` deaths per task).
    Held until the end (or while waiting behind one store write per task, which fell behind the workers),
    the results on that worker were wanted still, and the scheduler computed them all again, before the tasks
    not yet run: 109 of 200 Ω_ex lines of a two-worker map whose worker was killed with 54 of them on disk
    (``tests/sweeps/test_dask_cluster.py``), against the 2 or 3 the worker was running now."""
    from distributed import as_completed

    total = store.done.size
    futures = {client.submit(function, *arguments, pure=False): index for index, function, arguments in tasks}
    pending = as_completed(futures, loop=client.loop, with_results=True)  # the client is not the default one
    computed = 0
    try:
        while not pending.is_empty() and not held.received:
            if not pending.has_ready():
                held.wait(POLL)
                continue
            ready = []
            try:
                _take_ready(pending, futures, ready)
            finally:  # a task's error ends the map: the tasks finished before it are kept
                computed += _record(store, ready, progress, total)
        if held.received:
            ready = []
            _take_ready(pending, futures, ready, finished_only=True)
            computed += _record(store, ready)
    finally:
        store.flush()
        client.cancel(list(futures))
    return computed


def _take_ready(pending, futures: dict, ready: list, finished_only: bool = False) -> None:
    """Move the tasks finished by now from ``pending`` into ``ready`` as ``(index, values)``, their futures
    dropped from ``futures`` (released); a task's error is raised, the tasks before it left in ``ready``."""
    while pending.has_ready():
        future, values = next(pending)
        index = futures.pop(future)
        if not finished_only or future.status == "finished":
            ready.append((index, values))


def _record(store: SweepStore, ready: list, progress=None, total: int = 0) -> int:
    """Record the finished tasks ``ready``, write the store once, then tell ``progress`` the points done after
    each task in turn (all on disk by then); the number of points the tasks held."""
    if not ready:
        return 0
    done = []
    for index, values in ready:
        store.record(index, values)
        done.append(int(store.done.sum()))
    store.flush()
    for count in done if progress is not None else ():
        progress(count, total)
    return sum(int(np.size(store.done[index])) for index, _ in ready)
