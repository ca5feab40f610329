r"""Frequency-domain transfer matrices of a :class:`~antiresonance.models.shaft_line.ShaftLine`.

The station chain is swept from the free left end to the free right end in the Riccati form of the transfer
matrix method (Horner & Pilkey 1978), which carries the relation :math:`P_k = S_k u_k + e_k` between the
force a station's left neighbour takes and the station's displacement :math:`u_k = [y, z, \theta_y,
\theta_z]_k` instead of the 8-entry state vector, so it does not lose accuracy over many stations.  With
:math:`Z_k(\lambda) = \lambda^2 M_k + \lambda(C_k + \Omega G_k) + K_{b,k}` the point (station) dynamic stiffness
and :math:`K^{(k)}_{aa}, K^{(k)}_{ab}, K^{(k)}_{ba}, K^{(k)}_{bb}` the field (massless beam segment) blocks:

.. math::

    W_k = S_k + Z_k + K^{(k)}_{aa}, \qquad S_{k+1} = K^{(k)}_{bb} - K^{(k)}_{ba} W_k^{-1} K^{(k)}_{ab}, \qquad
    e_{k+1} = -K^{(k)}_{ba} W_k^{-1}(e_k - f_k),

:math:`S_0 = 0`, :math:`e_0 = 0`; the free right end requires :math:`(S_{N-1} + Z_{N-1}) u_{N-1} = f_{N-1} -
e_{N-1}` and the displacements follow backwards, :math:`u_k = -W_k^{-1}(K^{(k)}_{ab} u_{k+1} + e_k - f_k)`.
The boundary determinant times the pivots,

.. math::  D(\lambda) = \det(S_{N-1} + Z_{N-1}) \prod_k \det W_k = \det\bigl(\lambda^2 M + \lambda C + K\bigr),

is an entire function (a polynomial) of λ whose roots are the damped eigenvalues, so they are counted by the
argument principle, :math:`n = \frac{1}{2\pi}\Delta_{\partial R}\arg D`, on a rectangle R of the upper
half-plane, and located by bisecting R until each piece holds one root, which Newton's method on
:math:`\log D` then converges to (no root is missed or found twice: the counts must add up).  D is kept as
:math:`\log|D|` and :math:`\arg D`, so it neither overflows nor underflows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...models.shaft_line import ShaftLine
from .eigen import DENSE_MAX_STATES
from .peaks import refined_peaks
from .response import ResponseResult, dof_curves, station_amplitudes
from .speed_states import modes_at

BATCH = 256  # λ values per vectorised sweep
STABILITY_MODES = 12  # oscillatory modes the stability flag checks on a large system (ROSS's run_modal lists 12)


def _scaling(line: ShaftLine) -> np.ndarray:
    """Diagonal scaling of [y, z, θy, θz] (slopes times a mean segment length) to balance the 4×4 blocks."""
    length = float(np.mean([s.length for s in line.segments]))
    return np.array([1.0, 1.0, length, length])


@dataclass(frozen=True, eq=False)
class Chain:
    """The λ-independent parts of the sweep: scaled per-station M, G, bearing tables and segment blocks."""

    line: ShaftLine
    mass: np.ndarray  # (N, 4, 4)
    gyro: np.ndarray  # (N, 4, 4)
    blocks: np.ndarray  # (N-1, 8, 8)
    scale: np.ndarray  # (4,)

    @classmethod
    def of(cls, line: ShaftLine) -> "Chain":
        scale = _scaling(line)
        inv = 1.0 / scale
        m, g = line.station_inertia()
        s8 = np.concatenate([inv, inv])
        blocks = line.segment_stiffness() * s8[None, :, None] * s8[None, None, :]
        return cls(line, m * inv[:, None] * inv[None, :], g * inv[:, None] * inv[None, :], blocks, scale)

    def point(self, lam: np.ndarray, speeds: np.ndarray) -> np.ndarray:
        """Z_k(λ) for each (λ, Ω) pair, (P, N, 4, 4), scaled."""
        lam = np.asarray(lam, dtype=complex)
        speeds = np.broadcast_to(np.asarray(speeds, dtype=float), lam.shape)
        inv = 1.0 / self.scale
        z = (lam[:, None, None, None] ** 2 * self.mass[None]
             + (lam * speeds)[:, None, None, None] * self.gyro[None]).astype(complex)
        unique, which = np.unique(speeds, return_inverse=True)
        k_b, c_b = self.line.bearing_blocks_over(unique)
        scaling = inv[:, None] * inv[None, :]
        z += (k_b * scaling)[which] + lam[:, None, None, None] * (c_b * scaling)[which]
        return z

    def sweep(self, z: np.ndarray, force: np.ndarray | None = None):
        """Riccati sweep over stations for a batch of point matrices ``z`` (P, N, 4, 4).

        Returns ``(phase, log_abs)`` of D (module docstring) and, when ``force`` (P, N, 4) is given, the
        displacements (P, N, 4) solving Λ(λ) u = f (unscaled, SI)."""
        if force is None:
            return self._sweep(z, None)
        phase, log_abs, u = self._sweep(z, force[..., None])
        return phase, log_abs, u[..., 0]

    def solve(self, z: np.ndarray, force: np.ndarray) -> np.ndarray:
        """The displacements (P, N, 4, r) solving Λ(λ) u = f for r right-hand sides ``force`` (P, N, 4, r) at
        once (the harmonic balance's unit forces), m."""
        return self._sweep(z, force, determinant=False)[2]

    def _sweep(self, z: np.ndarray, force: np.ndarray | None, determinant: bool = True):
        """:meth:`sweep` with ``force`` (P, N, 4, r); D left at 1 without ``determinant``."""
        p, n = z.shape[0], z.shape[1]
        s = np.zeros((p, 4, 4), dtype=complex)
        phase = np.ones(p, dtype=complex)
        log_abs = np.zeros(p)
        keep = []
        f = None if force is None else force / self.scale[None, None, :, None]
        e = None if f is None else np.zeros((p, 4, f.shape[3]), dtype=complex)
        for k in range(n - 1):
            block = self.blocks[k]
            w = s + z[:, k] + block[None, :4, :4]
            if determinant:
                sign, logdet = np.linalg.slogdet(w)
                phase, log_abs = phase * sign, log_abs + logdet
            rhs = np.broadcast_to(block[:4, 4:], (p, 4, 4))
            if f is not None:
                solved = np.linalg.solve(w, np.concatenate([rhs, e - f[:, k]], axis=2))
                x, y = solved[:, :, :4], solved[:, :, 4:]
                keep.append((x, y))
                e = -(block[4:, :4] @ y)
            else:
                x = np.linalg.solve(w, rhs)
            s = block[None, 4:, 4:] - block[4:, :4] @ x  # matmul: einsum's C loop was 3× slower here
        t = s + z[:, n - 1]
        if determinant:
            sign, logdet = np.linalg.slogdet(t)
            phase, log_abs = phase * sign, log_abs + logdet
        if f is None:
            return phase, log_abs
        u = np.empty((p, n, 4, f.shape[3]), dtype=complex)
        u[:, n - 1] = np.linalg.solve(t, f[:, n - 1] - e)
        for k in range(n - 2, -1, -1):
            x, y = keep[k]
            u[:, k] = -(x @ u[:, k + 1] + y)
        return phase, log_abs, u * self.scale[None, None, :, None]

    def determinant(self, lam, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(phase, log|D|) of D(λ) at one speed, for an array of λ."""
        lam = np.atleast_1d(np.asarray(lam, dtype=complex))
        phase, log_abs = np.empty(lam.size, dtype=complex), np.empty(lam.size)
        for start in range(0, lam.size, BATCH):
            part = lam[start:start + BATCH]
            phase[start:start + BATCH], log_abs[start:start + BATCH] = self.sweep(self.point(part, speed))
        return phase, log_abs

    def mode_shape(self, lam: complex, speed: float) -> np.ndarray:
        """(N, 4) displacement shape at a root λ: the null vector of the end matrix, swept back."""
        z = self.point(np.array([lam]), speed)
        n = z.shape[1]
        s = np.zeros((4, 4), dtype=complex)
        xs = []
        for k in range(n - 1):
            block = self.blocks[k]
            x = np.linalg.solve(s + z[0, k] + block[:4, :4], block[:4, 4:])
            xs.append(x)
            s = block[4:, 4:] - block[4:, :4] @ x
        _, _, vh = np.linalg.svd(s + z[0, n - 1])
        u = np.empty((n, 4), dtype=complex)
        u[n - 1] = vh[-1].conj()
        for k in range(n - 2, -1, -1):
            u[k] = -xs[k] @ u[k + 1]
        u = u * self.scale[None, :]
        return u / u.ravel()[np.argmax(np.abs(u.ravel()))]


# --- counting and locating roots ------------------------------------------------------------------------

def _winding(chain: Chain, speed: float, a: complex, b: complex, passes: int = 40) -> float:
    r"""Change of arg D along the segment a → b (rad).

    The first samples are spaced so that the far-field part of D, :math:`\lambda^{2n}`, turns by less than
    π/8 between neighbours; then any step that turns by more than π/4 is halved until none does (a step
    whose turn is hidden by a multiple of 2π would need a root both within one spacing of the edge and
    aligned with the far field: the counts are checked against the degree 2n for that reason)."""
    degree = 2 * chain.mass.shape[0] * 4
    swing = abs(np.angle(b / a)) if a != 0 and b != 0 else math.pi
    points = int(min(20000, max(33, math.ceil(degree * swing / (math.pi / 8)) + 1)))
    t = np.linspace(0.0, 1.0, points)
    # real (overdamped) roots lie on the real axis: keep the spacing below half the distance to it
    low = min(a.imag, b.imag)
    if low > 0 and a.imag == b.imag:
        t = np.linspace(0.0, 1.0, int(min(20000, max(points, math.ceil(2 * abs(b - a) / low) + 1))))
    elif low > 0:
        graded = low * 1.25 ** np.arange(int(math.log(max(a.imag, b.imag) / low) / math.log(1.25)) + 1)
        t = np.union1d(t, (graded - a.imag) / (b.imag - a.imag))
        t = t[(t >= 0) & (t <= 1)]
    phase = chain.determinant(a + (b - a) * t, speed)[0]
    for _ in range(passes):
        turn = np.angle(phase[1:] / phase[:-1])
        bad = np.flatnonzero(np.abs(turn) > math.pi / 4)
        if bad.size == 0:
            return float(np.sum(turn))
        mid = 0.5 * (t[bad] + t[bad + 1])
        mid_phase = chain.determinant(a + (b - a) * mid, speed)[0]
        t = np.insert(t, bad + 1, mid)
        phase = np.insert(phase, bad + 1, mid_phase)
    raise ArithmeticError("arg D does not settle on the contour (a root lies on it)")


def _count(chain: Chain, speed: float, lo: complex, hi: complex, edges: dict) -> int:
    """Roots of D inside the rectangle with corners lo (lower left) and hi (upper right)."""
    corners = [lo, complex(hi.real, lo.imag), hi, complex(lo.real, hi.imag)]
    total = 0.0
    for a, b in zip(corners, corners[1:] + corners[:1]):
        key = (a, b)
        if key not in edges:
            if (b, a) in edges:
                edges[key] = -edges[(b, a)]
            else:
                edges[key] = _winding(chain, speed, a, b)
        total += edges[key]
    return int(round(total / (2 * math.pi)))


def _log_d(chain: Chain, speed: float, lam: np.ndarray) -> np.ndarray:
    phase, log_abs = chain.determinant(lam, speed)
    return log_abs + 1j * np.angle(phase)


def _newton(chain: Chain, speed: float, lam: complex, multiplicity: int = 1, iterations: int = 60) -> complex | None:
    r"""Newton's method on D for a root of multiplicity m, step
    :math:`\delta = -2mh/(D(\lambda+h)/D(\lambda) - D(\lambda-h)/D(\lambda))`: a central difference taken from
    ratios, exact for a locally linear D even when the step is far below h."""
    tolerance = 1e-12 if multiplicity == 1 else 1e-8
    for _ in range(iterations):
        h = 1e-6 * max(abs(lam), 1.0)
        values = _log_d(chain, speed, np.array([lam, lam + h, lam - h]))
        ratio = np.exp(values[1:] - values[0])
        if not np.all(np.isfinite(ratio)) or ratio[0] == ratio[1]:
            return lam if multiplicity > 1 and np.all(np.isinf(ratio)) else None
        step = -2 * h * multiplicity / (ratio[0] - ratio[1])
        lam = lam + step
        if abs(step) < tolerance * max(abs(lam), 1.0):
            return lam
    # rounding in D limits how closely a root of a long chain can be resolved: accept a stalled 1e-8
    return lam if abs(step) < 1e-8 * max(abs(lam), 1.0) else None


def _inside(root, lo, hi, slack=1e-9) -> bool:
    pad = slack * max(abs(lo), abs(hi))
    return lo.real - pad <= root.real <= hi.real + pad and lo.imag - pad <= root.imag <= hi.imag + pad


def _roots_in(chain, speed, lo, hi, count, edges, depth=0) -> list[complex]:
    """Roots in the rectangle (lo, hi) holding ``count`` of them: Newton once the rectangle is isolated
    (a multiple root is accepted when a small box around it holds all ``count``), bisection otherwise."""
    if count <= 0:
        return []
    width, height = hi.real - lo.real, hi.imag - lo.imag
    if depth >= 2:
        root = _newton(chain, speed, 0.5 * (lo + hi), count)
        if root is not None and _inside(root, lo, hi):
            if count == 1:
                return [root]
            box = 1e-6 * abs(root)
            if _count(chain, speed, root - box * (1 + 1j), root + box * (1 + 1j), {}) == count:
                return [root] * count
    centre = 0.5 * (lo + hi)
    if max(width, height) < 1e-8 * abs(centre):  # the count roots coincide to 1e-8 relative
        return [centre] * count
    if depth > 120:
        raise ArithmeticError(f"could not isolate {count} root(s) near {0.5 * (lo + hi)}")
    for fraction in (0.5 * (1 + 1e-3 * (depth % 3 - 1)), 0.4713, 0.5619):  # another cut if a root lies on it
        if width >= height:
            mid = lo.real + fraction * width
            parts = [(lo, complex(mid, hi.imag)), (complex(mid, lo.imag), hi)]
        else:
            mid = lo.imag + fraction * height
            parts = [(lo, complex(hi.real, mid)), (complex(lo.real, mid), hi)]
        try:
            first = _count(chain, speed, *parts[0], edges)
            break
        except ArithmeticError:
            continue
    else:
        raise ArithmeticError(f"no cut of the rectangle {lo}, {hi} avoids the roots")
    return (_roots_in(chain, speed, *parts[0], first, edges, depth + 1)
            + _roots_in(chain, speed, *parts[1], count - first, edges, depth + 1))


def region(omega_max: float, decay_max: float | None = None) -> tuple[complex, complex]:
    """The default search rectangle: 1e-2 ω_max < Im λ < ω_max, −decay_max < Re λ < 0.2 ω_max (default
    decay_max = 2 ω_max).  Roots with Im λ below 1e-2 ω_max (overdamped or rigid-body) are left out."""
    decay = 2.0 * omega_max if decay_max is None else decay_max
    return complex(-decay, 1e-2 * omega_max), complex(0.2 * omega_max, omega_max)


def roots(line: ShaftLine, speed: float, omega_max: float, decay_max: float | None = None,
          chain: Chain | None = None, seeds=None) -> tuple[np.ndarray, int]:
    """Eigenvalues λ of the shaft line at ``speed`` in :func:`region` (upper half-plane), sorted by Im λ.

    Returns the roots and the argument-principle count of the region, which they match by construction.
    ``seeds`` (e.g. the roots at a neighbouring speed) are tried first with Newton's method; they are kept
    only when they give as many distinct roots as the count, otherwise the region is bisected."""
    chain = Chain.of(line) if chain is None else chain
    lo, hi = region(omega_max, decay_max)
    edges: dict = {}
    count = _count(chain, speed, lo, hi, edges)
    found = None
    if seeds is not None and len(seeds) == count:
        tried = [_newton(chain, speed, complex(seed)) for seed in seeds]
        tried = [r for r in tried if r is not None and _inside(r, lo, hi, 0.0)]
        distinct = [r for k, r in enumerate(tried)
                    if all(abs(r - other) > 1e-7 * abs(r) for other in tried[:k])]
        if len(distinct) == count == len(tried):
            found = distinct
    if found is None:
        found = _roots_in(chain, speed, lo, hi, count, edges)
    found = np.array(sorted(found, key=lambda r: (r.imag, r.real)), dtype=complex)
    return found, count


# --- results --------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class TransferModes:
    """Damped modes from the transfer matrices: ``eigenvalues`` (m,) 1/s (upper half-plane), ``shapes``
    (m, N, 4) complex [y, z, θy, θz] per station, normalised to a largest entry of 1."""

    speed: float
    eigenvalues: np.ndarray
    shapes: np.ndarray
    count: int
    omega_max: float
    station_names: tuple[str, ...]
    positions: np.ndarray

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies Im λ, rad/s."""
        return self.eigenvalues.imag

    @property
    def damping_ratios(self) -> np.ndarray:
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    def directions(self) -> list[str]:
        """'y' (vertical) or 'z' (horizontal): the direction holding most of each mode's displacement."""
        return ["y" if np.sum(np.abs(s[:, 0]) ** 2) >= np.sum(np.abs(s[:, 1]) ** 2) else "z" for s in self.shapes]

    def to_dict(self) -> dict:
        return {"speed_rad_s": self.speed, "omega_max_rad_s": self.omega_max, "argument_principle_count": self.count,
                "modes": [{"real": float(l.real), "imag": float(l.imag), "frequency_rad_s": float(l.imag),
                           "damping_ratio": float(-l.real / abs(l)), "direction": d}
                          for l, d in zip(self.eigenvalues, self.directions())]}

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {"eigenvalue_real": ("mode", self.eigenvalues.real, {"units": "1/s"}),
             "eigenvalue_imag": ("mode", self.eigenvalues.imag, {"units": "rad/s"}),
             "damping_ratio": ("mode", self.damping_ratios, {"units": "1"}),
             "shape_real": (("mode", "station_index", "dof"), self.shapes.real, {"units": "1"}),
             "shape_imag": (("mode", "station_index", "dof"), self.shapes.imag, {"units": "1"})},
            coords={"mode": np.arange(self.eigenvalues.size), "dof": ["y", "z", "theta_y", "theta_z"],
                    "x": ("station_index", self.positions, {"units": "m"}),
                    "station_name": ("station_index", list(self.station_names))},
            attrs={"analysis": "transfer_matrix_modes", "speed_rad_s": self.speed, "count": self.count})


def transfer_modes(line: ShaftLine, speed: float, omega_max: float, decay_max: float | None = None,
                   seeds=None) -> TransferModes:
    """Damped natural frequencies, damping ratios and mode shapes at ``speed`` (rad/s) with Im λ < ω_max."""
    chain = Chain.of(line)
    found, count = roots(line, speed, omega_max, decay_max, chain, seeds)
    shapes = np.array([chain.mode_shape(r, speed) for r in found]).reshape(-1, line.n_stations, 4)
    return TransferModes(speed, found, shapes, count, omega_max, line.station_names, line.positions)


@dataclass(frozen=True, eq=False)
class CampbellResult:
    """Damped frequencies (speed, mode) rad/s and damping ratios, NaN-padded; mode directions y|z."""

    speeds: np.ndarray
    frequencies: np.ndarray
    damping_ratios: np.ndarray
    directions: np.ndarray

    def critical_speeds(self) -> list[dict]:
        """Speeds where a mode's damped frequency crosses the synchronous line Im λ(Ω) = Ω."""
        rows = []
        for mode in range(self.frequencies.shape[1]):
            gap = self.frequencies[:, mode] - self.speeds
            for k in np.flatnonzero((gap[:-1] > 0) & (gap[1:] <= 0)):
                fraction = gap[k] / (gap[k] - gap[k + 1])
                speed = self.speeds[k] + fraction * (self.speeds[k + 1] - self.speeds[k])
                zeta = self.damping_ratios[k, mode] + fraction * (self.damping_ratios[k + 1, mode]
                                                                 - self.damping_ratios[k, mode])
                rows.append({"mode": mode + 1, "speed_rad_s": float(speed), "damping_ratio": float(zeta),
                             "direction": str(self.directions[k, mode])})
        return sorted(rows, key=lambda r: r["speed_rad_s"])

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {"frequency": (("speed", "mode"), self.frequencies, {"units": "rad/s"}),
             "damping_ratio": (("speed", "mode"), self.damping_ratios, {"units": "1"}),
             "direction": (("speed", "mode"), self.directions.astype(str))},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "mode": np.arange(self.frequencies.shape[1])},
            attrs={"analysis": "campbell"})


