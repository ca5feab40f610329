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
transfer-matrix sweep of :mod:`antiresonance.analysis.linear.transfer_matrix` (forward: :math:`W_k = S_k + Z_k +
K_{aa}`, :math:`S_{k+1} = K_{bb} - K_{ba}W_k^{-1}K_{ab}`; backward: :math:`u_k = -W_k^{-1}(K_{ab}u_{k+1} +
e_k - r_k)`): 4×4 work per station, so the cost per step grows linearly with the number of stations.

Bearing coefficients: tabulated against speed on one grid (``table_speeds``), linearly interpolated at
:math:`\Omega_{n+1} = \Omega_s + \dot\Omega t_{n+1}`, and modulated per coefficient,
:math:`k_c(\Omega, \theta) = k_c(\Omega) + r_c(\Omega)\,g_c(\theta)`, θ = Ω_ex t, with packed waveforms
:math:`g_c` (:mod:`antiresonance.solvers.waveform`) and :math:`r_c = k_c` for the (1 + ε w) laws, for a Fourier
table of real pad motion the diagonal coefficient of c's row and column (their geometric mean off the
diagonal); the pads' induced force, if given, is :math:`k_{yy}(\Omega)\,g_{F_y}(\theta)`,
:math:`k_{zz}(\Omega)\,g_{F_z}(\theta)`.  Unbalance:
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
from .waveform_kernels import evaluate


class TransferOperands(NamedTuple):
    """What :func:`ttmm_chunk` integrates (all scaled alike, see
    :class:`antiresonance.analysis.linear.transfer_matrix.Chain`): ``blocks`` (N-1, 8, 8) segment stiffness; ``mass``,
    ``gyro`` (N, 4, 4) station blocks; ``bearing_of`` (N,) int, bearing index of each station or -1;
    ``table_speeds`` (ns,) rad/s and ``table`` (nb, ns, 8) [kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]; ``waves``
    packed waveform rows, ``wave_row`` (nb, 8) and ``wave_scale`` (nb, 8, 2) int: coefficient c of bearing b at
    the speed Ω and pad phase θ is ``table[b, c](Ω) + r · waves[wave_row[b, c]](θ)`` with r = ``table[b, i](Ω)``
    when both scale indices are i, else the geometric mean of ``table[b, i]`` and ``table[b, j]``;
    ``force_row`` (nb, 2) int: the force the moving pads induce on the journal in y and z,
    ``table[b, kyy|kzz](Ω) · waves[force_row[b, d]](θ)`` (−1: none); ``force_re``,
    ``force_im`` (N, 4) real and imaginary parts of the unbalance u (kg·m)."""

    blocks: np.ndarray
    mass: np.ndarray
    gyro: np.ndarray
    bearing_of: np.ndarray
    table_speeds: np.ndarray
    table: np.ndarray
    waves: np.ndarray
    wave_row: np.ndarray
    wave_scale: np.ndarray
    force_row: np.ndarray
    force_re: np.ndarray
    force_im: np.ndarray


@njit(cache=True, inline="always")
def _eliminate(t, m):
    """Solve W X = B in place for the augmented 4 × (4 + m) matrix t = [W | B]: Gaussian elimination with
    partial pivoting, then back substitution; X overwrites B (columns 4 … 3 + m)."""
    for c in range(4):
        p = c
        big = abs(t[c, c])
        for r in range(c + 1, 4):
            if abs(t[r, c]) > big:
                big = abs(t[r, c])
                p = r
        if p != c:
            for j in range(c, 4 + m):
                t[c, j], t[p, j] = t[p, j], t[c, j]
        inv = 1.0 / t[c, c]
        for r in range(c + 1, 4):
            f = t[r, c] * inv
            for j in range(c + 1, 4 + m):
                t[r, j] -= f * t[c, j]
    for r in range(3, -1, -1):
        inv = 1.0 / t[r, r]
        for j in range(4, 4 + m):
            x = t[r, j]
            for c in range(r + 1, 4):
                x -= t[r, c] * t[c, j]
            t[r, j] = x * inv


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


