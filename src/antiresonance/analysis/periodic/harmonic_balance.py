r"""Steady unbalance response of the system with time-periodic bearings, by harmonic balance (Hill's method).

At a constant speed Ω the unbalance force :math:`f = \mathrm{Re}[u\,\Omega^2 e^{i\Omega t}]` drives the
periodic system of :mod:`antiresonance.analysis.periodic.system`.  The family
:math:`e^{i(\Omega + k\Omega_{ex})t}` is closed under multiplication by the coefficients, so the steady
response is

.. math::

    q(t) = \mathrm{Re}\Bigl[e^{i\Omega t}\sum_{k=-H}^{H} q_k\,e^{ik\Omega_{ex}t}\Bigr],

with :math:`q_k` the solution of the Hill block system at :math:`s = i\Omega`, :math:`f_0 = u\Omega^2`
(one sparse LU per speed; a shaft line is re-assembled at every speed, its bearing coefficients following it).
At ε = 0 only :math:`q_0` is non-zero and it is the analytic response of
:func:`antiresonance.analysis.linear.response.unbalance_response`.  :math:`q_k` is the sideband at
:math:`\Omega + k\Omega_{ex}` (its amplitude is :math:`|q_k|`).

Time-domain maximum.  With :math:`Q(\theta) = \sum_k q_k e^{ik\theta}` the displacement is
:math:`\mathrm{Re}[Q(\Omega_{ex}t)\,e^{i\Omega t}]`.  When Ω/Ω_ex is irrational (what a run-up sweeps through)
the two phases fill the torus, so the largest |y| over time is :math:`\max_\theta|Q_y(\theta)|` and the largest
orbit radius is the largest major semi-axis of the ellipse :math:`(Q_y(\theta), Q_z(\theta))`; this is the
quantity a slow run-up envelope approaches (per revolution, per output station).  θ is sampled at
``OVERSAMPLING`` points per harmonic and the maximum refined by a parabola.

Harmonic count.  H rises from 1 until the maximum of every output over all speeds changes by less than
``tolerance`` (relative to that output's largest value) from H − 1 to H; the history is in ``convergence``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg.lapack import zgbsv as GBSV

from ...bearings.excitation import excitation_attrs
from ...errors import require
from ...models.shaft_line import ShaftLine
from ...solvers.waveform import fourier_coefficients
from ...units import to_rpm
from ..linear.peaks import peaks_near
from ..linear.transfer_matrix import Chain

OVERSAMPLING = 12  # θ samples per harmonic for the time-domain maximum (then refined by a parabola)


@dataclass(frozen=True)
class HarmonicControl:
    """``harmonics``: a fixed H, or None to choose it by the convergence check (``tolerance``, at most
    ``max_harmonics``)."""

    harmonics: int | None = None
    tolerance: float = 1e-3
    max_harmonics: int = 12

    def __post_init__(self) -> None:
        if self.harmonics is not None:
            require(isinstance(self.harmonics, int) and self.harmonics >= 0, "harmonics", self.harmonics,
                    "must be an integer ≥ 0")
        require(math.isfinite(self.tolerance) and self.tolerance > 0, "tolerance", self.tolerance, "must be > 0")
        require(isinstance(self.max_harmonics, int) and self.max_harmonics >= 1, "max_harmonics",
                self.max_harmonics, "must be an integer ≥ 1")


@dataclass(frozen=True, eq=False)
class HarmonicBalanceResult:
    """Harmonic-balance response: ``harmonics`` (speed, order, station, direction y|z) complex q_k (m) at the
    frequencies Ω + k Ω_ex of ``orders``; ``maximum`` (speed, station, component y|z|r) the time-domain
    maximum (m); ``peaks`` of the maximum near the critical speeds; ``convergence`` the harmonic-count check."""

    speeds: np.ndarray
    orders: np.ndarray
    harmonics: np.ndarray
    maximum: np.ndarray
    station_names: tuple[str, ...]
    omega_ex: float
    peaks: list[dict]
    convergence: dict
    excitation_attrs: dict
    status: str = "ok"
    message: str = ""

    def curves(self) -> dict[str, np.ndarray]:
        """dof name (``disc_y`` …) → time-domain maximum vs speed, m."""
        return {f"{name}_{c}": self.maximum[:, s, k] for s, name in enumerate(self.station_names)
                for k, c in enumerate("yzr")}

    def sidebands(self) -> np.ndarray:
        """(speed, order, station) amplitude of each harmonic's orbit (major semi-axis), m."""
        return major_axis(self.harmonics[..., 0], self.harmonics[..., 1])

    def operating_maximum(self, output: str, speed_max: float | None = None) -> tuple[float, float]:
        """(largest maximum of ``output`` over speeds ≤ ``speed_max``, its speed), m and rad/s."""
        curves = self.curves()
        require(output in curves, "output", output, f"must be one of {', '.join(curves)}")
        inside = self.speeds <= (self.speeds[-1] if speed_max is None else speed_max)
        values = np.where(inside, curves[output], -np.inf)
        k = int(np.argmax(values))
        return float(values[k]), float(self.speeds[k])

    def to_dict(self) -> dict:
        return {"peaks": self.peaks, "harmonics": self.convergence["harmonics"], "convergence": self.convergence,
                "status": self.status, "message": self.message, "omega_ex_rad_s": self.omega_ex,
                "excitation": self.excitation_attrs,
                "maximum_m": {name: float(np.max(curve)) for name, curve in self.curves().items()}}

    def to_xarray(self):
        import xarray as xr

        return xr.Dataset(
            {"maximum": (("speed", "station", "component"), self.maximum,
                         {"units": "m", "long_name": "time-domain maximum of |y|, |z| and orbit radius r"}),
             "harmonic_real": (("speed", "order", "station", "direction"), self.harmonics.real, {"units": "m"}),
             "harmonic_imag": (("speed", "order", "station", "direction"), self.harmonics.imag, {"units": "m"}),
             "sideband": (("speed", "order", "station"), self.sidebands(),
                          {"units": "m", "long_name": "orbit major semi-axis at omega + order * omega_ex"})},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "speed_rpm": ("speed", to_rpm(self.speeds), {"units": "rpm"}),
                    "order": ("order", self.orders, {"long_name": "k of the frequency omega + k omega_ex"}),
                    "station": list(self.station_names), "component": ["y", "z", "r"], "direction": ["y", "z"]},
            attrs={"analysis": "harmonic_balance", "harmonics": self.convergence["harmonics"],
                   "omega_ex_rad_s": self.omega_ex, "status": self.status, "message": self.message,
                   **{f"excitation_{k}": v for k, v in self.excitation_attrs.items()}})