def campbell(line: ShaftLine, speeds: np.ndarray, omega_max: float, decay_max: float | None = None) -> CampbellResult:
    """Campbell diagram with speed-dependent bearings and gyroscopic moments (transfer-matrix roots, each
    speed seeded with the previous speed's roots and checked against its argument-principle count)."""
    speeds = np.asarray(speeds, dtype=float)
    found = []
    for speed in speeds:
        seeds = found[-1].eigenvalues if found else None
        found.append(transfer_modes(line, float(speed), omega_max, decay_max, seeds))
    width = max((f.eigenvalues.size for f in found), default=0)
    freq = np.full((speeds.size, width), np.nan)
    zeta = np.full((speeds.size, width), np.nan)
    direction = np.full((speeds.size, width), "", dtype=object)
    for k, f in enumerate(found):
        m = f.eigenvalues.size
        freq[k, :m], zeta[k, :m] = f.frequencies, f.damping_ratios
        direction[k, :m] = f.directions()
    return CampbellResult(speeds, freq, zeta, direction)


def _eigenvalues(line: ShaftLine, speed: float) -> np.ndarray:
    """Every eigenvalue of the system at ``speed`` up to :data:`~.eigen.DENSE_MAX_STATES` states, else those of the
    lowest :data:`STABILITY_MODES` oscillatory modes (shift-invert, shared with the command's other analyses: a
    dense solve of ROSS's 1768-state compressor is 4.8 s, and its stability flag took nine)."""
    system = line.system(speed)
    if 2 * system.n_dof <= DENSE_MAX_STATES:
        return np.linalg.eigvals(system.state_matrix())
    return modes_at(line, speed, STABILITY_MODES).eigenvalues


