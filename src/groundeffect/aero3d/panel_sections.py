"""Chordwise C_p of a panel solution at a span station, split into upper and lower surfaces
(data for figures; no solving)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from groundeffect.aero3d.panel_kernels import panel_geometry

__all__ = ["StripPressure", "strip_pressure"]


@dataclass(frozen=True)
class StripPressure:
    """C_p of the strip of ``surface`` nearest ``y`` [m] (body axes): ``x_over_c`` (local
    chord fraction of each panel centroid, body axes), ``Cp``, ``upper`` (True on the upper
    surface: body-axes normal with z > 0); ``y`` the strip's mid-span [m]."""

    y: float
    x_over_c: np.ndarray
    Cp: np.ndarray
    upper: np.ndarray


def strip_pressure(solution, *, y: float, surface: int = 0) -> StripPressure:
    """The chordwise C_p at the strip nearest ``y`` on a half model (|y| used)."""
    mesh = solution.system.mesh
    m = mesh.strip_surface == surface
    k = int(np.flatnonzero(m)[np.argmin(np.abs(mesh.strip_y[m] - abs(y)))])
    sel = np.flatnonzero(mesh.strip_index == k)
    body = panel_geometry(mesh.corners[sel])
    c4 = mesh.strip_c4[k]
    chord = mesh.strip_chord[k]
    x_le = c4[0] - 0.25 * chord
    xc = (body.center[:, 0] - x_le) / chord
    return StripPressure(y=float(mesh.strip_y[k]), x_over_c=xc, Cp=solution.Cp[sel],
                         upper=body.n[:, 2] > 0)