@njit(cache=True, nogil=True, fastmath={"contract"})  # nogil: run-ups side by side in threads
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
    table_speeds, table, f_re, f_im = ops.table_speeds, ops.table, ops.force_re, ops.force_im
    waves, wave_row, wave_scale, force_row = ops.waves, ops.wave_row, ops.wave_scale, ops.force_row
    n = mass.shape[0]
    nb = table.shape[0]
    coeff = np.empty((max(nb, 1), 8))
    film = np.empty(8)  # the modulated coefficients of the bearing at hand
    xs = np.empty((n, 4, 4))
    ys = np.empty((n, 4))
    rhs = np.empty((n, 4))
    s = np.empty((4, 4))
    e = np.empty(4)
    t = np.empty((4, 9))
    dmp = np.empty((4, 4))
    pq = np.empty(4)
    dq = np.empty(4)
    qn = np.empty((n, 4))
    flat = q.reshape(4 * n)
    tr = rec.track.copy()
    batch = np.empty((BATCH, 2 + 2 * rec.stations.shape[0]))
    stations = rec.stations
    staged = 0
    c0 = 4.0 / (h * h)
    c1 = 2.0 / h
    c4 = 4.0 / h
    inertia = np.empty((n, 4, 4))  # 4/h² M_k + K_aa of the segment to the right: constant over the run
    for k in range(n):
        for i in range(4):
            for j in range(4):
                inertia[k, i, j] = c0 * mass[k, i, j] + (blocks[k, i, j] if k < n - 1 else 0.0)
    for step in range(step_begin, step_end):
        t1 = (step + 1) * h
        omega = omega_start + accel * t1
        phi = omega_start * t1 + 0.5 * accel * t1 * t1
        cos_phi, sin_phi = math.cos(phi), math.sin(phi)
        z_re = cos_phi * omega * omega + sin_phi * accel
        z_im = sin_phi * omega * omega - cos_phi * accel
        theta = omega_ex * t1
        cos_t, sin_t = math.cos(theta), math.sin(theta)
        if nb > 0:
            _interpolate(table_speeds, table, omega, coeff)
        # forward sweep
        for i in range(4):
            e[i] = 0.0
            for j in range(4):
                s[i, j] = 0.0
        for k in range(n):
            b = bearing_of[k]
            for j in range(4):
                pq[j] = c0 * q[k, j] + c4 * v[k, j] + a[k, j]
                dq[j] = c1 * q[k, j] + v[k, j]
            for i in range(4):
                for j in range(4):
                    dmp[i, j] = omega * gyro[k, i, j]
            if b >= 0:
                for c in range(8):
                    si, sj = wave_scale[b, c, 0], wave_scale[b, c, 1]
                    ref = coeff[b, si] if si == sj else math.sqrt(max(coeff[b, si] * coeff[b, sj], 0.0))
                    film[c] = coeff[b, c] + ref * evaluate(waves, wave_row[b, c], cos_t, sin_t)
                for i in range(2):
                    for j in range(2):
                        dmp[i, j] += film[4 + 2 * i + j]
            for i in range(4):
                r = f_re[k, i] * z_re - f_im[k, i] * z_im
                if b >= 0 and i < 2 and force_row[b, i] >= 0:
                    r += coeff[b, 3 * i] * evaluate(waves, force_row[b, i], cos_t, sin_t)
                for j in range(4):
                    r += mass[k, i, j] * pq[j] + dmp[i, j] * dq[j]
                rhs[k, i] = r
                for j in range(4):
                    t[i, j] = s[i, j] + inertia[k, i, j] + c1 * dmp[i, j]
            if b >= 0:
                for i in range(2):
                    for j in range(2):
                        t[i, j] += film[2 * i + j]
            if k == n - 1:
                break
            for i in range(4):
                for j in range(4):
                    t[i, 4 + j] = blocks[k, i, 4 + j]
                t[i, 8] = e[i] - rhs[k, i]
            _eliminate(t, 5)  # [W⁻¹K_ab | W⁻¹(e − r)]
            for i in range(4):
                for j in range(4):
                    xs[k, i, j] = t[i, 4 + j]
                ys[k, i] = t[i, 8]
            for i in range(4):  # e = −K_ba W⁻¹(e − r), S = K_bb − K_ba W⁻¹K_ab
                acc = 0.0
                for m in range(4):
                    acc -= blocks[k, 4 + i, m] * t[m, 8]
                e[i] = acc
                for j in range(4):
                    acc2 = blocks[k, 4 + i, 4 + j]
                    for m in range(4):
                        acc2 -= blocks[k, 4 + i, m] * t[m, 4 + j]
                    s[i, j] = acc2
        # right end and backward sweep
        for i in range(4):
            t[i, 4] = rhs[n - 1, i] - e[i]
        _eliminate(t, 1)
        for i in range(4):
            qn[n - 1, i] = t[i, 4]
        for k in range(n - 2, -1, -1):
            for i in range(4):
                acc = ys[k, i]
                for j in range(4):
                    acc += xs[k, i, j] * qn[k + 1, j]
                qn[k, i] = -acc
        for k in range(n):
            for i in range(4):
                a_new = c0 * (qn[k, i] - q[k, i]) - c4 * v[k, i] - a[k, i]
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
