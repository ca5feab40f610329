r"""The one run-up driver: :func:`integrate` runs any :class:`~antiresonance.analysis.transient.stepper.Stepper`.

It owns what every run-up shares: the step count (the stepper's step rounded to whole steps over the
run-up), the amplitude guard, the envelope, history and ring of recent samples
(:mod:`antiresonance.solvers.envelope`), chunks and progress, the final flush, the verdict and its words, and
the :class:`RunUpResult`, built complete.

The verdict.  A run stops and is reported as not stable

* when an orbit radius passes ``GROWTH_LIMIT`` (1000) times the largest steady amplitude over the run's speed
  range, the run-up's ``amplitude_limit``, or, at a bearing station, the bearing's radial clearance
  (the stepper's ``clearances``), whichever is smallest (checked every step; the words name the station and
  the clearance);
* when the motion grows without a steady cause: the envelope (its maximum per ``BLOCK`` = 4 revolutions) rises
  over ``WHIRL_BLOCKS`` (6) blocks in a row and ends above ``WHIRL_RATIO`` (10) times the steady (unmodulated)
  response at that speed, floored at 5% of its largest (checked
  between chunks of at most ``CHECK_REVOLUTIONS`` revolutions), e.g. an oil whip growing at a subsynchronous
  frequency long before it reaches the 1000× guard.  With modulated bearings the unmodulated steady response
  is no reference (a run-up through the combination resonances Ω ± Ω_ex = ω_k grows well above it and is
  stable), so such a growth is only a suspicion: the largest Floquet exponent at that speed
  (:func:`~antiresonance.analysis.periodic.floquet.growth_rate`, the stability analysis's own check) decides.  A
  positive one stops the run as a parametric instability; a negative one lets it go on, and a suspicion
  within ``CONFIRM_SPACING`` (2 %) of a speed already checked takes that check's answer.  On a model whose
  matrices do not depend on speed one check, made before the run, holds for the whole run: when it is stable
  no growth is looked for (it can only be forced).

Its words give the speeds over which the amplitude grew, and the growth rate, frequency and direction of the
growing motion measured from the motion itself (:func:`measured_whirl`: the spectral peak of :math:`w = y + iz`
of the growing station over the growth, positive for a forward whirl, and the growth of that component's
amplitude).  When the step used exceeds the stepper's stable step the
growth is the integrator's (``verdict = "numerical"``), and the words say so, with the step and the stable
step, instead of blaming the system.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...bearings.excitation import excitation_attrs
from ...solvers.envelope import (
    REVOLUTIONS,
    STATUS,
    STATUS_NOT_FINITE,
    STATUS_OK,
    STOP_STATION,
    flush,
    new_recorder,
    ring_samples,
)
from ...solvers.step_rule import StepControl
from ...units import to_rpm
from ..linear.peaks import peaks_near
from .stepper import RunUp, Steady, Stepper, forcing_frequencies

GROWTH_LIMIT = 1e3  # amplitude / largest steady amplitude at which a run is stopped
WHIRL_RATIO = 10.0  # envelope / steady amplitude at that speed above which a growing motion is unstable
BLOCK = 4  # revolutions per block of the envelope when looking for a growing motion
WHIRL_BLOCKS = 6  # blocks of uninterrupted growth that make a growing motion
STEADY_FLOOR = 0.05  # fraction of a station's largest steady amplitude below which its steady response is floored
CHECK_REVOLUTIONS = 200  # at most this many revolutions between two checks for a growing motion
RING_SAMPLES_PER_PERIOD = 8  # samples of the ring per period of the fastest forcing
FREE_FLOOR = 0.01  # a spectral peak outside the forced bands below this fraction of the largest is no free motion
GROWTH_BLOCKS = 8  # most blocks of the samples whose amplitudes at the whirl frequency give its growth rate
CONFIRM_SPACING = 0.02  # a suspicion within this fraction of a checked speed takes that Floquet check's answer
VERDICTS = ("stable", "unstable", "amplitude limit", "numerical", "film contact")


def envelope_curves(station_names, envelope: np.ndarray) -> dict[str, np.ndarray]:
    """dof name (``disc_y`` …) → envelope (revolution,) of ``envelope`` (revolution, station, y|z|r)."""
    return {f"{name}_{c}": envelope[:, s, k] for s, name in enumerate(station_names) for k, c in enumerate("yzr")}


@dataclass(frozen=True, eq=False)
class RunUpResult:
    """Envelope of a run-up: ``envelope`` (revolution, station, component y|z|r), m, at ``speeds`` (rad/s).

    ``verdict`` is one of ``VERDICTS``; ``growth`` describes the growing motion of a run that was stopped
    (speeds, growth rate, frequency, station), else None; ``floquet_checks`` the Floquet checks of a modulated
    run ``{"speed_rad_s", "max_real_per_s"}``: the one before the run, or those of its growing motions
    (module docstring)."""

    speeds: np.ndarray
    times: np.ndarray
    envelope: np.ndarray
    station_names: tuple[str, ...]
    peaks: list[dict]
    stable: bool
    message: str
    step: float
    n_steps: int
    runup: RunUp
    excitation: object
    parameters: dict
    history_time: np.ndarray | None = None
    history: np.ndarray | None = None
    history_dofs: tuple[str, ...] = ()
    step_rule: dict = field(default_factory=dict)
    verdict: str = "stable"
    growth: dict | None = None
    floquet_checks: tuple = ()
    film: dict | None = None

    def curves(self) -> dict[str, np.ndarray]:
        """dof name (``disc_y`` …) → envelope vs speed, m."""
        return envelope_curves(self.station_names, self.envelope)

    def to_dict(self) -> dict:
        out = {
            "peaks": self.peaks, "stable": self.stable, "verdict": self.verdict, "message": self.message,
            "step_s": self.step, "n_steps": self.n_steps, "step_rule": self.step_rule,
            "runup": {"speed_start_rad_s": self.runup.speed_start, "speed_end_rad_s": self.runup.speed_end,
                      "acceleration_rad_s2": self.runup.acceleration,
                      "amplitude_limit_m": self.runup.amplitude_limit},
            "excitation": excitation_attrs(self.excitation), "parameters": self.parameters,
        }
        if self.growth is not None:
            out["growth"] = self.growth
        if self.floquet_checks:
            out["floquet_checks"] = list(self.floquet_checks)
        if self.film is not None:
            out["film"] = self.film
        return out

    def to_xarray(self):
        import xarray as xr

        data = {
            "envelope": (("revolution", "station", "component"), self.envelope,
                         {"units": "m", "long_name": "maximum over each revolution of |y|, |z| and orbit radius r"}),
        }
        coords = {
            "revolution": np.arange(self.speeds.size),
            "speed": ("revolution", self.speeds, {"units": "rad/s", "long_name": "rotor speed at revolution end"}),
            "speed_rpm": ("revolution", to_rpm(self.speeds), {"units": "rpm"}),
            "time": ("revolution", self.times, {"units": "s"}),
            "station": list(self.station_names), "component": ["y", "z", "r"],
        }
        if self.history is not None:
            data["history"] = (("history_time", "dof"), self.history, {"units": "m"})
            coords["history_time"] = ("history_time", self.history_time, {"units": "s"})
            coords["dof"] = list(self.history_dofs)
        attrs = {"analysis": "runup", "stable": int(self.stable), "verdict": self.verdict, "message": self.message,
                 "step_s": self.step, "n_steps": self.n_steps, "speed_start_rad_s": self.runup.speed_start,
                 "speed_end_rad_s": self.runup.speed_end, "acceleration_rad_s2": self.runup.acceleration}
        attrs.update({f"excitation_{k}": v for k, v in excitation_attrs(self.excitation).items()})
        return xr.Dataset(data, coords=coords, attrs=attrs)


def integrate(stepper: Stepper, excitation, runup: RunUp, control: StepControl = StepControl(),
              history_interval: float | None = None, initial_state=None, progress=None,
              chunks: int = 100) -> RunUpResult:
    """Run ``stepper`` through ``runup`` and return its envelope, peaks and verdict (module docstring).

    Parameters
    ----------
    history_interval : float, optional
        Save the displacements of the output stations every this many seconds (rounded to whole steps).
    initial_state : optional
        The stepper's state at t = 0 (for the RK4 stepper [q, q̇], m and m/s); at rest by default.
    progress : callable, optional
        Called with the fraction done (0..1) between the chunks of the integration (at least ``chunks``).
    """
    h, rule = stepper.step(excitation, runup, control)
    n_steps = max(1, math.ceil(runup.duration / h))
    h = runup.duration / n_steps
    state, initial_amplitude = stepper.start(excitation, runup, h, initial_state)
    steady = stepper.steady(excitation, runup)
    scale = max(float(np.max(steady.radius)) if steady.radius.size else 0.0, initial_amplitude)
    limit = GROWTH_LIMIT * scale if scale > 0 else np.inf
    if runup.amplitude_limit is not None:
        limit = min(limit, runup.amplitude_limit)
    limit = np.minimum(limit, stepper.clearances)  # per station: a bearing's clearance where one is known
    hist_every = 0 if not history_interval else max(1, round(history_interval / h))
    fastest = max(*forcing_frequencies(excitation, runup), rule.get("omega_max_rad_s", math.inf))
    ring_every = math.floor(2 * math.pi / (RING_SAMPLES_PER_PERIOD * fastest * h))  # every step for a fixed h
    recorder = new_recorder(stepper.stations, int(runup.revolutions) + 3,
                            n_steps // hist_every if hist_every else 0, hist_every, ring_every, limit)
    n_chunks = min(n_steps, max(chunks, math.ceil(runup.revolutions / CHECK_REVOLUTIONS)))
    bounds = np.linspace(0, n_steps, n_chunks + 1).astype(np.int64)
    step, whirl, checks, reference = 0, None, [], floored(steady)
    watch = True  # look for a growing motion between chunks
    if excitation.active and not stepper.speed_dependent:  # one Floquet check holds for the whole run
        checks.append({"speed_rad_s": float(runup.speed_start),
                       "max_real_per_s": stepper.growth_rate(runup.speed_start, excitation)})
        watch = checks[0]["max_real_per_s"] >= 0  # stable at every speed: any growth is forced
    for end in bounds[1:]:
        step = stepper.advance(state, step, int(end), recorder)
        if progress is not None:
            progress(step / n_steps)
        if recorder.counters[STATUS] != STATUS_OK:
            break
        whirl = growing_motion(recorder, runup, reference) if watch else None
        if whirl is not None and excitation.active:
            whirl = _parametric(stepper, excitation, runup, recorder, whirl, checks)
        if whirl is not None:
            break
    partial = flush(recorder, step * h)
    used = int(recorder.counters[REVOLUTIONS])
    envelope, times = recorder.envelope[:used], recorder.times[:used]
    speeds = runup.speed_start + runup.acceleration * times
    status = int(recorder.counters[STATUS])
    verdict, message, growth = "stable", "stable", None
    if status != STATUS_OK or whirl is not None:
        verdict, message, growth = _verdict(stepper, excitation, runup, recorder, step, steady, times, envelope, h,
                                            scale, status, whirl, partial)
    history = history_time = None
    if hist_every:
        rows = min(recorder.history.shape[0], step // hist_every)
        history, history_time = recorder.history[:rows], (np.arange(rows) + 1) * hist_every * h
    peaks = peaks_near(speeds, envelope_curves(stepper.station_names, envelope), steady.criticals)
    return RunUpResult(speeds, times, envelope, stepper.station_names, peaks, verdict == "stable", message, h,
                       step, runup, excitation, stepper.parameters, history_time, history,
                       tuple(f"{name}_{c}" for name in stepper.station_names for c in "yz") if hist_every else (),
                       rule, verdict, growth, tuple(checks))


def floored(steady: Steady) -> Steady:
    """``steady`` with each station's radius floored at ``STEADY_FLOOR`` of its largest (a station's
    anti-resonance is no reference for a motion's size): the reference of :func:`growing_motion`."""
    if not np.any(steady.radius > 0):  # no steady response to compare with: no reference (an empty one)
        return steady._replace(speeds=steady.speeds[:0], radius=steady.radius[:0])
    return steady._replace(radius=np.maximum(steady.radius, STEADY_FLOOR * steady.radius.max(axis=0)[None, :]))


