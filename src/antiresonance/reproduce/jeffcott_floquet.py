"""The Floquet view of the paper's Jeffcott study (section 3): how much damping the modulation gives the
least-damped mode at the 1st critical speed, as a function of Ω_ex, where the paper only ran transients.

Writes ``floquet_damping.png`` (ζ_eq of the least-damped mode vs Ω_ex for ε = 0, 0.4, 0.8, with the paper's
Ω_ex = 5.576 Ω0, the rule (λ3 − λ2) and the Floquet optimum marked) and ``floquet_scan.nc``, and returns rows
for the summary table.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from ..analysis.design.maps import DesignProblem, floquet_map
from ..analysis.design.recommendation import anti_resonance
from ..analysis.linear.modes import critical_speeds
from ..analysis.periodic.floquet import floquet
from ..io.results import with_provenance, write_figure, write_netcdf
from .comparison import comparison_row

PAPER_OMEGA_EX = 5.576  # Ω_ex/Ω0, paper section 3
EPSILONS = (0.4, 0.8)


def floquet_view(spec, out_dir: Path) -> list[dict]:
    """Scan, figure and summary rows (see module docstring)."""
    import matplotlib.pyplot as plt

    from ..plots.maps import damping_vs_omega_ex

    omega0 = spec.model.omega0
    speed = float(critical_speeds(spec.model.system(0.0))[0])
    problem = DesignProblem(spec.model, spec.excitation, speed)
    system = problem.system
    grid = np.linspace(0.5, 15.0, 291) * omega0
    scan = floquet_map(problem, grid, (0.0,) + EPSILONS)
    write_netcdf(with_provenance(scan.to_xarray(), system.parameters, spec.source), out_dir / "floquet_scan.nc")
    best = anti_resonance(replace(problem, excitation=replace(spec.excitation, eps=0.8)),
                          grid[(grid > 4 * omega0) & (grid < 7 * omega0)])
    paper = replace(spec.excitation, omega_ex=PAPER_OMEGA_EX * omega0)
    at_paper = {eps: floquet(system, replace(paper, eps=eps), speed=speed) for eps in (0.0,) + EPSILONS}
    figure, ax = plt.subplots(figsize=(8, 4.5))
    damping_vs_omega_ex(grid, {f"ε = {eps}": scan.values["effective_damping"][:, k]
                               for k, eps in enumerate((0.0,) + EPSILONS)}, ax=ax, omega0=omega0,
                        marks={"paper 5.576": PAPER_OMEGA_EX * omega0, best["rule"]["rule"]: best["rule"]["omega_ex_rad_s"],
                               "Floquet optimum": best["omega_ex_rad_s"]},
                        title=f"least-damped mode at the 1st critical ({speed:.1f} rad/s): Floquet equivalent damping")
    ax.axhline(0.0, color="tab:red", lw=0.8)
    write_figure(figure, out_dir / "floquet_damping.png")
    plt.close(figure)
    unstable = scan.omega_ex[np.any(scan.values["max_real"] > 0, axis=1)] / omega0
    rows = [
        comparison_row("Floquet optimum Ω_ex / Ω0 at ε = 0.8 (max damping of the least-damped mode)", PAPER_OMEGA_EX,
             best["omega_ex_rad_s"] / omega0, note=f"rule {best['rule']['rule']} = "
             f"{best['rule']['omega_ex_rad_s'] / omega0:.3f}"),
        comparison_row("first-order averaging optimum Ω_ex / Ω0 at ε = 0.8", PAPER_OMEGA_EX,
             best["averaging"]["omega_ex_rad_s"] / omega0),
    ]
    for eps, result in at_paper.items():
        rows.append(comparison_row(f"ζ_eq of the least-damped mode at Ω_ex = 5.576 Ω0, ε = {eps}", "—",
                         result.effective_damping, note=f"decay rate {result.decay_rate:.3f} 1/s, "
                         f"stable: {result.stable}"))
    rows.append(comparison_row("Ω_ex / Ω0 in 0.5..15 unstable for some ε ≤ 0.8", "—",
                     ", ".join(f"{w:.2f}" for w in unstable) or "none"))
    return rows
