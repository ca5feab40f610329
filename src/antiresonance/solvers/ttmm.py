r"""Compiled Transient Transfer Matrix Method (TTMM) kernel: Newmark steps swept station by station.

Newmark's average-acceleration rule (γ = 1/2, β = 1/4, unconditionally stable, no numerical damping),

.. math::

    \ddot q_{n+1} = \tfrac{4}{h^2}(q_{n+1} - q_n) - \tfrac{4}{h}\dot q_n - \ddot q_n, \qquad
    \dot q_{n+1} = \dot q_n + \tfrac{h}{2}(\ddot q_n + \ddot q_{n+1}),

turns each station's inertia, gyroscopic and bearing forces at :math:`t_{n+1}` into a point dynamic stiffness
and a known load,

.. math::

    Z_k = K_{b,k}(t_{n+1}) + \tfrac{4}{h^2}M_k + \tfrac{2}{h}\bigl(C_{b,k}(t_{n+1}) + \Omega_{n+1}G_k\bigr),\quad
    r_k = f_k(t_{n+1}) + M_k\bigl(\tfrac{4}{h^2}q_k + \tfrac{4}{h}\dot q_k + \ddot q_k\bigr)
          + \bigl(C_{b,k} + \Omega_{n+1}G_k\bigr)\bigl(\tfrac{2}{h}q_k + \dot q_k\bigr),

so that every step is a static problem of the massless-beam chain with point springs, solved by the Riccati
transfer-matrix sweep of :mod:`antiresonance.analysis.transfer_matrix` (forward: :math:`W_k = S_k + Z_k +
K_{aa}`, :math:`S_{k+1} = K_{bb} - K_{ba}W_k^{-1}K_{ab}`; backward: :math:`u_k = -W_k^{-1}(K_{ab}u_{k+1} +
e_k - r_k)`): 4×4 work per station, so the cost per step grows linearly with the number of stations.

Bearing coefficients: tabulated against speed on one grid (``table_speeds``), linearly interpolated at
:math:`\Omega_{n+1} = \Omega_s + \dot\Omega t_{n+1}` and multiplied by :math:`1 + g_K(\Omega_{ex}t)`,
:math:`1 + g_C(\Omega_{ex}t)` (packed waveforms, :mod:`antiresonance.solvers.waveform`).  Unbalance:
:math:`f = \operatorname{Re}[u\,e^{i\varphi}(\Omega^2 - i\dot\Omega)]`, :math:`\varphi = \Omega_s t + \dot\Omega t^2/2`.

After every step the displacements are staged for :func:`antiresonance.solvers.envelope.drain` (revolution
envelope, amplitude limit, history, ring of recent samples), as for every stepper; resumable in chunks; nothing
allocated in the loop.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .envelope import BATCH, drain, stage
from .waveform import evaluate


class TransferOperands(NamedTuple):
    """What :func:`ttmm_chunk` integrates (all scaled alike, see
    :class:`antiresonance.analysis.transfer_matrix.Chain`): ``blocks`` (N-1, 8, 8) segment stiffness; ``mass``,
    ``gyro`` (N, 4, 4) station blocks; ``bearing_of`` (N,) int, bearing index of each station or -1;
    ``table_speeds`` (ns,) rad/s and ``table`` (nb, ns, 8) [kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]; ``wave_k``,
    ``wave_c`` packed waveform rows (1 or nb, width): bearing b's K × (1 + g_K), C × (1 + g_C) with row b (one
    row: the same for every bearing); ``force_re``,
    ``force_im`` (N, 4) real and imaginary parts of the unbalance u (kg·m)."""

    blocks: np.ndarray
    mass: np.ndarray
    gyro: np.ndarray
    bearing_of: np.ndarray
    table_speeds: np.ndarray
    table: np.ndarray
    wave_k: np.ndarray
    wave_c: np.ndarray
    force_re: np.ndarray
    force_im: np.ndarray


@njit(cache=True, inline="always")
def _lu4(w, piv):
    """In-place LU factorisation with partial pivoting of a 4×4 matrix."""
    for c in range(4):
        p = c
        big = abs(w[c, c])
        for r in range(c + 1, 4):
            if abs(w[r, c]) > big:
                big = abs(w[r, c])
                p = r
        piv[c] = p
        if p != c:
            for j in range(4):
                w[c, j], w[p, j] = w[p, j], w[c, j]
        inv = 1.0 / w[c, c]
        for r in range(c + 1, 4):
            w[r, c] *= inv
            for j in range(c + 1, 4):
                w[r, j] -= w[r, c] * w[c, j]


@njit(cache=True, inline="always")
def _lu4_solve(w, piv, b):
    """Solve in place with the factors of :func:`_lu4`."""
    for c in range(4):
        p = piv[c]
        if p != c:
            b[c], b[p] = b[p], b[c]
    for r in range(1, 4):
        for j in range(r):
            b[r] -= w[r, j] * b[j]
    for r in range(3, -1, -1):
        for j in range(r + 1, 4):
            b[r] -= w[r, j] * b[j]
        b[r] /= w[r, r]


@njit(cache=True)
def _interpolate(table_speeds, table, speed, out):
    """out (nb, 8) = coefficient tables (nb, ns, 8) linearly interpolated at ``speed``, held at the ends."""
    ns = table_speeds.shape[0]
    if ns == 1 or speed <= table_speeds[0]:
        j, f = 0, 0.0
    elif speed >= table_speeds[ns - 1]:
        j, f = ns - 2, 1.0
    else:
        j = 0
        while table_speeds[j + 1] < speed:
            j += 1
        f = (speed - table_speeds[j]) / (table_speeds[j + 1] - table_speeds[j])
    for b in range(table.shape[0]):
        for c in range(8):
            if ns == 1:
                out[b, c] = table[b, 0, c]
            else:
                out[b, c] = (1.0 - f) * table[b, j, c] + f * table[b, j + 1, c]


@njit(cache=True)
def ttmm_chunk(ops, omega_start, accel, omega_ex, h, step_begin, step_end, q, v, a, rec):
    """Advance the Newmark/transfer-matrix run-up over steps ``[step_begin, step_end)``.

    Parameters
    ----------
    ops : :class:`TransferOperands`.
    omega_start, accel, omega_ex, h : rad/s, rad/s², rad/s, s.
    q, v, a : (N, 4) displacement, velocity, acceleration, updated in place.
    rec : :class:`antiresonance.solvers.envelope.Recorder` (its stations index ``q`` flattened), updated in place.

    Returns
    -------
    int
        Index of the next step (``step_end`` unless the run stopped).
    """
    blocks, mass, gyro, bearing_of = ops.blocks, ops.mass, ops.gyro, ops.bearing_of
    table_speeds, table, wave_k, wave_c, f_re, f_im = (ops.table_speeds, ops.table, ops.wave_k, ops.wave_c,
                                                       ops.force_re, ops.force_im)
    n = mass.shape[0]
    nb = table.shape[0]
    coeff = np.empty((max(nb, 1), 8))
    xs = np.empty((n, 4, 4))
    ys = np.empty((n, 4))
    rhs = np.empty((n, 4))
    s = np.empty((4, 4))
    e = np.empty(4)
    w = np.empty((4, 4))
    dmp = np.empty((4, 4))
    col = np.empty(4)
    piv = np.empty(4, dtype=np.int64)
    qn = np.empty((n, 4))
    flat = q.reshape(4 * n)
    tr = rec.track.copy()
    batch = np.empty((BATCH, 2 + 2 * rec.stations.shape[0]))
    stations = rec.stations
    staged = 0
    c0 = 4.0 / (h * h)
    c1 = 2.0 / h
    for step in range(step_begin, step_end):
        t1 = (step + 1) * h
        omega = omega_start + accel * t1
        phi = omega_start * t1 + 0.5 * accel * t1 * t1
        cos_phi, sin_phi = math.cos(phi), math.sin(phi)
        z_re = cos_phi * omega * omega + sin_phi * accel
        z_im = sin_phi * omega * omega - cos_phi * accel
        theta = omega_ex * t1
        cos_t, sin_t = math.cos(theta), math.sin(theta)
        a_k = a_c = 1.0
        if nb > 0:
            _interpolate(table_speeds, table, omega, coeff)
        # forward sweep
        for i in range(4):
            e[i] = 0.0
            for j in range(4):
                s[i, j] = 0.0
        for k in range(n):
            b = bearing_of[k]
            for i in range(4):
                for j in range(4):
                    dmp[i, j] = omega * gyro[k, i, j]
            if b >= 0:
                row = b if wave_k.shape[0] > 1 else 0
                a_k = 1.0 + evaluate(wave_k, row, cos_t, sin_t)
                a_c = 1.0 + evaluate(wave_c, row, cos_t, sin_t)
                for i in range(2):
                    for j in range(2):
                        dmp[i, j] += a_c * coeff[b, 4 + 2 * i + j]
            for i in range(4):
                r = f_re[k, i] * z_re - f_im[k, i] * z_im
                for j in range(4):
                    r += mass[k, i, j] * (c0 * q[k, j] + 4.0 / h * v[k, j] + a[k, j]) \
                        + dmp[i, j] * (c1 * q[k, j] + v[k, j])
                rhs[k, i] = r
                for j in range(4):
                    w[i, j] = s[i, j] + c0 * mass[k, i, j] + c1 * dmp[i, j]
            if b >= 0:
                for i in range(2):
                    for j in range(2):
                        w[i, j] += a_k * coeff[b, 2 * i + j]
            if k == n - 1:
                break
            for i in range(4):
                for j in range(4):
                    w[i, j] += blocks[k, i, j]
            _lu4(w, piv)
            for j in range(4):
                for i in range(4):
                    col[i] = blocks[k, i, 4 + j]
                _lu4_solve(w, piv, col)
                for i in range(4):
                    xs[k, i, j] = col[i]
            for i in range(4):
                col[i] = e[i] - rhs[k, i]
            _lu4_solve(w, piv, col)
            for i in range(4):
                ys[k, i] = col[i]
            for i in range(4):
                acc = 0.0
                for j in range(4):
                    acc -= blocks[k, 4 + i, j] * ys[k, j]
                e[i] = acc
                for j in range(4):
                    acc2 = blocks[k, 4 + i, 4 + j]
                    for m in range(4):
                        acc2 -= blocks[k, 4 + i, m] * xs[k, m, j]
                    s[i, j] = acc2
        # right end and backward sweep
        _lu4(w, piv)
        for i in range(4):
            col[i] = rhs[n - 1, i] - e[i]
        _lu4_solve(w, piv, col)
        for i in range(4):
            qn[n - 1, i] = col[i]
        for k in range(n - 2, -1, -1):
            for i in range(4):
                acc = ys[k, i]
                for j in range(4):
                    acc += xs[k, i, j] * qn[k + 1, j]
                qn[k, i] = -acc
        for k in range(n):
            for i in range(4):
                a_new = c0 * (qn[k, i] - q[k, i]) - 4.0 / h * v[k, i] - a[k, i]
                v[k, i] += 0.5 * h * (a[k, i] + a_new)
                a[k, i] = a_new
                q[k, i] = qn[k, i]
        stage(stations, batch, staged, flat, t1, phi)
        staged += 1
        if staged == BATCH or step == step_end - 1:
            stop = drain(rec, tr, batch, staged, step + 1 - staged)
            staged = 0
            if stop >= 0:
                rec.track[:] = tr
                return stop + 1
    rec.track[:] = tr
    return step_end
