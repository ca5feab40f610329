"""Write the paper's Table 2 steam-turbine shaft lines (section 4, figure 8): one rotor, two bearing variants.

The paper gives totals only (mass 5500 kg, equivalent diameter 400 mm, polar moment 250 kg·m², bearing span
3.5 m, E = 210 GPa, two bearings, about 60 segments, "additional masses of blading").  The rotor below uses
nothing else (``docs/turbine.md``, "The Table 2 turbine"):

* a uniform body of about the equivalent diameter (``Variant.body_diameter``) between the two bearings (no necks, journals or
  overhangs: the paper gives none), 60 equal segments, bearing #1 at the first station, #2 at the last;
* the blading as added masses: the mass the body lacks to reach 5500 kg, spread uniformly along the body and
  lumped as the paper lumps its segments (half of each segment's share at each of its two ends), each share a
  thin ring whose radius ``blade_radius()`` makes the total polar moment 250 kg·m² (diametral = polar / 2).

The calibration knob is each variant's ``body_diameter`` (Ω0 = 319.4 rad/s on its bearings); the bearings are Reynolds tables of the Table 2
bearings (``examples/data/*.csv``, each with the command that made it), one model file per variant
(``VARIANTS``).

Run: ``python examples/make_turbine.py`` (rewrites the files of ``VARIANTS`` under examples/ and their
packaged copies under src/antiresonance/data/, which ``antiresonance reproduce turbine`` reads).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
RHO, E = 7850.0, 2.1e11
TOTAL_MASS, POLAR, SPAN = 5500.0, 250.0, 3.5
SEGMENTS = 60                # equal segments over the span ("about 60", paper section 4)
UNBALANCE_G = 2.5            # ISO 21940-11 balance quality grade G2.5, mm/s
MAX_SERVICE_SPEED = 700.0    # rad/s, the paper's nominal speed
OMEGA0 = 319.4               # rad/s, the paper's 1st vertical critical

PAPER_BEARING_RUNUP_END = 2.85 * OMEGA0  # rad/s: variant a is unstable above 2.90 Ω0 (docs/turbine.md)


@dataclass(frozen=True)
class Variant:
    """One model file: the rotor on one pair of bearing tables (``examples/data/``)."""

    title: str
    tables: tuple[str, str]
    bearings: str              # what the bearings are, for the [[bearing]] names
    body_diameter: float       # m, the calibration knob: Ω0 = 319.4 rad/s on these bearings
    speed_end: float           # rad/s, end of the [runup]


VARIANTS = {
    "turbine_paper_bearing.toml": Variant(
        "Table 2 steam turbine on the paper's bearing: 2-arc adjustable, 50° loaded sector (variant a)",
        ("bearing1_sector50.csv", "bearing2_sector50.csv"), "2-arc adjustable, 50° loaded sector, Reynolds",
        0.404, PAPER_BEARING_RUNUP_END),
    "turbine.toml": Variant(
        "Table 2 steam turbine on lemon-bore 2-arc bearings, stable to 5 Ω0 (variant b)",
        ("bearing1_reynolds.csv", "bearing2_reynolds.csv"), "2-arc lemon bore, preload 0.75, Reynolds",
        0.426, 5 * OMEGA0),
}


def body_mass_and_polar(diameter: float) -> tuple[float, float]:
    """Mass (kg) and polar moment (kg·m²) of the bare body of ``diameter`` (m) over the span."""
    mass = RHO * math.pi / 4 * diameter**2 * SPAN
    return mass, mass * diameter**2 / 8


def blade_radius(diameter: float) -> float:
    """Radius of the thin ring each blading share is, m: total polar moment 250 kg·m²."""
    mass, polar = body_mass_and_polar(diameter)
    return math.sqrt((POLAR - polar) / (TOTAL_MASS - mass))


def bearing_rows(path: Path) -> list[list[float]]:
    rows = []
    for line in path.read_text().splitlines():
        if line.startswith("#") or line.startswith("speed"):
            continue
        v = [float(x) for x in line.split(",")]
        rows.append([v[0], *v[4:12]])
    return rows


def command_of(path: Path) -> str:
    """The ``# command = …`` comment a table carries (how to regenerate it), or ''."""
    for line in path.read_text().splitlines():
        if line.startswith("# command"):
            return line.split("=", 1)[1].strip()
    return ""


def clearance_of(table: Path) -> float:
    """The radial (set) clearance, m, of the bearing file a table's ``# command`` was computed from."""
    import tomllib

    source = next(word for word in command_of(table).split() if word.endswith(".toml"))
    return float(tomllib.loads((HERE.parent / source).read_text())["bearing"]["clearance"])


def film_keys(table: Path) -> list[str]:
    """The ``film`` (and ``film_set``) lines naming the bearing file and overrides a table was computed from, for
    ``runup --film nonlinear``."""
    words = command_of(table).split()
    source = next(word for word in words if word.endswith(".toml"))
    sets = [words[k + 1] for k, word in enumerate(words) if word == "--set"]
    lines = [f'film = "{Path(source).name}"   # the geometry the table came from: runup --film nonlinear']
    if sets:
        lines.append("film_set = [" + ", ".join(f'"{s}"' for s in sets) + "]")
    return lines


