r"""Where the added damping of the anti-resonance comes from (issue 13 item 3): the Jeffcott rotor and the turbine.

For one system at the speed of the critical being reduced, with the paper's modulation (ε = 0.8, sine, on K
and C alike, at the study's Ω_ex), the decay rate σ = −Re ρ of the target mode's Floquet exponent:

1. **Bases.**  Full state by Hill's method (:func:`~antiresonance.analysis.periodic.hill.hill_exponent`, no
   truncation, no time step) against the reduced monodromy matrix on the lowest n complex modes (``modal``)
   and on n undamped modes plus the static shapes at the bearings (``ritz``).  A gain that a basis of the
   lowest complex modes does not show is not a modal interaction among those modes.
2. **Which coefficients.**  Stiffness only (ε_C = 0), damping only (ε_K = 0), both (full state).
3. **Over Ω_ex** (Ritz basis, or full state for a small model), with the design rule's candidates
   Ω_ex = (ω_j ∓ ω_t)/n of the paper (section 3) marked: a gain that is flat in Ω_ex is not a resonance of
   the rule.
4. **Against ζ1.**  The bearings' damping scaled by 0.25 … 1.5: the target mode's own decay σ0 = ζ1|λ1| and
   the modulated σ (a scale at which the mode of that number is another one, its shape's MAC with the nominal
   one ≤ 0.8, is left out); the peak reduction ≈ 1 − σ0/σ (the peak of a slowly passed resonance scales as 1/σ),
   beside the curve with the added damping Δσ held at its nominal value (fixed coupling).

For the Jeffcott rotor and both turbine variants (``reproduce/turbine_variants.py``).  Writes
``fig_mechanism_{jeffcott,turbine_b,turbine_a}.png``, ``mechanism.json`` and ``summary.md``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from ..analysis.periodic.floquet import FloquetControl, floquet, mode_labels
from ..analysis.periodic.hill import hill_exponent
from ..bearings.excitation import Excitation
from ..io.model_file import load_model
from ..io.results import write_figure, write_json, write_text

EPS = 0.8
DAMPING_SCALES = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5)
MAC_SAME = 0.8  # shape correlation above which a damping-scaled mode is the nominal target mode


def target_mode(system, near: float) -> int:
    """Number of the least-damped oscillatory mode among those within 10% of the frequency ``near`` rad/s."""
    lam = np.linalg.eigvals(system.state_matrix())
    labels = mode_labels(lam)
    upper = lam.imag > 0
    close = upper & (np.abs(lam.imag - near) < 0.1 * near)
    pick = np.flatnonzero(close)[np.argmax(lam.real[close] / np.abs(lam[close]))]
    return int(labels[pick])


def _mode(system, mode: int) -> tuple[complex, np.ndarray]:
    """(eigenvalue, displacement part of the eigenvector) of the oscillatory mode numbered ``mode``."""
    lam, vectors = np.linalg.eig(system.state_matrix())
    k = int(np.flatnonzero((mode_labels(lam) == mode) & (lam.imag > 0))[0])
    return complex(lam[k]), vectors[: system.n_dof, k]


def _mac(a: np.ndarray, b: np.ndarray) -> float:
    """Modal assurance criterion |aᴴb|² / (|a|²|b|²) of two complex shapes."""
    return float(abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real))


def _reduced_rate(system, excitation, mode: int, size: int | None, kind: str = "ritz") -> float:
    control = replace(FloquetControl(), basis=kind)
    return floquet(system, excitation, control, size, check_truncation=False).decay_rate_of(mode)


def study(name: str, system, omega_ex: float, omega0: float, sizes: tuple, sweep_size: int | None,
          sweep=np.linspace(0.3, 6.0, 39)) -> dict:
    """The four views of the module docstring for ``system`` at Ω_ex = ``omega_ex`` (rad/s); ``sweep`` in
    units of Ω0 (``omega0``); ``sweep_size`` the Ritz basis of the sweeps (None: full state)."""
    mode = target_mode(system, omega0)
    lam, shape = _mode(system, mode)
    both = Excitation(eps=EPS, omega_ex=omega_ex)
    full = hill_exponent(system, both, mode)
    parts = {"K and C": full.decay_rate,
             "K only": hill_exponent(system, Excitation(eps=EPS, eps_c=0.0, omega_ex=omega_ex), mode).decay_rate,
             "C only": hill_exponent(system, Excitation(eps=0.0, eps_c=EPS, omega_ex=omega_ex), mode).decay_rate}
    bases = [{"basis": kind, "modes": n, "decay_rate_per_s": _reduced_rate(system, both, mode, n, kind)}
             for kind in ("modal", "ritz") for n in sizes if n >= mode]
    rates = [_reduced_rate(system, Excitation(eps=EPS, omega_ex=w * omega0), mode, sweep_size) for w in sweep]
    values = np.linalg.eigvals(system.state_matrix())
    frequencies = np.sort(np.abs(values.imag[values.imag > 1e-6 * np.abs(values)]))[:6]
    rule = sorted({round(abs(w + sign * lam.imag) / n / omega0, 4) for w in frequencies if abs(w - lam.imag) > 1e-6
                   for sign in (-1, 1) for n in (1, 2)
                   if sweep[0] <= abs(w + sign * lam.imag) / n / omega0 <= sweep[-1]})
    scan = []
    for factor in DAMPING_SCALES:
        scaled = replace(system, bearing_damping=factor * system.bearing_damping)
        own, own_shape = _mode(scaled, mode)
        modulated = _reduced_rate(scaled, both, mode, sweep_size)
        scan.append({"damping_scale": factor, "zeta1": float(-own.real / abs(own)), "sigma0_per_s": float(-own.real),
                     "sigma_per_s": modulated, "reduction": float(1 + own.real / modulated),
                     # numbered by frequency, the mode of that number can be another one: its shape tells
                     "same_mode": _mac(shape, own_shape) > MAC_SAME})
    return {"name": name, "mode": mode, "eigenvalue": [lam.real, lam.imag], "zeta1": float(-lam.real / abs(lam)),
            "omega_ex_rad_s": omega_ex, "omega0_rad_s": omega0, "sigma0_per_s": float(-lam.real),
            "full_state": full.to_dict(), "parts": parts, "bases": bases,
            "sweep": {"omega_ex_over_omega0": list(map(float, sweep)), "decay_rate_per_s": rates,
                      "basis": f"ritz {sweep_size}" if sweep_size else "full state", "rule_over_omega0": rule},
            "damping_scan": scan, "added_per_s": full.decay_rate + lam.real}


def figure(result: dict):
    """2 × 2: σ per basis, the K/C parts, σ over Ω_ex with the rule's candidates, reduction against ζ1."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    sigma0, full = result["sigma0_per_s"], result["full_state"]["decay_rate_per_s"]
    ax = axes[0, 0]
    for kind, marker in (("modal", "o"), ("ritz", "s")):
        rows = [r for r in result["bases"] if r["basis"] == kind]
        ax.plot([r["modes"] for r in rows], [r["decay_rate_per_s"] for r in rows], marker=marker, label=f"{kind} basis")
    ax.axhline(full, color="k", lw=1.0, label=f"full state (Hill): {full:.1f} 1/s")
    ax.axhline(sigma0, color="0.5", ls="--", lw=1.0, label=f"unmodulated: {sigma0:.1f} 1/s")
    sizes = sorted({r["modes"] for r in result["bases"]})
    if sizes[-1] >= 4 * sizes[0]:
        ax.set_xscale("log", base=2)
    ax.set_xticks(sizes, [str(n) for n in sizes])
    ax.set_xlabel("modes in the basis")
    ax.set_ylabel("decay rate σ of the target mode (1/s)")
    ax.set_title(f"{result['name']}: σ at ε = {EPS} by basis", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, lw=0.3)
    ax = axes[0, 1]
    labels = ["unmodulated"] + list(result["parts"])
    ax.bar(labels, [sigma0] + list(result["parts"].values()), color=["0.6", "C0", "C1", "C2"])
    ax.set_ylabel("decay rate σ (1/s)")
    ax.set_title("which coefficients carry the gain (full state)", fontsize=9)
    ax.grid(True, axis="y", lw=0.3)
    ax = axes[1, 0]
    sweep = result["sweep"]
    ax.plot(sweep["omega_ex_over_omega0"], sweep["decay_rate_per_s"], lw=1.2, label=f"ε = {EPS} ({sweep['basis']})")
    ax.axhline(sigma0, color="0.5", ls="--", lw=1.0, label="unmodulated")
    for k, position in enumerate(sweep["rule_over_omega0"]):
        ax.axvline(position, color="C3", ls=":", lw=0.8, label="(ω_j ∓ ω_t)/n, n = 1, 2" if k == 0 else None)
    ax.axvline(result["omega_ex_rad_s"] / result["omega0_rad_s"], color="k", lw=0.8, label="study's Ω_ex")
    ax.set_xlabel("Ω_ex / Ω0 (-)")
    ax.set_ylabel("decay rate σ of the target mode (1/s)")
    ax.set_title("σ over the excitation frequency", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, lw=0.3)
    ax = axes[1, 1]
    scan = sorted((r for r in result["damping_scan"] if r["same_mode"]), key=lambda r: r["zeta1"])
    zeta = np.array([r["zeta1"] for r in scan])
    ax.plot(zeta, [100 * r["reduction"] for r in scan], "o-", label="Floquet: 1 − σ0/σ")
    fine = np.linspace(zeta.min(), zeta.max(), 50)
    sigma_fine = fine * abs(complex(*result["eigenvalue"]))
    added = result["added_per_s"]
    ax.plot(fine, 100 * added / (sigma_fine + added), "--", label=f"fixed coupling Δσ = {added:.1f} 1/s")
    ax.axvline(result["zeta1"], color="0.5", lw=0.8, label=f"nominal ζ1 = {result['zeta1']:.3f}")
    ax.set_xlabel("ζ1 of the target mode (bearing damping scaled)")
    ax.set_ylabel("predicted 1st-critical reduction (%)")
    ax.set_title("reduction against the mode's own damping", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    return fig


def _markdown(results: list[dict]) -> str:
    lines = ["# The mechanism of the anti-resonance: where the added damping comes from", "",
             f"Target mode decay rate σ (1/s) at ε = {EPS} (sine on K and C, the study's Ω_ex).", "",
             "| quantity | " + " | ".join(r["name"] for r in results) + " |", "|---|" + "---|" * len(results)]

    def row(label, values):
        lines.append(f"| {label} | " + " | ".join(values) + " |")

    row("target mode, λ at ε = 0 (1/s)", [f"{r['mode']}: {r['eigenvalue'][0]:.1f} ± {r['eigenvalue'][1]:.1f}i"
                                           for r in results])
    row("ζ1", [f"{r['zeta1']:.3f}" for r in results])
    row("Ω_ex / Ω0", [f"{r['omega_ex_rad_s'] / r['omega0_rad_s']:.2f}" for r in results])
    row("σ unmodulated", [f"{r['sigma0_per_s']:.1f}" for r in results])
    for part in ("K and C", "K only", "C only"):
        row(f"σ full state, {part}", [f"{r['parts'][part]:.1f}" for r in results])
    for kind in ("modal", "ritz"):
        row(f"σ on the {kind} basis (modes: σ)", ["; ".join(f"{b['modes']}: {b['decay_rate_per_s']:.1f}"
                                                             for b in r["bases"] if b["basis"] == kind)
                                                  for r in results])
    row("σ over Ω_ex: min … max (at Ω_ex/Ω0)", [
        f"{min(r['sweep']['decay_rate_per_s']):.1f} … {max(r['sweep']['decay_rate_per_s']):.1f} (at "
        f"{r['sweep']['omega_ex_over_omega0'][int(np.argmax(r['sweep']['decay_rate_per_s']))]:.2f})" for r in results])
    row("reduction 1 − σ0/σ at ζ1 scaled ×0.25 / ×1 / ×1.5", [
        " / ".join(f"{100 * s['reduction']:.0f}% (ζ1 {s['zeta1']:.3f})" if s["same_mode"] else "(another mode)"
                   for s in r["damping_scan"] if s["damping_scale"] in (0.25, 1.0, 1.5)) for r in results])
    return "\n".join(lines) + "\n"


def run(out_dir: Path, progress) -> dict:
    import matplotlib.pyplot as plt

    from .jeffcott import model_path as jeffcott_path
    from .turbine import OMEGA0
    from .turbine_variants import model_path as turbine_path

    out_dir.mkdir(parents=True, exist_ok=True)
    results = []
    jeffcott = load_model(jeffcott_path())
    cases = [("Jeffcott rotor", "jeffcott", jeffcott.model.system(), jeffcott.excitation.omega_ex,
              jeffcott.model.omega0, (2, 3), None)]
    for variant, label in (("b", "turbine (variant b, lemon bore)"), ("a", "turbine (variant a, paper's bearing)")):
        turbine = load_model(turbine_path(variant))
        cases.append((label, f"turbine_{variant}", turbine.model.system(OMEGA0), turbine.excitation.omega_ex, OMEGA0,
                      (4, 8, 16, 32), 16))
    for name, tag, system, omega_ex, omega0, sizes, sweep_size in cases:
        with progress(f"mechanism: {name}") as bar:
            results.append(study(name, system, omega_ex, omega0, sizes, sweep_size))
            if bar is not None:
                bar(1.0)
        fig = figure(results[-1])
        write_figure(fig, out_dir / f"fig_mechanism_{tag}.png")
        plt.close(fig)
    markdown = _markdown(results)
    write_json({"cases": results}, out_dir / "mechanism.json")
    write_text(markdown, out_dir / "summary.md")
    return {"cases": results, "markdown": markdown}