def _decaying(eigenvalues: np.ndarray) -> bool:
    """Re λ < 1e-9 |λ| for every eigenvalue: the stiff local modes far from the bearings are undamped to
    rounding (|Re λ| ~ 1e-10 |λ| either sign), which is not an instability."""
    return bool(np.all(eigenvalues.real < 1e-9 * np.abs(eigenvalues)))


def steady_criticals(speeds: np.ndarray, amplitude: np.ndarray) -> list[tuple[str, float]]:
    """Labelled critical speeds ('y critical 1', 'z critical 2', …) of a steady response (``amplitude``
    (speed, station, y|z|…) m over ``speeds`` rad/s): the local maxima of the largest amplitude over the output
    stations, per direction, above 5% of that direction's highest."""
    labelled = []
    for c, direction in ((0, "y"), (1, "z")):
        top = np.max(amplitude[:, :, c], axis=1)
        inner = np.flatnonzero((top[1:-1] > top[:-2]) & (top[1:-1] >= top[2:]) & (top[1:-1] > 0.05 * top.max())) + 1
        labelled += [(f"{direction} critical {j + 1}", float(speeds[k])) for j, k in enumerate(inner)]
    return labelled


def steady_amplitudes(line: ShaftLine, speeds: np.ndarray, chain: Chain | None = None) -> np.ndarray:
    """(len(speeds), output station, y|z|r) 0-pk amplitudes of the steady unbalance response, m (no stability
    check, no peaks: what a run-up needs for its scale and its critical speeds)."""
    return station_amplitudes(station_response(line, speeds, chain))[0]


