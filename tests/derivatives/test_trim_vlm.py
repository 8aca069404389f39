"""Trim of the vortex-lattice configuration: checked by independent solves of the result."""

import dataclasses
import math

import pytest

from groundeffect.aero3d import solve_vlm
from groundeffect.derivatives.trim import solve_trim, with_deflection
from groundeffect.errors import InputError, SolverError


@pytest.mark.parametrize("z", [None, 1.0])
def test_trim_alpha_and_elevator(paper_aircraft, z):
    g = paper_aircraft.geometry
    H = None if z is None else z * g.c_ref
    t = solve_trim(g, CL_target=1.8, H=H)
    assert t.control == "elevator"
    # another code path: a fresh solve of the geometry with the elevator set in the geometry
    # (not via the control_deflections mapping the trim used)
    s = solve_vlm(with_deflection(g, "elevator", t.deflection), alpha=t.alpha, H=H)
    assert s.CL == pytest.approx(1.8, abs=1e-6)
    assert s.Cm == pytest.approx(0.0, abs=1e-6)
    assert 5.0 < math.degrees(t.alpha) < 11.0          # a plausible approach attitude
    assert t.assemblies <= 6


def test_ground_needs_more_nose_down_elevator(paper_aircraft):
    """Near the ground the tail's downwash falls, the tail lifts more (nose down): the trim
    asks for more trailing-edge-up elevator (paper: 'an adverse nose-down pitching moment')."""
    g = paper_aircraft.geometry
    free = solve_trim(g, CL_target=1.8, H=None)
    low = solve_trim(g, CL_target=1.8, H=0.5 * g.c_ref)
    assert low.deflection < free.deflection - math.radians(3)


def test_alpha_only_trim_without_elevator(paper_aircraft):
    g = paper_aircraft.geometry
    tail = dataclasses.replace(g.tails[0], controls=())
    g2 = dataclasses.replace(g, surfaces=(g.wing, tail))
    t = solve_trim(g2, CL_target=1.2, H=None)
    assert t.control is None and math.isnan(t.deflection)
    s = solve_vlm(g2, alpha=t.alpha, H=None)
    assert s.CL == pytest.approx(1.2, abs=1e-6) and t.Cm == pytest.approx(s.Cm)


def test_unreachable_lift_is_refused(paper_aircraft):
    with pytest.raises(SolverError, match="trim to C_L = 40"):
        solve_trim(paper_aircraft.geometry, CL_target=40.0, H=None, max_iter=4)
    with pytest.raises(InputError, match="no control named 'rudder'"):
        with_deflection(paper_aircraft.geometry, "rudder", 0.1)
