"""Reproduce paper section 4: the steam-turbine shaft line (Table 2), TTMM run-ups at ε = 0, 0.4, 0.6, 0.8.

Writes to ``out_dir``: ``fig9_bearing_coefficients.png`` (stiffness and damping of both bearings vs speed,
with the ε = 0.4 band of K_yy and C_yy), ``fig10_runup_eps0.0.png`` … ``fig13_runup_eps0.8.png`` (run-up
envelopes |y|, |z| at mid-span, left, and at bearing 1, right), ``fig_first_critical.png`` (mid-span |y|
near the 1st critical for every ε), ``fig_response.png`` (steady transfer-matrix response),
``fig_campbell.png``, ``fig_pad_motion.png`` (the run-ups on real pad motion, :mod:`.turbine_pad_motion`),
NetCDF files of every result, and ``summary.md`` / ``summary.json`` against the numbers the paper gives, with
the sideband resonances of every modulated run-up.  The model (``data/turbine.toml``, written by ``examples/make_turbine.py``) is
calibrated on the 1st vertical critical only (body diameter); everything else follows from the assumptions
in ``docs/turbine.md``.
"""

from __future__ import annotations

from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np

from ..analysis.linear.peaks import peak_in, peak_of
from ..analysis.linear.transfer_matrix import campbell, unbalance_response
from ..analysis.transient.runup import peak_changes
from ..analysis.transient.ttmm import ttmm_run_up
from ..io.model_file import load_model
from ..io.results import with_provenance, write_figure, write_json, write_netcdf, write_text
from . import turbine_pad_motion as pad_motion
from . import turbine_variants
from .comparison import comparison_markdown, comparison_row

EPSILONS = (0.0, 0.4, 0.6, 0.8)
OMEGA0 = 319.4  # rad/s, the paper's 1st vertical critical
PAPER = {"omega0_rad_s": OMEGA0, "second_horizontal_over_omega0": 3.95, "peak_eps0_um": 440.0,
         "peak_eps0.4_um": 390.0, "reduction_eps0.8_percent": 50.0, "omega_ex_over_omega0": 2.95}


def model_path() -> Path:
    return Path(str(resources.files("antiresonance.data") / "turbine.toml"))


