"""The aerodynamic solver behind trim and the derivative tables, as a value: the vortex lattice
(default) or the 3D panel method with thickness.

An :class:`AeroSolver` has ``assemble(geometry, alpha=, H=, control_deflections=)`` ->
system and ``solve_assembled_cases(system, q_hats, control_deflections=)`` -> solutions with
the vortex lattice's coefficient fields (``CL``, ``CD``, ``CDi``, ``Cm``, ``Cm_surface``,
``tail_downwash_angle``, ``control_deflections``). The vortex lattice reuses an assembly for
any deflection (only normals tilt); the panel method re-meshes and re-assembles when a
deflection changes (a thick flap moves its panels).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

__all__ = ["AeroSolver", "vlm_solver", "panel_solver", "solver_for"]


@dataclass(frozen=True)
class AeroSolver:
    """``name`` ('vlm', 'panel'), ``label`` for table sources, and the two functions above."""

    name: str
    label: str
    assemble: Callable[..., Any]
    solve_assembled_cases: Callable[..., list]

    def solve_assembled(self, system, *, q_hat: float = 0.0,
                        control_deflections: Mapping[str, float] | None = None):
        return self.solve_assembled_cases(system, [q_hat],
                                          control_deflections=control_deflections)[0]

    def solve(self, geometry, *, alpha: float, H: float | None, q_hat: float = 0.0,
              control_deflections: Mapping[str, float] | None = None):
        system = self.assemble(geometry, alpha=alpha, H=H,
                               control_deflections=control_deflections)
        return self.solve_assembled(system, q_hat=q_hat, control_deflections=control_deflections)


def _vlm_assemble(geometry, *, alpha, H, control_deflections=None):
    from groundeffect.aero3d import assemble_vlm

    return assemble_vlm(geometry, alpha=alpha, H=H,
                        control_deflections=control_deflections)


def _vlm_cases(system, q_hats, *, control_deflections=None):
    from groundeffect.aero3d import solve_assembled_cases

    return solve_assembled_cases(system, q_hats, control_deflections=control_deflections)


def vlm_solver() -> AeroSolver:
    """The vortex lattice (:func:`groundeffect.aero3d.solve_vlm`)."""
    return AeroSolver("vlm", "vortex lattice", _vlm_assemble, _vlm_cases)


@dataclass(frozen=True)
class PanelAircraftSystem:
    """A panel system of ``geometry`` at (alpha, height) with the control deflections [rad]
    (every control of the geometry, by name) it was meshed with."""

    geometry: Any
    alpha: float
    H: float | None
    deflections: dict
    system: Any


def _deflection_map(geometry, given: Mapping[str, float] | None) -> dict:
    out = {c.name: float(c.deflection) for s in geometry.surfaces for c in s.controls}
    for k, v in (given or {}).items():
        out[k] = float(v)
    return out


def panel_solver(*, n_chord: int | None = None, n_span: int | None = None,
                 base_dir: Path | None = None) -> AeroSolver:
    """The 3D panel method (:func:`groundeffect.aero3d.panel_aircraft.solve_panel_aircraft`)
    with ``n_chord`` panels per section side (default
    :data:`~groundeffect.geometry.panel_mesh.DEFAULT_CHORD_PANELS`), ``n_span`` per half span
    (default: each surface's) and airfoil files relative to ``base_dir``."""

    def assemble(geometry, *, alpha, H, control_deflections=None):
        from groundeffect.aero3d.panel_aircraft import assemble_panel_aircraft
        from groundeffect.geometry.panel_mesh import DEFAULT_CHORD_PANELS

        defl = _deflection_map(geometry, control_deflections)
        system = assemble_panel_aircraft(
            geometry, alpha=alpha, H=H, control_deflections=defl,
            n_chord=DEFAULT_CHORD_PANELS if n_chord is None else n_chord, n_span=n_span,
            base_dir=base_dir)
        return PanelAircraftSystem(geometry, float(alpha), H, defl, system)

    def cases(psys: PanelAircraftSystem, q_hats: Sequence[float], *, control_deflections=None):
        from groundeffect.aero3d.panel_solver import solve_assembled_panel

        defl = _deflection_map(psys.geometry, {**psys.deflections,
                                               **(control_deflections or {})})
        if defl != psys.deflections:
            psys = assemble(psys.geometry, alpha=psys.alpha, H=psys.H,
                            control_deflections=defl)
        return [dataclasses.replace(s, control_deflections=dict(defl))
                for s in solve_assembled_panel(psys.system, q_hats)]

    return AeroSolver("panel", "panel method", assemble, cases)


def solver_for(source: str, *, base_dir: Path | None = None) -> AeroSolver:
    """The solver of a derivative ``--source``: 'vlm' or 'panel'."""
    if source == "panel":
        return panel_solver(base_dir=base_dir)
    return vlm_solver()