def _steady_at(reference: Steady, speeds: np.ndarray) -> np.ndarray:
    """The :func:`floored` steady orbit radius (len(speeds), ns) at ``speeds``."""
    return np.column_stack([np.interp(speeds, reference.speeds, reference.radius[:, s])
                            for s in range(reference.radius.shape[1])])


def _rising(values: np.ndarray) -> int:
    """Index where the trailing strictly rising run of ``values`` begins."""
    falls = np.flatnonzero(np.diff(values) <= 0)
    return int(falls[-1] + 1) if falls.size else 0


def growing_motion(recorder, runup: RunUp, reference: Steady) -> dict | None:
    """The growing motion at the end of the revolutions recorded so far (module docstring), else None:
    ``{"first", "station", "ratio"}``, the first revolution of the growth, the station and its envelope over
    the steady response (``reference``, :func:`floored`).  The envelope is taken per block of ``BLOCK``
    revolutions, so that a whirl slower than the rotation (a few revolutions per period) shows its growth and not
    its beat with the unbalance response."""
    used = int(recorder.counters[REVOLUTIONS])
    blocks = min(used, 4096) // BLOCK
    if blocks < WHIRL_BLOCKS + 1 or not reference.radius.size:
        return None
    last = recorder.envelope[used - BLOCK:used, :, 2].max(axis=0)
    speed = runup.speed_start + runup.acceleration * recorder.times[used - 1]
    if np.max(last / _steady_at(reference, np.array([speed]))[0]) < WHIRL_RATIO:
        return None  # the cheap test first: it runs between every two chunks
    begin = used - blocks * BLOCK
    radius = recorder.envelope[begin:used, :, 2].reshape(blocks, BLOCK, -1).max(axis=1)
    speeds = runup.speed_start + runup.acceleration * recorder.times[begin + BLOCK - 1:used:BLOCK]
    ratio = radius / _steady_at(reference, speeds)
    station = int(np.argmax(ratio[-1]))
    if ratio[-1, station] < WHIRL_RATIO:
        return None
    first = _rising(radius[:, station])
    if blocks - 1 - first < WHIRL_BLOCKS:
        return None
    return {"first": begin + first * BLOCK, "station": station, "ratio": float(ratio[-1, station])}


