"""The paper's studies, end to end: ``antiresonance reproduce NAME --out DIR``.

Each module has ``run(out_dir, progress) -> dict`` writing figures, NetCDF results and ``summary.md`` /
``summary.json`` (quantity | paper | this model | difference) under ``out_dir``.
"""

REPRODUCTIONS = {"jeffcott": "antiresonance.reproduce.jeffcott", "bearings": "antiresonance.reproduce.bearings",
                "turbine": "antiresonance.reproduce.turbine", "mechanism": "antiresonance.reproduce.mechanism",
                "film": "antiresonance.reproduce.film"}
