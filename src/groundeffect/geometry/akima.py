"""Akima's local cubic interpolation (Akima, J. ACM 17 (1970) 589-602), as AVL applies it.

AVL interpolates camber-line slopes with it twice (:mod:`groundeffect.geometry.avl_camber`).
The rule: on each interval the cubic Hermite between the two end points, with the slope at a
point the weighted mean ``(|m4 - m3| m2 + |m2 - m1| m3) / (|m4 - m3| + |m2 - m1|)`` of the chord
slopes m1..m4 of the four intervals around it (the plain mean when both weights are zero);
missing chord slopes beyond the ends are extrapolated linearly (``m[-1] = 2 m[0] - m[1]``, and
so on). Points outside the data use the end interval's cubic. Array shapes: ``x``, ``y`` (n,)
with ``x`` strictly increasing and n >= 2; ``xx`` any shape, returned alike.
"""

from __future__ import annotations

import numpy as np

__all__ = ["akima"]


def akima(x, y, xx) -> tuple[np.ndarray, np.ndarray]:
    """(y, dy/dx) of Akima's interpolant through (``x``, ``y``) at ``xx``."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    xx = np.asarray(xx, dtype=float)
    n = x.size
    if n == 2:  # a straight line
        m = (y[1] - y[0]) / (x[1] - x[0])
        return y[0] + m * (xx - x[0]), np.full_like(xx, m)
    m = np.diff(y) / np.diff(x)
    # chord slopes padded by two on each side (linear extrapolation of the slopes)
    lo1 = 2.0 * m[0] - m[1]
    hi1 = 2.0 * m[-1] - m[-2]
    mp = np.concatenate([[2.0 * lo1 - m[0], lo1], m, [hi1, 2.0 * hi1 - m[-1]]])
    # slope at every data point k from the chord slopes of intervals k-2 .. k+1
    w_left = np.abs(mp[3:] - mp[2:-1])   # |m4 - m3|, weight of m2
    w_right = np.abs(mp[1:-2] - mp[:-3])  # |m2 - m1|, weight of m3
    both = w_left + w_right
    flat = both == 0.0
    wl = np.where(flat, 1.0, w_left)
    wr = np.where(flat, 1.0, w_right)
    t = (wl * mp[1:-2] + wr * mp[2:-1]) / (wl + wr)
    i = np.clip(np.searchsorted(x, xx, side="right") - 1, 0, n - 2)
    h = x[i + 1] - x[i]
    d = xx - x[i]
    p1 = t[i]
    p2 = (3.0 * m[i] - 2.0 * t[i] - t[i + 1]) / h
    p3 = (t[i] + t[i + 1] - 2.0 * m[i]) / (h * h)
    return y[i] + d * (p1 + d * (p2 + d * p3)), p1 + d * (2.0 * p2 + 3.0 * d * p3)
