r"""The Table 2 turbine on its two bearing variants, side by side (issue 13 items 1-2; ``docs/turbine.md``).

* variant a, ``data/turbine_paper_bearing.toml``: the paper's bearing as section 4 describes it, a 2-arc
  adjustable bearing with a 50° loaded sector (stiff, high-eccentricity film): a lightly damped 1st vertical
  mode, well damped horizontal modes, but unstable above about 2.9 Ω0, so its run-up ends below that;
* variant b, ``data/turbine.toml``: lemon-bore 2-arc bearings (preload 0.75), stable to 5 Ω0.

For each: Ω0 (steady mid-span |y| peak), the 2nd horizontal critical (steady mid-span |z| peak above 2.5 Ω0),
ζ1 of the 1st vertical mode from the eigenvalue at Ω0 (:math:`\zeta = -\mathrm{Re}\,\lambda/|\lambda|`), the
modes below Ω0 and their damping, the eigenvalue stability threshold and its whirl frequency, and TTMM run-ups
at ε = 0, 0.4, 0.8 (Ω_ex = 2.95 Ω0, the file's ``[runup]``) with the 1st-critical mid-span |y| peak and its
reduction.  The paper's 440 µm is read through the peak's scaling, ≈ 1/ζ1 and linear in the unbalance: the
ζ1 that would give 440 µm at our unbalance, and the unbalance that would give it at our ζ1.
"""

from __future__ import annotations

from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np

from ..analysis.linear.modes import modes
from ..analysis.linear.peaks import peak_in, peak_of
from ..analysis.linear.stability import stability_threshold
from ..analysis.linear.transfer_matrix import unbalance_response
from ..analysis.transient.ttmm import ttmm_run_up
from ..io.model_file import load_model
from ..io.results import write_json, write_text

OMEGA0 = 319.4  # rad/s, the paper's 1st vertical critical
EPSILONS = (0.0, 0.4, 0.8)
FILES = {"a": "turbine_paper_bearing.toml", "b": "turbine.toml"}
FIRST = "1st vertical critical"
PAPER = {"omega0": "319.4", "second": "3.95", "zeta1": "—", "below": "— (horizontal well damped)",
         "threshold": "> 5 Ω0", "peak0": "440", "peak0.4": "390 (−11 %)", "peak0.8": "≈ 220 (≈ −50 %)"}


def model_path(variant: str) -> Path:
    return Path(str(resources.files("antiresonance.data") / FILES[variant]))


def oscillatory_modes(line, speed: float) -> list[dict]:
    """Forward-and-backward oscillatory modes of ``line`` at ``speed``: frequency (rad/s), ζ, and whether the
    mode moves mostly vertically (y) or horizontally (z), ascending in frequency."""
    result = modes(line.system(speed))
    lam = result.eigenvalues
    rows = []
    for k in np.flatnonzero(lam.imag > 1e-6 * np.abs(lam)):
        shape = np.abs(result.shapes[:, k])
        rows.append({"frequency_rad_s": float(lam[k].imag), "damping_ratio": float(-lam[k].real / abs(lam[k])),
                     "direction": "vertical" if shape[0::2].max() >= shape[1::2].max() else "horizontal"})
    return sorted(rows, key=lambda r: r["frequency_rad_s"])


def characterise(line) -> dict:
    """Ω0, the 2nd horizontal critical, ζ1, the modes below Ω0 and the stability threshold of ``line``."""
    speeds = np.arange(0.9 * OMEGA0, 1.1 * OMEGA0, 0.5)
    omega0, peak = peak_in(speeds, unbalance_response(line, speeds, criticals=[]).curves()["midspan_y"], 0, np.inf)
    high = np.arange(2.5 * OMEGA0, 5.0 * OMEGA0, 4.0)
    curves = unbalance_response(line, high, criticals=[]).curves()
    second = peak_in(high, curves["midspan_z"], 0, np.inf)[0]
    rows = oscillatory_modes(line, omega0)
    vertical = [r for r in rows if r["direction"] == "vertical" and abs(r["frequency_rad_s"] / omega0 - 1) < 0.15]
    first = min(vertical, key=lambda r: abs(r["frequency_rad_s"] - omega0))
    below = [r for r in rows if r["frequency_rad_s"] < 0.95 * omega0]
    stability = stability_threshold(line, np.linspace(400.0, 1600.0, 13), n_modes=10)
    return {"omega0_rad_s": omega0, "steady_peak_m": peak, "second_horizontal_over_omega0": second / OMEGA0,
            "zeta1": first["damping_ratio"], "first_mode_rad_s": first["frequency_rad_s"], "modes_below": below,
            "onset_rad_s": stability.onset_speed, "whirl_rad_s": stability.onset_frequency}


def runups(line, spec, omega0: float, progress, known=None, label: str = "") -> dict:
    """{ε: RunUpResult} of TTMM run-ups at :data:`EPSILONS` (``known`` runs are reused)."""
    known = known or {}
    out = {}
    for eps in EPSILONS:
        if eps in known:
            out[eps] = known[eps]
            continue
        with progress(f"TTMM run-up ε = {eps} {label}") as bar:
            out[eps] = ttmm_run_up(line, replace(spec.excitation, eps=eps), spec.runup, spec.control, progress=bar,
                                   criticals=[(FIRST, omega0)])
    return out


