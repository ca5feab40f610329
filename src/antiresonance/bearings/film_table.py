r"""The nonlinear film force of a bearing from a table of dimensionless pad forces, for time integration.

A direct Reynolds solve (:class:`~antiresonance.bearings.reynolds.FilmModel`) costs 0.3-13 ms; a run-up needs
millions.  Two exact properties of the discretised film reduce the force of a pad to a function of three
variables, tabulated once per pad shape and grid:

1. **Pad motion is journal motion.** A pad displaced by d along its centre line θ_p adds
   :math:`-d\cos(\theta-\theta_p)` to its film: the same as the journal moved by :math:`d\,(\cos\theta_p,
   \sin\theta_p)`, for that pad alone (pads are solved apart, each with p = 0 at its edges).  So every pad sees
   an *effective* journal position :math:`\mathbf x_k = \mathbf e/c + (d_k/c)\mathbf n_k` and velocity
   :math:`\mathbf v_k = \dot{\mathbf e}/c + (\dot d_k/c)\mathbf n_k`.
2. **The right-hand side is one sinusoid, and the cavitation problem is positively homogeneous.** On the grid
   (face differences of the film, :mod:`antiresonance.solvers.reynolds_kernels`) the right-hand side times ω is
   :math:`X\sin\theta - Y\cos\theta = \rho\sin(\theta-\alpha)` with, in the pad's frame (θ_p turned to 0),
   :math:`X = \omega\sigma(x+\bar\delta) - 2v_z`, :math:`Y = \omega\sigma y + 2v_y` (σ = sin(Δθ/2)/(Δθ/2) the
   grid's factor, δ̄ the lobe offset of the preload).  The complementarity problem p ≥ 0, R(p) ≥ 0, pR(p) = 0
   scales with its right-hand side, so the pad force is :math:`\rho\,G(x, y, \alpha)` exactly.

Hence :math:`\mathbf F = \frac{6\mu R^4}{c^2}\sum_k \mathbf R(\theta_{p,k})\,\rho_k\,G_{s(k)}(\ldots)`: one table
G per pad *shape* (arc, preload, offset, cells, L/D, grid), independent of speed, load, viscosity and clearance,
valid for every journal position, squeeze velocity (pure squeeze at ω = 0 included) and pad displacement and
rate.  The table variables and interpolant are in :mod:`antiresonance.solvers.film_table_kernels`; the 360°
plain bearing uses its rotational symmetry (one φ column).  Its accuracy against direct solves is measured by
:func:`accuracy`, and the table covers the lobe's full-circle film down to ``w_min`` (default 0.02 c): a
journal nearer contact than that stops a run as film contact.

Cavitation: the Reynolds (Swift-Stieber) condition of the direct solver, p ≥ 0 with zero pressure gradient at
rupture; it does not conserve mass at reformation (a JFO/Elrod film would), which matters most for orbits of
large squeeze velocity such as a full oil whip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import require
from ..solvers import film_table_kernels as kernels
from ..solvers import reynolds_kernels
from .geometry import JournalBearing
from .grid import Grid
from .reynolds import FilmModel

W_MIN = 0.02  # thinnest full-circle film (fraction of c) that the table covers
POWER = 2.0  # tabulated: G · w^POWER, w the full-circle film (flattens the growth towards contact)


@dataclass(frozen=True)
class Resolution:
    """Table nodes: ``n_t`` towards contact (geometric in the film w), ``n_phi`` around the lobe centre,
    ``n_alpha`` over the direction of the right-hand side."""

    n_t: int = 32
    n_phi: int = 96
    n_alpha: int = 192

    def __post_init__(self) -> None:
        require(isinstance(self.n_t, int) and self.n_t >= 6, "n_t", self.n_t, "must be an integer ≥ 6")
        for key in ("n_phi", "n_alpha"):
            value = getattr(self, key)
            require(isinstance(value, int) and value >= 8 and value % 2 == 0, key, value,
                    "must be an even integer ≥ 8")


@dataclass(frozen=True, eq=False)
class FilmTable:
    """Tabulated film of ``bearing`` on ``grid`` (module docstring).

    ``shapes`` (n_shapes, 10) the canonical pad shapes, ``pads`` (n_pads, 7) each pad's shape, centre line θ_p,
    static displacement d/c, movable flag, phase (rad), cos θ_p and sin θ_p, ``values`` (n_shapes, n_t, n_phi, n_alpha, 2) the
    tabulated w^p G, ``sweeps`` the projected-SOR sweeps per table line (negative: not converged)."""

    bearing: JournalBearing
    grid: Grid
    resolution: Resolution
    shapes: np.ndarray
    pads: np.ndarray
    values: np.ndarray
    sweeps: np.ndarray
    w_min: float = W_MIN
    power: float = POWER

    @property
    def force_unit(self) -> float:
        """6μR⁴/c², N·s: newtons per unit tabulated force times ρ (1/s)."""
        b = self.bearing
        return 6.0 * b.viscosity * b.radius ** 4 / b.clearance ** 2

    @property
    def movable(self) -> np.ndarray:
        return self.pads[:, kernels.PAD_MOVABLE] > 0

    def evaluate(self, speed: float, position, velocity=(0.0, 0.0), displacement=None, rate=None):
        """(status, thinnest film over c, (F_y, F_z) N) at journal position (m), velocity (m/s), total pad
        displacements (m, default the static ones) and pad rates (m/s, default 0), journal speed ω ≥ 0 (rad/s);
        status is the kernel's (:data:`~antiresonance.solvers.film_table_kernels.STATUS_OUTSIDE` beyond the
        table)."""
        c = self.bearing.clearance
        n = self.pads.shape[0]
        static = self.pads[:, kernels.PAD_STATIC]
        disp = np.zeros(n) if displacement is None else np.asarray(displacement, dtype=float) / c - static
        pad_rate = np.zeros(n) if rate is None else np.asarray(rate, dtype=float) / c
        out, work = np.zeros(2), np.zeros(2)
        e = np.asarray(position, dtype=float) / c
        v = np.asarray(velocity, dtype=float) / c
        status, thinnest, _ = kernels.bearing_force(self.values, self.shapes, self.pads, self.w_min, self.power,
                                                    float(speed), e[0], e[1], v[0], v[1], disp, pad_rate, out, work)
        return status, thinnest, out * self.force_unit

    def force(self, speed: float, position, velocity=(0.0, 0.0), displacement=None, rate=None) -> np.ndarray:
        """Film force (F_y, F_z), N, for the arguments of :meth:`evaluate` (those of :meth:`FilmModel.force
        <antiresonance.bearings.reynolds.FilmModel.force>`).

        Raises :class:`~antiresonance.bearings.reynolds.FilmContact` where a pad's full-circle film is below
        ``w_min`` c (outside the table)."""
        from .reynolds import FilmContact

        status, thinnest, force = self.evaluate(speed, position, velocity, displacement, rate)
        if status != reynolds_kernels.STATUS_OK:
            e = np.asarray(position, dtype=float) / self.bearing.clearance
            raise FilmContact(f"journal at e/c = ({e[0]:.4g}, {e[1]:.4g}) is beyond the film table (a pad's "
                              f"full-circle film below {self.w_min:g} c; thinnest film {thinnest:.3g} c)")
        return force


def _pad_shapes(bearing: JournalBearing, grid: Grid) -> tuple[list[tuple], np.ndarray]:
    """The distinct canonical pad shapes (rows of ``shapes``) and the per-pad rows."""
    c = bearing.clearance
    if bearing.periodic:
        dtheta = 2 * math.pi / grid.n_theta
        shape = (0.0, dtheta, float(grid.n_theta), 1.0, 0.0, _sinc(dtheta), 1.0, 2 * math.pi, 0.0, 2 * math.pi)
        return [shape], np.array([[0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]])
    shapes: list[tuple] = []
    rows = []
    for pad in bearing.pads:
        cells = max(8, math.ceil(grid.n_theta * pad.extent / (2 * math.pi)))
        dtheta = pad.extent / cells
        cp = 1.0 / (1.0 - pad.preload)
        theta0 = -pad.offset * pad.extent
        interior = (cells - 2) * dtheta  # the span of the interior nodes θ_1 … θ_{n−2}
        sector = math.pi + interior if interior < math.pi else 2 * math.pi
        shape = (theta0, dtheta, float(cells + 1), cp, cp - 1.0, _sinc(dtheta), 0.0, pad.extent, theta0 + dtheta,
                 sector)
        if shape not in shapes:
            shapes.append(shape)
        rows.append([shapes.index(shape), pad.centre_line, pad.displacement / c, float(pad.movable), 0.0,
                     math.cos(pad.centre_line), math.sin(pad.centre_line)])
    return shapes, np.array(rows, dtype=float)


def _sinc(dtheta: float) -> float:
    return math.sin(dtheta / 2) / (dtheta / 2)


def build(bearing: JournalBearing, grid: Grid = Grid(), resolution: Resolution = Resolution(),
          tol: float = 1e-9) -> FilmTable:
    """Tabulate ``bearing``'s pads on ``grid`` (n_t × n_phi × n_alpha direct solves per distinct pad shape,
    n_t × n_alpha for the plain bearing; projected SOR to ``tol``, warm-started along α)."""
    shapes, pads = _pad_shapes(bearing, grid)
    n_phi = 1 if bearing.periodic else resolution.n_phi
    values = np.zeros((len(shapes), resolution.n_t, n_phi, resolution.n_alpha, 2))
    sweeps = np.zeros((len(shapes), resolution.n_t, n_phi), dtype=np.int64)
    dz = (bearing.length / bearing.diameter) / grid.n_axial
    for s, shape in enumerate(shapes):
        row = np.array(shape, dtype=float)
        nt = int(row[kernels.SHAPE_NT])
        omega = reynolds_kernels.sor_factor(nt, grid.n_axial, row[kernels.SHAPE_DTHETA], dz, bearing.periodic)
        kernels.build_pad_table(row, grid.n_axial, dz, W_MIN, POWER, resolution.n_t, n_phi, resolution.n_alpha,
                                omega, tol, grid.max_sweeps, grid.cavitation, values[s], sweeps[s])
    return FilmTable(bearing, grid, resolution, np.array(shapes, dtype=float), pads, values, sweeps)


def random_states(table: FilmTable, count: int, seed: int = 0, max_eccentricity: float = 0.95,
                  max_squeeze: float = 0.5, max_pad: float = 0.1) -> list[dict]:
    """``count`` random journal states: position uniform over the disc |e| ≤ ``max_eccentricity`` c, velocity
    uniform over |ė| ≤ ``max_squeeze`` cω, movable pads displaced uniformly within ±``max_pad`` c at rates within
    ±``max_pad`` cω (dimensionless: e/c, ė/(cω), d/c, ḋ/(cω)); states a pad's table does not reach are skipped."""
    rng = np.random.default_rng(seed)
    movable = table.movable
    static = table.pads[:, kernels.PAD_STATIC]
    states = []
    while len(states) < count:
        r, a = max_eccentricity * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
        s, b = max_squeeze * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
        d = static + movable * rng.uniform(-max_pad, max_pad, movable.size)
        rate = movable * rng.uniform(-max_pad, max_pad, movable.size)
        state = {"position": np.array([r * math.cos(a), r * math.sin(a)]),
                 "velocity": np.array([s * math.cos(b), s * math.sin(b)]), "displacement": d, "rate": rate}
        if _inside(table, state):
            states.append(state)
    return states


