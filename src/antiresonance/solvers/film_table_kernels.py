r"""Compiled kernels of the film-force table (private: use :mod:`antiresonance.bearings.film_table`).

One pad in its canonical frame (its bore centre line θ_p turned to θ = 0): film
:math:`\bar h = \bar c_p - \bar\delta\cos\theta - x\cos\theta - y\sin\theta = \bar c_p - \rho_L\cos(\theta-\varphi)`,
:math:`(x + \bar\delta, y) = \rho_L(\cos\varphi, \sin\varphi)` (ρ_L: the journal's distance from the lobe's
centre), and right-hand side of :mod:`antiresonance.solvers.reynolds_kernels` on the grid,
:math:`X\sin\theta - Y\cos\theta = \rho\sin(\theta-\alpha)`.  The table holds, at nodes of
:math:`(t, \varphi, \alpha)`, the force of the unit right-hand side ρ = 1 times
:math:`(1 - \rho_L^2/\bar c_p^2)^p` (≈ (2w/c̄_p)^p near contact, w = c̄_p − ρ_L the thinnest film of the lobe's
full circle), with :math:`t = \operatorname{atanh}(\rho_L/\bar c_p)/\operatorname{atanh}(1 - w_{min}/\bar c_p)`:
nodes spaced geometrically in w towards contact, and both t and the factor odd/even in ρ_L, so that the stencil
in t continues through the lobe's centre to the nodes at φ + π (t = 0 is no edge).

The direction α: the pad carries no pressure at all when the right-hand side is ≥ 0 at every interior node
(p = 0 solves the complementarity problem), i.e. for α in a sector of π − β_i (β_i the span of the interior
nodes, from θ_1 to θ_{n−2}); the force rises from zero at its edges, a kink no polynomial follows.  So the table
spans the other sector only, α = θ_1 + ψ(π + β_i), ψ ∈ [0, 1], with its end nodes on the kinks, and the force is
exactly zero outside it.  Its nodes are uniform in ψ on two pieces: ``ALPHA_SHARE`` (60 %) of the intervals on
the first ``ALPHA_SPLIT`` (40 %) of the sector, where the pressure starts at one end of the pad and its
pressurised set grows node by node (below).  A pad of β_i ≥ π, and the plain bearing, has no such sector: ψ is periodic over 2π
(the plain bearing's α measured from φ, by its rotational symmetry).

Interpolation: Lagrange cubic in each of t, φ, ψ (4 × 4 × 4 nodes; φ periodic; the ψ stencil within one piece).
At a fixed journal position the discrete film's force is piecewise linear in the right-hand side (the solution
of a linear complementarity problem is, on each cone of right-hand sides with one pressurised set), so piecewise
sinusoidal in α, with a kink wherever a grid node enters or leaves the pressurised set.  Near contact the kinks
are dense and steep where the pressure starts (measured on a 150° pad at w = 0.07 c, 1.7° from the sector's
edge: the slope doubles 3.3° from it, and a cubic stencil across that, on 128 uniform nodes, errs by 27 %);
hence the finer nodes there.  Measured on a 2-arc 150° bearing's 80 worst pad states of 800 at |e| ≤ 0.95 c
(error in units of max(1 % W, 2 % |F|), α alone): cubic on 128 uniform nodes 1.61, linear 2.45; cubic on 192
nodes of the two pieces 0.20, linear 0.40.  Linear interpolation would also make the film's stiffness and
damping (its slopes) first-order: at small amplitude the sine law on the nonlinear film then differed from the
linearised film by 1.7 %, against 0.2 % with the cubic.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .reynolds_kernels import STATUS_OK, pad_force, prepare_pad, psor_pad

STATUS_OUTSIDE = 3  # the full-circle film of a pad's lobe is below the table's w_min
ALPHA_SPLIT = 0.4  # the first fraction of a pad's sector (where its pressure starts) ...
ALPHA_SHARE = 0.6  # ... holds this fraction of its α intervals (module docstring)

# columns of the per-shape parameter rows
(SHAPE_THETA0, SHAPE_DTHETA, SHAPE_NT, SHAPE_CP, SHAPE_DELTA, SHAPE_SINC, SHAPE_PERIODIC, SHAPE_EXTENT,
 SHAPE_ALPHA0, SHAPE_SECTOR) = range(10)
SHAPE_COLUMNS = 10
# columns of the per-pad rows of a bearing
PAD_SHAPE, PAD_CENTRE, PAD_STATIC, PAD_MOVABLE, PAD_PHASE, PAD_COS, PAD_SIN = range(7)
PAD_COLUMNS = 7  # PAD_COS, PAD_SIN: cos θ_p, sin θ_p


@nb.njit(parallel=True, cache=True)
def build_pad_table(shape, nz, dz, w_min, power, n_t, n_phi, n_alpha, omega_sor, tol, max_sweeps, cavitation,
                    values, sweeps):
    """Fill ``values`` (n_t, n_phi, n_alpha, 2) with w^p F̄(t, φ, α) of one pad shape; ``sweeps`` (n_t, n_phi)
    receives the projected-SOR sweeps of each (t, φ) line (negative where a solve did not converge)."""
    theta0, dtheta, nt = shape[SHAPE_THETA0], shape[SHAPE_DTHETA], int(shape[SHAPE_NT])
    cp, delta, sinc, periodic = shape[SHAPE_CP], shape[SHAPE_DELTA], shape[SHAPE_SINC], shape[SHAPE_PERIODIC] > 0
    span = math.atanh(1.0 - w_min / cp)
    for job in nb.prange(n_t * n_phi):
        i = job // n_phi
        j = job % n_phi
        p = np.zeros((nt, nz))
        hn = np.empty(nt)
        hf3 = np.empty(nt)
        rhs = np.empty(nt)
        out = np.zeros(2)
        rho_l = cp * math.tanh(span * i / (n_t - 1))
        scale = (1.0 - (rho_l / cp) ** 2) ** power
        phi = 2.0 * math.pi * j / n_phi
        x = rho_l * math.cos(phi) - delta
        y = rho_l * math.sin(phi)
        total = 0
        for k in range(n_alpha):
            alpha = _direction(shape, k, n_alpha) + (phi if periodic else 0.0)
            # velocities that make the grid's right-hand side sin(θ − α) (module docstring)
            vz = 0.5 * (sinc * (x + delta) - math.cos(alpha))
            vy = 0.5 * (math.sin(alpha) - sinc * y)
            prepare_pad(theta0, dtheta, nt, cp, delta, 0.0, 0.0, 0.0, x, y, vy, vz, periodic, hn, hf3, rhs)
            done = psor_pad(p, nt, nz, dtheta, dz, periodic, hn, hf3, rhs, omega_sor, tol, max_sweeps, cavitation)
            out[0] = 0.0
            out[1] = 0.0
            pad_force(p, nt, nz, theta0, dtheta, dz, out)
            values[i, j, k, 0] = out[0] * scale
            values[i, j, k, 1] = out[1] * scale
            if done < 0 or total < 0:
                total = -1 if total >= 0 else total
            else:
                total += done
        sweeps[i, j] = total


@nb.njit(cache=True, inline="always")
def _first_piece(n_alpha):
    """Intervals of a sector's first piece (``ALPHA_SHARE`` of the n_alpha − 1)."""
    return max(1, min(n_alpha - 2, int(round(ALPHA_SHARE * (n_alpha - 1)))))


