"""AVL's camber-line slopes of a section (the rule for ``.avl`` decks: AFILE, AIRFOIL, NACA).

AVL 3.40 turns a section's airfoil into a table of camber slopes in three steps (read from its
source, ``ainput.f``, ``airutil.f``, ``sgutil.f``, ``spline.f``), and this module follows them:

1. **Mean line** (contours: AFILE files and inline AIRFOIL coordinates). The contour is splined
   in its arc length s, x(s) and z(s) each a cubic spline with zero third derivative at the
   ends (a parabola on each end interval; the contour splits into separate splines at a
   repeated point). The leading edge is the point of the spline where dx/ds = 0 (Newton from
   the first point where x starts to grow). The contour is scaled to unit chord with x = 0 at
   that point and x = 1 at the mean of the first and last points' x (z scaled alike, not
   shifted, not rotated: the file's x axis is the chord line). At 50 cosine-spaced x from 0 to
   1 the upper and lower surfaces are found on the spline (Newton on x(s), each point from the
   one before); the mean line is their average.
2. **Slope table**: 50 points equally spaced over the used range x1 .. x2 of the airfoil (the
   optional ``X1 X2`` after the keyword; 0 .. 1 by default), the slope of the mean line there
   from Akima's interpolant of the 50 mean-line points (NACA 4-digit sections: the analytic
   mean-line slope at those points). The range is then stretched to the section's chord
   (section x/c = 0 .. 1 takes the airfoil's slope at x1 .. x2, not rescaled).
3. **At the lattice's control points**: Akima's interpolant of that table at the control
   point's x/c (:meth:`CamberLine.slope`), then blended between the two sections of the strip
   weighted by chord (:mod:`groundeffect.geometry.lattice`).

Our TOML path keeps its own rule (the mean line halfway between the surfaces, sampled at 41
cosine-spaced points, its slope linear between them): see ``docs/vlm_solver.md`` for the two
rules side by side.
"""

from __future__ import annotations

import numpy as np

from groundeffect.errors import GeometryError
from groundeffect.geometry.akima import akima
from groundeffect.geometry.planform import CamberLine

__all__ = ["AVL_CAMBER_POINTS", "avl_camber_from_contour", "avl_naca4_camber",
           "avl_mean_line", "ContourSpline"]

#: AVL's number of mean-line points and of slope-table points (NIN = MIN(50, IBX)).
AVL_CAMBER_POINTS = 50
#: AVL's Newton tolerances: a step below 1e-5 of the contour's arc length ends the iteration.
_NEWTON_TOL = 1e-5


def _spline_slopes(s: np.ndarray, f: np.ndarray) -> np.ndarray:
    """df/ds at the knots of the C2 cubic spline through (s, f) whose end intervals are
    parabolas (zero third derivative at both ends). Shapes (n,), n >= 2. The tridiagonal
    system is solved by elimination without pivoting, as AVL's TRISOL does (here in numpy, so
    that reading a deck needs no scipy)."""
    n = s.size
    if n == 2:
        return np.full(2, (f[1] - f[0]) / (s[1] - s[0]))
    sub, main, sup, rhs = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    dm, dp = s[1:-1] - s[:-2], s[2:] - s[1:-1]
    sub[1:-1], main[1:-1], sup[1:-1] = dp, 2.0 * (dm + dp), dm
    rhs[1:-1] = 3.0 * ((f[2:] - f[1:-1]) * dm / dp + (f[1:-1] - f[:-2]) * dp / dm)
    # zero third derivative on the end intervals: f'(0) + f'(1) = 2 (f1 - f0) / (s1 - s0)
    main[0], sup[0], rhs[0] = 1.0, 1.0, 2.0 * (f[1] - f[0]) / (s[1] - s[0])
    sub[-1], main[-1], rhs[-1] = 1.0, 1.0, 2.0 * (f[-1] - f[-2]) / (s[-1] - s[-2])
    c, d = np.zeros(n), np.zeros(n)
    c[0], d[0] = sup[0] / main[0], rhs[0] / main[0]
    for k in range(1, n):
        den = main[k] - sub[k] * c[k - 1]
        c[k] = sup[k] / den
        d[k] = (rhs[k] - sub[k] * d[k - 1]) / den
    for k in range(n - 2, -1, -1):
        d[k] -= c[k] * d[k + 1]
    return d