def run(out_dir: Path, progress) -> dict:
    import matplotlib.pyplot as plt

    from ..plots.amplitude import amplitude_vs_speed, envelope_figure
    from ..plots.bearings import coefficients_vs_speed
    from ..plots.shaft_line import campbell_diagram

    out_dir.mkdir(parents=True, exist_ok=True)
    spec = load_model(model_path())
    line = spec.model
    params = line.parameters()
    omega_ex = spec.excitation.omega_ex

    # figure 9: bearing coefficients
    figure, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    for k, bearing in enumerate(line.bearings):
        for j, (which, kind) in enumerate((("K", "stiffness"), ("C", "damping"))):
            coefficients_vs_speed(bearing, which, ax=axes[k, j], omega0=OMEGA0, eps=0.4,
                                  title=f"{bearing.name}: {kind} (paper fig. 9)")
    figure.tight_layout()
    write_figure(figure, out_dir / "fig9_bearing_coefficients.png")
    plt.close(figure)

    # steady response (transfer matrices) and the criticals it shows
    speeds = np.linspace(0.02 * OMEGA0, spec.runup.speed_end, 1600)
    response = unbalance_response(line, speeds)
    write_netcdf(with_provenance(response.to_xarray(), params, spec.source), out_dir / "response.nc")
    curves = response.curves()
    first = peak_in(speeds, curves["midspan_y"], 0.8 * OMEGA0, 1.2 * OMEGA0)
    second = peak_in(speeds, curves["midspan_z"], 2.5 * OMEGA0, 5.0 * OMEGA0)
    second_b1 = peak_in(speeds, curves["bearing1_z"], 2.5 * OMEGA0, 5.0 * OMEGA0)
    figure, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, station in zip(axes, ("midspan", "bearing1")):
        amplitude_vs_speed(speeds, {f"{station} |{c}|": curves[f"{station}_{c}"] for c in "yz"}, ax=ax,
                           omega0=OMEGA0, title=f"{station}: steady unbalance response (transfer matrices)")
    write_figure(figure, out_dir / "fig_response.png")
    plt.close(figure)

    with progress("Campbell diagram (transfer-matrix roots)") as bar:
        camp = campbell(line, np.linspace(0.2, 5.0, 5) * OMEGA0, 1.05 * spec.runup.speed_end)
        if bar is not None:
            bar(1.0)
    write_netcdf(with_provenance(camp.to_xarray(), params, spec.source), out_dir / "campbell.nc")
    figure, ax = plt.subplots(figsize=(6.4, 4.8))
    campbell_diagram(camp, ax=ax, omega0=OMEGA0, title="Campbell diagram, speed-dependent bearings")
    write_figure(figure, out_dir / "fig_campbell.png")
    plt.close(figure)

    criticals = [("1st vertical critical", first[0]), ("2nd horizontal critical", second[0]),
                 ("excitation", omega_ex)]
    runs = {}
    for eps in EPSILONS:
        excitation = replace(spec.excitation, eps=eps)
        with progress(f"TTMM run-up ε = {eps}") as bar:
            runs[eps] = ttmm_run_up(line, excitation, spec.runup, spec.control, progress=bar, criticals=criticals)
        write_netcdf(with_provenance(runs[eps].to_xarray(), params, spec.source), out_dir / f"runup_eps{eps}.nc")
        number = {0.0: 10, 0.4: 11, 0.6: 12, 0.8: 13}[eps]
        figure = envelope_figure(runs[eps], ("midspan", "bearing1"), omega0=OMEGA0,
                                 caption=f"run-up ε = {eps}, Ω_ex = {omega_ex / OMEGA0:.2f} Ω0 (paper fig. {number})")
        write_figure(figure, out_dir / f"fig{number}_runup_eps{eps}.png")
        plt.close(figure)
    with progress("TTMM run-up ε = 0, half step") as bar:
        fine = ttmm_run_up(line, spec.excitation, spec.runup, spec.control.halved(), progress=bar,
                           criticals=criticals)
    convergence = peak_changes(runs[0.0], fine)
    by_label = {label: max((r["relative_change"] for r in convergence["peaks"] if r["near"] == label), default=0.0)
                for label, _ in criticals}
    convergence["max_relative_change_by_window"] = by_label

    figure, ax = plt.subplots(figsize=(6.4, 4.2))
    window = {eps: (r.speeds > 0.6 * OMEGA0) & (r.speeds < 1.4 * OMEGA0) for eps, r in runs.items()}
    for eps, result in runs.items():
        amplitude_vs_speed(result.speeds[window[eps]], {f"ε = {eps}": result.curves()["midspan_y"][window[eps]]},
                           ax=ax, omega0=OMEGA0, title="mid-span |y| at the 1st critical")
    write_figure(figure, out_dir / "fig_first_critical.png")
    plt.close(figure)

    def peak(eps, dof, near="1st vertical critical"):
        row = peak_of(runs[eps].peaks, dof, near)
        return row["amplitude_m"] * 1e6 if row else float("nan")

    def near_second(eps):
        result = runs[eps]
        return peak_in(result.speeds, result.curves()["midspan_z"], 0.95 * second[0], 1.05 * second[0])[1] * 1e6

    def highest_above(eps, low=2.0 * OMEGA0):
        result = runs[eps]
        return peak_in(result.speeds, result.curves()["midspan_r"], low, spec.runup.speed_end)

    reference = peak(0.0, "midspan_y")
    rows = [
        comparison_row("Ω0: 1st vertical critical (steady mid-span |y| peak)", OMEGA0, first[0], "rad/s",
             "calibrated (body diameter)"),
        comparison_row("2nd horizontal critical / Ω0 (steady mid-span |z| peak)", PAPER["second_horizontal_over_omega0"],
             second[0] / OMEGA0, "", f"bearing 1 |z| peaks at {second_b1[0] / OMEGA0:.3f} Ω0"),
        comparison_row("1st critical mid-span |y| peak, steady response", PAPER["peak_eps0_um"], first[1] * 1e6, "µm",
             "unbalance ISO 21940-11 G2.5 (see docs/turbine.md)"),
        comparison_row("1st critical mid-span |y| peak, run-up ε = 0", PAPER["peak_eps0_um"], reference, "µm"),
    ]
    for eps in EPSILONS[1:]:
        value = peak(eps, "midspan_y")
        paper = PAPER["peak_eps0.4_um"] if eps == 0.4 else "—"
        rows.append(comparison_row(f"1st critical mid-span |y| peak, ε = {eps}", paper, value, "µm"))
        paper_reduction = {0.4: (1 - 390 / 440) * 100, 0.8: PAPER["reduction_eps0.8_percent"]}.get(eps, "—")
        rows.append(comparison_row(f"reduction of that peak, ε = {eps}", paper_reduction, (1 - value / reference) * 100, "%"))
        second_peak = near_second(eps)
        stopped = "" if np.isfinite(second_peak) else (
            f"; the run stopped at {runs[eps].speeds[-1] / OMEGA0:.3f} Ω0, before it: {runs[eps].message}")
        rows.append(comparison_row(f"mid-span |z| peak within ±5% of the 2nd horizontal critical, ε = {eps}", "increased",
                         second_peak if np.isfinite(second_peak) else "—", "µm",
                         f"ε = 0: {near_second(0.0):.3g} µm{stopped}"))
    rows.append(comparison_row("stable up to 5 Ω0 (no eigenvalue with Re λ ≥ 0 at 9 speeds; ε = 0 run-up)",
                     "yes (instability only above 5 Ω0)", "yes" if response.stable and runs[0.0].stable else "no",
                     "", runs[0.0].message))
    extra = [
        f"Model: {line.n_stations} stations, {len(line.segments)} segments, total mass {line.total_mass:.0f} kg, "
        f"polar moment {params['polar_moment_kg_m2']:.1f} kg·m²; unbalance {line.unbalances[0].magnitude:.4g} kg·m at "
        "mid-span (ISO 21940-11 G2.5 at 700 rad/s); bearings: Reynolds 2-arc tables (docs/turbine.md).",
        f"Ω_ex = {omega_ex:.2f} rad/s = 2.95 × 319.4; Ω̇ = {spec.runup.acceleration} rad/s²; "
        f"TTMM step {runs[0.0].step:.3e} s ({runs[0.0].n_steps} steps per run).",
        "Campbell crossings (transfer-matrix roots, 5 speeds, linear between them): " + ", ".join(
            f"{r['speed_rad_s'] / OMEGA0:.2f} Ω0 ({r['direction']}, ζ = {r['damping_ratio']:.3f})"
            for r in camp.critical_speeds()) + ".",
        f"Convergence: halving the step (N = {spec.control.points_per_period:g} → "
        f"{spec.control.halved().points_per_period:g} points per period) changes the ε = 0 peaks by at most "
        + ", ".join(f"{v:.1e} near the {k}" for k, v in by_label.items())
        + " (relative; Newmark's period error (ωh)²/12 grows with the frequency).",
        "Largest mid-span orbit above 2 Ω0 (the modulation adds resonances where Ω ± Ω_ex meets a natural "
        "frequency): " + "; ".join(f"ε={e}: {highest_above(e)[1] * 1e6:.3g} µm at {highest_above(e)[0] / OMEGA0:.3f} Ω0"
                                   for e in EPSILONS) + ".",
        "Every run-up: " + "; ".join(f"ε={e}: {runs[e].message}" for e in EPSILONS) + ".",
    ]
    pad_rows, pad_notes, pad_cases = pad_motion.run(out_dir, line, spec, criticals, runs, OMEGA0, progress)
    side_notes, side_rows = pad_motion.sidebands(line, spec, runs, OMEGA0)
    rows += pad_rows
    extra += pad_notes + side_notes
    markdown = comparison_markdown("Steam-turbine shaft line (paper section 4)", rows, extra)
    summary = {"rows": rows, "convergence": convergence, "peaks": {str(k): r.peaks for k, r in runs.items()},
               "steady_peaks": response.peaks, "campbell_critical_speeds": camp.critical_speeds(),
               "stable": {str(k): r.stable for k, r in runs.items()}, "notes": extra,
               "pad_motion": pad_cases, "sidebands": side_rows}
    variants = turbine_variants.run(out_dir, progress, known={"b": runs})  # variant b is this model
    markdown += "\n" + variants["markdown"]
    summary["variants"] = variants["results"]
    write_json(summary, out_dir / "summary.json")
    write_text(markdown, out_dir / "summary.md")
    summary["markdown"] = markdown
    return summary