def _parametric(stepper, excitation, runup: RunUp, recorder, whirl: dict, checks: list) -> dict | None:
    """A growing motion of a modulated run (module docstring) confirmed by the Floquet exponents at the current
    speed (or by a check already made within ``CONFIRM_SPACING`` of it, or at any speed when the stepper's
    matrices do not depend on speed): ``whirl`` with the check's ``max_real_per_s`` and ``speed_rad_s`` when the
    largest is ≥ 0, else None.  A new check joins ``checks`` as ``{"speed_rad_s", "max_real_per_s"}``."""
    speed = runup.speed_start + runup.acceleration * recorder.times[int(recorder.counters[REVOLUTIONS]) - 1]
    near = [done for done in checks
            if not stepper.speed_dependent or abs(speed - done["speed_rad_s"]) <= CONFIRM_SPACING * speed]
    if near:
        check = near[-1]
    else:
        check = {"speed_rad_s": float(speed), "max_real_per_s": stepper.growth_rate(speed, excitation)}
        checks.append(check)
    return None if check["max_real_per_s"] < 0 else {**whirl, **check}


def forced_frequencies(runup: RunUp, excitation, t: np.ndarray) -> np.ndarray:
    r"""(k, F) frequencies (rad/s, signed as a whirl of w = y + iz) at the times ``t`` (s from the run's start)
    of the forced response's components: the unbalance's :math:`\pm\Omega(t)` (forward and backward: an
    anisotropic rotor's orbit is an ellipse) and with modulated bearings its sidebands
    :math:`\pm(\Omega(t) + h\Omega_{ex})`, h = ±1 … ±H (H the excitation's ``harmonics``)."""
    speed = runup.speed_start + runup.acceleration * t
    orders = range(-excitation.harmonics, excitation.harmonics + 1) if excitation.active else (0,)
    columns = [speed + h * excitation.omega_ex for h in orders]
    return np.stack(columns + [-c for c in columns], axis=1)


