"""Resource limits that model-file loading shares with the commands (:mod:`antiresonance.commands.guards`),
kept free of the numerical stack so that ``antiresonance --help`` imports nothing heavy."""

from __future__ import annotations

from ..errors import InputError

FILM_CELLS = 2e4  # cells n_theta × n_axial of a Reynolds grid refused unless allow_large (the film_cells limit)
LARGE = "--allow-large"  # the knob that lifts it (commands.guards.KNOB)


def require_film_cells(grid, path: str = "grid", allow_large: bool = False) -> None:
    """Refuse a Reynolds ``grid`` (:class:`~antiresonance.bearings.reynolds.Grid`) of more than :data:`FILM_CELLS`
    cells (``n_theta × n_axial``) before any film is solved, naming the larger of its two keys under ``path``,
    unless ``allow_large``: the bearing command's limit, and a shaft-line geometry bearing's, which is solved when
    its model file is loaded."""
    cells = float(grid.n_theta) * float(grid.n_axial)
    if allow_large or cells <= FILM_CELLS:
        return
    name = "n_theta" if grid.n_theta >= grid.n_axial else "n_axial"
    raise InputError(f"{path}.{name}", getattr(grid, name), f"asks for {cells:.3g} film cells ({grid.n_theta} × "
                                                         f"{grid.n_axial}), above the limit of {FILM_CELLS:.3g}: "
                                                         f"change it or pass {LARGE}")
