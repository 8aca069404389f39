"""Test geometries: flat rectangular, tapered and elliptic wings (chord 1 m scale)."""

from __future__ import annotations

import numpy as np

from groundeffect.geometry.planform import (AircraftGeometry, ControlSurface, LiftingSurface,
                                            WingSection)


def rectangular(AR=6.0, c=1.0, n_chord=4, n_span=20, chord_spacing="uniform",
                span_spacing="cosine", controls=(), tail=False):
    s = 0.5 * AR * c
    wing = LiftingSurface("wing", (WingSection(0.0, c, 0.0), WingSection(s, c, 0.0)),
                          controls=tuple(controls), n_chord=n_chord, n_span=n_span,
                          chord_spacing=chord_spacing, span_spacing=span_spacing)
    surfaces = (wing,)
    if tail:
        surfaces += (LiftingSurface(
            "tail", (WingSection(0.0, 0.4 * c, 4.0 * c, 0.3 * c),
                     WingSection(1.0 * c, 0.4 * c, 4.0 * c, 0.3 * c)),
            controls=(ControlSurface("elevator", 0.3, 0.0, 0.0, 1.0 * c),),
            incidence=np.radians(-2.0), n_chord=3, n_span=6),)
    return AircraftGeometry(surfaces, S_ref=AR * c * c, c_ref=c, b_ref=AR * c, x_cg=0.25 * c)


def tapered(AR=8.0, taper=0.4, n_chord=4, n_span=40):
    """Unswept quarter-chord line, root chord 1 m."""
    b = AR * (1.0 + taper) / 2.0
    wing = LiftingSurface("wing", (WingSection(0.0, 1.0, -0.25),
                                   WingSection(b / 2, taper, -0.25 * taper)),
                          n_chord=n_chord, n_span=n_span, chord_spacing="uniform")
    mac, _, _ = wing.mean_aerodynamic_chord()
    return AircraftGeometry((wing,), S_ref=wing.area(), c_ref=mac, b_ref=b, x_cg=0.0)


def elliptic(AR=10.0, n_sections=41, n_chord=4, n_span=60):
    """Elliptic chord c0 cos(theta) at y = s sin(theta), straight quarter-chord line; the tip
    section gets a small chord (a chord must be > 0)."""
    c0 = 1.0
    s = AR * np.pi * c0 / 8.0
    th = np.linspace(0.0, np.pi / 2, n_sections)
    y, c = s * np.sin(th), c0 * np.cos(th)
    c[-1] = 0.05 * c[-2]
    wing = LiftingSurface("wing", tuple(WingSection(float(yy), float(cc), float(-cc / 4))
                                        for yy, cc in zip(y, c)),
                          n_chord=n_chord, n_span=n_span, chord_spacing="uniform")
    return AircraftGeometry((wing,), S_ref=wing.area(), c_ref=c0, b_ref=2 * s, x_cg=0.0)


def circular(n_sections=81, n_chord=8, n_span=40):
    """Circular planform of radius 1 m (A = 4 / pi): chord 2 cos(theta) at y = sin(theta),
    straight mid-chord line; the tip section gets a small chord (a chord must be > 0)."""
    th = np.linspace(0.0, np.pi / 2, n_sections)
    y, c = np.sin(th), 2.0 * np.cos(th)
    c[-1] = 0.02 * c[-2]
    wing = LiftingSurface("wing", tuple(WingSection(float(yy), float(cc), float(-cc / 2))
                                        for yy, cc in zip(y, c)),
                          n_chord=n_chord, n_span=n_span, chord_spacing="uniform")
    return AircraftGeometry((wing,), S_ref=wing.area(), c_ref=1.0, b_ref=2.0, x_cg=0.0)


def lifting_line_rectangular(AR, n_terms=60):
    """Prandtl's lifting line for a flat rectangular wing (a0 = 2 pi), Glauert's Fourier
    series in odd terms collocated at n_terms stations: CL_alpha = pi A A_1 / alpha."""
    n = np.arange(1, 2 * n_terms, 2)
    th = np.linspace(np.pi / 2, 0.0, n_terms + 1)[:-1]
    mu = 2 * np.pi / (4 * AR)  # a0 c / (4 b)
    M = np.sin(np.outer(th, n)) * (mu * n[None, :] + np.sin(th)[:, None])
    A = np.linalg.solve(M, mu * np.sin(th))
    return np.pi * AR * A[0]


def two_strip_horseshoes():
    """Kernel test case: two strips of three chordwise horseshoes each, legs chained through
    ``next_index``, trailing-edge nodes 0.2 m behind the last panels: (a, b, a_next, b_next,
    next_index)."""
    a = np.array([[0.0, 0.2, 1.0], [0.3, 0.2, 0.95], [0.6, 0.2, 0.9],
                  [0.05, 0.7, 1.1], [0.35, 0.7, 1.05], [0.65, 0.7, 1.0]])
    b = a + np.array([0.02, 0.5, 0.01])
    nxt = np.array([1, 2, -1, 4, 5, -1])
    an = np.where((nxt >= 0)[:, None], a[np.maximum(nxt, 0)], a + [0.2, 0.0, -0.03])
    bn = np.where((nxt >= 0)[:, None], b[np.maximum(nxt, 0)], b + [0.2, 0.0, -0.03])
    return a, b, an, bn, nxt
