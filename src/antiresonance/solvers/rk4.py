r"""Compiled fixed-step RK4 integrator for run-ups of linear time-periodic rotor systems.

Solves, in first-order form :math:`x = [q, \dot q]`,

.. math::

    \ddot q = M^{-1}f(t) - \Bigl(\hat C_0 + \sum_j g^C_j(\theta)\hat C_j\Bigr)\dot q
                         - \Bigl(\hat K_0 + \sum_j g^K_j(\theta)\hat K_j\Bigr) q,
    \qquad \theta = \Omega_{ex} t,

with hats meaning premultiplied by :math:`M^{-1}`, :math:`g_j` packed waveform terms
(:mod:`antiresonance.solvers.waveform`) and the unbalance force
:math:`M^{-1}f = \operatorname{Re}[\hat u\,e^{i\varphi}(\Omega^2 - i\dot\Omega)]`,
:math:`\Omega = \Omega_s + \dot\Omega t`, :math:`\varphi = \Omega_s t + \dot\Omega t^2/2`.

Performance notes.  The matrices are held as sparse rows (:class:`SparseRows`, one pattern shared by the
constant and modulated parts) since rotor matrices are mostly zeros.  :math:`e^{i\varphi}` and
:math:`e^{i\theta}` advance from half-step to half-step by rotations (for the chirp φ the rotation itself
rotates by :math:`e^{i\dot\Omega h^2/4}`), recomputed exactly every 1024 steps (counted from step 0, so that
slicing a run changes nothing), so the loop calls no trigonometric function.  Nothing is allocated inside the loop.

After every step it stages the displacements (:func:`antiresonance.solvers.envelope.stage`), and every
``BATCH`` steps :func:`~antiresonance.solvers.envelope.drain` does the book-keeping every stepper shares
(revolution envelope, amplitude limit, history, ring of recent samples).

The kernel is state-in/state-out and resumable: :func:`runup_chunk` advances steps ``[step_begin, step_end)``
and keeps everything it needs between calls in ``x``, ``track`` and ``counters``, so a long integration can run
in slices (for a progress bar) with the same result as one call.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .envelope import BATCH, drain, stage
from .sparse import SparseRows, assemble

RESYNC = 1024  # steps between exact recomputations of the rotating phasors


class AssembledOperands(NamedTuple):
    """What :func:`runup_chunk` integrates: :math:`M^{-1}K` and :math:`M^{-1}C` as :class:`SparseRows`
    (1/s², 1/s) with their packed waveform rows, and the real and imaginary parts of :math:`M^{-1}u` (m)."""

    stiffness: SparseRows
    stiffness_waves: np.ndarray
    damping: SparseRows
    damping_waves: np.ndarray
    force_re: np.ndarray
    force_im: np.ndarray


@njit(cache=True, inline="always")
def _phasors(ph, t, half, omega_start, accel, omega_ex):
    """Exact e^{iφ(t)}, the half-step increment e^{iδ} = e^{i(φ(t+h/2) − φ(t))} and e^{iΩ_ex t} into ph."""
    phi = omega_start * t + 0.5 * accel * t * t
    delta = (omega_start + accel * (t + 0.5 * half)) * half
    theta = omega_ex * t
    ph[0], ph[1], ph[2], ph[3] = math.cos(phi), math.sin(phi), math.cos(delta), math.sin(delta)
    ph[4], ph[5] = math.cos(theta), math.sin(theta)


@njit(cache=True, inline="always")
def _half_step(ph, chirp_re, chirp_im, ex_re, ex_im):
    """Advance the phasors ph = [e^{iφ}, e^{iδ}, e^{iθ}] (re/im pairs) by half a step:
    e^{iφ} *= e^{iδ}, e^{iδ} *= e^{iΩ̇h²/4}, e^{iθ} *= e^{iΩ_ex h/2}."""
    e_re, e_im, d_re, d_im, th_re, th_im = ph[0], ph[1], ph[2], ph[3], ph[4], ph[5]
    ph[0], ph[1] = e_re * d_re - e_im * d_im, e_re * d_im + e_im * d_re
    ph[2], ph[3] = d_re * chirp_re - d_im * chirp_im, d_re * chirp_im + d_im * chirp_re
    ph[4], ph[5] = th_re * ex_re - th_im * ex_im, th_re * ex_im + th_im * ex_re


@njit(cache=True, inline="always")
def _force(omega, accel, e_re, e_im, f_re, f_im, force):
    """force = Re[f̂ e^{iφ} (Ω² − iΩ̇)] for e^{iφ} = e_re + i e_im."""
    w2 = omega * omega
    z_re = e_re * w2 + e_im * accel
    z_im = e_im * w2 - e_re * accel
    for i in range(force.shape[0]):
        force[i] = f_re[i] * z_re - f_im[i] * z_im


@njit(cache=True, inline="always")
def _derivative(x, k_ptr, k_col, kv, c_ptr, c_col, cv, force, out):
    """out = dx/dt = [q̇, force − K q − C q̇] with K, C as sparse rows."""
    n = force.shape[0]
    for i in range(n):
        out[i] = x[n + i]
        s_k = force[i]
        for e in range(k_ptr[i], k_ptr[i + 1]):
            s_k -= kv[e] * x[k_col[e]]
        s_c = 0.0
        for e in range(c_ptr[i], c_ptr[i + 1]):
            s_c -= cv[e] * x[n + c_col[e]]
        out[n + i] = s_k + s_c


@njit(cache=True, nogil=True, fastmath={"contract"})  # nogil: run-ups side by side in threads
def runup_chunk(ops, omega_start, accel, omega_ex, h, step_begin, step_end, x, phasors, rec):
    """Advance the run-up from step ``step_begin`` to ``step_end`` (exclusive); see module docstring.

    Parameters
    ----------
    ops : :class:`AssembledOperands`.
    omega_start, accel, omega_ex, h : rad/s, rad/s², rad/s, s.
    x : (2n,) state [q, q̇] (m, m/s), updated in place.
    phasors : (6,) e^{iφ}, e^{iδ}, e^{iθ} as re/im pairs where the last call stopped (NaN before the first).
    rec : :class:`antiresonance.solvers.envelope.Recorder`, updated in place.

    Returns
    -------
    int
        Index of the next step to take (``step_end`` unless the run stopped early).
    """
    k_ptr, k_col, k_base, k_terms = ops.stiffness
    c_ptr, c_col, c_base, c_terms = ops.damping
    wave_k, wave_c = ops.stiffness_waves, ops.damping_waves
    f_re, f_im = ops.force_re, ops.force_im
    n = f_re.shape[0]
    m2 = 2 * n
    k1 = np.empty(m2)
    k2 = np.empty(m2)
    k3 = np.empty(m2)
    k4 = np.empty(m2)
    xs = np.empty(m2)
    kva = np.empty(k_base.shape[0])
    kvm = np.empty(k_base.shape[0])
    kvb = np.empty(k_base.shape[0])
    cva = np.empty(c_base.shape[0])
    cvm = np.empty(c_base.shape[0])
    cvb = np.empty(c_base.shape[0])
    fa = np.empty(n)
    fm = np.empty(n)
    fb = np.empty(n)
    half = 0.5 * h
    chirp_re, chirp_im = math.cos(accel * half * half), math.sin(accel * half * half)
    ex_re, ex_im = math.cos(omega_ex * half), math.sin(omega_ex * half)
    tr = rec.track.copy()  # a local copy: no aliasing with the state arrays
    batch = np.empty((BATCH, 2 + 2 * rec.stations.shape[0]))
    stations = rec.stations
    staged = 0
    modulated = omega_ex > 0.0 and wave_k.shape[0] + wave_c.shape[0] > 0
    ph = np.empty(6)
    t_begin = step_begin * h
    if step_begin % RESYNC == 0 or math.isnan(phasors[0]):
        _phasors(ph, t_begin, half, omega_start, accel, omega_ex)
    else:
        ph[:] = phasors
    assemble(k_base, k_terms, wave_k, ph[4], ph[5], kvm)  # constant when not modulated
    assemble(c_base, c_terms, wave_c, ph[4], ph[5], cvm)
    assemble(k_base, k_terms, wave_k, ph[4], ph[5], kvb)
    assemble(c_base, c_terms, wave_c, ph[4], ph[5], cvb)
    for step in range(step_begin, step_end):
        t0 = step * h
        t1 = (step + 1) * h
        if step == step_begin or step % RESYNC == 0:
            # exact phasors (or those saved by the previous slice) and the step's starting coefficients: the
            # same work at a slice boundary as inside one, so that slicing a run changes nothing
            if step != step_begin:
                _phasors(ph, t0, half, omega_start, accel, omega_ex)
            _force(omega_start + accel * t0, accel, ph[0], ph[1], f_re, f_im, fa)
            assemble(k_base, k_terms, wave_k, ph[4], ph[5], kva)
            assemble(c_base, c_terms, wave_c, ph[4], ph[5], cva)
        _half_step(ph, chirp_re, chirp_im, ex_re, ex_im)
        _force(omega_start + accel * (t0 + half), accel, ph[0], ph[1], f_re, f_im, fm)
        if modulated:
            assemble(k_base, k_terms, wave_k, ph[4], ph[5], kvm)
            assemble(c_base, c_terms, wave_c, ph[4], ph[5], cvm)
        _half_step(ph, chirp_re, chirp_im, ex_re, ex_im)
        _force(omega_start + accel * t1, accel, ph[0], ph[1], f_re, f_im, fb)
        if modulated:
            assemble(k_base, k_terms, wave_k, ph[4], ph[5], kvb)
            assemble(c_base, c_terms, wave_c, ph[4], ph[5], cvb)
        _derivative(x, k_ptr, k_col, kva, c_ptr, c_col, cva, fa, k1)
        for i in range(m2):
            xs[i] = x[i] + half * k1[i]
        _derivative(xs, k_ptr, k_col, kvm, c_ptr, c_col, cvm, fm, k2)
        for i in range(m2):
            xs[i] = x[i] + half * k2[i]
        _derivative(xs, k_ptr, k_col, kvm, c_ptr, c_col, cvm, fm, k3)
        for i in range(m2):
            xs[i] = x[i] + h * k3[i]
        _derivative(xs, k_ptr, k_col, kvb, c_ptr, c_col, cvb, fb, k4)
        for i in range(m2):
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        for i in range(n):
            fa[i] = fb[i]
        if modulated:
            for e in range(kva.shape[0]):
                kva[e] = kvb[e]
            for e in range(cva.shape[0]):
                cva[e] = cvb[e]
        stage(stations, batch, staged, x, t1, omega_start * t1 + 0.5 * accel * t1 * t1)
        staged += 1
        if staged == BATCH or step == step_end - 1:
            stop = drain(rec, tr, batch, staged, step + 1 - staged)
            staged = 0
            if stop >= 0:
                rec.track[:] = tr
                return stop + 1
    phasors[:] = ph
    rec.track[:] = tr
    return step_end


def rk4_reference(state_matrix_of_t, force_of_t, x0, h, n_steps):
    """Plain-NumPy RK4 of :math:`\\dot x = A(t)x + b(t)`: the reference the compiled kernel is tested against."""
    x = np.array(x0, dtype=float)
    out = np.empty((n_steps + 1, x.size))
    out[0] = x

    def rhs(tt, xx):
        return state_matrix_of_t(tt) @ xx + force_of_t(tt)

    for step in range(n_steps):
        t = step * h
        s1 = rhs(t, x)
        s2 = rhs(t + h / 2, x + h / 2 * s1)
        s3 = rhs(t + h / 2, x + h / 2 * s2)
        s4 = rhs(t + h, x + h * s3)
        x = x + h / 6 * (s1 + 2 * s2 + 2 * s3 + s4)
        out[step + 1] = x
    return out