class ContourSpline:
    """x(s), z(s) of a contour (shape (n,) each), s its chord-length arc parameter; split into
    independent splines at repeated points (a corner). Evaluation beyond the ends continues the
    end interval's cubic."""

    def __init__(self, x: np.ndarray, z: np.ndarray):
        x = np.asarray(x, dtype=float)
        z = np.asarray(z, dtype=float)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(z)))])
        if s.size < 3 or s[1] == s[0] or s[-1] == s[-2]:
            raise GeometryError("an airfoil contour needs at least 3 points, the first two and "
                                "the last two distinct")
        xp, zp = np.empty_like(x), np.empty_like(z)
        joints = np.flatnonzero(np.diff(s) == 0.0)  # point j repeats as j + 1
        starts = np.concatenate([[0], joints + 1])
        ends = np.concatenate([joints + 1, [s.size]])
        for a, b in zip(starts, ends):
            if b - a < 2:
                raise GeometryError("an airfoil contour repeats a point twice in a row; "
                                    "remove the duplicate")
            xp[a:b] = _spline_slopes(s[a:b], x[a:b])
            zp[a:b] = _spline_slopes(s[a:b], z[a:b])
        self.s, self.x, self.z, self.xp, self.zp = s, x, z, xp, zp

    def _interval(self, ss: float):
        s = self.s
        i = int(np.clip(np.searchsorted(s, ss, side="right"), 1, s.size - 1))
        h = s[i] - s[i - 1]
        return i, h, (ss - s[i - 1]) / h

    def value(self, ss: float, f: np.ndarray, fp: np.ndarray) -> float:
        i, h, t = self._interval(ss)
        c1 = h * fp[i - 1] - f[i] + f[i - 1]
        c2 = h * fp[i] - f[i] + f[i - 1]
        return float(t * f[i] + (1.0 - t) * f[i - 1] + (t - t * t) * ((1.0 - t) * c1 - t * c2))

    def derivative(self, ss: float, f: np.ndarray, fp: np.ndarray) -> float:
        i, h, t = self._interval(ss)
        c1 = h * fp[i - 1] - f[i] + f[i - 1]
        c2 = h * fp[i] - f[i] + f[i - 1]
        return float((f[i] - f[i - 1] + (1.0 - 4.0 * t + 3.0 * t * t) * c1
                      + t * (3.0 * t - 2.0) * c2) / h)

    def second_derivative(self, ss: float, f: np.ndarray, fp: np.ndarray) -> float:
        i, h, t = self._interval(ss)
        c1 = h * fp[i - 1] - f[i] + f[i - 1]
        c2 = h * fp[i] - f[i] + f[i - 1]
        return float(((6.0 * t - 4.0) * c1 + (6.0 * t - 2.0) * c2) / h**2)

    def leading_edge(self) -> float:
        """s of the leftmost point: dx/ds = 0 by Newton from the first point where x grows."""
        x, s = self.x, self.s
        grow = np.flatnonzero(np.diff(x) > 0.0)
        k = int(grow[0]) if grow.size else x.size - 1
        s_le = s0 = float(s[k])
        span = s[-1] - s[0]
        for _ in range(20):
            curvature = self.second_derivative(s_le, x, self.xp)
            if not (np.isfinite(curvature) and curvature != 0.0):
                break
            step = -self.derivative(s_le, x, self.xp) / curvature
            s_le += step
            if abs(step) / span < _NEWTON_TOL:
                return s_le
        return s0  # AVL keeps the starting point when Newton fails

    def s_at_x(self, s_guess: float, x_target: float) -> float:
        """s where x(s) = ``x_target``, by Newton from ``s_guess`` (the branch it starts on)."""
        ss, span = s_guess, self.s[-1] - self.s[0]
        for _ in range(10):
            slope = self.derivative(ss, self.x, self.xp)
            if not (np.isfinite(slope) and slope != 0.0):
                break
            step = -(self.value(ss, self.x, self.xp) - x_target) / slope
            ss += step
            if abs(step / span) < _NEWTON_TOL:
                break
        return ss


