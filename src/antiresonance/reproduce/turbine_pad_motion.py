r"""The turbine run up on real pad motion (issue 13 item 4) and the sideband resonances of its run-ups (item 5).

Real pad motion.  Each Table 2 bearing (``data/bearing_table2_{1,2}.toml``, the geometry its speed table in
``data/turbine.toml`` was computed from) has its movable pads displaced by :math:`d_0\sin\Omega_{ex}t`; the
Reynolds pad-motion model (:func:`~antiresonance.bearings.pad_motion.pad_motion`, at the 1st critical
Ω0 = 319.4 rad/s, where the reduction is sought) gives K(τ), C(τ) and the force the pads induce, and
:func:`amplitude_for` chooses d0 per bearing so that the equivalent depth of K_yy is the target ε (0.4, 0.8).
The TTMM run-up takes that Fourier table (:class:`~antiresonance.bearings.periodic.PeriodicCoefficients`,
every coefficient with its own harmonics, the variation scaled with the film's K_yy(Ω), C_yy(Ω) away from
Ω0), without and with the induced force, beside the paper's idealised law (1 + ε sin Ω_ex t) on K and C.

Sidebands.  :mod:`antiresonance.analysis.periodic.sidebands` on the tracked Campbell lines: every speed of the run-up
where Ω ± Ω_ex meets a natural frequency, with the modulated run-up's mid-span orbit there beside the
unmodulated one's.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from ..analysis.linear.campbell import campbell
from ..analysis.linear.peaks import peak_of
from ..analysis.periodic.sidebands import sideband_crossings, sideband_peaks
from ..analysis.transient.ttmm import ttmm_run_up
from ..bearings.equilibrium import bearing_coefficients
from ..bearings.pad_motion import pad_motion
from ..bearings.periodic import PeriodicCoefficients
from ..bearings.reynolds import FilmContact, FilmModel
from ..errors import InputError, require
from ..io.bearing_file import load_bearing_file
from ..io.results import with_provenance, write_figure, write_netcdf

PRELOAD = 0.75  # lobe preload of the turbine's 2-arc bearings (docs/turbine.md, "The Table 2 turbine" item 5)
TARGETS = (0.4, 0.8)  # equivalent depth of K_yy the pad amplitude is chosen for
PHASES = 32  # pad phases per period
HARMONICS = 4  # Fourier harmonics of K(τ), C(τ), ΔF(τ) carried into the run-up
PAPER_REDUCTION = {0.4: "11% reduction", 0.8: "≈ 50% reduction"}  # of the 1st critical peak, paper section 4
SIDEBAND_RATIO = 1.5  # a crossing whose orbit is this many times the unmodulated one is an excited sideband


def bearing_films() -> list[tuple[FilmModel, np.ndarray]]:
    """(film, load N) of the turbine's two bearings, in the line's order, with the lobe preload their speed
    tables in ``data/turbine.toml`` were computed with (docs/turbine.md)."""
    out = []
    for k in (1, 2):
        spec = load_bearing_file(Path(str(resources.files("antiresonance.data") / f"bearing_table2_{k}.toml")),
                                 [f"bearing.preload={PRELOAD}"])
        out.append((FilmModel(spec.bearing, spec.grid), spec.load))
    return out


def amplitude_for(film: FilmModel, load, speed: float, omega_ex: float, target: float, static=None):
    """(d0/c, :class:`~antiresonance.bearings.pad_motion.PadMotionResult`) whose K_yy depth is ``target``: the
    bracket grows from 0.02 c by half until the depth passes the target (an error naming the amplitude where the
    pads would touch the journal first, or past 0.5 c)."""
    static = static or bearing_coefficients(film, speed, load)

    def depth(amplitude):
        return pad_motion(film, speed, load, amplitude, omega_ex, PHASES, static).depth()[0][0, 0] - target

    low, high = 1e-4, 0.02
    while True:
        try:
            if depth(high) > 0:
                break
        except FilmContact:
            raise InputError("pad_amplitude", high * film.bearing.clearance,
                             f"the pads touch the journal at d0 = {high:.3g} c before K_yy's depth reaches "
                             f"{target}") from None
        low, high = high, 1.5 * high
        require(high <= 0.5, "pad_amplitude", high, f"K_yy's depth stays below {target} up to d0 = 0.5 c")
    amplitude = brentq(depth, low, high, xtol=1e-6)
    return amplitude, pad_motion(film, speed, load, amplitude, omega_ex, PHASES, static)


def run(out_dir: Path, line, spec, criticals, idealised: dict, omega0: float, progress) -> tuple[list, list, dict]:
    """Pad-motion run-ups and sidebands: (comparison rows, notes, summary entries); writes
    ``fig_pad_motion.png`` and ``runup_pad_eps*.nc``."""
    import matplotlib.pyplot as plt

    from ..plots.amplitude import amplitude_vs_speed
    from .comparison import comparison_row

    omega_ex = spec.excitation.omega_ex
    films = bearing_films()
    statics = [bearing_coefficients(film, omega0, load) for film, load in films]
    params = line.parameters()
    reference = peak_of(idealised[0.0].peaks, "midspan_y", "1st vertical critical")["amplitude_m"]
    rows, notes, cases = [], [], {}
    figure, axes = plt.subplots(len(TARGETS), 2, figsize=(11, 4.2 * len(TARGETS)), squeeze=False)
    for n, target in enumerate(TARGETS):
        found = [amplitude_for(film, load, omega0, omega_ex, target, static)
                 for (film, load), static in zip(films, statics)]
        motions = [m for _, m in found]
        runs = {}
        for forced in (False, True):
            law = PeriodicCoefficients.from_pad_motion(motions, HARMONICS, induced_force=forced)
            label = f"pad motion ε_yy = {target}" + (" + induced force" if forced else "")
            with progress(f"TTMM run-up, {label}") as bar:
                runs[forced] = ttmm_run_up(line, law, spec.runup, spec.control, progress=bar, criticals=criticals)
            write_netcdf(with_provenance(runs[forced].to_xarray(), params, spec.source),
                         out_dir / f"runup_pad_eps{target}{'_force' if forced else ''}.nc")
        depths = [m.depth() for m in motions]
        notes.append(f"Pad motion for ε_yy = {target} at Ω0, Ω_ex = {omega_ex:.1f} rad/s: d0 = "
                     + ", ".join(f"{a:.4f} c" for a, _ in found) + " (bearings 1, 2); other depths ε_K = "
                     + "; ".join(np.array2string(d[0], precision=2, separator=", ").replace("\n", "")
                                 for d in depths)
                     + ", ε_C = " + "; ".join(np.array2string(d[1], precision=2, separator=", ").replace("\n", "")
                                              for d in depths)
                     + "; induced force max |ΔF|/W = " + ", ".join(f"{m.to_dict()['induced_force_over_load']:.2f}"
                                                                  for m in motions) + ".")
        ideal = idealised.get(target)
        entries = ([("idealised (1 + ε sin) on K and C", ideal)] if ideal is not None else []) + [
            ("pad motion (Reynolds K(τ), C(τ))", runs[False]), ("pad motion + induced force", runs[True])]
        for name, result in entries:
            row = peak_of(result.peaks, "midspan_y", "1st vertical critical")
            value = row["amplitude_m"] if row else float("nan")
            rows.append(comparison_row(f"1st critical mid-span |y| peak, ε_yy = {target}, {name}",
                                       PAPER_REDUCTION.get(target, "—"), value * 1e6, "µm",
                                       f"reduction {(1 - value / reference) * 100:.1f}%; {result.message}"))
            top = int(np.argmax(result.curves()["midspan_r"]))
            rows.append(comparison_row(f"largest mid-span orbit over the run-up, ε_yy = {target}, {name}", "—",
                                       result.curves()["midspan_r"][top] * 1e6, "µm",
                                       f"at {result.speeds[top] / omega0:.3f} Ω0"))
        cases[str(target)] = {"d0_over_c": [a for a, _ in found], "pad_motion": [m.to_dict() for m in motions]}
        window = (idealised[0.0].speeds > 0.6 * omega0) & (idealised[0.0].speeds < 1.4 * omega0)
        curves = {"ε = 0": (idealised[0.0], window)}
        for name, result in entries:
            inside = (result.speeds > 0.6 * omega0) & (result.speeds < 1.4 * omega0)
            curves[name] = (result, inside)
        for name, (result, inside) in curves.items():
            amplitude_vs_speed(result.speeds[inside], {name: result.curves()["midspan_y"][inside]}, ax=axes[n, 0],
                               omega0=omega0, title=f"ε_yy = {target}: mid-span |y| at the 1st critical")
            label = name if result.stable else f"{name}: stopped at {result.speeds[-1] / omega0:.2f} Ω0"
            amplitude_vs_speed(result.speeds, {label: result.curves()["midspan_r"]}, ax=axes[n, 1], omega0=omega0,
                               title=f"ε_yy = {target}: mid-span orbit radius (log), whole run-up")
        axes[n, 1].set_yscale("log")  # a run that stops on a clearance or a limit would flatten the others
    figure.tight_layout()
    write_figure(figure, out_dir / "fig_pad_motion.png")
    plt.close(figure)
    return rows, notes, cases


def sidebands(line, spec, runs: dict, omega0: float) -> tuple[list[str], dict]:
    """Every Ω ± Ω_ex crossing of the run-up range with the mid-span orbit of each modulated run there:
    (note lines, {ε: rows})."""
    top = spec.runup.speed_end
    lines = campbell(line, np.linspace(0.02 * omega0, top, 40), n_modes=8)
    crossings = sideband_crossings(lines, spec.excitation.omega_ex, spec.runup.speed_start, top)
    found, notes = {}, []
    for eps, result in runs.items():
        if eps == 0.0:
            continue
        rows = sideband_peaks(crossings, result, runs[0.0], "midspan_r")
        found[str(eps)] = rows
        excited = [r for r in rows if r["ratio"] >= SIDEBAND_RATIO]
        notes.append(f"Sideband resonances excited at ε = {eps} (mid-span orbit ≥ {SIDEBAND_RATIO}× the ε = 0 "
                     "run's within ±3% of the crossing): " + ("; ".join(
                         f"{r['combination']} ({r['whirl']}, ω = {r['frequency_rad_s']:.0f} rad/s) at "
                         f"{r['speed_rad_s'] / omega0:.3f} Ω0: {r['amplitude_m'] * 1e6:.3g} µm vs "
                         f"{r['unmodulated_m'] * 1e6:.3g} µm" for r in excited) or "none") + ".")
    return notes, {"crossings": crossings, "by_eps": found}
