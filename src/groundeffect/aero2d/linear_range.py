"""The end of a section's linear lift range from its inviscid 2D panel solution.

The pressure-difference rule (Valarezo and Chin, 1994): a section nears C_lmax when the
difference between its suction peak and its trailing-edge pressure, Cp_TE - Cp_min, reaches
about 14 at high Reynolds number. This package takes :data:`LINEAR_RANGE_DELTA_CP` = 10 as the
end of the linear range (a choice, below C_lmax: the lift slope bends before the maximum). The
panel method gives NACA 0012 about 13 deg there and 15.6 deg at 14, where the measured
section stalls near 16 deg at Reynolds numbers of millions.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

#: Suction-peak to trailing-edge pressure difference taken as the end of the linear range.
LINEAR_RANGE_DELTA_CP = 10.0


def pressure_difference(solution) -> np.ndarray:
    """Cp_TE - Cp_min of a :class:`~groundeffect.aero2d.section.SectionSolution` per alpha."""
    cp_te = 0.5 * (solution.Cp[:, 0] + solution.Cp[:, -1])
    return cp_te - solution.Cp.min(axis=1)


@lru_cache(maxsize=16)
def section_linear_alpha(airfoil: str, delta_cp: float = LINEAR_RANGE_DELTA_CP) -> float | None:
    """The angle of attack [rad] where the free-air pressure difference of section ``airfoil``
    (a name or a coordinate file) first reaches ``delta_cp``; None if the section cannot be
    loaded or does not reach it below 25 deg."""
    from groundeffect.aero2d.section import solve_section
    from groundeffect.errors import GroundEffectError
    from groundeffect.geometry.airfoil import load_section

    try:
        af = load_section(airfoil)
    except (GroundEffectError, OSError):
        return None
    alphas = np.radians(np.arange(0.0, 25.01, 0.5))
    dcp = pressure_difference(solve_section(af, alphas, n_panels=120))
    above = np.flatnonzero(dcp >= delta_cp)
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return float(alphas[0])
    f = (delta_cp - dcp[k - 1]) / (dcp[k] - dcp[k - 1])
    return float(alphas[k - 1] + f * (alphas[k] - alphas[k - 1]))
