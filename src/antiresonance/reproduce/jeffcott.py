"""Reproduce paper section 3: the Jeffcott rotor, analytic response and run-ups at ε = 0, 0.4, 0.8.

Writes to ``out_dir``: ``fig4_response.png`` (analytic disc and journal amplitude vs speed),
``fig5_runup_eps0.png``, ``fig6_runup_eps0.4.png``, ``fig7_runup_eps0.8.png`` (run-up envelopes, disc and
journals), ``fig_first_critical.png`` (the 1st critical for the three ε), NetCDF files of every result, and
``summary.md`` / ``summary.json`` comparing with the numbers the paper gives.  Nothing is tuned to the paper
except the unbalance δ, which the paper does not give and which is set so the analytic disc peak is 90 µm.
"""

from __future__ import annotations

from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np

from ..analysis.linear.modes import modes
from ..analysis.linear.peaks import peak_of
from ..analysis.linear.response import unbalance_response
from ..analysis.transient.runup import peak_changes, run_up
from ..io.model_file import load_model
from ..io.results import with_provenance, write_figure, write_json, write_netcdf, write_text
from .comparison import comparison_markdown, comparison_row

EPSILONS = (0.0, 0.4, 0.8)
PAPER = {  # paper section 3 and figures 4-7
    "lambda1_over_omega0": 0.971, "lambda2_over_omega0": 6.547, "omega_ex_over_omega0": 5.576,
    "disc_peak_um": 90.0, "journal_peak_um": 6.0, "reduction_eps0.8_percent": 70.0,
}


def model_path() -> Path:
    return Path(str(resources.files("antiresonance.data") / "jeffcott.toml"))


