"""Sweeps of a section over alpha and height (data for paper Fig. 3 and the docs' tables)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from groundeffect.aero2d.section import DEFAULT_PANELS, solve_section, world_point
from groundeffect.geometry.airfoil import Airfoil
from groundeffect.validation import as_finite_array


@dataclass(frozen=True)
class LiftCurve:
    """CL and Cm against alpha at one height (None: free air).

    ``alpha`` [rad] ``(K,)``; ``CL``, ``Cm_c4``, ``CL_circulation`` ``(K,)``; ``Cm`` ``(K,)``
    about ``moment_reference`` (x/c, z/c in section axes; c/4 by default); ``touches`` ``(K,)``
    True where the contour would touch or cross the ground at that alpha, in which case the
    coefficients there are NaN (not solved: the panel method cannot represent contact).
    """

    name: str
    height_over_chord: Optional[float]
    alpha: np.ndarray
    CL: np.ndarray
    Cm_c4: np.ndarray
    CL_circulation: np.ndarray
    touches: np.ndarray
    Cm: np.ndarray
    moment_reference: tuple[float, float] = (0.25, 0.0)


def lift_curves(airfoil: Airfoil, alpha, heights: Sequence[Optional[float]], *,
                pivot: float = 0.25, n_panels: int = DEFAULT_PANELS,
                moment_reference: tuple[float, float] = (0.25, 0.0)) -> list[LiftCurve]:
    """One :class:`LiftCurve` per height in ``heights`` (h/c of the pivot; None for free air)
    over the angles ``alpha`` [rad]. Conditions where the section would touch the ground are
    marked in ``touches`` and left NaN; every other alpha of a height is solved in one batch."""
    alpha = as_finite_array("alpha", np.atleast_1d(alpha))
    ref = tuple(float(v) for v in as_finite_array("moment_reference", moment_reference))
    af = airfoil.with_closed_trailing_edge().repanel(n_panels)
    curves = []
    for h in heights:
        CL = np.full(alpha.shape, np.nan)
        Cm = np.full(alpha.shape, np.nan)
        CLc = np.full(alpha.shape, np.nan)
        Cmr = np.full(alpha.shape, np.nan)
        if h is None:
            ok = np.ones(alpha.shape, bool)
        else:
            _, zw = world_point(af.x, af.z, alpha, np.full(alpha.shape, float(h)), pivot)
            ok = zw.min(axis=1) > 0.0
        if np.any(ok):
            s = solve_section(af, alpha[ok], height_over_chord=None if h is None else float(h),
                              pivot=pivot, repanel=False)
            CL[ok], Cm[ok], CLc[ok] = s.CL, s.Cm_c4, s.CL_circulation
            Cmr[ok] = s.Cm_about(*ref)
        curves.append(LiftCurve(af.name, None if h is None else float(h), alpha, CL, Cm, CLc,
                                ~ok, Cmr, ref))
    return curves


@dataclass(frozen=True)
class SectionDerivatives:
    """Derivatives of a section's lift curves in ground effect, at the solved points.

    ``h_over_c`` (n_h,) the heights (descending, free air left out), ``alpha`` (n_a,) [rad];
    ``CL``, ``CL_alpha`` [1/rad], ``CL_z``, ``Cm_alpha``, ``Cm_z`` (n_h, n_a) with z = h/c and
    C_m about the quarter chord: central differences inside the grid, one-sided at its edges
    (``numpy.gradient``), NaN where a point or its neighbour is not solved.
    """

    h_over_c: np.ndarray
    alpha: np.ndarray
    CL: np.ndarray
    CL_alpha: np.ndarray
    CL_z: np.ndarray
    Cm_alpha: np.ndarray
    Cm_z: np.ndarray

    def moment_derivatives_about(self, x_cg: float) -> tuple[np.ndarray, np.ndarray]:
        """(C_malpha, C_mz) about the chord point x_cg [fraction of c from the leading edge]
        by the small-angle transfer of the paper's Eq. 6, C_m,cg = C_m,c/4 + C_L (x_cg - 1/4),
        nose up positive (the lift's tilt with alpha is left out: under 1 % at a few
        degrees)."""
        arm = float(x_cg) - 0.25
        return self.Cm_alpha + self.CL_alpha * arm, self.Cm_z + self.CL_z * arm


def section_derivatives(curves: Sequence[LiftCurve]) -> SectionDerivatives:
    """:class:`SectionDerivatives` from :func:`lift_curves` output with at least two heights
    and two angles (free air, if present, is left out)."""
    ground = sorted((c for c in curves if c.height_over_chord is not None),
                    key=lambda c: -c.height_over_chord)
    if len(ground) < 2 or ground[0].alpha.size < 2:
        raise ValueError("section derivatives need at least two heights and two angles")
    h = np.array([c.height_over_chord for c in ground])
    alpha = ground[0].alpha
    CL = np.array([c.CL for c in ground])
    Cm = np.array([c.Cm_c4 for c in ground])
    return SectionDerivatives(h_over_c=h, alpha=alpha, CL=CL,
                              CL_alpha=np.gradient(CL, alpha, axis=1),
                              CL_z=np.gradient(CL, h, axis=0),
                              Cm_alpha=np.gradient(Cm, alpha, axis=1),
                              Cm_z=np.gradient(Cm, h, axis=0))
