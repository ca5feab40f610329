r"""What a run-up records after every step, shared by every compiled stepper (RK4, TTMM, …).

A stepper hands the displacements :math:`(y_s, z_s)` of its output stations after each step to :func:`stage`,
which writes them (with the time and the angle of rotation) to a small buffer of ``BATCH`` steps; :func:`drain`
then does the book-keeping on the staged steps in a loop of its own, apart from the stepper's arithmetic (mixed
into the step loop it cost about as much as the RK4 step of the Jeffcott rotor).  Per output station s it

* keeps the maximum over each revolution (the angle of rotation :math:`\varphi` advancing by 2π) of
  :math:`|y|`, :math:`|z|` and :math:`r = \sqrt{y^2 + z^2}`, refined by a parabola through the three samples (of
  the squares) around each sampled maximum, so the envelope is not limited by the sampling of the step;
* stops the run at the first step (nothing after it is recorded; the stepper's own state may have gone on by up
  to ``BATCH`` − 1 steps), with status :data:`STATUS_AMPLITUDE_LIMIT` (or :data:`STATUS_NOT_FINITE` when a
  displacement is no longer a finite number), when some station's r exceeds its ``limits`` entry (the station
  is kept in the counters);
* writes the history (every ``history_every`` steps) and a ring of the last :data:`RING` samples taken every
  :math:`2^{ring\_shift}` steps (time, then y and z of every station), from which the driver measures the
  frequency and growth rate of a growing motion.

The trackers work on y², z², r² (smooth where |y| has kinks, and no square root per step).  Everything lives in
the :class:`Recorder`'s arrays, so a run can go on in slices (chunks) with the same result as one call.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

STATUS_OK, STATUS_AMPLITUDE_LIMIT, STATUS_NOT_FINITE = 0, 1, 2
RING = 4096  # samples in the ring of recent displacements (a power of two)
BATCH = 64  # steps a stepper stages before the book-keeping runs on them
REVOLUTIONS, NEXT_ANGLE, STATUS, STOP_STATION = range(4)  # entries of Recorder.counters


class Recorder(NamedTuple):
    """The arrays :func:`drain` writes to (see the module docstring).

    ``stations`` (ns, 2) int indices of y and z of each output station in the stepper's displacement vector;
    ``track`` (ns, 3, 3) the revolution trackers [max, previous sample, sample before it] of y², z², r²;
    ``counters`` (4,) [revolutions written, angle of the next revolution end (rad), status, the station that stopped the run]; ``envelope`` (n_rev, ns, 3) m and ``times`` (n_rev,) s of each
    revolution's end; ``history`` (n_hist, 2 ns) m, one row every ``history_every`` steps (0: none);
    ``ring`` (RING, 1 + 2 ns) [t, y_1, z_1, …], sample k after step (k + 1) 2^ring_shift − 1; ``limits`` (ns,)
    the orbit radius each station must stay below, m.  Nothing but the trackers is written at most steps (a store per step to a shared
    counter costs as much as the RK4 step of a small rotor)."""

    stations: np.ndarray
    track: np.ndarray
    counters: np.ndarray
    envelope: np.ndarray
    times: np.ndarray
    history: np.ndarray
    history_every: int
    ring: np.ndarray
    ring_shift: int
    limits: np.ndarray


def new_recorder(stations: np.ndarray, revolutions: int, history_rows: int, history_every: int,
                 ring_every: int, limit) -> Recorder:
    """An empty :class:`Recorder` for ``revolutions`` revolutions and ``history_rows`` history rows, with a
    ring sample every ``ring_every`` steps or the power of two below; ``limit`` (m) one orbit radius for every
    station or one per station."""
    ns = stations.shape[0]
    return Recorder(np.ascontiguousarray(stations, dtype=np.int64), np.zeros((ns, 3, 3)),
                    np.array([0.0, 2.0 * math.pi, STATUS_OK, -1.0]), np.zeros((revolutions, ns, 3)),
                    np.zeros(revolutions), np.zeros((history_rows, 2 * ns)), int(history_every),
                    np.zeros((RING, 1 + 2 * ns)), max(0, int(math.floor(math.log2(max(1, ring_every))))),
                    np.array(np.broadcast_to(np.asarray(limit, dtype=float), (ns,))))


def ring_samples(recorder: Recorder, steps: int) -> np.ndarray:
    """The ring's samples in time order after ``steps`` steps, (k, 1 + 2 ns) [t, y_1, z_1, …]."""
    written = steps >> recorder.ring_shift
    if written <= RING:
        return recorder.ring[:written].copy()
    start = written % RING
    return np.concatenate([recorder.ring[start:], recorder.ring[:start]])


@njit(cache=True, inline="always")
def _tracked(peak, previous, before, value):
    """One sample of a running revolution maximum with parabolic refinement: (peak, previous, before) of the
    squared signal after ``value``."""
    if previous >= before and previous >= value:
        curvature = 2.0 * previous - before - value
        top = previous + (before - value) * (before - value) / (8.0 * curvature) if curvature > 0.0 else previous
        if top > peak:
            peak = top
    if value > peak:
        peak = value
    return peak, value, previous