def avl_mean_line(x, z, n: int = AVL_CAMBER_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """AVL's mean line of the contour (``x``, ``z``) (any order, any scale): (x/c, z/c) at
    ``n`` cosine-spaced points, x/c from 0 (the spline's leading edge) to 1 (the mean of the
    end points' x); z/c on the file's own axis, scaled by the chord, not shifted."""
    sp = ContourSpline(x, z)
    s_le = sp.leading_edge()
    x_le = sp.value(s_le, sp.x, sp.xp)
    x_te = 0.5 * (sp.x[0] + sp.x[-1])
    chord = x_te - x_le
    if not chord > 0.0:
        raise GeometryError(f"the airfoil contour's ends (mean x = {x_te:g}) are not aft of its "
                            f"leading edge (x = {x_le:g}); give the contour from the trailing "
                            "edge round to the trailing edge")
    # unit chord, leading edge at x = 0 (the spline's slopes dx/ds, dz/ds are unchanged)
    sp.x, sp.z, sp.s = (sp.x - x_le) / chord, sp.z / chord, sp.s / chord
    s_le /= chord
    xc = 0.5 * (1.0 - np.cos(np.pi * np.arange(n) / (n - 1)))
    zc = np.empty(n)
    zc[0] = sp.value(s_le, sp.z, sp.zp)
    su, sl = s_le - 0.01, s_le + 0.01
    for k in range(1, n):
        su = sp.s_at_x(su, xc[k])
        sl = sp.s_at_x(sl, xc[k])
        zc[k] = 0.5 * (sp.value(su, sp.z, sp.zp) + sp.value(sl, sp.z, sp.zp))
    if not np.all(np.isfinite(zc)):
        raise GeometryError("no mean line found on the airfoil contour (its surfaces could not "
                            "be followed from the leading edge to the trailing edge); give the "
                            "contour from the trailing edge round to the trailing edge")
    return xc, zc


def _range(x_range) -> tuple[float, float]:
    x1, x2 = max(0.0, float(x_range[0])), min(1.0, float(x_range[1]))
    if not x1 < x2:
        raise GeometryError(f"airfoil range X1 X2 = {x_range[0]:g} {x_range[1]:g}: give "
                            "0 <= X1 < X2 <= 1 (the part of the airfoil the section uses)")
    return x1, x2


def _table(x1: float, x2: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(section x/c nodes, airfoil x/c they take their slope from)."""
    u = np.arange(n) / (n - 1)
    return u, x1 + u * (x2 - x1)


def avl_camber_from_contour(x, z, *, x_range=(0.0, 1.0), name: str) -> CamberLine:
    """The camber line AVL makes of a contour (AFILE, AIRFOIL): its slope table (module
    docstring, steps 1-2) and, for heights, the mean line over ``x_range`` stretched to the
    section's chord, from z = 0 at the section's leading edge."""
    x1, x2 = _range(x_range)
    xc, zc = avl_mean_line(x, z)
    u, xa = _table(x1, x2, AVL_CAMBER_POINTS)
    zh, slope = akima(xc, zc, xa)
    return CamberLine(u, (zh - zh[0]) / (x2 - x1), name=name, slope_table=(u, slope))


def avl_naca4_camber(m: float, p: float, *, x_range=(0.0, 1.0), name: str) -> CamberLine:
    """AVL's NACA 4-digit section (max camber ``m`` at x/c = ``p``, fractions of the chord):
    the analytic mean-line slope at the table's 50 points (zero at x = p exactly, as AVL)."""
    x1, x2 = _range(x_range)
    u, xa = _table(x1, x2, AVL_CAMBER_POINTS)
    if m == 0.0:
        slope = np.zeros_like(xa)
        zc = np.zeros_like(xa)
    else:
        fore, aft = xa < p, xa > p
        slope = np.where(fore, 2.0 * m * (p - xa) / p**2,
                         np.where(aft, 2.0 * m * (p - xa) / (1.0 - p)**2, 0.0))
        zc = np.where(xa < p, m * (2.0 * p * xa - xa**2) / p**2,
                      m * ((1.0 - 2.0 * p) + 2.0 * p * xa - xa**2) / (1.0 - p)**2)
    return CamberLine(u, (zc - zc[0]) / (x2 - x1), name=name, slope_table=(u, slope))