def toml_text(variant: Variant) -> str:
    diameter = variant.body_diameter
    body_mass, _ = body_mass_and_polar(diameter)
    blading, radius = TOTAL_MASS - body_mass, blade_radius(diameter)
    share = blading / SEGMENTS  # per segment, half at each end
    unbalance = UNBALANCE_G * 1e-3 * TOTAL_MASS / MAX_SERVICE_SPEED  # kg·m (U = G m / Ω)
    out = ["# Steam-turbine shaft line of paper section 4, Table 2 (generated by examples/make_turbine.py;",
           "# every assumption in docs/turbine.md).  SI units; speeds in rad/s.", "",
           "[model]", 'type = "shaft_line"', f'name = "{variant.title}"', "",
           "[rotor]", 'start = "bearing1"', f"youngs_modulus = {E:.4g}", f"density = {RHO}", "gyroscopic = true",
           "nominal_speed = 700.0",
           "# probes: the journals, the quarter points and mid-span (every station is named for its blading)",
           "outputs = [" + ", ".join(f'"{station_name(k)}"' for k in OUTPUTS) + "]", "",
           f"# uniform body Ø{diameter * 1e3:.0f} mm over the {SPAN} m bearing span, {SEGMENTS} equal segments"]
    for k in range(1, SEGMENTS + 1):
        out += ["[[segment]]", f"length = {SPAN / SEGMENTS:.12g}", f"outer_diameter = {diameter:.6g}",
                f'end = "{station_name(k)}"', ""]
    out.append(f"# blading: {blading:.1f} kg spread uniformly along the body, {share:.4g} kg per segment, half at "
               f"each end; thin rings of radius {radius:.4f} m (total polar moment {POLAR} kg·m²)")
    for k in range(SEGMENTS + 1):
        m = share * (0.5 if k in (0, SEGMENTS) else 1.0)
        out += ["[[added_mass]]", f'station = "{station_name(k)}"', f"mass = {m:.8g}", f"polar = {m * radius**2:.8g}",
                f"diametral = {m * radius**2 / 2:.8g}", ""]
    for k, (name, table) in enumerate(zip(("bearing1", "bearing2"), variant.tables), start=1):
        path = HERE / "data" / table
        out += ["[[bearing]]", f'station = "{name}"', f'name = "bearing #{k} ({variant.bearings})"',
                f"clearance = {clearance_of(path):.6g}   # m, radial (set) clearance: a run-up stops at it",
                'extrapolate = "hold"   # outside the tabulated speeds: the end values (the film needs speed)',
                *film_keys(path),
                f"# examples/data/{table}: {command_of(path)}",
                "# [speed rad/s, kyy, kyz, kzy, kzz N/m, cyy, cyz, czy, czz N·s/m]", "coefficients = ["]
        out += ["  [" + ", ".join(f"{v:.6g}" for v in row) + "]," for row in bearing_rows(path)]
        out += ["]", ""]
    out += ["[[unbalance]]  # ISO 21940-11 G2.5 at 700 rad/s: U = G m / Ω", 'station = "midspan"',
            f"magnitude = {unbalance:.6g}", "phase_deg = 0.0", "",
            "[excitation]", "eps = 0.0", f"omega_ex = {2.95 * OMEGA0:.6g}   # 2.95 Ω0", "",
            "[runup]", "speed_start = 0.0", f"speed_end = {variant.speed_end:.6g}   # {variant.speed_end / OMEGA0:.3g} Ω0",
            "acceleration = 10.0", "", "[solver]", "points_per_period = 20.0", ""]
    return "\n".join(out)


OUTPUTS = (0, SEGMENTS // 4, SEGMENTS // 2, 3 * SEGMENTS // 4, SEGMENTS)  # stations recorded by run-ups


def station_name(k: int) -> str:
    """Name of station k (0 … SEGMENTS, from bearing #1) in the generated files."""
    return {0: "bearing1", SEGMENTS // 2: "midspan", SEGMENTS: "bearing2"}.get(k, f"s{k}")


def main() -> int:
    for filename, variant in VARIANTS.items():
        text = toml_text(variant)
        (HERE / filename).write_text(text)
        (HERE.parent / "src" / "antiresonance" / "data" / filename).write_text(text)  # for `reproduce turbine`
        d = variant.body_diameter
        mass, polar = body_mass_and_polar(d)
        print(f"{filename}: body Ø{d * 1e3:.0f} mm {mass:.0f} kg, {polar:.1f} kg m²; blading {TOTAL_MASS - mass:.0f} "
              f"kg on rings of radius {blade_radius(d):.4f} m; {SEGMENTS} segments")
    return 0


if __name__ == "__main__":
    sys.exit(main())