@njit(cache=True)
def flush(rec, t):
    """Write the partial last revolution (ending at time t) to the envelope; none when no step was taken since
    the last whole revolution (a run stopped on a revolution's end).  True when one was written."""
    rev = int(rec.counters[REVOLUTIONS])
    if 0 < rev <= rec.times.shape[0] and t <= rec.times[rev - 1]:
        return False
    for s in range(rec.track.shape[0]):
        for c in range(3):
            if rev < rec.envelope.shape[0]:
                rec.envelope[rev, s, c] = math.sqrt(rec.track[s, c, 0])
            rec.track[s, c, 0] = 0.0
    if rev < rec.envelope.shape[0]:
        rec.times[rev] = t
        rec.counters[REVOLUTIONS] = rev + 1
    return rev < rec.envelope.shape[0]


@njit(cache=True, inline="always")
def stage(stations, batch, k, q, t1, angle):
    """Row k of ``batch``: [t1, angle, y_1, z_1, …] of the output stations of the displacements q."""
    batch[k, 0] = t1
    batch[k, 1] = angle
    for s in range(stations.shape[0]):
        batch[k, 2 + 2 * s] = q[stations[s, 0]]
        batch[k, 3 + 2 * s] = q[stations[s, 1]]


# Each stepper's loop ends with the same few lines (stage, count, drain when full or last); a shared inline
# helper returning (staged, stop) measured 95 ns/step slower on the Jeffcott kernel (150 → 245), so they stay.
@njit(cache=True)
def drain(rec, track, batch, count, first_step):
    """The book-keeping of the ``count`` staged steps ``first_step, first_step + 1, …`` (see the module
    docstring); ``track`` is the stepper's working copy of ``rec.track``.  The index of the step at which the run
    stops, or −1 when it goes on.

    Station by station over the batch, the trackers held in local variables (stepping through the samples
    with every station's trackers in memory cost about as much as the RK4 step of a small rotor): first the
    step that stops the run, if any, and the revolution ends before it, then each station's maxima."""
    ns = rec.stations.shape[0]
    limits = rec.limits
    counters = rec.counters
    stop = -1
    for k in range(count):
        for s in range(ns):
            y, z = batch[k, 2 + 2 * s], batch[k, 3 + 2 * s]
            if not y * y + z * z <= limits[s] * limits[s] and stop < 0:
                stop = k
                counters[STOP_STATION] = s
        if stop >= 0:
            break
    used = count if stop < 0 else stop + 1  # samples whose maxima count (the stopping one too)
    ends = np.empty(count, dtype=np.int64)  # samples closing a revolution (not the stopping one)
    n_ends = 0
    for k in range(used if stop < 0 else stop):
        angle = batch[k, 1]
        if angle >= counters[NEXT_ANGLE]:
            ends[n_ends] = k
            n_ends += 1
            while counters[NEXT_ANGLE] <= angle:
                counters[NEXT_ANGLE] += 2.0 * math.pi
    rev = int(counters[REVOLUTIONS])
    room = rec.envelope.shape[0]
    for s in range(ns):
        py, qy, by = track[s, 0, 0], track[s, 0, 1], track[s, 0, 2]
        pz, qz, bz = track[s, 1, 0], track[s, 1, 1], track[s, 1, 2]
        pr, qr, br = track[s, 2, 0], track[s, 2, 1], track[s, 2, 2]
        e = 0
        for k in range(used):
            y, z = batch[k, 2 + 2 * s], batch[k, 3 + 2 * s]
            py, qy, by = _tracked(py, qy, by, y * y)
            pz, qz, bz = _tracked(pz, qz, bz, z * z)
            pr, qr, br = _tracked(pr, qr, br, y * y + z * z)
            if e < n_ends and ends[e] == k:
                if rev + e < room:
                    rec.envelope[rev + e, s, 0] = math.sqrt(py)
                    rec.envelope[rev + e, s, 1] = math.sqrt(pz)
                    rec.envelope[rev + e, s, 2] = math.sqrt(pr)
                py = pz = pr = 0.0
                e += 1
        track[s, 0, 0], track[s, 0, 1], track[s, 0, 2] = py, qy, by
        track[s, 1, 0], track[s, 1, 1], track[s, 1, 2] = pz, qz, bz
        track[s, 2, 0], track[s, 2, 1], track[s, 2, 2] = pr, qr, br
    for e in range(n_ends):
        if rev + e < room:
            rec.times[rev + e] = batch[ends[e], 0]
            counters[REVOLUTIONS] = rev + e + 1
    mask = (1 << rec.ring_shift) - 1
    every = rec.history_every
    for k in range(used):
        step = first_step + k
        if (step + 1) & mask == 0:
            row = (((step + 1) >> rec.ring_shift) - 1) & (RING - 1)
            rec.ring[row, 0] = batch[k, 0]
            for c in range(2 * ns):
                rec.ring[row, 1 + c] = batch[k, 2 + c]
        if k != stop and every > 0 and (step + 1) % every == 0:
            row = (step + 1) // every - 1
            if row < rec.history.shape[0]:
                for c in range(2 * ns):
                    rec.history[row, c] = batch[k, 2 + c]
    if stop >= 0:
        status = STATUS_AMPLITUDE_LIMIT
        for c in range(2 * ns):
            if not math.isfinite(batch[stop, 2 + c]):
                status = STATUS_NOT_FINITE
        counters[STATUS] = status
        return first_step + stop
    return -1
