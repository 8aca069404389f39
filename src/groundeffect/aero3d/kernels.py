"""Biot–Savart kernels of straight vortex segments, semi-infinite legs and horseshoes, with the
ground image (reflect z, negate circulation) and the left-right image (reflect y).

Array-shape rule: ``points`` (P, 3), vortex end points (S, 3); an *influence* is the velocity
per unit circulation, shape (P, S, 3) [1/m]; multiply by circulation Gamma [m^2/s] for m/s.
A vortex A -> B of positive circulation turns by the right-hand rule about A -> B.

Horseshoe (one per panel j, unit circulation): leg from +infinity along -x to the trailing-edge
node of the left strip edge, along the left edge forward through the nodes ``a_next`` of the
panels behind to ``a``; bound ``a`` -> ``b``; back along the right edge through ``b_next`` to the
trailing edge and to +infinity along +x. The legs' nodes are shared with the panels behind
(``next_index``), so the kernel sums them from the trailing edge forward: per pair it evaluates
three finite segments (bound + one per edge) and, for trailing-edge panels, two semi-infinite
legs, for each of the 1, 2 or 4 copies (real, y-image, ground images). The panel loop reads
per-coordinate arrays and has no branches, so it vectorises (SIMD where the CPU has it); the legs'
running sums along each strip are a second, scalar pass.

Singular core: a point on a segment or on a leg's line (perpendicular distance, or distance
to an end point, below ``core`` [m], default :data:`CORE`) gets zero, not NaN. Horseshoe
legs run from the bound end points to x = +infinity along +x (the ground frame:
parallel to the ground, downstream). The numpy functions are the reference; the numba kernel
:func:`horseshoe_influence` is the fast path of the solver (tested against them).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import njit, prange

__all__ = ["CORE", "segment_influence", "semi_infinite_influence", "horseshoe_influence",
           "horseshoe_influence_reference", "FLOPS_PER_PAIR_COPY"]

#: Default vanishing-core radius [m] (see module docstring); the solver scales it with the
#: configuration (1e-9 of its span).
CORE = 1e-9

#: Floating-point operations per (point, panel, copy), a square root or division counted as
#: one: four nodes (11 each: offset, distance), three segments (42 each: cross product,
#: |r0|^2, the two projections r0 . r, one division, scaling), two masked semi-infinite legs
#: (8 each) and the accumulation (23): 9 divisions or roots in all. Used by the benchmark's
#: flop count.
FLOPS_PER_PAIR_COPY = 209

_INV4PI = 1.0 / (4.0 * math.pi)


def segment_influence(points, a, b, *, core: float = CORE) -> np.ndarray:
    """Velocity (P, S, 3) at ``points`` of unit-circulation segments ``a`` -> ``b``.

    Closed form: |v| = (cos a1 - cos a2) / (4 pi d), d the distance to the segment's line.
    """
    p = np.asarray(points, float)[:, None, :]
    a = np.asarray(a, float)[None, :, :]
    b = np.asarray(b, float)[None, :, :]
    r1, r2, r0 = p - a, p - b, b - a
    cr = np.cross(r1, r2)
    c2 = np.sum(cr * cr, axis=-1)
    n1 = np.linalg.norm(r1, axis=-1)
    n2 = np.linalg.norm(r2, axis=-1)
    l2 = np.sum(r0 * r0, axis=-1)
    bad = (c2 <= core * core * l2) | (n1 <= core) | (n2 <= core)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.sum(r0 * (r1 / n1[..., None] - r2 / n2[..., None]), axis=-1) / c2
    k = np.where(bad, 0.0, k) * _INV4PI
    return k[..., None] * np.where(bad[..., None], 0.0, cr)


def semi_infinite_influence(points, a, direction, *, core: float = CORE,
                            wake_core: float = 0.0) -> np.ndarray:
    """Velocity (P, S, 3) of unit-circulation semi-infinite vortices from ``a`` (S, 3) to
    infinity along unit ``direction`` (3,) or (S, 3).

    |v| = (1 + cos a1) / (4 pi d), a1 the angle at ``a`` between the direction and the point;
    with a finite ``wake_core`` r_c [m]: (1 + cos a1) d / (4 pi (d^2 + r_c^2)) (a Scully-type
    core: the field of a vortex whose vorticity is spread over about r_c).
    """
    p = np.asarray(points, float)[:, None, :]
    a = np.asarray(a, float)[None, :, :]
    d = np.broadcast_to(np.asarray(direction, float), np.shape(a))
    r = p - a
    cr = np.cross(d, r)
    c2 = np.sum(cr * cr, axis=-1)
    nr = np.linalg.norm(r, axis=-1)
    bad = (c2 <= core * core) | (nr <= core)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = (1.0 + np.sum(r * d, axis=-1) / nr) / (c2 + wake_core * wake_core)
    k = np.where(bad, 0.0, k) * _INV4PI
    return k[..., None] * np.where(bad[..., None], 0.0, cr)


def _copies(arrs, mirror_y: bool, ground: bool):
    """(a, b, a_next, b_next, sign) of the horseshoes and their images: the y-image swaps the
    left and right edges (same circulation), the ground image reflects z (circulation negated)."""
    fy = np.array([1.0, -1.0, 1.0])
    fz = np.array([1.0, 1.0, -1.0])
    a, b, an, bn = arrs
    out = [(a, b, an, bn, 1.0)]
    if mirror_y:
        out.append((b * fy, a * fy, bn * fy, an * fy, 1.0))
    if ground:
        out += [(p * fz, q * fz, pn * fz, qn * fz, -s) for p, q, pn, qn, s in out]
    return out


def horseshoe_influence_reference(points, a, b, a_next, b_next, next_index, *,
                                  mirror_y: bool = False, ground: bool = False,
                                  core: float = CORE, wake_core: float = 0.0) -> np.ndarray:
    """Numpy reference of :func:`horseshoe_influence`: (P, S, 3), built leg by leg from
    :func:`segment_influence` and :func:`semi_infinite_influence` (slow; for tests)."""
    x = np.array([1.0, 0.0, 0.0])
    nxt = np.asarray(next_index)
    out = 0.0
    for p, q, pn, qn, s in _copies([np.asarray(v, float) for v in (a, b, a_next, b_next)],
                                   mirror_y, ground):
        v = segment_influence(points, p, q, core=core)
        for j in range(p.shape[0]):
            k = j
            while True:  # walk the legs aft to the trailing edge
                v[:, j] += (segment_influence(points, q[k:k + 1], qn[k:k + 1], core=core)[:, 0]
                            - segment_influence(points, p[k:k + 1], pn[k:k + 1], core=core)[:, 0])
                if nxt[k] < 0:
                    leg = lambda n: semi_infinite_influence(  # noqa: E731
                        points, n[k:k + 1], x, core=core, wake_core=wake_core)[:, 0]
                    v[:, j] += leg(qn) - leg(pn)
                    break
                k = nxt[k]
        out = out + s * v
    return out


@njit(cache=True, fastmath=False, inline="always")
def _seg(r1x, r1y, r1z, n1, r2x, r2y, r2z, n2, cc, core):
    """Unit segment from the node at r1 (= p - start, n1 = |r1|) to the node at r2, without
    1/(4 pi): (r1 x r2) r0 . (r1/n1 - r2/n2) / |r1 x r2|^2, r0 = r1 - r2, written over one
    division, (n2 r0.r1 - n1 r0.r2) / (|r1 x r2|^2 n1 n2); zero inside the core. Without
    branches on arrays, so that the panel loop of the kernel vectorises."""
    cx = r1y * r2z - r1z * r2y
    cy = r1z * r2x - r1x * r2z
    cz = r1x * r2y - r1y * r2x
    c2 = cx * cx + cy * cy + cz * cz
    r0x, r0y, r0z = r1x - r2x, r1y - r2y, r1z - r2z
    l2 = r0x * r0x + r0y * r0y + r0z * r0z
    lim = cc * l2
    ok = (c2 > lim) & (n1 > core) & (n2 > core)
    d1 = r0x * r1x + r0y * r1y + r0z * r1z
    d2 = r0x * r2x + r0y * r2y + r0z * r2z
    k = (d1 * n2 - d2 * n1) / (c2 * n1 * n2 if ok else 1.0)
    k = k if ok else 0.0
    return k * cx, k * cy, k * cz

@njit(cache=True, fastmath=False, inline="always")
def _influence_row(i, points, A, B, AN, BN, last, nxt, mirror_y, ground, core, rw2, tsurf,
                   ssurf, out):
    """Row i of the influence tensor (all panels at point i), written into ``out``."""
    n_s = A.shape[1]
    n_copy = (2 if mirror_y else 1) * (2 if ground else 1)
    cc = core * core
    px, py, pz = points[i, 0], points[i, 1], points[i, 2]
    vx = np.zeros(n_s)
    vy = np.zeros(n_s)
    vz = np.zeros(n_s)
    lx = np.zeros(n_s)
    ly = np.zeros(n_s)
    lz = np.zeros(n_s)
    for c in range(n_copy):
        fy = -1.0 if (mirror_y and c % 2 == 1) else 1.0
        fz = -1.0 if (ground and c >= n_copy // 2) else 1.0
        sign = fy * fz  # each reflection reverses the sense of circulation
        for j in range(n_s):
            # four nodes: a, b, a_next, b_next
            ax, ay, az = px - A[0, j], py - fy * A[1, j], pz - fz * A[2, j]
            bx, by, bz = px - B[0, j], py - fy * B[1, j], pz - fz * B[2, j]
            cx, cy, cz = px - AN[0, j], py - fy * AN[1, j], pz - fz * AN[2, j]
            dx, dy, dz = px - BN[0, j], py - fy * BN[1, j], pz - fz * BN[2, j]
            na = math.sqrt(ax * ax + ay * ay + az * az)
            nb = math.sqrt(bx * bx + by * by + bz * bz)
            nc = math.sqrt(cx * cx + cy * cy + cz * cz)
            nd = math.sqrt(dx * dx + dy * dy + dz * dz)
            u0, v0, w0 = _seg(ax, ay, az, na, bx, by, bz, nb, cc, core)
            u1, v1, w1 = _seg(ax, ay, az, na, cx, cy, cz, nc, cc, core)
            u2, v2, w2 = _seg(bx, by, bz, nb, dx, dy, dz, nd, cc, core)
            # semi-infinite legs along +x from the trailing-edge nodes (last panels)
            sd = dy * dy + dz * dz
            okd = (sd > cc) & (nd > core)
            rc2 = rw2 if ssurf[j] != tsurf[i] else 0.0  # the core acts across surfaces only
            fd = last[j] * (nd + dx) / ((sd + rc2) * nd if okd else 1.0)
            fd = fd if okd else 0.0
            sc = cy * cy + cz * cz
            okc = (sc > cc) & (nc > core)
            fc = last[j] * (nc + cx) / ((sc + rc2) * nc if okc else 1.0)
            fc = fc if okc else 0.0
            vx[j] += sign * u0
            vy[j] += sign * v0
            vz[j] += sign * w0
            lx[j] += sign * (u2 - u1)
            ly[j] += sign * (v2 - v1 - fd * dz + fc * cz)
            lz[j] += sign * (w2 - w1 + fd * dy - fc * cy)
    for j in range(n_s - 1, -1, -1):  # legs: running sums from the trailing edge
        k = nxt[j]
        if k >= 0:
            lx[j] += lx[k]
            ly[j] += ly[k]
            lz[j] += lz[k]
    for j in range(n_s):
        out[i, j, 0] = (vx[j] + lx[j]) * _INV4PI
        out[i, j, 1] = (vy[j] + ly[j]) * _INV4PI
        out[i, j, 2] = (vz[j] + lz[j]) * _INV4PI


@njit(cache=True, fastmath=False)
def _prepare(a, b, an, bn, nxt):
    """Per-coordinate copies (3, S) of the vortex nodes, so that the panel loop vectorises."""
    last = np.empty(a.shape[0])
    for j in range(a.shape[0]):
        last[j] = 1.0 if nxt[j] < 0 else 0.0
    return (np.ascontiguousarray(a.T), np.ascontiguousarray(b.T), np.ascontiguousarray(an.T),
            np.ascontiguousarray(bn.T), last)


@njit(cache=True, fastmath=False, parallel=True)
def _influence_parallel(points, a, b, an, bn, nxt, mirror_y, ground, core, rw2, tsurf, ssurf):
    A, B, AN, BN, last = _prepare(a, b, an, bn, nxt)
    out = np.empty((points.shape[0], a.shape[0], 3))  # every entry is written
    for i in prange(points.shape[0]):
        _influence_row(i, points, A, B, AN, BN, last, nxt, mirror_y, ground, core, rw2, tsurf,
                       ssurf, out)
    return out


#: Below this many (point, panel, copy) evaluations the kernel runs on one thread: for small
#: lattices (the default configuration has 176 unknowns) waking a second thread costs more
#: than it saves, the more so on a loaded machine. The ``parallel=True`` kernel run on one
#: thread is no slower than the same loop compiled without it, so there is no separate serial
#: kernel. ``python benchmarks/bench_vlm.py`` prints assembly times by panel count.
PARALLEL_MIN_WORK = 4_000_000


def horseshoe_influence(points, a, b, a_next, b_next, next_index, *, mirror_y: bool = False,
                        ground: bool = False, core: float = CORE, wake_core: float = 0.0,
                        point_surface=None, panel_surface=None) -> np.ndarray:
    """Velocity (P, S, 3) at ``points`` of unit-circulation horseshoes (see the module
    docstring: legs along the strip edges through ``a_next`` / ``b_next`` to the trailing edge,
    then along +x to infinity), plus their y-images (``mirror_y``, same circulation) and ground
    images (``ground``, z reflected, circulation negated). ``next_index`` (S,) must point aft
    (``next_index[j] > j``, -1 at the trailing edge). ``wake_core`` [m]: finite core radius of
    the free (semi-infinite) legs only, as in :func:`semi_infinite_influence`; 0: none. With
    ``point_surface`` (P,) and ``panel_surface`` (S,) surface indices, the core acts only
    where they differ (a wing's wake on a tail, not on the wing itself)."""
    nxt = np.ascontiguousarray(next_index, dtype=np.int64)
    idx = np.arange(nxt.size)
    if np.any((nxt >= 0) & (nxt <= idx)) or np.any(nxt >= nxt.size):
        raise ValueError("next_index must point to a later panel (or be -1)")
    f = lambda v: np.ascontiguousarray(v, dtype=np.float64)  # noqa: E731
    p = f(points)
    copies = (2 if mirror_y else 1) * (2 if ground else 1)
    if point_surface is None or panel_surface is None:  # the core acts everywhere
        tsurf, ssurf = np.full(p.shape[0], -1, np.int64), np.zeros(nxt.size, np.int64)
    else:
        tsurf = np.ascontiguousarray(point_surface, dtype=np.int64)
        ssurf = np.ascontiguousarray(panel_surface, dtype=np.int64)
    args = (p, f(a), f(b), f(a_next), f(b_next), nxt, bool(mirror_y), bool(ground), float(core),
            float(wake_core) ** 2, tsurf, ssurf)
    if p.shape[0] * nxt.size * copies >= PARALLEL_MIN_WORK:
        return _influence_parallel(*args)
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # this thread's parallel regions only; restored below
    try:
        return _influence_parallel(*args)
    finally:
        numba.set_num_threads(threads)
