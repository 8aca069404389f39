"""Rectangular test wings for the 3D panel method (thick sections)."""

from groundeffect.config.geometry import camber_from_airfoil
from groundeffect.geometry.planform import AircraftGeometry, LiftingSurface, WingSection


def rectangular_wing(aspect_ratio: float, airfoil: str, *, n_span: int = 16,
                     chord: float = 1.0) -> AircraftGeometry:
    """Untwisted rectangular wing of chord 1 m, c.g. and height reference at the quarter
    chord (the 2D section's pivot)."""
    cam = camber_from_airfoil(airfoil)
    half = 0.5 * aspect_ratio * chord
    s = LiftingSurface("wing", (WingSection(0.0, chord, 0.0, camber=cam),
                                WingSection(half, chord, 0.0, camber=cam)), n_span=n_span)
    return AircraftGeometry((s,), S_ref=aspect_ratio * chord ** 2, c_ref=chord,
                            b_ref=aspect_ratio * chord, x_cg=0.25 * chord,
                            height_reference=(0.25 * chord, 0.0))
