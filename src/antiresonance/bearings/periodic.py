r"""Time-periodic bearing coefficients per bearing slot: a Fourier table, or one excitation law per bearing.

Two laws implement the run-up and Floquet contract (``kernel_matrices(system)``, ``omega_ex``, the depths) per
:class:`~antiresonance.models.system.BearingSlot` instead of scaling all bearings alike:

* :class:`PeriodicCoefficients`, a Fourier table of K(θ), C(θ) per slot (below);
* :class:`BearingExcitations`, one :class:`~antiresonance.bearings.excitation.Excitation` per slot: slot s's
  matrices are :math:`(1 + \varepsilon_{K,s} w_s(\Omega_{ex}t))K_s`, :math:`(1 + \varepsilon_{C,s}
  w_s(\Omega_{ex}t + \varphi_{C,s}))C_s`, every moving bearing at the same Ω_ex.  With the same law on every
  slot it is the whole-rotor :class:`~antiresonance.bearings.excitation.Excitation`.

For each bearing slot s of a :class:`~antiresonance.models.system.RotorSystem` (where its 2×2 y/z matrices
enter, see :class:`~antiresonance.models.system.BearingSlot`) the coefficients vary with the pad phase
θ = Ω_ex t as a Fourier series about the system's own bearing matrices (which hold the mean):

.. math::

    K_s(\theta) = K_s + \sum_{h=1}^{H} A^K_{s,h}\cos h\theta + B^K_{s,h}\sin h\theta,
    \qquad C_s(\theta)\ \text{likewise}.

The run-up kernel receives one matrix per harmonic term (:math:`\sum_s` of the slot's A or B placed at its
DOFs) with a packed unit waveform (``fourier`` kind, a_h = 1 or b_h = 1), so no compiled code changes.
:meth:`PeriodicCoefficients.from_pad_motion` builds it from a Reynolds pad-motion analysis; its mean
stiffness and damping are what the rotor's bearing matrices should be.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError, require
from ..solvers.waveform import HEADER, pack_term
from .excitation import DIAGONAL, CoefficientWaves, Excitation


@dataclass(frozen=True, eq=False)
class PeriodicCoefficients:
    """Fourier-series variation of the bearing coefficients per slot.

    Parameters
    ----------
    omega_ex : float
        Ω_ex, rad/s.
    stiffness_cos, stiffness_sin, damping_cos, damping_sin : (n_slots, H, 2, 2) arrays
        A_h, B_h of each slot's K (N/m) and C (N·s/m), harmonic 1 first.
    mean_stiffness, mean_damping : (n_slots, 2, 2)
        The slot's mean matrices (used for the depth estimates that set the RK4 step).
    force_cos, force_sin : (n_slots, H, 2) arrays, optional
        A_h, B_h of the force the moving pads induce on the journal (y, z), N; ``None``: left out (the paper's
        model).  Only a shaft line's TTMM run-up applies it.
    """

    omega_ex: float
    stiffness_cos: np.ndarray
    stiffness_sin: np.ndarray
    damping_cos: np.ndarray
    damping_sin: np.ndarray
    mean_stiffness: np.ndarray
    mean_damping: np.ndarray
    phase_c: float = 0.0
    waveform: str = "periodic"
    force_cos: np.ndarray | None = None
    force_sin: np.ndarray | None = None

    def __post_init__(self) -> None:
        require(math.isfinite(self.omega_ex) and self.omega_ex >= 0, "omega_ex", self.omega_ex, "must be ≥ 0 rad/s")
        shape = np.shape(self.stiffness_cos)
        for key in ("stiffness_cos", "stiffness_sin", "damping_cos", "damping_sin"):
            object.__setattr__(self, key, np.asarray(getattr(self, key), dtype=float))
            require(getattr(self, key).shape == shape and len(shape) == 4 and shape[2:] == (2, 2), key,
                    getattr(self, key).shape, f"must be (n_slots, H, 2, 2) like stiffness_cos {shape}")
        for key in ("mean_stiffness", "mean_damping"):
            object.__setattr__(self, key, np.asarray(getattr(self, key), dtype=float))
            require(getattr(self, key).shape == (shape[0], 2, 2), key, getattr(self, key).shape,
                    f"must be ({shape[0]}, 2, 2)")
        require((self.force_cos is None) == (self.force_sin is None), "force_sin", self.force_sin,
                "the induced force needs both its cosine and sine parts")
        for key in ("force_cos", "force_sin"):
            if getattr(self, key) is not None:
                object.__setattr__(self, key, np.asarray(getattr(self, key), dtype=float))
                require(getattr(self, key).shape == shape[:2] + (2,), key, getattr(self, key).shape,
                        f"must be {shape[:2] + (2,)} (n_slots, H, y|z)")

    @classmethod
    def from_pad_motion(cls, results, harmonics: int = 4, induced_force: bool = False) -> "PeriodicCoefficients":
        """One slot per :class:`~antiresonance.bearings.pad_motion.PadMotionResult` (all at the same Ω_ex);
        with ``induced_force`` the force the moving pads induce comes along."""
        omegas = {r.omega_ex for r in results}
        require(len(omegas) == 1, "omega_ex", sorted(omegas), "every bearing must move at the same Ω_ex")
        parts = [(r.harmonics(r.stiffness, harmonics), r.harmonics(r.damping, harmonics)) for r in results]
        force = [r.harmonics(r.force, harmonics) for r in results] if induced_force else None
        return cls(omegas.pop(), np.array([k[0] for k, _ in parts]), np.array([k[1] for k, _ in parts]),
                   np.array([c[0] for _, c in parts]), np.array([c[1] for _, c in parts]),
                   np.array([r.mean_stiffness for r in results]), np.array([r.mean_damping for r in results]),
                   force_cos=None if force is None else np.array([f[0] for f in force]),
                   force_sin=None if force is None else np.array([f[1] for f in force]))

    def scaled(self, factor: float) -> "PeriodicCoefficients":
        """This table with every harmonic (the variation about the mean, and the induced force: both first
        order in the pad amplitude) multiplied by ``factor``."""
        keys = ("stiffness_cos", "stiffness_sin", "damping_cos", "damping_sin") + (
            ("force_cos", "force_sin") if self.induces_force else ())
        return replace(self, **{key: factor * getattr(self, key) for key in keys})

    def at_depth(self, eps: float) -> "PeriodicCoefficients":
        """This table scaled to the stiffness depth bound :attr:`eps` = ``eps``."""
        return self.scaled(_depth_factor(eps, self.eps, "a pad-motion table"))

    def at_frequency(self, omega_ex: float) -> "PeriodicCoefficients":
        return replace(self, omega_ex=float(omega_ex))

    @property
    def harmonics(self) -> int:
        """H, the number of harmonics of the table (what the step rule resolves)."""
        return self.stiffness_cos.shape[1]

    def _depth(self, cos, sin, mean) -> float:
        amplitude = np.sqrt(cos ** 2 + sin ** 2).sum(axis=1)  # bound on |Σ_h| per entry
        scale = np.abs(mean).max(axis=(1, 2))[:, None, None]
        return float(np.max(amplitude / np.where(scale > 0, scale, np.inf)))

    @property
    def eps(self) -> float:
        """Bound on the relative stiffness variation (max over slots of Σ_h |A_h, B_h| / max |K̄|)."""
        return self._depth(self.stiffness_cos, self.stiffness_sin, self.mean_stiffness)

    @property
    def eps_damping(self) -> float:
        return self._depth(self.damping_cos, self.damping_sin, self.mean_damping)

    @property
    def active(self) -> bool:
        return self.omega_ex > 0 and (self.eps > 0 or self.eps_damping > 0)

    @property
    def induces_force(self) -> bool:
        """Whether the table carries the force the moving pads induce (applied by the TTMM run-up only)."""
        return self.force_cos is not None

    def coefficient_waves(self, n_bearings: int) -> CoefficientWaves:
        r"""The table on a shaft line's bearings (slot b = bearing b) as the TTMM kernel takes it.

        The line's bearings change with speed and the table holds one speed's variation, so each entry's
        variation is carried relative to the slot's mean diagonal coefficients of its row and column
        (:math:`\Delta K_{ij}/\sqrt{\bar K_{ii}\bar K_{jj}}`, likewise C; the induced force in y over
        :math:`\bar K_{yy}`, in z over :math:`\bar K_{zz}`) and scaled with the line's own diagonal coefficients
        at Ω: exact at the table's speed, elsewhere the same relative modulation of each direction's film
        stiffness and damping.  The mean of the table (the static coefficients plus a shift of second order in
        the pad amplitude) is the line's own."""
        require(n_bearings == self.stiffness_cos.shape[0], "bearings", n_bearings,
                f"the line has {n_bearings} bearings, the table {self.stiffness_cos.shape[0]} slots")
        active = 1.0 if self.omega_ex > 0 else 0.0
        waves, row = [], np.empty((n_bearings, 8), dtype=np.int64)
        force = -np.ones((n_bearings, 2), dtype=np.int64)
        parts = ((0, self.stiffness_cos, self.stiffness_sin, self.mean_stiffness, "mean_stiffness"),
                 (4, self.damping_cos, self.damping_sin, self.mean_damping, "mean_damping"))
        for b in range(n_bearings):
            for first, cos, sin, mean, key in parts:
                diagonal = np.diag(mean[b])
                require(bool(np.all(diagonal > 0)), key, diagonal.tolist(),
                        f"slot {b}'s mean diagonal coefficients must be > 0 (they scale the variation)")
                for c in range(4):  # yy, yz, zy, zz
                    i, j = divmod(c, 2)
                    reference = np.sqrt(diagonal[i] * diagonal[j])
                    row[b, first + c] = len(waves)
                    waves.append(pack_term("fourier", active, 0.0, cos[b, :, i, j] / reference,
                                           sin[b, :, i, j] / reference))
            if self.force_cos is not None:
                for d in range(2):
                    force[b, d] = len(waves)
                    stiffness = self.mean_stiffness[b, d, d]
                    waves.append(pack_term("fourier", active, 0.0, self.force_cos[b, :, d] / stiffness,
                                           self.force_sin[b, :, d] / stiffness))
        return CoefficientWaves(np.array(waves), row, np.tile(DIAGONAL, (n_bearings, 1, 1)), force)

    def kernel_matrices(self, system) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        r"""(K terms (2H, n, n), waveform rows, C terms, waveform rows) for the run-up kernel and the Floquet
        analysis, each entry's variation scaled with the system's own diagonal bearing coefficients as
        :meth:`coefficient_waves` does (:math:`\Delta K_{ij}\sqrt{K_{ii}K_{jj}/\bar K_{ii}\bar K_{jj}}`, K the
        system's, K̄ the table's mean): the table as it is at its own speed, and the same relative modulation
        on a system assembled at another speed."""
        slots = system.bearing_slots
        require(len(slots) == self.stiffness_cos.shape[0], "bearing_slots", len(slots),
                f"the system has {len(slots)} bearing slots, the table {self.stiffness_cos.shape[0]}")
        scale_k = _slot_scales(system, system.bearing_stiffness, self.mean_stiffness, "mean_stiffness")
        scale_c = _slot_scales(system, system.bearing_damping, self.mean_damping, "mean_damping")
        h_count = self.harmonics
        waves, k_terms, c_terms = [], [], []
        for h in range(h_count):
            for kind, k_part, c_part in (("cos", self.stiffness_cos, self.damping_cos),
                                         ("sin", self.stiffness_sin, self.damping_sin)):
                unit = np.zeros(h_count)
                unit[h] = 1.0
                waves.append(pack_term("fourier", 1.0 if self.omega_ex > 0 else 0.0, 0.0,
                                       unit if kind == "cos" else np.zeros(h_count),
                                       unit if kind == "sin" else np.zeros(h_count)))
                k_terms.append(system.place_bearings(k_part[:, h] * scale_k))
                c_terms.append(system.place_bearings(c_part[:, h] * scale_c))
        rows = np.array(waves)
        return np.array(k_terms), rows, np.array(c_terms), rows.copy()


