"""Derivative tables from the 3D panel method through the vortex lattice's own trim and
differencing (the solver is a parameter): the trim holds when re-solved directly, and the
table's slopes match independent wider differences."""

import math

import numpy as np
import pytest

from groundeffect.aero3d.panel_aircraft import solve_panel_aircraft
from groundeffect.derivatives.aero_solver import panel_solver
from groundeffect.derivatives.vlm_table import solve_vlm_derivatives

N_CHORD, N_SPAN = 8, 6


@pytest.fixture(scope="module")
def result(paper_aircraft_module):
    return solve_vlm_derivatives(paper_aircraft_module, heights=[2.0, 0.5],
                                 solver=panel_solver(n_chord=N_CHORD, n_span=N_SPAN))


@pytest.fixture(scope="module")
def paper_aircraft_module():
    from groundeffect.config import load_aircraft

    return load_aircraft()


def test_trim_holds_when_solved_directly(result, paper_aircraft_module):
    CL_0 = paper_aircraft_module.parameters.CL_0
    for h in result.heights:
        t = h.trim
        s = solve_panel_aircraft(t.geometry, alpha=t.alpha, H=h.z * t.geometry.c_ref,
                                 n_chord=N_CHORD, n_span=N_SPAN)
        assert s.CL == pytest.approx(CL_0, abs=1e-6)
        assert s.Cm == pytest.approx(0.0, abs=1e-6)
    assert "panel method" in result.table.source


def test_slopes_match_wider_differences(result):
    h = result.heights[-1]  # z = 0.5
    g, a0, H = h.trim.geometry, h.trim.alpha, h.z * h.trim.geometry.c_ref
    da = math.radians(1.0)
    sp, sm = (solve_panel_aircraft(g, alpha=a0 + s * da, H=H, n_chord=N_CHORD,
                                   n_span=N_SPAN) for s in (1, -1))
    # a wider step differs by O(da^2) terms of a nearly linear method: within 1 %
    assert h.set.CL_alpha == pytest.approx((sp.CL - sm.CL) / (2 * da), rel=0.01)
    assert h.set.Cm_alpha == pytest.approx((sp.Cm - sm.Cm) / (2 * da), rel=0.01)
    dz = 0.05  # 10 % of z: CL(z) curves near the ground; O(dz^2) error about 2 %
    zp, zm = (solve_panel_aircraft(g, alpha=a0, H=(h.z + s * dz) * g.c_ref,
                                   n_chord=N_CHORD, n_span=N_SPAN) for s in (1, -1))
    assert h.set.CL_z == pytest.approx((zp.CL - zm.CL) / (2 * dz), rel=0.03)
    assert h.set.Cm_z == pytest.approx((zp.Cm - zm.Cm) / (2 * dz), rel=0.03)
    assert np.isfinite(h.set.Cm_q) and h.set.Cm_q < 0
