r"""Speed-dependent bearing coefficients: a table over speed, interpolated in between.

A :class:`SpeedTable` is a :class:`~antiresonance.bearings.protocol.Bearing`: the 8 coefficients of one bearing
at N speeds (rad/s, increasing), each entry interpolated in speed by :meth:`SpeedTable.coefficients`, linearly
(``interpolation = "linear"``, the default) or by the shape-preserving piecewise-cubic Hermite interpolant
(``"pchip"``, Fritsch & Carlson, *SIAM J. Numer. Anal.* 17, 1980, :mod:`antiresonance.bearings.pchip`; the
same as SciPy's ``PchipInterpolator``, what ROSS 3.x uses): C¹, through every row, and monotone on every interval where the rows are (no overshoot).  Outside the
tabulated range it raises an :class:`~antiresonance.errors.InputError` naming the bearing and the range, unless
it was built with ``extrapolate = "hold"`` (end values held) or ``"linear"`` (straight on from each end with the
interpolant's end slope: the end interval's for a linear table, PCHIP's end derivative for a PCHIP one, as ROSS
extrapolates).  A one-speed table is constant at every speed (the one-row form of a linear bearing in
shaft-line files); a two-speed PCHIP table is the straight line.

:meth:`SpeedTable.breakpoints`, the piecewise-linear form the compiled run-up kernels interpolate, is the table
itself when linear; a PCHIP table's is its curve sampled on each interval cut in 2, 4, …, :data:`MAX_CUTS` until
the chord is within :data:`BREAKPOINT_TOLERANCE` of the curve at every cut's midpoint (relative to the table's
largest stiffness, or damping, entry; :attr:`SpeedTable.breakpoint_deviation` is what was reached).  Beyond its
ends the breakpoints hold; :meth:`SpeedTable.over` gives the breakpoints that also carry a linear extrapolation
over a run's speed range.  A table from the Reynolds solver
(:func:`~antiresonance.bearings.equilibrium.coefficient_table`) also carries the equilibrium (ε, attitude,
Sommerfeld number, load); a table from rows or sampled from another bearing (:meth:`SpeedTable.sampled`)
leaves them NaN::

    K, C = table.coefficients(700.0)                # 2×2 N/m and N·s/m, y-vertical / z-horizontal

Serialised forms (file access lives in :mod:`antiresonance.io.bearing_table`): an xarray Dataset
(:meth:`to_xarray`, variables ``K``/``C`` over (speed, row, col)) and CSV text (:meth:`to_csv`, one row per
speed: ``speed_rad_s, eccentricity, attitude_deg, sommerfeld, K_yy, K_yz, K_zy, K_zz, C_yy, C_yz, C_zy,
C_zz``, header lines ``# key = value`` with the name, method and load).
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from ..errors import InputError, require
from ..units import to_rpm
from .coefficients import BearingCoefficients

ENTRIES = ("yy", "yz", "zy", "zz")
CSV_COLUMNS = ("speed_rad_s", "eccentricity", "attitude_deg", "sommerfeld",
               *(f"K_{e}" for e in ENTRIES), *(f"C_{e}" for e in ENTRIES))
EXTRAPOLATION = ("error", "hold", "linear")
INTERPOLATION = ("linear", "pchip")
BREAKPOINT_TOLERANCE = 1e-4  # a PCHIP table's breakpoints: chord within this fraction of its largest entry
MAX_CUTS = 64  # at most this many breakpoint intervals per interval of a PCHIP table


def _unknown(n: int) -> np.ndarray:
    return np.full(n, np.nan)


@dataclass(frozen=True, eq=False)
class SpeedTable:
    """Coefficients of one bearing over speed.

    Parameters
    ----------
    speeds : (n,) rad/s, strictly increasing, n ≥ 1 (one speed: constant)
    stiffness, damping : (n, 2, 2) N/m and N·s/m, y-vertical / z-horizontal
    eccentricity, attitude_deg, sommerfeld : (n,) equilibrium ε, attitude angle (degrees) and S (NaN: unknown)
    load : (2,) load vector (W_y, W_z), N (NaN: unknown)
    name, method : str
    extrapolate : {"error", "hold", "linear"}
        Outside the tabulated speeds: raise (default), hold the end values, or go on linearly with the end slopes.
    interpolation : {"linear", "pchip"}
        Between the tabulated speeds: linear (default), or shape-preserving piecewise-cubic Hermite (module
        docstring).
    """

    speeds: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    eccentricity: np.ndarray | None = None
    attitude_deg: np.ndarray | None = None
    sommerfeld: np.ndarray | None = None
    load: np.ndarray | None = None
    name: str = ""
    method: str = "reynolds"
    extrapolate: str = "error"
    interpolation: str = "linear"

    def __post_init__(self) -> None:
        speeds = np.asarray(self.speeds, dtype=float).reshape(-1)
        n = speeds.size
        defaults = {"eccentricity": _unknown(n), "attitude_deg": _unknown(n), "sommerfeld": _unknown(n),
                    "load": _unknown(2)}
        object.__setattr__(self, "speeds", speeds)
        for key in ("stiffness", "damping", "eccentricity", "attitude_deg", "sommerfeld", "load"):
            value = getattr(self, key)
            object.__setattr__(self, key, defaults[key] if value is None else np.asarray(value, dtype=float))
        require(n >= 1 and np.all(np.isfinite(speeds)) and np.all(speeds >= 0) and np.all(np.diff(speeds) > 0),
                "speeds", speeds.tolist()[:5], "need finite speeds ≥ 0 rad/s, strictly increasing")
        for key in ("stiffness", "damping"):
            value = getattr(self, key)
            require(value.shape == (n, 2, 2) and np.all(np.isfinite(value)), key, value.shape,
                    f"must be finite, one 2×2 matrix per speed ({n}, 2, 2)")
        for key in ("eccentricity", "attitude_deg", "sommerfeld"):
            require(getattr(self, key).shape == (n,), key, getattr(self, key).shape, f"must be ({n},)")
        require(self.extrapolate in EXTRAPOLATION, "extrapolate", self.extrapolate,
                f"must be one of {', '.join(EXTRAPOLATION)}")
        require(self.interpolation in INTERPOLATION, "interpolation", self.interpolation,
                f"must be one of {', '.join(INTERPOLATION)}")

    @classmethod
    def from_results(cls, results: list[BearingCoefficients], name: str = "") -> "SpeedTable":
        """A table from per-speed results (sorted by speed)."""
        results = sorted(results, key=lambda r: r.speed)
        return cls(np.array([r.speed for r in results]), np.array([r.stiffness for r in results]),
                   np.array([r.damping for r in results]), np.array([r.eccentricity for r in results]),
                   np.array([math.degrees(r.attitude) for r in results]),
                   np.array([r.sommerfeld for r in results]), results[0].load, name, results[0].method)

    @classmethod
    def from_rows(cls, rows, name: str = "", extrapolate: str = "error",
                  interpolation: str = "linear") -> "SpeedTable":
        """From rows ``[speed, kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]`` (rad/s, N/m, N·s/m), any order."""
        table = np.asarray(rows, dtype=float)
        if table.ndim != 2 or table.shape[1] != 9:
            raise InputError("coefficients", rows, "rows must be [speed, kyy, kyz, kzy, kzz, cyy, cyz, czy, czz]")
        table = table[np.argsort(table[:, 0])]
        return cls(table[:, 0], table[:, 1:5].reshape(-1, 2, 2), table[:, 5:9].reshape(-1, 2, 2), name=name,
                   method="table", extrapolate=extrapolate, interpolation=interpolation)

    @classmethod
    def sampled(cls, bearing, speeds, extrapolate: str = "error") -> "SpeedTable":
        """Any :class:`~antiresonance.bearings.protocol.Bearing` tabulated at ``speeds`` (rad/s)."""
        speeds = np.asarray(speeds, dtype=float)
        pairs = [bearing.coefficients(float(w)) for w in speeds]
        return cls(speeds, np.array([k for k, _ in pairs]), np.array([c for _, c in pairs]),
                   name=bearing.name, method=f"sampled {type(bearing).__name__}", extrapolate=extrapolate)

    def holding(self) -> "SpeedTable":
        """The same table holding its end values outside its speeds."""
        return replace(self, extrapolate="hold")

    @property
    def table_range(self) -> tuple[float, float]:
        """(first, last) tabulated speed, rad/s."""
        return float(self.speeds[0]), float(self.speeds[-1])

    @property
    def speed_range(self) -> tuple[float, float]:
        """Where :meth:`coefficients` answers: the tabulated range, or every speed (one speed, or held)."""
        if self.speeds.size == 1 or self.extrapolate != "error":
            return 0.0, math.inf
        return self.table_range

    @cached_property
    def _flat(self) -> np.ndarray:
        """(n, 8) rows [K (row-major), C (row-major)]."""
        return np.column_stack([self.stiffness.reshape(-1, 4), self.damping.reshape(-1, 4)])

    @cached_property
    def _curve(self):
        """The PCHIP through the rows, (n, 8) over speed (:mod:`antiresonance.bearings.pchip`; None: linear, or
        under 3 speeds)."""
        if self.interpolation != "pchip" or self.speeds.size < 3:
            return None
        from .pchip import Pchip

        return Pchip(self.speeds, self._flat)

    def _inside(self, speeds: np.ndarray) -> np.ndarray:
        """(m, 8) interpolated rows at ``speeds`` within the table (clipped to it: held beyond)."""
        speeds = np.clip(speeds, *self.table_range)
        if self._curve is not None:
            return self._curve(speeds)
        return np.column_stack([np.interp(speeds, self.speeds, column) for column in self._flat.T])

    @cached_property
    def end_slopes(self) -> tuple[np.ndarray, np.ndarray]:
        """(8,) d(row)/d(speed) at the first and last speed, s (``extrapolate = "linear"`` goes on with them):
        PCHIP's derivative there, or the end interval's slope (zero for one speed)."""
        if self.speeds.size == 1:
            return np.zeros(8), np.zeros(8)
        if self._curve is not None:
            return self._curve.slopes[0], self._curve.slopes[-1]
        s, v = self.speeds, self._flat
        return (v[1] - v[0]) / (s[1] - s[0]), (v[-1] - v[-2]) / (s[-1] - s[-2])

    def rows(self, speeds) -> np.ndarray:
        """(m, 8) rows [K, C] (row-major) at ``speeds`` rad/s, extrapolated as the table says (no range check)."""
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        out = self._inside(speeds)
        first, last = self.table_range
        below, above = speeds <= first, speeds >= last
        low, high = self.end_slopes if self.extrapolate == "linear" else (np.zeros(8), np.zeros(8))
        out[below] = self._flat[0] + (speeds[below] - first)[:, None] * low
        out[above] = self._flat[-1] + (speeds[above] - last)[:, None] * high
        return out

    @cached_property
    def _breakpoints(self) -> tuple[np.ndarray, np.ndarray, float]:
        """(speeds, (m, 8) rows, largest deviation) of the piecewise-linear form (module docstring)."""
        if self._curve is None:
            return self.speeds, self._flat, 0.0
        flat = self._flat
        k, c = np.max(np.abs(flat[:, :4])), np.max(np.abs(flat[:, 4:]))
        scale = np.repeat([k if k > 0 else 1.0, c if c > 0 else 1.0], 4)
        speeds, worst = [self.speeds[:1]], 0.0
        for a, b in zip(self.speeds[:-1], self.speeds[1:]):
            cuts = 2
            while True:
                grid = np.linspace(a, b, cuts + 1)
                values = self._curve(grid)
                middle = self._curve(0.5 * (grid[:-1] + grid[1:]))
                error = float(np.max(np.abs(middle - 0.5 * (values[:-1] + values[1:])) / scale))
                if error <= BREAKPOINT_TOLERANCE or cuts >= MAX_CUTS:
                    break
                cuts *= 2
            worst = max(worst, error)
            speeds.append(grid[1:])
        speeds = np.concatenate(speeds)
        values = self._curve(speeds)
        values[[0, -1]] = flat[[0, -1]]
        return speeds, values, worst

    @property
    def breakpoint_deviation(self) -> float:
        """Largest |chord − curve| of :meth:`breakpoints` at the cuts' midpoints over the largest entry (0: linear)."""
        return self._breakpoints[2]

    def breakpoints(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(speeds (m,), K (m, 2, 2), C (m, 2, 2)) of the piecewise-linear form, held beyond its ends (module
        docstring)."""
        speeds, values, _ = self._breakpoints
        return speeds.copy(), values[:, :4].reshape(-1, 2, 2).copy(), values[:, 4:].reshape(-1, 2, 2).copy()

    def over(self, low: float, high: float) -> "SpeedTable":
        """A linear table holding its ends whose rows are :meth:`breakpoints` plus a row at ``low`` and at ``high``
        (rad/s) where they go past the table, at the coefficients there: the form a run-up kernel interpolates,
        exact over [low, high] for every extrapolation this table answers (:class:`InputError` for one it does
        not)."""
        speeds, stiffness, damping = self.breakpoints()
        rows = np.column_stack([speeds, stiffness.reshape(-1, 4), damping.reshape(-1, 4)])
        extra = [w for w in (low, high) if (w < speeds[0] or w > speeds[-1])]
        for w in extra:
            k, c = self.coefficients(w)
            rows = np.vstack([rows, [w, *k.ravel(), *c.ravel()]])
        table = SpeedTable.from_rows(rows, self.name, "hold")
        return replace(table, method=self.method)

    def coefficients(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) at ``speed`` (rad/s), each entry interpolated (linear or PCHIP); outside the table
        :class:`InputError`, the end values held, or linearly extrapolated, as ``extrapolate`` says."""
        low, high = self.speed_range
        if not (math.isfinite(speed) and low <= speed <= high):
            first, last = self.table_range
            raise InputError("speed", speed, f"outside the speed range [{first:g}, {last:g}] rad/s of bearing "
                             f"'{self.name or 'unnamed'}' (extrapolate = 'hold' holds the end values, 'linear' "
                             "extrapolates)")
        values = self.rows([speed])[0]
        return values[:4].reshape(2, 2), values[4:].reshape(2, 2)

    def to_dict(self) -> list[dict]:
        """Per speed, the JSON record of :meth:`BearingCoefficients.to_dict` without the load-frame values."""
        return [{"speed_rad_s": float(w), "eccentricity": float(e), "attitude_deg": float(a), "sommerfeld": float(s),
                 "K": k.tolist(), "C": c.tolist()}
                for w, e, a, s, k, c in zip(self.speeds, self.eccentricity, self.attitude_deg, self.sommerfeld,
                                            self.stiffness, self.damping)]

    def to_xarray(self):
        import xarray as xr

        coords = {"speed": ("speed", self.speeds, {"units": "rad/s"}),
                  "speed_rpm": ("speed", to_rpm(self.speeds), {"units": "rpm"}),
                  "row": ["y", "z"], "col": ["y", "z"]}
        data = {"K": (("speed", "row", "col"), self.stiffness, {"units": "N/m", "long_name": "film stiffness"}),
                "C": (("speed", "row", "col"), self.damping, {"units": "N s/m", "long_name": "film damping"}),
                "eccentricity": ("speed", self.eccentricity, {"units": "1", "long_name": "e/c"}),
                "attitude": ("speed", self.attitude_deg, {"units": "degree"}),
                "sommerfeld": ("speed", self.sommerfeld, {"units": "1", "long_name": "mu N L D / W (R/c)^2"})}
        return xr.Dataset(data, coords=coords, attrs={"analysis": "bearing_speed_table", "name": self.name,
                                                      "method": self.method, "load_N": self.load,
                                                      "frame": "y vertical (up), z horizontal; restoring"})

    @classmethod
    def from_xarray(cls, dataset, extrapolate: str = "error") -> "SpeedTable":
        """The table of a Dataset written by :meth:`to_xarray` (``K``, ``C`` over speed required)."""
        missing = [key for key in ("speed", "K", "C") if key not in dataset.variables]
        if missing:
            raise InputError("bearing table", dataset.attrs.get("name", ""),
                             f"not a bearing speed table: no {', '.join(missing)} (write one with "
                             f"antiresonance bearing --out)")

        def optional(key):
            return dataset[key].values if key in dataset.variables else None

        return cls(dataset["speed"].values, dataset["K"].values, dataset["C"].values, optional("eccentricity"),
                   optional("attitude"), optional("sommerfeld"),
                   np.atleast_1d(dataset.attrs["load_N"]) if "load_N" in dataset.attrs else None,
                   str(dataset.attrs.get("name", "")), str(dataset.attrs.get("method", "")), extrapolate)

    def to_csv(self) -> str:
        out = io.StringIO()
        out.write(f"# name = {self.name}\n# method = {self.method}\n"
                  f"# load_N = {float(self.load[0])!r}, {float(self.load[1])!r}\n")
        out.write(",".join(CSV_COLUMNS) + "\n")
        for row in zip(self.speeds, self.eccentricity, self.attitude_deg, self.sommerfeld,
                       self.stiffness.reshape(-1, 4), self.damping.reshape(-1, 4)):
            values = [*row[:4], *row[4], *row[5]]
            out.write(",".join(repr(float(v)) for v in values) + "\n")
        return out.getvalue()

    @classmethod
    def from_csv(cls, text: str, extrapolate: str = "error") -> "SpeedTable":
        """The table of CSV text written by :meth:`to_csv`."""
        meta, lines = {}, []
        for line in text.splitlines():
            if line.startswith("#"):
                key, _, value = line[1:].partition("=")
                meta[key.strip()] = value.strip()
            elif line.strip():
                lines.append(line)
        if not lines or tuple(lines[0].split(",")) != CSV_COLUMNS:
            raise InputError("bearing table", lines[0] if lines else "", f"CSV header must be {','.join(CSV_COLUMNS)}")
        try:
            data = np.array([[float(v) for v in line.split(",")] for line in lines[1:]], dtype=float)
            load = np.array([float(v) for v in meta.get("load_N", "nan, nan").split(",")])
        except ValueError as error:
            raise InputError("bearing table", str(error), "every CSV entry must be a number") from None
        if data.ndim != 2 or data.shape[1] != len(CSV_COLUMNS):
            raise InputError("bearing table", data.shape, f"need one row of {len(CSV_COLUMNS)} numbers per speed")
        return cls(data[:, 0], data[:, 4:8].reshape(-1, 2, 2), data[:, 8:12].reshape(-1, 2, 2), data[:, 1],
                   data[:, 2], data[:, 3], load, meta.get("name", ""), meta.get("method", ""), extrapolate)
