r"""Compiled fixed-step RK4 for run-ups of a rotor on nonlinear fluid films (moving pads included).

Solves, with x = [q, q̇],

.. math::

    \ddot q = M^{-1}\Bigl(f_g + \operatorname{Re}[u\,e^{i\varphi}(\Omega^2 - i\dot\Omega)] - K_r q
              - (C_r + \Omega G)\dot q
              + \sum_b n_b B_b\,\mathbf F_b(\mathbf e_b, \dot{\mathbf e}_b, \Omega, d_b(t), \dot d_b(t))\Bigr),

:math:`\Omega = \Omega_s + \dot\Omega t`, :math:`\varphi = \Omega_s t + \dot\Omega t^2/2`, with f_g the weight,
K_r, C_r the rotor's own matrices, G the gyroscopic one, and for every bearing b (acting n_b times at the
journal dofs B_b) its film force, by one of two laws:

* ``LAW_NONLINEAR``: the tabulated Reynolds film (:mod:`antiresonance.solvers.film_table_kernels`) with the
  movable pads at :math:`d_k(t) = d_0\sin(\Omega_{ex}t + \phi_k)`;
* ``LAW_LINEAR``: the same film linearised at its static equilibrium at each speed,
  :math:`\mathbf F = \mathbf F_0(\Omega) - K(\Omega)(\mathbf e - \mathbf e_0(\Omega)) - C(\Omega)\dot{\mathbf e}`
  (coefficients interpolated linearly in Ω): the linear run-up of the same model, for comparison.  Its pads
  move by a Fourier table about that (the linear pad-motion model, issue 20:
  :class:`~antiresonance.bearings.pad_motion.PadMotionResult` at one speed), when ``pad_waves`` holds one:
  :math:`\mathbf F \mathrel{+}= \Delta\mathbf F(\theta) - \Delta K(\theta)(\mathbf e - \mathbf e_0)
  - \Delta C(\theta)\dot{\mathbf e}`, θ = Ω_ex t, each a sum of harmonics
  :math:`\sum_h a_h\cos h\theta + b_h\sin h\theta`.

Either law can carry the paper's sine law instead of moving pads (``eps`` > 0, pads at rest): the film's
dynamic force, its departure from the static load it carries, is scaled by :math:`1 + \varepsilon\sin\Omega_{ex}t`,

.. math::

    \mathbf F_\varepsilon = \mathbf F_0 + (1 + \varepsilon\sin\Omega_{ex}t)\,
        \bigl(\mathbf F(\mathbf e, \dot{\mathbf e}) - \mathbf F_0\bigr),

which on the linear law is exactly K(t) = (1 + ε sin Ω_ex t) K, C(t) = (1 + ε sin Ω_ex t) C about e_0 (paper
eqs. 3-4), and on the nonlinear one the same modulation of the whole nonlinear restoring force: the paper's law
with the film's nonlinearity, and nothing of the pads' physics.

q may be reduced coordinates (the journal dofs kept physical); what is recorded is the motion of the output
stations about the static equilibrium at the current speed, :math:`T_o(q - q_0(\Omega))` (q_0 interpolated in
Ω), so that the envelope is the orbit a probe reads.  Per bearing it
tracks the thinnest film (fraction of c) and the largest eccentricity ratio |e|/c over the run; a film that
leaves the table (thinner than its w_min) stops the run with the bearing, time and film in ``info``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .envelope import BATCH, STATUS, STATUS_AMPLITUDE_LIMIT, drain, stage
from .film_table_kernels import STATUS_OK, bearing_force

LAW_NONLINEAR, LAW_LINEAR = 0, 1
# columns of FilmOperands.bearings
B_CLEARANCE, B_UNIT, B_AMPLITUDE, B_LAW, B_IY, B_IZ, B_COUNT, B_PAD0, B_PAD1 = range(9)
# entries of the info array
INFO_STATUS, INFO_BEARING, INFO_TIME, INFO_FILM = range(4)
# columns of the film track (per bearing)
TRACK_MIN_FILM, TRACK_MIN_TIME, TRACK_MAX_ECC, TRACK_MAX_TIME = range(4)


class FilmOperands(NamedTuple):
    """What :func:`film_runup_chunk` integrates (SI; see the module docstring).

    ``stiffness``, ``damping``, ``gyroscopic`` (n, n) M⁻¹K_r, M⁻¹C_r and M⁻¹G; ``outputs`` (n_o, n) T_o, the
    output stations' (y, z) from q; ``force_re``/``force_im`` (n,) M⁻¹u; ``gravity`` (n,)
    M⁻¹f_g; ``inverse_mass`` (n, n); ``bearings`` (nb, 9) rows [c, 6μR⁴/c², d0/c, law, iy, iz, count, first pad,
    end pad]; ``tables``, ``shapes``, ``pads`` the film tables of all bearings (pads of bearing b in rows
    first..end); ``omega_ex`` the pads' (or the sine law's) frequency, ``eps`` the sine law's depth (0: none); ``speeds`` (ns,) the speeds of the linear law's ``f0`` (nb, ns,
    2), ``e0`` (nb, ns, 2), ``k`` and ``c`` (nb, ns, 2, 2); ``static_speeds`` (m,) those of ``static`` (m, n_o), T_o q_0;
    ``pad_waves`` (nb, H, 2, 10) the linear law's pad-motion harmonics a_h (``[:, h, 0]``) and b_h (``[:, h, 1]``)
    of [ΔK_yy, ΔK_yz, ΔK_zy, ΔK_zz, ΔC_yy, ΔC_yz, ΔC_zy, ΔC_zz, ΔF_y, ΔF_z] (H = 0: none)."""

    stiffness: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    outputs: np.ndarray
    force_re: np.ndarray
    force_im: np.ndarray
    gravity: np.ndarray
    inverse_mass: np.ndarray
    bearings: np.ndarray
    tables: np.ndarray
    shapes: np.ndarray
    pads: np.ndarray
    omega_ex: float
    eps: float
    w_min: float
    power: float
    speeds: np.ndarray
    static_speeds: np.ndarray
    static: np.ndarray
    f0: np.ndarray
    e0: np.ndarray
    k: np.ndarray
    c: np.ndarray
    pad_waves: np.ndarray


@njit(cache=True, inline="always")
def _bracket(speeds, omega):
    """(index i, weight w) so that a value at ω is (1 − w) v[i] + w v[i + 1] (held beyond the ends)."""
    n = speeds.shape[0]
    if n == 1 or omega <= speeds[0]:
        return 0, 0.0
    if omega >= speeds[n - 1]:
        return n - 2, 1.0
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if speeds[mid] <= omega:
            lo = mid
        else:
            hi = mid
    return lo, (omega - speeds[lo]) / (speeds[lo + 1] - speeds[lo])


@njit(cache=True, inline="always")
def _derivative(ops, t, omega_start, accel, x, out, film, work, disp, rate, wave, info, track):
    """out = ẋ at time t; returns False when a film left its table (``info`` then says where)."""
    n = ops.force_re.shape[0]
    omega = omega_start + accel * t
    phi = omega_start * t + 0.5 * accel * t * t
    e_re, e_im = math.cos(phi), math.sin(phi)
    z_re = e_re * omega * omega + e_im * accel
    z_im = e_im * omega * omega - e_re * accel
    for i in range(n):
        out[i] = x[n + i]
        s = ops.gravity[i] + ops.force_re[i] * z_re - ops.force_im[i] * z_im
        for j in range(n):
            s -= ops.stiffness[i, j] * x[j] + (ops.damping[i, j] + omega * ops.gyroscopic[i, j]) * x[n + j]
        out[n + i] = s
    theta = ops.omega_ex * t
    ok = True
    for b in range(ops.bearings.shape[0]):
        c = ops.bearings[b, B_CLEARANCE]
        iy, iz = int(ops.bearings[b, B_IY]), int(ops.bearings[b, B_IZ])
        ey, ez, vy, vz = x[iy], x[iz], x[n + iy], x[n + iz]
        if int(ops.bearings[b, B_LAW]) == LAW_LINEAR:
            i0, w = _bracket(ops.speeds, omega)
            i1 = min(i0 + 1, ops.speeds.shape[0] - 1)
            dy = ey - ((1 - w) * ops.e0[b, i0, 0] + w * ops.e0[b, i1, 0])
            dz = ez - ((1 - w) * ops.e0[b, i0, 1] + w * ops.e0[b, i1, 1])
            for r in range(2):
                kr0 = (1 - w) * ops.k[b, i0, r, 0] + w * ops.k[b, i1, r, 0]
                kr1 = (1 - w) * ops.k[b, i0, r, 1] + w * ops.k[b, i1, r, 1]
                cr0 = (1 - w) * ops.c[b, i0, r, 0] + w * ops.c[b, i1, r, 0]
                cr1 = (1 - w) * ops.c[b, i0, r, 1] + w * ops.c[b, i1, r, 1]
                film[r] = ((1 - w) * ops.f0[b, i0, r] + w * ops.f0[b, i1, r]
                           - kr0 * dy - kr1 * dz - cr0 * vy - cr1 * vz)
            if ops.pad_waves.shape[1] > 0:  # the linear pad-motion model (module docstring)
                wave[:] = 0.0
                for h in range(ops.pad_waves.shape[1]):
                    ch, sh = math.cos((h + 1) * theta), math.sin((h + 1) * theta)
                    for q in range(10):
                        wave[q] += ch * ops.pad_waves[b, h, 0, q] + sh * ops.pad_waves[b, h, 1, q]
                for r in range(2):
                    film[r] += (wave[8 + r] - wave[2 * r] * dy - wave[2 * r + 1] * dz - wave[4 + 2 * r] * vy
                                - wave[5 + 2 * r] * vz)
        else:
            first, end = int(ops.bearings[b, B_PAD0]), int(ops.bearings[b, B_PAD1])
            amplitude = ops.bearings[b, B_AMPLITUDE]
            for k in range(end - first):
                if ops.pads[first + k, 3] > 0 and amplitude > 0:
                    arg = theta + ops.pads[first + k, 4]
                    disp[k] = amplitude * math.sin(arg)
                    rate[k] = amplitude * ops.omega_ex * math.cos(arg)
                else:
                    disp[k] = 0.0
                    rate[k] = 0.0
            status, thinnest, _ = bearing_force(ops.tables, ops.shapes, ops.pads, ops.w_min, ops.power, omega,
                                                ey / c, ez / c, vy / c, vz / c, disp, rate, film, work, first, end)
            if thinnest < track[b, TRACK_MIN_FILM]:
                track[b, TRACK_MIN_FILM] = thinnest
                track[b, TRACK_MIN_TIME] = t
            if status != STATUS_OK:
                info[INFO_STATUS] = status
                info[INFO_BEARING] = b
                info[INFO_TIME] = t
                info[INFO_FILM] = thinnest
                ok = False
            film[0] *= ops.bearings[b, B_UNIT]
            film[1] *= ops.bearings[b, B_UNIT]
        if ops.eps != 0.0:  # the sine law on the film's dynamic force (module docstring)
            i0, w = _bracket(ops.speeds, omega)
            i1 = min(i0 + 1, ops.speeds.shape[0] - 1)
            scale = 1.0 + ops.eps * math.sin(theta)
            for r in range(2):
                f0 = (1 - w) * ops.f0[b, i0, r] + w * ops.f0[b, i1, r]
                film[r] = f0 + scale * (film[r] - f0)
        eccentricity = math.sqrt(ey * ey + ez * ez) / c
        if eccentricity > track[b, TRACK_MAX_ECC]:
            track[b, TRACK_MAX_ECC] = eccentricity
            track[b, TRACK_MAX_TIME] = t
        count = ops.bearings[b, B_COUNT]
        for i in range(n):
            out[n + i] += count * (ops.inverse_mass[i, iy] * film[0] + ops.inverse_mass[i, iz] * film[1])
    return ok


@njit(cache=True)
def film_runup_chunk(ops, omega_start, accel, h, step_begin, step_end, x, rec, info, track):
    """Advance steps [``step_begin``, ``step_end``) of h (s); ``x`` (2n,) [q, q̇] m, m/s in place, ``rec`` a
    :class:`~antiresonance.solvers.envelope.Recorder` of T_o(q − q_0(Ω)), ``info`` (4,) and ``track`` (nb, 4) (module
    docstring).  Returns the next step to take (earlier than ``step_end`` when the run stopped)."""
    n = ops.force_re.shape[0]
    m2 = 2 * n
    k1 = np.empty(m2)
    k2 = np.empty(m2)
    k3 = np.empty(m2)
    k4 = np.empty(m2)
    xs = np.empty(m2)
    n_out = ops.outputs.shape[0]
    dq = np.empty(n_out)
    film = np.empty(2)
    work = np.empty(2)
    most = 1
    for b in range(ops.bearings.shape[0]):
        most = max(most, int(ops.bearings[b, B_PAD1] - ops.bearings[b, B_PAD0]))
    disp = np.empty(most)
    rate = np.empty(most)
    wave = np.empty(10)
    tr = rec.track.copy()
    batch = np.empty((BATCH, 2 + 2 * rec.stations.shape[0]))
    staged = 0
    half = 0.5 * h
    for step in range(step_begin, step_end):
        t0 = step * h
        ok = _derivative(ops, t0, omega_start, accel, x, k1, film, work, disp, rate, wave, info, track)
        for i in range(m2):
            xs[i] = x[i] + half * k1[i]
        ok &= _derivative(ops, t0 + half, omega_start, accel, xs, k2, film, work, disp, rate, wave, info, track)
        for i in range(m2):
            xs[i] = x[i] + half * k2[i]
        ok &= _derivative(ops, t0 + half, omega_start, accel, xs, k3, film, work, disp, rate, wave, info, track)
        for i in range(m2):
            xs[i] = x[i] + h * k3[i]
        ok &= _derivative(ops, t0 + h, omega_start, accel, xs, k4, film, work, disp, rate, wave, info, track)
        if not ok:  # a film left its table: stop as at a limit (the driver's words are replaced by the caller's)
            if staged > 0:
                drain(rec, tr, batch, staged, step - staged)
            rec.counters[STATUS] = STATUS_AMPLITUDE_LIMIT
            rec.track[:] = tr
            return step
        for i in range(m2):
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        t1 = t0 + h
        i0, w = _bracket(ops.static_speeds, omega_start + accel * t1)
        i1 = min(i0 + 1, ops.static_speeds.shape[0] - 1)
        for i in range(n_out):
            v = -((1 - w) * ops.static[i0, i] + w * ops.static[i1, i])
            for j in range(n):
                v += ops.outputs[i, j] * x[j]
            dq[i] = v
        stage(rec.stations, batch, staged, dq, t1, omega_start * t1 + 0.5 * accel * t1 * t1)
        staged += 1
        if staged == BATCH or step == step_end - 1:
            stop = drain(rec, tr, batch, staged, step + 1 - staged)
            staged = 0
            if stop >= 0:
                rec.track[:] = tr
                return stop + 1
    rec.track[:] = tr
    return step_end
