"""Where a derivative table comes from: the configuration file's table or the vortex lattice."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

from groundeffect.aircraft import Aircraft
from groundeffect.derivatives.table import DerivativeTable
from groundeffect.derivatives.vlm_table import build_derivative_table, solve_vlm_derivative_set
from groundeffect.errors import InputError

SOURCES = ("paper", "vlm", "panel")


def derivative_table(aircraft: Aircraft, *, source: Optional[str] = None,
                     heights: Optional[list[float]] = None):
    """The derivative table of an aircraft, by ``source``.

    ``"paper"``: the configuration's ``[derivatives]`` table (Table A1 for the default aircraft);
    ``"vlm"``: computed by the vortex lattice from the configuration's geometry; ``"panel"``:
    by the 3D panel method with thickness (same trim and differencing, slower). ``None``: the
    file's table if it has one, else the vortex lattice. ``heights`` (z = H/c_bar) resamples the
    table. Returns ``(table, sets)`` where ``sets`` is a one-element list of DerivativeSet when a
    single height was asked for (a table needs two), else None; with ``source="vlm"`` and a
    single height the table is None (only that height is computed).
    """
    if source is None:
        source = "paper" if aircraft.derivatives is not None else "vlm"
    if source not in SOURCES:
        raise InputError(f"--source {source!r} is unknown; use one of {', '.join(SOURCES)}")
    if source == "paper":
        table = aircraft.derivatives
        if table is None:
            raise InputError("the configuration has no [derivatives] table; use --source vlm "
                             "with a configuration that has geometry")
        if heights is not None:
            sets = [table.at(z) for z in heights]
            if len(sets) == 1:
                return table, sets
            return DerivativeTable.from_sets(sets, method=table.method, source=table.source), None
        return table, None
    from groundeffect.derivatives.aero_solver import solver_for

    base = None if getattr(aircraft, "source", None) is None else Path(aircraft.source).parent
    solver = solver_for(source, base_dir=base)
    if aircraft.geometry is None:
        raise InputError(f"the configuration has no geometry; --source {source} needs [wing] and "
                         "[tail] tables (see docs/configuration.md)")
    if heights is not None and len(heights) == 1:
        # one height: its derivative set, and no table (a table needs two heights)
        return None, [solve_vlm_derivative_set(aircraft, heights[0], solver=solver).set]
    return build_derivative_table(aircraft, heights=heights, solver=solver), None