def major_axis(y_hat: np.ndarray, z_hat: np.ndarray) -> np.ndarray:
    r"""Major semi-axis of the orbit :math:`\mathrm{Re}[(\hat y, \hat z)e^{i\phi}]`: the larger singular value
    of :math:`[[\mathrm{Re}\,\hat y, -\mathrm{Im}\,\hat y], [\mathrm{Re}\,\hat z, -\mathrm{Im}\,\hat z]]`,
    :math:`\sigma^2 = \tfrac12\bigl(F + \sqrt{F^2 - 4\det^2}\bigr)`, F the squared Frobenius norm (the closed
    form of :func:`antiresonance.analysis.linear.response.ellipse_axes`, for large batches)."""
    frobenius = np.abs(y_hat) ** 2 + np.abs(z_hat) ** 2
    det = (y_hat.conj() * z_hat).imag
    return np.sqrt(0.5 * (frobenius + np.sqrt(np.maximum(frobenius**2 - 4 * det**2, 0.0))))


def time_maximum(harmonics: np.ndarray) -> np.ndarray:
    """(…, station, component y|z|r) time-domain maximum (module docstring) of harmonics (…, order, station,
    direction) whose orders run −H..H."""
    size = harmonics.shape[-3]
    samples = OVERSAMPLING * size
    spectrum = np.zeros(harmonics.shape[:-3] + (samples,) + harmonics.shape[-2:], dtype=complex)
    half = size // 2
    spectrum[..., :half + 1, :, :] = harmonics[..., half:, :, :]  # k = 0..H
    if half:
        spectrum[..., -half:, :, :] = harmonics[..., :half, :, :]  # k = −H..−1
    path = np.fft.ifft(spectrum, axis=-3) * samples  # Q(θ_j), θ_j = 2πj/samples
    values = np.stack([np.abs(path[..., 0]), np.abs(path[..., 1]), major_axis(path[..., 0], path[..., 1])], -1)
    return periodic_maximum(values, axis=-3)


