r"""The rule of the paper and the instability bands of a Floquet map.

The rule (section 3, refs [29-33]) puts the anti-resonance at :math:`\Omega_{ex} = (\omega_j - \omega_i)/n` and
the combination resonances at :math:`(\omega_j + \omega_i)/n`; the principal parametric resonances lie near
:math:`2\omega_k/n`, with :math:`\omega_k` the damped natural frequencies of the unmodulated system.
:func:`instability_bands` lists the unstable Ω_ex intervals of a map with the nearest rule frequency.
"""

from __future__ import annotations

import numpy as np

from ...models.system import RotorSystem
from ..linear.modes import modes
from .maps import DesignMap


def rule_frequencies(system: RotorSystem, orders=(1, 2, 3), n_modes: int | None = None) -> list[dict]:
    """The rule frequencies: (ω_j ∓ ω_i)/n (difference, sum) and 2ω_k/n (principal parametric), rad/s, over
    the lowest ``n_modes`` oscillatory modes (default all: pass the Floquet basis of a large model)."""
    result = modes(system)
    frequencies = result.natural_frequencies()[:n_modes]
    rows = [dict(c, rule=f"(ω{c['mode_j']} {'-' if c['kind'] == 'difference' else '+'} ω{c['mode_i']})/{c['n']}")
            for c in result.candidates(n_modes=len(frequencies), orders=orders)]
    for k, omega in enumerate(frequencies, start=1):
        for n in orders:
            rows.append({"mode_i": k, "mode_j": k, "n": n, "kind": "principal", "omega_ex_rad_s": float(2 * omega / n),
                         "rule": f"2ω{k}/{n}"})
    return rows


def instability_bands(design_map: DesignMap, system: RotorSystem, n_modes: int | None = None) -> list[dict]:
    """Unstable Ω_ex intervals (max Re ρ > 0) at each ε of a Floquet map, with the nearest rule frequency
    (of the lowest ``n_modes`` modes, default all).  When the unmodulated ``system`` is unstable already
    (an eigenvalue with Re λ ≥ 0), a band is that instability, not a parametric one: it is named so
    (``kind`` "unmodulated", ``nearest_rule`` "unstable without the modulation") instead of by a rule."""
    rules = rule_frequencies(system, n_modes=n_modes)
    growth = float(np.max(modes(system).eigenvalues.real))
    bands = []
    for j, eps in enumerate(design_map.eps):
        unstable = design_map.values["max_real"][:, j] > 0
        edges = np.flatnonzero(np.diff(np.concatenate([[0], unstable.astype(int), [0]])))
        for start, stop in zip(edges[::2], edges[1::2]):
            low, high = design_map.omega_ex[start], design_map.omega_ex[stop - 1]
            centre = 0.5 * (low + high)
            nearest = min(rules, key=lambda r: abs(r["omega_ex_rad_s"] - centre))
            if growth >= 0:
                nearest = {"rule": f"unstable without the modulation (largest Re λ {growth:.3g} 1/s)",
                           "kind": "unmodulated", "omega_ex_rad_s": None}
            bands.append({"eps": float(eps), "omega_ex_from_rad_s": float(low), "omega_ex_to_rad_s": float(high),
                          "max_growth_rate_per_s": float(np.max(design_map.values["max_real"][start:stop, j])),
                          "nearest_rule": nearest["rule"], "kind": nearest["kind"],
                          "rule_omega_ex_rad_s": nearest["omega_ex_rad_s"],
                          "unmodulated_max_real_per_s": growth})
    return bands