def growth_words(factor: float, rate: float, speed) -> str:
    """"amplitude grew ×F between Ω = A and B rad/s (growth rate R 1/s)", in words where F or R is not finite
    (a run that grew from a zero amplitude, or over no time): a result never prints inf."""
    by = f"×{factor:.3g}" if math.isfinite(factor) else "from zero (no earlier amplitude to compare with)"
    pace = f"growth rate {rate:.3g} 1/s" if math.isfinite(rate) else "growth rate not measurable over this span"
    return f"amplitude grew {by} between Ω = {speed[0]:.1f} and {speed[1]:.1f} rad/s ({pace})"


def measured_whirl(recorder, steps: int, station: int, t_begin: float, forced=None) -> tuple[float, float]:
    r"""(frequency ω in rad/s, growth rate σ in 1/s) of the dominant free motion w = y + iz at ``station`` in
    the ring's samples after ``t_begin`` (at least the last 256, at most the last 2048).

    A first σ₀ from the one-pole fit :math:`\mu = \sum w_{k+1}\bar w_k / \sum |w_k|^2`, σ₀ = ln|μ|/Δt; ω: the
    largest spectral peak of :math:`w e^{-\sigma_0 t}` (Hann window, 8× zero padding, parabolic refinement),
    positive for a forward whirl, *outside the bands swept by the forced response* (``forced``: a function of
    the sample times, :func:`forced_frequencies`, each band widened by three resolutions 2π/T of the samples'
    span T) unless nothing but the forced response is there (its peaks under :data:`FREE_FLOOR` of the largest):
    a growing whirl shares the samples with the unbalance response, and the largest peak can be the latter's (a
    whip at 0.42 × the running speed was reported at 0.96 ×, issue 21).  σ: the least-squares slope of the log
    of that component's amplitude in successive blocks of the samples (a Hann-windowed transform at ω each, which
    the forced response's other frequencies do not leak into; blocks of at least three periods, at most
    :data:`GROWTH_BLOCKS`), σ₀ when fewer than three blocks fit."""
    samples = ring_samples(recorder, steps)
    if samples.shape[0] < 16:
        return math.nan, math.nan
    keep = max(min(int(np.count_nonzero(samples[:, 0] >= t_begin)), 2048), min(256, samples.shape[0]))
    t = samples[-keep:, 0] - samples[-1, 0]
    w = samples[-keep:, 1 + 2 * station] + 1j * samples[-keep:, 2 + 2 * station]
    dt = float(np.mean(np.diff(t)))
    mu = np.sum(w[1:] * np.conj(w[:-1])) / max(float(np.sum(np.abs(w[:-1]) ** 2)), 1e-300)
    sigma0 = math.log(abs(mu)) / dt if abs(mu) > 0 else math.nan
    level = w * np.exp(-(sigma0 if math.isfinite(sigma0) else 0.0) * t)
    size = 8 * w.size
    spectrum = np.abs(np.fft.fft((level - level.mean()) * np.hanning(w.size), size))
    bins = 2 * math.pi * np.fft.fftfreq(size, dt)
    k = int(np.argmax(spectrum))
    if forced is not None:
        bands = forced(samples[-keep:, 0])
        margin = 3 * 2 * math.pi / max(float(np.ptp(t)), dt)
        inside = np.any((bins[:, None] >= bands.min(axis=0) - margin) & (bins[:, None] <= bands.max(axis=0) + margin),
                        axis=1)
        free = np.where(inside, 0.0, spectrum)
        if free.max() >= FREE_FLOOR * spectrum[k]:
            k = int(np.argmax(free))
    a, b, c = spectrum[k - 1], spectrum[k], spectrum[(k + 1) % size]
    offset = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    omega = float(bins[k] + 2 * math.pi * offset / (size * dt))
    period = 2 * math.pi / max(abs(omega), 1e-300)
    count = min(GROWTH_BLOCKS, int(np.ptp(t) / (3 * period)))
    if count < 3:
        return omega, sigma0
    edges = np.linspace(0, w.size, count + 1).astype(int)
    centres, amplitudes = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        window = np.hanning(hi - lo)
        amplitudes.append(abs(np.sum(window * w[lo:hi] * np.exp(-1j * omega * t[lo:hi]))) / np.sum(window))
        centres.append(t[lo:hi].mean())
    if min(amplitudes) <= 0:
        return omega, sigma0
    return omega, float(np.polyfit(centres, np.log(amplitudes), 1)[0])