def periodic_maximum(values: np.ndarray, axis: int) -> np.ndarray:
    """Maximum of periodic samples along ``axis``, refined by the parabola through the largest sample and its
    two neighbours (error O(h⁴) for a smooth curve: below 1e-4 relative at 12 samples per harmonic)."""
    values = np.moveaxis(values, axis, -1)
    k = np.argmax(values, axis=-1)[..., None]
    count = values.shape[-1]
    left = np.take_along_axis(values, (k - 1) % count, -1)[..., 0]
    centre = np.take_along_axis(values, k, -1)[..., 0]
    right = np.take_along_axis(values, (k + 1) % count, -1)[..., 0]
    curvature = left - 2 * centre + right
    safe = np.where(curvature < 0, curvature, -1.0)
    vertex = centre - (right - left) ** 2 / (8 * safe)
    return np.where(curvature < 0, np.maximum(vertex, centre), centre)


class _Speeds:
    r"""The Hill systems of every speed, condensed on the modulated dofs S (module docstring of
    :mod:`antiresonance.analysis.periodic.system`; S the dofs any speed's modulated matrices touch), solved for
    all speeds at once.  The solves with the diagonal blocks :math:`D_k = s_k^2 M + s_k\hat C_0 + \hat K_0`,
    :math:`s_k = i(\Omega + k\Omega_{ex})`, are cached per order k: for a shaft line by the batched
    transfer-matrix sweep (:meth:`~antiresonance.analysis.linear.transfer_matrix.Chain.solve`, block-tridiagonal
    over its stations, every speed in one sweep), for any other model by one banded LU per speed; the condensed
    systems of all speeds are solved as one batch.  (One speed at a time, the solves and the condensed systems
    were 40 % of a turbine ``design``.)"""

    def __init__(self, model, systems, excitation, speeds: np.ndarray, wave_harmonics: int, outputs: np.ndarray):
        parts, forces, banded = [], [], []
        self.chain = Chain.of(model) if isinstance(model, ShaftLine) else None
        for system in systems:
            k_terms, wave_k, c_terms, wave_c = excitation.kernel_matrices(system)
            terms = np.concatenate([k_terms, c_terms])
            touched = np.flatnonzero(np.any(terms != 0, axis=(0, 1)) | np.any(terms != 0, axis=(0, 2)))
            sub = (slice(None),) + np.ix_(touched, touched)
            coefficients_k = np.array([fourier_coefficients(row, wave_harmonics) for row in wave_k])
            coefficients_c = np.array([fourier_coefficients(row, wave_harmonics) for row in wave_c])
            parts.append((touched, np.einsum("jh,jab->hab", coefficients_k, k_terms[sub]),
                          np.einsum("jh,jab->hab", coefficients_c, c_terms[sub])))
            forces.append(system.unbalance)
            if self.chain is None:
                banded.append(_banded_matrices(system))
        self.modulated = np.unique(np.concatenate([part[0] for part in parts])).astype(int)
        m = self.modulated.size
        self.stiffness_h = np.zeros((speeds.size, wave_harmonics, m, m), complex)
        self.damping_h = np.zeros((speeds.size, wave_harmonics, m, m), complex)
        for p, (touched, stiffness_h, damping_h) in enumerate(parts):
            at = np.searchsorted(self.modulated, touched)
            self.stiffness_h[p][:, at[:, None], at[None, :]] = stiffness_h
            self.damping_h[p][:, at[:, None], at[None, :]] = damping_h
        self.speeds, self.omega_ex, self.outputs = speeds, float(excitation.omega_ex), outputs
        self.force = np.array(forces) * speeds[:, None] ** 2
        self.banded = banded
        self.cache = {}

    def solves(self, k: int):
        """(G_k = D_k⁻¹ restricted to S×S (P, m, m), D_k⁻¹ from S to the outputs (P, o, m), D_k⁻¹ f at S (P, m),
        at the outputs (P, o)) at the P speeds."""
        if k not in self.cache:
            m, (points, n) = self.modulated.size, self.force.shape
            rhs = np.zeros((points, n, m + 1), dtype=complex)
            rhs[:, self.modulated, np.arange(m)] = 1.0
            if k == 0:
                rhs[:, :, m] = self.force
            s_k = 1j * (self.speeds + k * self.omega_ex)
            if self.chain is not None:
                stations = self.chain.mass.shape[0]
                solved = self.chain.solve(self.chain.point(s_k, self.speeds),
                                          rhs.reshape(points, stations, 4, m + 1)).reshape(points, n, m + 1)
            else:
                solved = np.array([_banded_solve(band, s, b, speed, k)
                                   for band, s, b, speed in zip(self.banded, s_k, rhs, self.speeds)])
            self.cache[k] = (solved[:, self.modulated, :m], solved[:, self.outputs, :m],
                             solved[:, self.modulated, m], solved[:, self.outputs, m])
        return self.cache[k]

    def coupling(self, harmonics: int) -> np.ndarray:
        """B_kl = K̂_{k−l} + s_l Ĉ_{k−l} on S×S for k, l = −H..H, (P, 2H+1, 2H+1, m, m); zero for k = l and
        beyond the kept waveform harmonics."""
        points, count, m = self.stiffness_h.shape[0], self.stiffness_h.shape[1], self.modulated.size
        zero = np.zeros((points, 1, m, m), complex)
        stiffness = np.concatenate([self.stiffness_h[:, ::-1].conj(), zero, self.stiffness_h], axis=1)  # −Hw..Hw
        damping = np.concatenate([self.damping_h[:, ::-1].conj(), zero, self.damping_h], axis=1)
        orders = np.arange(-harmonics, harmonics + 1)
        h = orders[:, None] - orders[None, :]
        inside = np.abs(h) <= count
        index = np.clip(h, -count, count) + count
        s_l = 1j * (self.speeds[:, None] + orders[None, :] * self.omega_ex)
        blocks = stiffness[:, index] + s_l[:, None, :, None, None] * damping[:, index]
        return np.where(inside[None, :, :, None, None], blocks, 0.0)

    def response(self, harmonics: int) -> np.ndarray:
        """q_k at the outputs, (speed, order, output dof) for k = −H..H."""
        orders = range(-harmonics, harmonics + 1)
        points, m, size = self.speeds.size, self.modulated.size, 2 * harmonics + 1
        solves = [self.solves(k) for k in orders]
        out = np.zeros((points, size, self.outputs.size), dtype=complex)
        out[:, harmonics] = solves[harmonics][3]
        if not m:
            return out
        coupling = self.coupling(harmonics)
        g = np.stack([row[0] for row in solves], axis=1)  # (P, size, m, m)
        small = np.eye(size * m, dtype=complex) + np.einsum("pkab,pklbc->pkalc", g, coupling).reshape(
            points, size * m, size * m)
        rhs = np.zeros((points, size * m, 1), dtype=complex)
        rhs[:, harmonics * m:(harmonics + 1) * m, 0] = solves[harmonics][2]
        y = np.linalg.solve(small, rhs)[:, :, 0].reshape(points, size, m)
        drive = np.einsum("pklab,plb->pka", coupling, y)
        out -= np.einsum("pkoa,pka->pko", np.stack([row[1] for row in solves], axis=1), drive)
        return out