@dataclass(frozen=True)
class BearingExcitations:
    """One :class:`Excitation` per bearing slot, in the order of the system's ``bearing_slots`` (module
    docstring).  Every active law has the same Ω_ex."""

    laws: tuple[Excitation, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "laws", tuple(self.laws))
        require(len(self.laws) >= 1 and all(isinstance(law, Excitation) for law in self.laws), "laws",
                len(self.laws), "need one Excitation per bearing slot")
        omegas = {law.omega_ex for law in self.laws if law.active}
        if len(omegas) > 1:
            k = next(k for k, law in enumerate(self.laws) if law.active and law.omega_ex != min(omegas))
            raise InputError(f"[{k}].excitation.omega_ex", self.laws[k].omega_ex,
                             f"every moving bearing moves at the same Ω_ex (another moves at {min(omegas):g} "
                             f"rad/s)")

    @classmethod
    def of(cls, laws) -> "BearingExcitations":
        return cls(tuple(laws))

    def scaled(self, factor: float) -> "BearingExcitations":
        """Every bearing's depths ε_K and ε_C multiplied by ``factor`` (their ratios to each other kept)."""
        return BearingExcitations(tuple(law.scaled(factor) for law in self.laws))

    def at_depth(self, eps: float) -> "BearingExcitations":
        """Every bearing's law scaled alike so that the deepest ε_K is ``eps`` (each bearing's ε_C/ε_K kept)."""
        return self.scaled(_depth_factor(eps, self.eps, "per-bearing excitation"))

    def at_frequency(self, omega_ex: float) -> "BearingExcitations":
        """Every bearing moving at Ω_ex = ``omega_ex`` (rad/s)."""
        return BearingExcitations(tuple(law.at_frequency(omega_ex) for law in self.laws))

    @property
    def _moving(self) -> tuple[Excitation, ...]:
        return tuple(law for law in self.laws if law.active)

    @property
    def active(self) -> bool:
        return bool(self._moving)

    @property
    def omega_ex(self) -> float:
        """The common Ω_ex of the moving bearings, rad/s (0 when none moves)."""
        return self._moving[0].omega_ex if self._moving else 0.0

    @property
    def eps(self) -> float:
        """Largest stiffness depth over the bearings (bounds the step rules)."""
        return max(law.eps for law in self.laws)

    @property
    def eps_damping(self) -> float:
        return max(law.eps_damping for law in self.laws)

    @property
    def eps_c(self) -> float:
        return self.eps_damping

    @property
    def phase_c(self) -> float:
        return self._moving[0].phase_c if self._moving else 0.0

    @property
    def waveform(self) -> str:
        kinds = {law.waveform for law in self._moving}
        return kinds.pop() if len(kinds) == 1 else "per_bearing"

    @property
    def harmonics(self) -> int:
        """H, the most harmonics of any bearing's waveform (what the step rule resolves)."""
        return max(law.harmonics for law in self.laws)

    def kernel_terms(self) -> tuple[np.ndarray, np.ndarray]:
        """Packed waveform rows ``(stiffness rows, damping rows)``, (n_slots, 4 + 2H) each: slot s's K × (1 +
        g_K,s), C × (1 + g_C,s) (as :meth:`Excitation.kernel_terms`, one row per slot)."""
        width = HEADER + 2 * self.harmonics
        rows = np.zeros((2, len(self.laws), width))
        for s, law in enumerate(self.laws):
            for kind, term in enumerate(law.kernel_terms()):
                rows[kind, s, : term.shape[1]] = term[0]
        return rows[0], rows[1]

    induces_force = False

    def coefficient_waves(self, n_bearings: int) -> CoefficientWaves:
        """Bearing b's own law (the TTMM kernel's form)."""
        require(n_bearings == len(self.laws), "bearings", n_bearings,
                f"the line has {n_bearings} bearings, the excitation {len(self.laws)} laws")
        return CoefficientWaves.per_bearing(*self.kernel_terms(), n_bearings)

    def kernel_matrices(self, system) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(K terms (n_slots, n, n), waveform rows, C terms, waveform rows): slot s's own bearing matrices
        (read from the system's assembled bearing matrices at its DOFs) with its law's rows."""
        slots = system.bearing_slots
        require(len(slots) == len(self.laws), "bearing_slots", len(slots),
                f"the system has {len(slots)} bearing slots, the excitation {len(self.laws)} laws")
        require(len({(s.iy, s.iz) for s in slots}) == len(slots), "bearing_slots", [s.name for s in slots],
                "per-bearing excitation needs one bearing per station")
        wave_k, wave_c = self.kernel_terms()
        k_terms, c_terms = [], []
        for s, slot in enumerate(slots):
            index = np.ix_([slot.iy, slot.iz], [slot.iy, slot.iz])
            unit = [np.zeros((2, 2))] * len(slots)
            for matrices, out in ((system.bearing_stiffness, k_terms), (system.bearing_damping, c_terms)):
                unit[s] = matrices[index] / slot.count
                out.append(system.place_bearings(unit))
        return np.array(k_terms), wave_k, np.array(c_terms), wave_c


def _slot_scales(system, matrix: np.ndarray, mean: np.ndarray, key: str) -> np.ndarray:
    r"""(n_slots, 2, 2) factors :math:`\sqrt{d_i d_j/(\bar d_i \bar d_j)}`: d the diagonal of each slot's own 2×2
    block of the system's bearing ``matrix`` (over its count), d̄ that of the table's ``mean`` (exactly 1 where
    they are equal)."""
    out = np.empty((len(system.bearing_slots), 2, 2))
    for s, slot in enumerate(system.bearing_slots):
        index = [slot.iy, slot.iz]
        own = np.diag(matrix[np.ix_(index, index)]) / slot.count
        reference = np.diag(mean[s])
        require(bool(np.all(reference > 0)) and bool(np.all(own > 0)), key, reference.tolist(),
                f"slot {s}'s mean diagonal coefficients and the system's ({own.tolist()}) must be > 0 (they scale "
                "the variation)")
        out[s] = np.sqrt(np.outer(own, own) / np.outer(reference, reference))
    return out


def _depth_factor(eps: float, template: float, what: str) -> float:
    """The factor taking a law of depth ``template`` to depth ``eps``; a law of depth 0 has nothing to scale."""
    require(math.isfinite(eps) and 0 <= eps < 1, "eps", eps, "must be in [0, 1)")
    if eps == 0:
        return 0.0
    require(template > 0, "excitation.eps", template,
            f"{what} with every depth ε = 0 has no shape to scale to ε = {eps:g}: give one bearing ε > 0 "
            "(its [bearing.excitation] eps)")
    return eps / template
