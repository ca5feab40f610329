r"""Eigenvalues and anti-resonance candidates of the (unmodulated) rotor-bearing system.

The eigenvalues :math:`\lambda = -\zeta\omega_n \pm i\omega_d` of the first-order matrix
(:meth:`RotorSystem.state_matrix`) give the damped natural frequency :math:`\omega_d = |\mathrm{Im}\,\lambda|`
(rad/s) and the damping ratio :math:`\zeta = -\mathrm{Re}\,\lambda/|\lambda|`.  Modal interaction between modes
i and j is expected at the excitation frequencies :math:`\Omega_{ex} = (\omega_j - \omega_i)/n` (difference type)
and :math:`(\omega_j + \omega_i)/n` (sum type), n = 1, 2, 3 (paper section 3, refs [29-33]).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...models.system import RotorSystem

OSCILLATORY = 1e-9  # |Im λ| / |λ| below which a root counts as real (overdamped)


@dataclass(frozen=True, eq=False)
class ModesResult:
    """Eigen-analysis of a system.

    ``eigenvalues`` (2n,) complex, 1/s, sorted by |Im| then Re; ``shapes`` (n, 2n) complex displacement
    parts, each column scaled so its largest entry is 1.
    """

    eigenvalues: np.ndarray
    shapes: np.ndarray
    dof_labels: tuple[str, ...]
    parameters: dict

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies |Im λ|, rad/s."""
        return np.abs(self.eigenvalues.imag)

    @property
    def damping_ratios(self) -> np.ndarray:
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    def oscillatory(self) -> np.ndarray:
        """The eigenvalues of the oscillatory modes, one of each pair (Im λ > 0), ascending in frequency, 1/s."""
        lam = self.eigenvalues
        upper = lam[(lam.imag > OSCILLATORY * np.abs(lam))]
        return upper[np.argsort(upper.imag)]

    def natural_frequencies(self) -> np.ndarray:
        """Distinct damped natural frequencies of the oscillatory modes, ascending (rad/s)."""
        return self.oscillatory().imag

    def candidates(self, n_modes: int = 3, orders: tuple[int, ...] = (1, 2, 3)) -> list[dict]:
        """Candidate excitation frequencies (ω_j ∓ ω_i)/n for the lowest ``n_modes`` oscillatory modes.

        No difference candidate is offered for two modes closer than their half-power bandwidths (ω_j − ω_i ≤
        σ_i + σ_j, σ = −Re λ): they are one resonance (the y and z of a split pair), not two modes to couple,
        and (ω_j − ω_i)/n would be a quasi-static pad motion."""
        upper = self.oscillatory()[:n_modes]
        omegas, decay = upper.imag, -upper.real
        rows = []
        for i in range(len(omegas)):
            for j in range(i + 1, len(omegas)):
                pairs = [("sum", omegas[j] + omegas[i])]
                if omegas[j] - omegas[i] > decay[i] + decay[j]:
                    pairs.insert(0, ("difference", omegas[j] - omegas[i]))
                for kind, value in pairs:
                    for n in orders:
                        rows.append({"mode_i": i + 1, "mode_j": j + 1, "n": n, "kind": kind,
                                     "omega_ex_rad_s": float(value / n)})
        return rows

    def to_dict(self) -> dict:
        rows = []
        for k, lam in enumerate(self.eigenvalues):
            shape = self.shapes[:, k]
            rows.append({
                "real": float(lam.real), "imag": float(lam.imag),
                "frequency_rad_s": float(abs(lam.imag)), "damping_ratio": float(-lam.real / abs(lam)),
                "dominant_dof": self.dof_labels[int(np.argmax(np.abs(shape)))],
                "shape": {label: [float(v.real), float(v.imag)] for label, v in zip(self.dof_labels, shape)},
            })
        return {"eigenvalues": rows, "natural_frequencies_rad_s": self.natural_frequencies().tolist(),
                "candidates": self.candidates(), "parameters": self.parameters}

    def to_xarray(self):
        import xarray as xr

        mode = np.arange(self.eigenvalues.size)
        return xr.Dataset(
            {
                "eigenvalue_real": ("mode", self.eigenvalues.real, {"units": "1/s"}),
                "eigenvalue_imag": ("mode", self.eigenvalues.imag, {"units": "rad/s"}),
                "damping_ratio": ("mode", self.damping_ratios, {"units": "1"}),
                "shape_real": (("dof", "mode"), self.shapes.real, {"units": "1"}),
                "shape_imag": (("dof", "mode"), self.shapes.imag, {"units": "1"}),
            },
            coords={"mode": mode, "dof": list(self.dof_labels)},
            attrs={"analysis": "modes"},
        )


def modes(system: RotorSystem, a_k: float = 1.0, a_c: float = 1.0) -> ModesResult:
    """Eigenvalues and mode shapes, bearing matrices scaled by a_K, a_C (1 = nominal): every eigenvalue, by the
    dense eigensolution of the state matrix."""
    values, vectors = np.linalg.eig(system.state_matrix(a_k, a_c))
    return modes_result(system, values, vectors[: system.n_dof, :])


def modes_result(system: RotorSystem, values: np.ndarray, shapes: np.ndarray) -> ModesResult:
    """The :class:`ModesResult` of eigenvalues ``values`` and their displacement parts ``shapes`` (n_dof, m):
    ordered by |Im λ| then Re λ, each shape scaled to 1 at its largest entry, kept at the output stations."""
    order = np.lexsort((values.real, np.round(np.abs(values.imag), 9)))
    values, shapes = values[order], shapes[:, order]
    scale = shapes[np.argmax(np.abs(shapes), axis=0), np.arange(shapes.shape[1])]
    shapes = shapes / np.where(scale == 0, 1, scale)
    labels = tuple(f"{s.name}_{c}" for s in system.stations for c in ("y", "z"))
    dof_index = [idx for s in system.stations for idx in (s.iy, s.iz)]
    return ModesResult(values, shapes[dof_index, :], labels, dict(system.parameters))


def critical_speeds(system: RotorSystem, merge: float = 0.05) -> np.ndarray:
    """Damped natural frequencies, rad/s, with those within a relative ``merge`` of each other merged.

    For speed-independent coefficients these are the critical speeds of synchronous unbalance excitation.
    """
    omegas = modes(system).natural_frequencies()
    merged: list[list[float]] = []
    for w in omegas:
        if merged and w <= merged[-1][0] * (1 + merge):
            merged[-1].append(w)
        else:
            merged.append([w])
    return np.array([np.mean(group) for group in merged])