def _banded_matrices(system) -> tuple[int, int, list[np.ndarray]]:
    """(l, u, [M, C, K] in LAPACK gbsv storage, l spare rows on top) of a system's mean matrices."""
    mass, damping, stiffness = system.matrices()
    rows, cols = np.nonzero((mass != 0) | (damping != 0) | (stiffness != 0))
    lower, upper = int(np.max(rows - cols, initial=0)), int(np.max(cols - rows, initial=0))
    return lower, upper, [np.concatenate([np.zeros((lower, matrix.shape[0])), _banded(matrix, lower, upper)])
                          for matrix in (mass, damping, stiffness)]


def _banded_solve(banded, s_k: complex, rhs: np.ndarray, speed: float, k: int) -> np.ndarray:
    """(s_k² M + s_k C + K)⁻¹ rhs by one banded LU (LAPACK gbsv)."""
    lower, upper, (mass, damping, stiffness) = banded
    *_, solved, info = GBSV(lower, upper, s_k**2 * mass + s_k * damping + stiffness, rhs, overwrite_ab=True,
                            overwrite_b=False)
    require(info == 0, "speed", speed, f"the dynamic stiffness of order {k} is singular there")
    return solved


def _banded(matrix: np.ndarray, lower: int, upper: int) -> np.ndarray:
    """``matrix`` in the (l + u + 1, n) diagonal-ordered form of LAPACK's band storage."""
    n = matrix.shape[0]
    out = np.zeros((lower + upper + 1, n), dtype=matrix.dtype)
    for offset in range(-lower, upper + 1):
        diagonal = np.diagonal(matrix, offset)
        if offset >= 0:
            out[upper - offset, offset:] = diagonal
        else:
            out[upper - offset, :n + offset] = diagonal
    return out