def _finite(value: float) -> float | None:
    """``value`` as a float, None when it is not finite (JSON has no NaN or infinity)."""
    return float(value) if math.isfinite(value) else None


def _verdict(stepper, excitation, runup, recorder, steps, steady, times, envelope, h, scale, status, whirl,
             partial):
    """(verdict, message, growth) of a run that was stopped (module docstring); ``partial``: the envelope ends
    with a partial revolution."""
    radius = np.where(np.isfinite(envelope[:, :, 2]), envelope[:, :, 2], np.finfo(float).max)
    if whirl is not None:  # stopped between chunks: a flushed partial last revolution is left out
        station, first, last = whirl["station"], whirl["first"], radius.shape[0] - (2 if partial else 1)
        series = radius[:, station]
    else:  # stopped at the step that passed the limit: the last revolution holds it
        series = radius.max(axis=1)
        station = int(np.argmax(radius[-1])) if radius.size else 0
        last = series.size - 1
        first = _rising(series) if last > 0 else last
    if first < last and series[first] > 0:
        base, t_base = series[first], times[first]
    else:
        base, t_base = scale, (times[last - 1] if last > 0 else 0.0)
    t_last = times[last] if last >= 0 else 0.0
    factor = series[last] / base if last >= 0 and base > 0 else math.inf
    # a growing motion is a free one: its whirl is looked for outside the forced response's bands; what reached
    # a limit is described as it is (on a modulated rotor, often a forced sideband resonance)
    frequency, rate = measured_whirl(recorder, steps, station, t_base, None if whirl is None else
                                     lambda t: forced_frequencies(runup, excitation, t))
    if not math.isfinite(rate):
        span = t_last - t_base
        rate = math.log(factor) / span if span > 0 and 0 < factor < math.inf else math.inf
    speed = runup.speed_start + runup.acceleration * np.array([t_base, t_last])
    running = float(speed[1])
    growth = {"speed_begin_rad_s": float(speed[0]), "speed_end_rad_s": running, "factor": _finite(factor),
              "growth_rate_per_s": _finite(rate), "frequency_rad_s": _finite(frequency),
              "station": stepper.station_names[station] if stepper.station_names else ""}
    grew = growth_words(factor, rate, speed)
    stable_step = stepper.stable_step(excitation)
    if h > stable_step * (1 + 1e-9):
        return "numerical", (
            f"numerical instability of the integrator ({stepper.name}), not of the system: the step {h:.3e} s"
            f" is above its stable step {stable_step:.3e} s (the largest h with every h·λ inside its stability"
            f" region); {grew}; lower solver.step or leave it to the step rule"), growth

    measured_at = growth["station"]  # where the whirl was measured
    confirmed = whirl is not None and "max_real_per_s" in whirl  # a modulated growth checked by Floquet
    at = whirl["speed_rad_s"] if confirmed else running
    largest = whirl["max_real_per_s"] if confirmed else stepper.growth_rate(running, excitation)
    growth["max_real_per_s"] = _finite(largest)
    growth["max_real_of"] = "floquet exponents" if excitation.active else "eigenvalues"

    def described(adjective):
        """The motion's whirl and the largest eigenvalue (unmodulated) or Floquet exponent (modulated) real
        part, as clauses."""
        parts = []
        if math.isfinite(frequency) and running > 0:
            kind = "forward" if frequency >= 0 else "backward"
            parts.append(f"the {adjective}motion at {measured_at} is a {kind} whirl at {abs(frequency):.1f}"
                         f" rad/s ({abs(frequency) / running:.2f} × running speed)")
        if excitation.active:
            parts.append(f"largest Floquet exponent real part {largest:.3g} 1/s at Ω = {at:.1f} rad/s (ε = "
                         f"{excitation.eps:g}, Ω_ex = {excitation.omega_ex:.4g} rad/s)")
        else:
            parts.append(f"largest eigenvalue real part {largest:.3g} 1/s at Ω = {at:.1f} rad/s")
        return parts

    words = "; ".join([grew, *described("growing ")])
    kind = ""
    if excitation.active and largest >= 0:  # parametric, unless the unmodulated system grows there too
        frozen = stepper.growth_rate(at, excitation.scaled(0.0))
        growth["max_real_unmodulated_per_s"] = _finite(frozen)
        if frozen < 0:
            kind = "parametric instability: "
        else:
            words += f"; unstable without the modulation too (largest eigenvalue real part {frozen:.3g} 1/s)"
    if whirl is not None:
        return "unstable", (f"unstable: {kind}{words}, {whirl['ratio']:.3g}× the steady response"), growth
    stopper = int(recorder.counters[STOP_STATION])
    limit = float(recorder.limits[stopper]) if stopper >= 0 else math.inf
    if status != STATUS_NOT_FINITE and stopper >= 0 and limit == stepper.clearances[stopper]:
        growth["station"] = stepper.station_names[stopper]
        what = words if rate > 0 else "; ".join(described(""))  # a forced resonance need not be growing
        return "amplitude limit", (f"bearing clearance: the orbit at {stepper.station_names[stopper]} passed its "
                                   f"radial clearance {limit * 1e6:.4g} µm at Ω = {running:.1f} rad/s"
                                   + (f"; {what}" if what else "")), growth
    if status != STATUS_NOT_FINITE and runup.amplitude_limit is not None and limit == runup.amplitude_limit:
        return "amplitude limit", (f"amplitude limit: an orbit radius passed amplitude_limit = {limit:.3g} m at"
                                   f" Ω = {running:.1f} rad/s; {words}"), growth
    return "unstable", f"unstable: {kind}{words}", growth