def run(out_dir: Path, progress) -> dict:
    import matplotlib.pyplot as plt

    from ..plots.amplitude import amplitude_vs_speed, envelope_figure

    out_dir.mkdir(parents=True, exist_ok=True)
    spec = load_model(model_path())
    system = spec.model.system()
    omega0 = spec.model.omega0
    params = system.parameters

    eig = modes(system)
    omegas = eig.natural_frequencies()
    lam1 = omegas[np.argmin(abs(omegas - PAPER["lambda1_over_omega0"] * omega0))]
    lam2 = omegas[-1]
    write_netcdf(with_provenance(eig.to_xarray(), params, spec.source), out_dir / "modes.nc")

    speeds = np.linspace(0.0, spec.runup.speed_end, 24001)
    response = unbalance_response(system, speeds)
    write_netcdf(with_provenance(response.to_xarray(), params, spec.source), out_dir / "response.nc")
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.4), layout="constrained")
    for ax, station in zip(axes, ("disc", "journal")):
        curves = {k: v for k, v in response.curves().items() if k.startswith(station)}
        amplitude_vs_speed(speeds, curves, ax=ax, omega0=omega0,
                           title=f"{station}: analytic unbalance response (paper fig. 4)")
    write_figure(figure, out_dir / "fig4_response.png")
    plt.close(figure)

    runs, convergence = {}, {}
    for eps in EPSILONS:
        excitation = replace(spec.excitation, eps=eps)
        with progress(f"run-up ε = {eps}") as bar:
            runs[eps] = run_up(system, excitation, spec.runup, spec.control, progress=bar)
        with progress(f"run-up ε = {eps}, half step") as bar:
            fine = run_up(system, excitation, spec.runup, spec.control.halved(), progress=bar)
        convergence[eps] = peak_changes(runs[eps], fine)
        write_netcdf(with_provenance(runs[eps].to_xarray(), params, spec.source), out_dir / f"runup_eps{eps}.nc")
        number = {0.0: 5, 0.4: 6, 0.8: 7}[eps]
        figure = envelope_figure(runs[eps], ("disc", "journal"), omega0=omega0,
                                 caption=f"run-up ε = {eps}, Ω_ex = {spec.excitation.omega_ex / omega0:.3f} Ω0"
                                         f" (paper fig. {number})")
        write_figure(figure, out_dir / f"fig{number}_runup_eps{eps}.png")
        plt.close(figure)

    figure, axes = plt.subplots(1, 2, figsize=(11, 4.4), layout="constrained")
    for ax, station in zip(axes, ("disc", "journal")):
        for eps in EPSILONS:
            window = (runs[eps].speeds > 0.6 * omega0) & (runs[eps].speeds < 1.4 * omega0)
            amplitude_vs_speed(runs[eps].speeds[window], {f"ε = {eps}": runs[eps].curves()[f"{station}_y"][window]},
                               ax=ax, omega0=omega0, title=f"{station} |y| envelope at the 1st critical")
    write_figure(figure, out_dir / "fig_first_critical.png")
    plt.close(figure)

    def peak(eps, dof, near="mode 1"):
        row = peak_of(runs[eps].peaks, dof, near)
        return row["amplitude_m"] * 1e6 if row else float("nan")

    disc_ref = peak(0.0, "disc_y")
    analytic_disc = peak_of(response.peaks, "disc_y", "mode 1")["amplitude_m"] * 1e6
    analytic_journal = peak_of(response.peaks, "journal_y", "mode 1")["amplitude_m"] * 1e6
    analytic_journal_r = peak_of(response.peaks, "journal_r", "mode 1")["amplitude_m"] * 1e6
    rows = [
        comparison_row("λ1 / Ω0 (damped, nearest oscillatory mode)", PAPER["lambda1_over_omega0"], float(lam1 / omega0)),
        comparison_row("λ2 / Ω0", PAPER["lambda2_over_omega0"], float(lam2 / omega0)),
        comparison_row("(λ2 − λ1) / Ω0 = candidate Ω_ex", PAPER["omega_ex_over_omega0"], float((lam2 - lam1) / omega0)),
        comparison_row("disc vertical peak, analytic", PAPER["disc_peak_um"], analytic_disc, "µm",
             "δ calibrated to this value"),
        comparison_row("journal vertical peak, analytic", PAPER["journal_peak_um"], analytic_journal, "µm"),
        comparison_row("journal orbit major semi-axis peak, analytic", PAPER["journal_peak_um"], analytic_journal_r, "µm",
             "the paper does not say which amplitude its 6 µm is"),
        comparison_row("disc vertical 1st-critical peak, run-up ε = 0", PAPER["disc_peak_um"], disc_ref, "µm",
             "paper fig. 5 reads ≈ 90"),
    ]
    for eps in EPSILONS[1:]:
        reduction = (1 - peak(eps, "disc_y") / disc_ref) * 100
        paper = PAPER["reduction_eps0.8_percent"] if eps == 0.8 else "small ('without suppressing much')"
        rows.append(comparison_row(f"disc vertical 1st-critical peak, ε = {eps}", "—", peak(eps, "disc_y"), "µm"))
        rows.append(comparison_row(f"reduction of the disc 1st-critical peak, ε = {eps}", paper, reduction, "%",
                         "paper: 'decreased at about 70%'" if eps == 0.8 else ""))
        rows.append(comparison_row(f"journal vertical peak near Ω = Ω_ex, ε = {eps}", "resonance at Ω = Ω_ex",
                         peak(eps, "journal_y", "excitation"), "µm"))
    from .jeffcott_floquet import floquet_view
    rows += floquet_view(spec, out_dir)
    worst = max(c["max_relative_change"] for c in convergence.values())
    extra = [
        f"Ω0 = {omega0:.1f} rad/s; Ω_ex = {spec.excitation.omega_ex:.2f} rad/s; Ω̇ = {spec.runup.acceleration} rad/s²;"
        f" δ = {spec.model.unbalance_eccentricity:.4e} m.",
        "Eigenvalues of the literal Table 1 reading (Ω/Ω0): "
        + ", ".join(f"{w / omega0:.4f}" for w in omegas) + " (two close modes near 0.97: vertical and horizontal).",
        f"Convergence: rerunning every run-up at half the step changes no 1st/2nd-critical or Ω_ex peak by more "
        f"than {worst:.1e} (relative); steps " + ", ".join(f"ε={e}: {runs[e].step:.3e} s" for e in EPSILONS) + ".",
        "Every run-up: " + "; ".join(f"ε={e}: {runs[e].message}" for e in EPSILONS) + ".",
    ]
    markdown = comparison_markdown("Jeffcott rotor (paper section 3)", rows, extra)
    summary = {"rows": rows, "convergence": {str(k): v for k, v in convergence.items()},
               "peaks": {str(k): r.peaks for k, r in runs.items()}, "analytic_peaks": response.peaks,
               "stable": {str(k): r.stable for k, r in runs.items()}, "notes": extra}
    write_json(summary, out_dir / "summary.json")
    write_text(markdown, out_dir / "summary.md")
    summary["markdown"] = markdown
    return summary
