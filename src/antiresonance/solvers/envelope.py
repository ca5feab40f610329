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
  displacement is no longer a finite number), when some r exceeds the :class:`Recorder`'s ``limit``;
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
REVOLUTIONS, NEXT_ANGLE, STATUS = range(3)  # entries of Recorder.counters


class Recorder(NamedTuple):
    """The arrays :func:`drain` writes to (see the module docstring).

    ``stations`` (ns, 2) int indices of y and z of each output station in the stepper's displacement vector;
    ``track`` (ns, 3, 3) the revolution trackers [max, previous sample, sample before it] of y², z², r²;
    ``counters`` (3,) [revolutions written, angle of the next revolution end (rad), status]; ``envelope`` (n_rev, ns, 3) m and ``times`` (n_rev,) s of each
    revolution's end; ``history`` (n_hist, 2 ns) m, one row every ``history_every`` steps (0: none);
    ``ring`` (RING, 1 + 2 ns) [t, y_1, z_1, …], sample k after step (k + 1) 2^ring_shift − 1; ``limit`` the
    amplitude limit, m.  Nothing but the trackers is written at most steps (a store per step to a shared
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
    limit: float


def new_recorder(stations: np.ndarray, revolutions: int, history_rows: int, history_every: int,
                 ring_every: int, limit: float) -> Recorder:
    """An empty :class:`Recorder` for ``revolutions`` revolutions and ``history_rows`` history rows, with a
    ring sample every ``ring_every`` steps or the power of two below."""
    ns = stations.shape[0]
    return Recorder(np.ascontiguousarray(stations, dtype=np.int64), np.zeros((ns, 3, 3)),
                    np.array([0.0, 2.0 * math.pi, STATUS_OK]), np.zeros((revolutions, ns, 3)),
                    np.zeros(revolutions), np.zeros((history_rows, 2 * ns)), int(history_every),
                    np.zeros((RING, 1 + 2 * ns)), max(0, int(math.floor(math.log2(max(1, ring_every))))),
                    float(limit))


def ring_samples(recorder: Recorder, steps: int) -> np.ndarray:
    """The ring's samples in time order after ``steps`` steps, (k, 1 + 2 ns) [t, y_1, z_1, …]."""
    written = steps >> recorder.ring_shift
    if written <= RING:
        return recorder.ring[:written].copy()
    start = written % RING
    return np.concatenate([recorder.ring[start:], recorder.ring[:start]])


@njit(cache=True, inline="always")
def _track(track, s, c, value):
    """Running revolution maximum of one (squared) signal with parabolic refinement."""
    a, b = track[s, c, 2], track[s, c, 1]
    if b >= a and b >= value:
        curvature = 2.0 * b - a - value
        peak = b + (a - value) * (a - value) / (8.0 * curvature) if curvature > 0.0 else b
        if peak > track[s, c, 0]:
            track[s, c, 0] = peak
    if value > track[s, c, 0]:
        track[s, c, 0] = value
    track[s, c, 2] = b
    track[s, c, 1] = value


@njit(cache=True, inline="always")
def _close_revolution(track, counters, envelope, times, t):
    """End the current revolution at time t: its maxima (squared in ``track``) go to the envelope as
    amplitudes and the trackers restart (nothing is written once the envelope is full)."""
    rev = int(counters[REVOLUTIONS])
    for s in range(track.shape[0]):
        for c in range(3):
            if rev < envelope.shape[0]:
                envelope[rev, s, c] = math.sqrt(track[s, c, 0])
            track[s, c, 0] = 0.0
    if rev < envelope.shape[0]:
        times[rev] = t
        counters[REVOLUTIONS] = rev + 1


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
    stops, or −1 when it goes on."""
    ns = rec.stations.shape[0]
    limit_sq = rec.limit * rec.limit
    mask = (1 << rec.ring_shift) - 1
    every = rec.history_every
    counters = rec.counters
    for k in range(count):
        step = first_step + k
        over = False
        for s in range(ns):
            y = batch[k, 2 + 2 * s]
            z = batch[k, 3 + 2 * s]
            y2 = y * y
            z2 = z * z
            _track(track, s, 0, y2)
            _track(track, s, 1, z2)
            _track(track, s, 2, y2 + z2)
            if not y2 + z2 <= limit_sq:
                over = True
        if (step + 1) & mask == 0:
            row = (((step + 1) >> rec.ring_shift) - 1) & (RING - 1)
            rec.ring[row, 0] = batch[k, 0]
            for c in range(2 * ns):
                rec.ring[row, 1 + c] = batch[k, 2 + c]
        if over:
            status = STATUS_AMPLITUDE_LIMIT
            for c in range(2 * ns):
                if not math.isfinite(batch[k, 2 + c]):
                    status = STATUS_NOT_FINITE
            counters[STATUS] = status
            return step
        if every > 0 and (step + 1) % every == 0:
            row = (step + 1) // every - 1
            if row < rec.history.shape[0]:
                for c in range(2 * ns):
                    rec.history[row, c] = batch[k, 2 + c]
        angle = batch[k, 1]
        if angle >= counters[NEXT_ANGLE]:
            _close_revolution(track, counters, rec.envelope, rec.times, batch[k, 0])
            while counters[NEXT_ANGLE] <= angle:
                counters[NEXT_ANGLE] += 2.0 * math.pi
    return -1


@njit(cache=True)
def flush(rec, t):
    """Write the partial last revolution (ending at time t) to the envelope."""
    _close_revolution(rec.track, rec.counters, rec.envelope, rec.times, t)