def line_critical_speeds(line: ShaftLine, top: float, points: int = 801) -> list[tuple[str, float]]:
    """:func:`steady_criticals` of the steady unbalance response on ``points`` speeds from rest to ``top``
    rad/s, ordered by speed: the critical speeds an engineer reads off the response, the bearings taken at each
    speed."""
    speeds = np.linspace(0.0, top, points)
    return sorted(steady_criticals(speeds, steady_amplitudes(line, speeds)), key=lambda row: row[1])


def unbalance_response(line: ShaftLine, speeds: np.ndarray, criticals=None) -> ResponseResult:
    r"""Steady unbalance response vs speed by the transfer-matrix sweep at :math:`\lambda = i\Omega`.

    :math:`\Lambda(i\Omega)\hat q = u\,\Omega^2` with the bearings and gyroscopic moments at each Ω; the result
    is the analytic response's :class:`ResponseResult` (0-pk amplitudes, orbit semi-axes, peaks near ``criticals``:
    a list of (label, rad/s), by default the response's own :func:`steady_criticals`; ``[]``: no peaks).  ``stable`` says
    whether the assembled system has no growing eigenvalue (:func:`_decaying`, :func:`_eigenvalues`) at 9 speeds over the range."""
    speeds = np.asarray(speeds, dtype=float)
    chain = Chain.of(line)
    station = station_response(line, speeds, chain)
    amplitude, minor = station_amplitudes(station)
    stable = bool(all(_decaying(_eigenvalues(line, float(s))) for s in np.linspace(speeds[0], speeds[-1], 9)))
    names = tuple(s.name for s in line.outputs())
    criticals = steady_criticals(speeds, amplitude) if criticals is None else criticals

    def evaluate(at):
        return dof_curves(names, steady_amplitudes(line, at, chain))

    # an explicitly empty list of criticals asks for no peaks
    peaks = refined_peaks(speeds, dof_curves(names, amplitude), evaluate, criticals) if criticals else []
    return ResponseResult(speeds, station, amplitude, minor, names, peaks, stable, line.parameters())


def station_response(line: ShaftLine, speeds: np.ndarray, chain: Chain | None = None) -> np.ndarray:
    """Phasors (len(speeds), output station, y|z) of the unbalance response by the sweep at λ = iΩ, m."""
    chain = Chain.of(line) if chain is None else chain
    speeds = np.asarray(speeds, dtype=float)
    u = line.unbalance_vector()
    index = [s.iy // 4 for s in line.outputs()]
    station = np.empty((speeds.size, len(index), 2), dtype=complex)
    for start in range(0, speeds.size, BATCH):
        part = speeds[start:start + BATCH]
        z = chain.point(1j * part, part)
        _, _, q = chain.sweep(z, u[None] * (part**2)[:, None, None])
        station[start:start + BATCH] = q[:, index, :2]
    return station
