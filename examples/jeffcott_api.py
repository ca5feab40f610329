"""The Python API on the paper's Jeffcott rotor: modes, the design rule, and a run-up with and without
parametric excitation.  Run: ``python examples/jeffcott_api.py [speed_end_rad_s]``."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.linear.peaks import peak_of
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.io.model_file import load_model

spec = load_model(Path(__file__).with_name("jeffcott.toml"))
system = spec.model.system()
omega0 = spec.model.omega0
eig = modes(system)
w = eig.natural_frequencies()
print("damped natural frequencies / Ω0:", ", ".join(f"{v / omega0:.4f}" for v in w))
omega_ex = w[-1] - w[0]  # the difference-type rule (λ2 − λ1)/1
print(f"candidate Ω_ex = λ2 − λ1 = {omega_ex:.1f} rad/s = {omega_ex / omega0:.3f} Ω0")

speed_end = float(sys.argv[1]) if len(sys.argv) > 1 else 2 * omega0
runup = RunUp(0.0, speed_end, spec.runup.acceleration)
for eps in (0.0, 0.8):
    result = run_up(system, replace(spec.excitation, eps=eps, omega_ex=omega_ex), runup)
    disc = peak_of(result.peaks, "disc_y", "mode 1")
    print(f"ε = {eps}: disc vertical 1st-critical peak {disc['amplitude_m'] * 1e6:.1f} µm at "
          f"{disc['speed_rad_s']:.1f} rad/s ({result.message})")