@nb.njit(cache=True)
def _direction(shape, k, n_alpha):
    """α of node k (for the plain bearing: measured from φ)."""
    sector = shape[SHAPE_SECTOR]
    if sector >= 2.0 * math.pi:
        return shape[SHAPE_ALPHA0] + 2.0 * math.pi * k / n_alpha
    m = _first_piece(n_alpha)
    psi = ALPHA_SPLIT * k / m if k <= m else ALPHA_SPLIT + (1.0 - ALPHA_SPLIT) * (k - m) / (n_alpha - 1 - m)
    return shape[SHAPE_ALPHA0] + sector * psi


@nb.njit(cache=True, inline="always")
def _wrap(index, n):
    """``index`` mod ``n`` for −n ≤ index < 2n, without a division."""
    if index < 0:
        return index + n
    if index >= n:
        return index - n
    return index


@nb.njit(cache=True, inline="always")
def _lagrange(xi):
    """Cubic Lagrange weights of nodes 0..3 at position ξ (in node spacings from node 0), a 4-tuple."""
    a, b, c, d = xi, xi - 1.0, xi - 2.0, xi - 3.0
    return -b * c * d / 6.0, a * c * d / 2.0, -a * b * d / 2.0, a * b * c / 6.0


@nb.njit(cache=True)
def pad_table_force(tables, s, shape, w_min, power, rho_l, phi, big_x, big_y, out):
    """Add the canonical-frame force ρ G of one pad of shape ``s`` (``tables[s]``) to ``out``: journal at ρ_L, φ
    from the lobe's centre (dimensionless), right-hand side (X, Y) in any consistent unit.  Returns (status, w),
    w the lobe's full-circle film."""
    n_t, n_phi, n_alpha = tables.shape[1], tables.shape[2], tables.shape[3]
    cp = shape[SHAPE_CP]
    w = cp - rho_l
    if w < w_min:
        return STATUS_OUTSIDE, w
    rho = math.sqrt(big_x * big_x + big_y * big_y)
    if rho == 0.0:
        return STATUS_OK, w
    alpha = math.atan2(big_y, big_x)
    turn = 0.0
    if shape[SHAPE_PERIODIC] > 0:  # rotational symmetry: one φ column at φ = 0, α from φ
        turn = phi
        alpha -= phi
        phi = 0.0
    sector = shape[SHAPE_SECTOR]
    cyclic = sector >= 2.0 * math.pi
    psi = ((alpha - shape[SHAPE_ALPHA0]) % (2.0 * math.pi)) / (2.0 * math.pi if cyclic else sector)
    if not cyclic and psi >= 1.0:  # the right-hand side is ≥ 0 on the whole pad: no pressure
        return STATUS_OK, w
    t = math.atanh(rho_l / cp) / math.atanh(1.0 - w_min / cp) * (n_t - 1)
    i0 = min(int(math.floor(t)) - 1, n_t - 4)
    fp = (phi % (2.0 * math.pi)) / (2.0 * math.pi) * n_phi
    j0 = int(math.floor(fp)) - 1
    if cyclic:
        fa = psi * n_alpha
        k0 = int(math.floor(fa)) - 1
    else:  # the stencil within one piece of uniform nodes (module docstring)
        m = _first_piece(n_alpha)
        if psi < ALPHA_SPLIT:
            fa = psi / ALPHA_SPLIT * m
            k0 = max(0, min(int(math.floor(fa)) - 1, m - 3))
        else:
            fa = m + (psi - ALPHA_SPLIT) / (1.0 - ALPHA_SPLIT) * (n_alpha - 1 - m)
            k0 = max(m, min(int(math.floor(fa)) - 1, n_alpha - 4))
    wt = _lagrange(t - i0)
    if n_phi == 1:
        wp = (1.0, 0.0, 0.0, 0.0)
        j0 = 0
    else:
        wp = _lagrange(fp - j0)
    wa = _lagrange(fa - k0)
    fy = 0.0
    fz = 0.0
    for ia in range(4):
        i = i0 + ia
        shift_phi = 0
        shift_alpha = 0
        sign = 1.0
        if i < 0:  # through the lobe's centre: the node at −t lies at t, φ + π
            i = -i
            if n_phi > 1:
                shift_phi = n_phi // 2
            else:  # the plain bearing's one column turned by π: α from φ is α − π, the force turned by π
                shift_alpha = n_alpha // 2
                sign = -1.0
        k = _wrap(k0 + shift_alpha, n_alpha)
        for ib in range(4 if n_phi > 1 else 1):
            j = _wrap(j0 + ib + shift_phi, n_phi)
            wab = sign * wt[ia] * wp[ib]
            if k + 3 < n_alpha:  # the four α nodes in a row (no wrap): the common case, unrolled
                sy = (wa[0] * tables[s, i, j, k, 0] + wa[1] * tables[s, i, j, k + 1, 0]
                      + wa[2] * tables[s, i, j, k + 2, 0] + wa[3] * tables[s, i, j, k + 3, 0])
                sz = (wa[0] * tables[s, i, j, k, 1] + wa[1] * tables[s, i, j, k + 1, 1]
                      + wa[2] * tables[s, i, j, k + 2, 1] + wa[3] * tables[s, i, j, k + 3, 1])
            else:
                sy = 0.0
                sz = 0.0
                for ic in range(4):
                    kc = _wrap(k + ic, n_alpha)
                    sy += wa[ic] * tables[s, i, j, kc, 0]
                    sz += wa[ic] * tables[s, i, j, kc, 1]
            fy += wab * sy
            fz += wab * sz
    q = 1.0 - (rho_l / cp) ** 2
    scale = rho / (q * q if power == 2.0 else q ** power)
    if turn != 0.0:
        cs, sn = math.cos(turn), math.sin(turn)
        fy, fz = cs * fy - sn * fz, sn * fy + cs * fz
    out[0] += scale * fy
    out[1] += scale * fz
    return STATUS_OK, w


