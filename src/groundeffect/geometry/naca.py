"""NACA 4- and 5-digit section definitions (Abbott & von Doenhoff, *Theory of Wing Sections*, 1959).

All lengths are fractions of the chord c. The mean lines are analytic; the thickness is the
standard NACA distribution, with either the classic open trailing edge (last coefficient
-0.1015, a finite trailing-edge thickness of 0.0105 t) or a closed one (-0.1036).

5-digit ``LPQXX``: design lift coefficient 0.15 L, maximum camber at x/c = P/20, Q = 0 for the
standard mean line (Q = 1, the reflexed line, is not supported), XX thickness in percent.
The standard 5-digit line uses the published constants m and k1 (for C_l = 0.3, k1 scaled
linearly with the design C_l), so that the coordinates match the published sections;
:func:`naca5_constants` computes them from their definitions (maximum camber at p; ideal lift
coefficient from thin-airfoil theory) and the tests compare the two.
"""

from __future__ import annotations

import numpy as np

from groundeffect.errors import InputError

THICKNESS_COEFFS_OPEN = (0.2969, -0.1260, -0.3516, 0.2843, -0.1015)
THICKNESS_COEFFS_CLOSED = (0.2969, -0.1260, -0.3516, 0.2843, -0.1036)


def naca_thickness(x, t: float, *, closed_te: bool = True):
    """Half thickness y_t/c at ``x`` = x/c in [0, 1] for maximum thickness ``t`` (fraction of c)."""
    a0, a1, a2, a3, a4 = THICKNESS_COEFFS_CLOSED if closed_te else THICKNESS_COEFFS_OPEN
    x = np.asarray(x, dtype=float)
    return 5.0 * t * (a0 * np.sqrt(np.clip(x, 0.0, None)) + a1 * x + a2 * x**2 + a3 * x**3
                      + a4 * x**4)


def naca4_camber(x, m: float, p: float):
    """NACA 4-digit mean line: (z_c/c, dz_c/dx) at x/c for max camber ``m`` at x/c = ``p``."""
    x = np.asarray(x, dtype=float)
    if m == 0.0:
        return np.zeros_like(x), np.zeros_like(x)
    fore = x < p
    zc = np.where(fore, m / p**2 * (2 * p * x - x**2), m / (1 - p)**2 * ((1 - 2 * p) + 2 * p * x
                                                                          - x**2))
    dz = np.where(fore, 2 * m / p**2 * (p - x), 2 * m / (1 - p)**2 * (p - x))
    return zc, dz


def naca5_constants(design_cl: float, p: float) -> tuple[float, float]:
    """(m, k1) of the standard NACA 5-digit mean line with max camber at ``p`` and ideal C_l.

    m solves dz_c/dx(p) = 0, i.e. 3 p^2 - 6 m p + m^2 (3 - m) = 0 with 0 < m < 1. k1 scales the
    line so that thin-airfoil theory gives C_l = pi A_1 = ``design_cl`` at the ideal angle.
    """
    from scipy.optimize import brentq  # here, so that loading a geometry needs no scipy

    m = brentq(lambda mm: 3 * p**2 - 6 * mm * p + mm**2 * (3 - mm), p, 1.0)
    # Thin-airfoil A_1 = (2/pi) int_0^pi dz/dx cos(theta) dtheta for k1 = 1, by Gauss-Legendre.
    th, w = np.polynomial.legendre.leggauss(64)  # smooth integrand on each piece
    theta_m = np.arccos(1 - 2 * m)
    a1 = 0.0
    for lo, hi in ((0.0, theta_m), (theta_m, np.pi)):
        t = 0.5 * (hi - lo) * th + 0.5 * (hi + lo)
        x = 0.5 * (1 - np.cos(t))
        _, dz = _naca5_line(x, m, 1.0)
        a1 += 0.5 * (hi - lo) * np.sum(w * dz * np.cos(t))
    a1 *= 2.0 / np.pi
    k1 = design_cl / (np.pi * a1)
    return float(m), float(k1)


def _naca5_line(x, m: float, k1: float):
    x = np.asarray(x, dtype=float)
    fore = x < m
    zc = np.where(fore, k1 / 6 * (x**3 - 3 * m * x**2 + m**2 * (3 - m) * x), k1 * m**3 / 6
                  * (1 - x))
    dz = np.where(fore, k1 / 6 * (3 * x**2 - 6 * m * x + m**2 * (3 - m)), -k1 * m**3 / 6)
    return zc, dz


# Published constants of the standard 5-digit mean lines for C_l = 0.3 (Abbott & von Doenhoff):
# p -> (m, k1).
NACA5_TABLE = {0.05: (0.0580, 361.4), 0.10: (0.1260, 51.64), 0.15: (0.2025, 15.957),
               0.20: (0.2900, 6.643), 0.25: (0.3910, 3.230)}


def naca5_camber(x, design_cl: float, p: float):
    """Standard NACA 5-digit mean line (published constants): (z_c/c, dz_c/dx) at x/c."""
    m, k1_03 = NACA5_TABLE[round(p, 2)]
    return _naca5_line(x, m, k1_03 * design_cl / 0.3)


def parse_naca(digits: str):
    """Return ``(camber_fn, t, label)`` for a 4- or 5-digit string; ``camber_fn(x)`` ->
    (z_c, dz_c/dx)."""
    if not digits.isdigit() or len(digits) not in (4, 5):
        raise InputError(f"NACA designation {digits!r} must have 4 or 5 digits, e.g. naca2412 or "
                         "naca23012")
    if len(digits) == 4:
        m, p, t = int(digits[0]) / 100, int(digits[1]) / 10, int(digits[2:]) / 100
        if m > 0 and not 0 < p < 1:
            raise InputError(f"NACA {digits}: cambered 4-digit sections need the second digit "
                             "(max camber position in tenths) between 1 and 9")
        if t <= 0:
            raise InputError(f"NACA {digits}: thickness digits must be > 00")
        return (lambda x: naca4_camber(x, m, p)), t, f"NACA {digits}"
    L, P, Q, t = int(digits[0]), int(digits[1]), int(digits[2]), int(digits[3:]) / 100
    if Q != 0:
        raise InputError(f"NACA {digits}: reflexed 5-digit mean lines (third digit 1) are not "
                         "supported; use the standard line (third digit 0) or a .dat file")
    if not 1 <= P <= 5 or L == 0:
        raise InputError(f"NACA {digits}: 5-digit sections need a first digit >= 1 and a second "
                         "digit 1..5 (max camber at x/c = P/20)")
    if t <= 0:
        raise InputError(f"NACA {digits}: thickness digits must be > 00")
    cl, p = 0.15 * L, P / 20
    return (lambda x: naca5_camber(x, cl, p)), t, f"NACA {digits}"
