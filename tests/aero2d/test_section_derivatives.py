"""Height derivatives of a section's lift curves (the section claims of the report)."""

from __future__ import annotations

import numpy as np
import pytest

from groundeffect.aero2d.sweeps import lift_curves, section_derivatives
from groundeffect.geometry.airfoil import load_section


@pytest.fixture(scope="module")
def curves():
    return lift_curves(load_section("clarky"), np.radians([0.0, 2.0, 4.0]), (None, 0.5, 0.3, 0.2))


def test_central_differences_inside_the_grid(curves):
    d = section_derivatives(curves)
    assert d.h_over_c.tolist() == [0.5, 0.3, 0.2]         # free air left out, descending
    c5, c3, c2 = curves[1], curves[2], curves[3]
    # at h/c = 0.3 (inside, uneven grid): the slope of the parabola through the three heights
    for k in range(3):
        parabola = np.polyfit([0.5, 0.3, 0.2], [c5.CL[k], c3.CL[k], c2.CL[k]], 2)
        assert d.CL_z[1, k] == pytest.approx(np.polyval(np.polyder(parabola), 0.3), rel=1e-9)
    np.testing.assert_allclose(d.CL_alpha[1, 1], (c3.CL[2] - c3.CL[0]) / np.radians(4.0),
                               rtol=1e-12)


def test_moment_about_another_point_shifts_by_the_lift(curves):
    d = section_derivatives(curves)
    Cma, Cmz = d.moment_derivatives_about(0.25)
    np.testing.assert_array_equal(Cma, d.Cm_alpha)
    Cma, Cmz = d.moment_derivatives_about(0.0)          # c.g. at the leading edge
    np.testing.assert_allclose(Cma, d.Cm_alpha - 0.25 * d.CL_alpha)
    np.testing.assert_allclose(Cmz, d.Cm_z - 0.25 * d.CL_z)
    # the panel solver's own moment about the leading edge (the exact transfer): the
    # small-angle transfer leaves out the lift's tilt with alpha, d/dalpha of
    # C_L (1 - cos alpha) / 4 ~ C_L sin(alpha) / 4 = 0.006 here, under 1 % of C_malpha
    le = lift_curves(load_section("clarky"), np.radians([0.0, 2.0, 4.0]), (0.5, 0.3),
                     moment_reference=(0.0, 0.0))
    np.testing.assert_allclose(np.gradient(le[0].Cm, np.radians([0.0, 2.0, 4.0]))[1],
                               Cma[0, 1], rtol=0.01)


def test_needs_two_heights(curves):
    with pytest.raises(ValueError, match="two heights"):
        section_derivatives(curves[:2])