def first_peak(result) -> float:
    """1st-critical mid-span |y| peak of a run-up, m (NaN if the run-up did not reach it)."""
    row = peak_of(result.peaks, "midspan_y", FIRST)
    return row["amplitude_m"] if row else float("nan")


def summarise(variant: str, progress, known=None) -> dict:
    spec = load_model(model_path(variant))
    line = spec.model
    data = characterise(line)
    runs = runups(line, spec, data["omega0_rad_s"], progress, known, FILES[variant])
    peaks = {eps: first_peak(r) for eps, r in runs.items()}
    data.update({"file": FILES[variant], "speed_end_rad_s": spec.runup.speed_end,
                 "runup_peaks_m": {str(e): p for e, p in peaks.items()},
                 "runup_messages": {str(e): r.message for e, r in runs.items()},
                 "reductions_percent": {str(e): (1 - peaks[e] / peaks[0.0]) * 100 for e in EPSILONS[1:]},
                 "unbalance_kg_m": line.unbalances[0].magnitude,
                 "zeta1_for_440um": data["zeta1"] * peaks[0.0] / 440e-6,
                 "unbalance_for_440um_kg_m": line.unbalances[0].magnitude * 440e-6 / peaks[0.0]})
    return data


def _modes_text(rows) -> str:
    return ", ".join(f"{r['frequency_rad_s'] / OMEGA0:.2f} Ω0 {r['direction'][0].upper()} ζ {r['damping_ratio']:.3f}"
                     for r in rows) or "none"


def table(results: dict) -> str:
    """Markdown: quantity | paper | variant a | variant b."""
    def both(f):
        return [f(results[v]) for v in ("a", "b")]

    def onset(d):
        if d["onset_rad_s"] is None:
            return "stable to 5 Ω0 (13 speeds 400-1600 rad/s)"
        return (f"{d['onset_rad_s']:.1f} rad/s = {d['onset_rad_s'] / OMEGA0:.2f} Ω0, whirl "
                f"{d['whirl_rad_s']:.0f} rad/s (ratio {d['whirl_rad_s'] / d['onset_rad_s']:.2f})")

    rows = [("model file", "—", *both(lambda d: f"`{d['file']}`")),
            ("Ω0, steady mid-span \\|y\\| peak (rad/s)", PAPER["omega0"], *both(lambda d: f"{d['omega0_rad_s']:.1f}")),
            ("2nd horizontal critical / Ω0 (steady mid-span \\|z\\| peak)", PAPER["second"],
             *both(lambda d: f"{d['second_horizontal_over_omega0']:.2f}")),
            ("ζ1, 1st vertical mode (eigenvalue at Ω0)", PAPER["zeta1"], *both(lambda d: f"{d['zeta1']:.3f}")),
            ("modes below Ω0 (frequency, direction, ζ)", PAPER["below"], *both(lambda d: _modes_text(d["modes_below"]))),
            ("stability threshold (eigenvalues)", PAPER["threshold"], *both(onset)),
            ("run-up end", "5 Ω0", *both(lambda d: f"{d['speed_end_rad_s'] / OMEGA0:.2f} Ω0")),
            ("1st-critical mid-span \\|y\\| peak, ε = 0 (µm)", PAPER["peak0"],
             *both(lambda d: f"{d['runup_peaks_m']['0.0'] * 1e6:.1f}"))]
    for eps, paper in ((0.4, PAPER["peak0.4"]), (0.8, PAPER["peak0.8"])):
        rows.append((f"ε = {eps} (µm, reduction)", paper, *both(
            lambda d: f"{d['runup_peaks_m'][str(eps)] * 1e6:.1f} (−{d['reductions_percent'][str(eps)]:.1f} %)")))
    rows += [("ζ1 that gives 440 µm at our unbalance (peak ∝ 1/ζ1)", "—",
              *both(lambda d: f"{d['zeta1_for_440um']:.4f}")),
             ("unbalance that gives 440 µm at our ζ1 (kg·m; G2.5: 0.0196)", "—",
              *both(lambda d: f"{d['unbalance_for_440um_kg_m']:.3g} ({d['unbalance_for_440um_kg_m'] / d['unbalance_kg_m']:.0f}× G2.5)"))]
    lines = ["| quantity | paper | variant a (paper's bearing) | variant b (lemon bore) |", "|---|---|---|---|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def run(out_dir: Path, progress, known=None) -> dict:
    """Both variants; writes ``variants.md`` and ``variants.json``.  ``known``: {variant: {ε: RunUpResult}}
    already computed (the main reproduction's run-ups of ``turbine.toml``)."""
    known = known or {}
    results = {v: summarise(v, progress, known.get(v)) for v in FILES}
    markdown = "## The two bearing variants (docs/turbine.md)\n\n" + table(results) + "\n"
    write_json(results, out_dir / "variants.json")
    write_text(markdown, out_dir / "variants.md")
    return {"results": results, "markdown": markdown}