def _inside(table: FilmTable, state: dict) -> bool:
    """Whether the table reaches ``state`` (dimensionless, evaluated at ω = 1 with c = 1 units)."""
    c = table.bearing.clearance
    status, _, _ = table.evaluate(1.0, state["position"] * c, state["velocity"] * c, state["displacement"] * c,
                                  state["rate"] * c)
    return status == reynolds_kernels.STATUS_OK


def accuracy(table: FilmTable, load: float, speed: float, count: int = 200, seed: int = 0, **ranges) -> dict:
    """The table's force against direct solves on its grid at ``count`` :func:`random_states`.

    The error of a state is |F_table − F_direct| over max(0.01 W, 0.02 |F_direct|) (the acceptance measure:
    within 1 % of the static load ``load`` (N) or 2 % relative, whichever is larger); ≤ 1 passes.
    Returns ``{"states", "speed_rad_s", "load_N", "worst": {...}, "passed", "median_relative_error",
    "max_relative_error", "max_error_over_load"}``."""
    film = FilmModel(table.bearing, table.grid)
    c = table.bearing.clearance
    rows = []
    for state in random_states(table, count, seed, **ranges):
        film.pressure[:] = 0.0
        direct = film.force(speed, state["position"] * c, state["velocity"] * c * speed,
                            state["displacement"] * c, state["rate"] * c * speed)
        tabled = table.force(speed, state["position"] * c, state["velocity"] * c * speed,
                             state["displacement"] * c, state["rate"] * c * speed)
        error = float(np.hypot(*(tabled - direct)))
        size = float(np.hypot(*direct))
        rows.append({"error_N": error, "force_N": size, "measure": error / max(0.01 * load, 0.02 * size),
                     "eccentricity": float(np.hypot(*state["position"])),
                     "squeeze": float(np.hypot(*state["velocity"]))})
    worst = max(rows, key=lambda row: row["measure"])
    relative = np.array([row["error_N"] / max(row["force_N"], 1e-300) for row in rows])
    return {"states": len(rows), "speed_rad_s": speed, "load_N": load, "worst": worst,
            "passed": sum(row["measure"] <= 1.0 for row in rows),
            "median_relative_error": float(np.median(relative)), "max_relative_error": float(relative.max()),
            "max_error_over_load": max(row["error_N"] for row in rows) / load}