@nb.njit(cache=True)
def pad_min_film(shape, rho_l, phi):
    """Thinnest film h̄ over the pad's arc (canonical frame, edges θ_0 and θ_0 + β), the journal at ρ_L, φ from
    the lobe's centre."""
    cp = shape[SHAPE_CP]
    if shape[SHAPE_PERIODIC] > 0:
        return cp - rho_l
    theta0 = shape[SHAPE_THETA0]
    extent = shape[SHAPE_EXTENT]
    inside = (phi - theta0) % (2.0 * math.pi)
    if inside <= extent:
        return cp - rho_l
    return min(cp - rho_l * math.cos(theta0 - phi), cp - rho_l * math.cos(theta0 + extent - phi))


@nb.njit(cache=True)
def bearing_force(tables, shapes, pads, w_min, power, speed, ey, ez, vy, vz, disp, rate, out, work, first=0, end=-1):
    """Film force of one bearing, dimensionless except for the rate unit: ``out`` = Σ_k ρ_k G_k (multiply by
    6μR⁴/c² for newtons).

    The bearing's pads are rows ``first`` … ``end`` − 1 of ``pads`` (default all).  Position (ey, ez) is e/c;
    velocities (vy, vz) are ė/c (1/s); ``disp``, ``rate`` (its pads) the pads' displacements d/c and rates ḋ/c
    (1/s) beyond their static ones; ``speed`` ω (rad/s).  Returns (status, thinnest film h̄ over the pads, index
    of the pad with the thinnest film, from 0).  ``work`` is a (2,) scratch array."""
    out[0] = 0.0
    out[1] = 0.0
    status = STATUS_OK
    thinnest = 1e300
    which = 0
    stop = pads.shape[0] if end < 0 else end
    for k in range(stop - first):
        row = first + k
        s = int(pads[row, PAD_SHAPE])
        shape = shapes[s]
        cs, sn = pads[row, PAD_COS], pads[row, PAD_SIN]
        d = pads[row, PAD_STATIC] + disp[k]
        x = ey + d * cs
        y = ez + d * sn
        wy = vy + rate[k] * cs
        wz = vz + rate[k] * sn
        # canonical frame: turn by −θ_p
        xc, yc = cs * x + sn * y, -sn * x + cs * y
        vyc, vzc = cs * wy + sn * wz, -sn * wy + cs * wz
        sinc = shape[SHAPE_SINC]
        big_x = speed * sinc * (xc + shape[SHAPE_DELTA]) - 2.0 * vzc
        big_y = speed * sinc * yc + 2.0 * vyc
        work[0] = 0.0
        work[1] = 0.0
        u = xc + shape[SHAPE_DELTA]
        rho_l = math.sqrt(u * u + yc * yc)
        phi = math.atan2(yc, u)
        code, _ = pad_table_force(tables, s, shape, w_min, power, rho_l, phi, big_x, big_y, work)
        if code != STATUS_OK:
            status = code
        h = pad_min_film(shape, rho_l, phi)
        if h < thinnest:
            thinnest = h
            which = k
        out[0] += cs * work[0] - sn * work[1]
        out[1] += sn * work[0] + cs * work[1]
    return status, thinnest, which