def _solve(points: _Speeds, harmonics: int, n_stations: int) -> np.ndarray:
    """q_k at the output stations, (speed, order, station, direction y|z), for H = ``harmonics``."""
    return points.response(harmonics).reshape(points.speeds.size, 2 * harmonics + 1, n_stations, 2)


def harmonic_balance(model, excitation, speeds, control: HarmonicControl = HarmonicControl(),
                     criticals=None) -> HarmonicBalanceResult:
    """Harmonic-balance steady response of ``model`` (a :class:`RotorSystem`, or a model with ``system()`` or
    ``system(speed)``) under ``excitation`` at each of ``speeds`` (rad/s); see the module docstring.

    ``criticals``: (label, rad/s) pairs to report peaks near (default: the speeds of the largest maxima, one
    per output direction, found as local maxima of the response)."""
    speeds = np.asarray(speeds, dtype=float)
    require(speeds.ndim == 1 and speeds.size >= 1 and np.all(np.isfinite(speeds)) and np.all(speeds >= 0),
            "speeds", speeds.tolist()[:4], "must be finite speeds ≥ 0 rad/s")
    shared = None if model.speed_dependent else model.system()
    systems = (model.system(float(w)) if shared is None else shared for w in speeds)  # one at a time
    stations = (shared or model.system(float(speeds[0]))).stations
    outputs = np.array([[st.iy, st.iz] for st in stations]).ravel()
    wave_harmonics = 2 * (control.harmonics if control.harmonics is not None else control.max_harmonics)
    points = _Speeds(model, systems, excitation, speeds, wave_harmonics, outputs)
    active = excitation.active
    if not active or control.harmonics is not None:
        h = 0 if not active else control.harmonics
        harmonics = _solve(points, h, len(stations))
        history = [{"harmonics": h, "max_relative_change": None}]
        converged = True
    else:
        h, previous, history, converged = 0, None, [], False
        while h < control.max_harmonics:
            h += 1
            harmonics = _solve(points, h, len(stations))
            maximum = time_maximum(harmonics)
            change = None
            if previous is not None:
                scale = np.maximum(maximum.max(axis=0), 1e-300)
                change = float(np.max(np.abs(maximum - previous) / scale))
            history.append({"harmonics": h, "max_relative_change": change})
            if change is not None and change < control.tolerance:
                converged = True
                break
            previous = maximum
    maximum = time_maximum(harmonics)
    convergence = {"harmonics": h, "tolerance": control.tolerance, "converged": converged, "history": history,
                   "chosen": "fixed" if control.harmonics is not None or not active else "convergence check"}

    names = tuple(s.name for s in stations)
    curves = {f"{name}_{c}": maximum[:, s, k] for s, name in enumerate(names) for k, c in enumerate("yzr")}
    labelled = local_peaks(speeds, maximum) if criticals is None else list(criticals)
    return HarmonicBalanceResult(speeds, np.arange(-h, h + 1), harmonics, maximum, names,
                                 float(excitation.omega_ex), peaks_near(speeds, curves, labelled, refine=True),
                                 convergence, excitation_attrs(excitation), "ok" if converged else "not converged",
                                 "" if converged else f"the maximum still changed by "
                                 f"{history[-1]['max_relative_change']:.3g} at H = {h}")


def local_peaks(speeds: np.ndarray, maximum: np.ndarray) -> list[tuple[str, float]]:
    """(label, speed) of the local maxima of the largest orbit-radius maximum over the stations, above 5 % of
    its top."""
    top = maximum[:, :, 2].max(axis=1)
    inner = np.flatnonzero((top[1:-1] > top[:-2]) & (top[1:-1] >= top[2:]) & (top[1:-1] > 0.05 * top.max())) + 1
    return [(f"peak {j + 1}", float(speeds[k])) for j, k in enumerate(inner)]
