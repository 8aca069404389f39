"""Ground effect by images: the ground condition, free-air limit, explicit two-body equivalence,
convergence near the ground, clearance errors, derivatives and HS."""

from __future__ import annotations

import numpy as np
import pytest

from groundeffect.aero2d.flowfield import streamfunction_at, velocity_at
from groundeffect.aero2d.panels import solve_bodies
from groundeffect.aero2d.section import section_derivatives, solve_section
from groundeffect.derivatives.height_stability import height_stability
from groundeffect.errors import GeometryError, InputError
from groundeffect.geometry.airfoil import load_section


@pytest.fixture(scope="module")
def clarky():
    return load_section("clarky")


@pytest.mark.parametrize("h", [0.15, 0.5, 2.0])
def test_normal_velocity_on_the_ground_vanishes_at_nonzero_alpha(clarky, h):
    s = solve_section(clarky, np.radians([-2.0, 5.0]), h_over_c=h)
    xs = np.linspace(-3.0, 4.0, 57)
    for k in range(2):
        x, z, g = s.x[k], s.z[k], s.gamma[k]
        u, w = velocity_at(xs, np.zeros_like(xs), x, z, g, ground=True)
        _, w_free = velocity_at(xs, np.zeros_like(xs), x, z, g, ground=False)
        assert np.max(np.abs(w)) <= 1e-14 * max(1.0, np.max(np.abs(w_free)))
        assert np.max(np.abs(w_free)) > 1e-3  # without the image the ground would leak
        # The ground is the streamline psi = 0.
        assert np.max(np.abs(streamfunction_at(xs, 0 * xs, x, z, g, ground=True))) < 1e-14


def test_section_contour_is_a_streamline_converging_at_second_order(clarky):
    spreads = []
    for n in (80, 160, 320):
        s = solve_section(clarky, np.radians(6.0), h_over_c=0.3, n_panels=n)
        psi = streamfunction_at(s.x[0], s.z[0], s.x[0], s.z[0], s.gamma[0], ground=True)
        spreads.append(np.ptp(psi))
    orders = np.log2(np.array(spreads[:-1]) / np.array(spreads[1:]))
    assert np.all(orders > 1.8) and spreads[-1] < 3e-5


def test_large_height_recovers_free_air_with_the_analytic_first_order_term(clarky):
    # Far from the ground the image of the bound vortex (strength CL/2 V c, 2h below) slows the
    # flow at the section by CL/(8 pi h): CL -> CL_free (1 - CL/(8 pi h))^2, so that
    # h (CL - CL_free) -> -CL_free^2 / (4 pi). In 2D the free-air limit is approached as 1/h.
    a = np.radians([-4.0, 2.0, 8.0])
    free = solve_section(clarky, a)
    errs = []
    for h in (10.0, 100.0, 1000.0):
        s = solve_section(clarky, a, h_over_c=h)
        errs.append(np.max(np.abs(s.CL - free.CL)))
        np.testing.assert_allclose(s.Cm_c4, free.Cm_c4, atol=20.0 / h**1)
    s = solve_section(clarky, a, h_over_c=1e4)
    np.testing.assert_allclose(1e4 * (s.CL - free.CL), -free.CL**2 / (4 * np.pi), rtol=2e-3,
                               atol=2e-4)  # 2e-8 in CL: roundoff of the differences
    assert errs[-1] < 2e-4 and 8 < errs[0] / errs[1] < 12 and 9 < errs[1] / errs[2] < 11


def test_image_solution_equals_explicit_two_body_free_air_solution(clarky):
    s = solve_section(clarky, np.radians(4.0), h_over_c=0.3)
    x, z = s.x[0], s.z[0]
    # The mirrored body, re-ordered to stay counter-clockwise, in free air with the real one.
    two = solve_bodies([(x, z), (x[::-1], -z[::-1])], ground=False)
    np.testing.assert_allclose(two.gammas[0], s.gamma[0], atol=1e-8)
    np.testing.assert_allclose(two.gammas[1], -s.gamma[0][::-1], atol=1e-8)
    # And the general multi-body path with ground=True gives the same as the fast path.
    one = solve_bodies([(x, z)], ground=True)
    np.testing.assert_allclose(one.gammas[0], s.gamma[0], atol=1e-10)


def test_convergence_under_refinement_at_h_over_c_0_1(clarky):
    a = np.radians(4.0)
    ns = (80, 160, 320, 640)
    sols = [solve_section(clarky, a, h_over_c=0.1, n_panels=n) for n in ns]
    CL = np.array([s.CL[0] for s in sols])
    Cm = np.array([s.Cm_c4[0] for s in sols])
    for q in (CL, Cm):
        d = np.abs(np.diff(q))
        order = np.log2(d[:-1] / d[1:])
        assert np.all(order > 1.5), order
    # Richardson-extrapolated CL within 1e-3 of the 320-panel value.
    CL_inf = CL[-1] + (CL[-1] - CL[-2]) / 3
    assert abs(CL[2] - CL_inf) < 1e-3


def test_ground_batch_equals_single_conditions(clarky):
    a = np.radians([0.0, 3.0, 6.0])
    h = np.array([0.2, 0.4, 0.8])
    batch = solve_section(clarky, a, h_over_c=h)
    for k in range(3):
        one = solve_section(clarky, a[k], h_over_c=h[k])
        assert one.CL[0] == pytest.approx(batch.CL[k], rel=1e-12)
        assert one.Cm_c4[0] == pytest.approx(batch.Cm_c4[k], rel=1e-12)


def test_pressure_lift_differs_from_freestream_circulation_lift_near_ground(clarky):
    s = solve_section(clarky, np.radians(4.0), h_over_c=0.15)
    assert abs(s.CL[0] - s.CL_circulation[0]) > 0.05
    # Total x-force on the pair is zero and, by mirror symmetry, equal on both: no drag.
    assert abs(s.CD_pressure[0]) < 1e-3


def test_contour_touching_the_ground_is_refused_with_point_and_clearance(clarky):
    # Pivot at c/4, h/c = 0.05: at alpha = 6 deg the trailing edge is ~0.03 c below the ground.
    with pytest.raises(GeometryError, match=r"reaches the ground: its point x/c = 1\.0000.*"
                                            r"clearance -0\.0[0-9]+ c <= 0.*alpha = 6\.00 deg"):
        solve_section(clarky, np.radians(6.0), h_over_c=0.05)
    with pytest.raises(InputError, match="must be > 0"):
        solve_section(clarky, 0.0, h_over_c=-1.0)
    with pytest.raises(InputError, match="pivot"):
        solve_section(clarky, 0.0, pivot=1.5)
    with pytest.raises(InputError, match="finite"):
        solve_section(clarky, np.nan)


def test_derivatives_equal_finite_differences_with_a_halved_step(clarky):
    a, h = np.radians(4.0), 0.3
    d1 = section_derivatives(clarky, a, h_over_c=h)
    d2 = section_derivatives(clarky, a, h_over_c=h, d_alpha=5e-4, dz_relative=5e-4)
    for name in ("CL_alpha", "CL_z", "Cm_alpha", "Cm_z"):
        assert getattr(d1, name) == pytest.approx(getattr(d2, name), rel=1e-5, abs=1e-7)
    # A wide independent check: secant over +-0.05 h.
    lo = solve_section(clarky, a, h_over_c=0.95 * h).CL[0]
    hi = solve_section(clarky, a, h_over_c=1.05 * h).CL[0]
    assert d1.CL_z == pytest.approx((hi - lo) / (0.1 * h), rel=2e-2)
    assert d1.HS == pytest.approx(height_stability(d1.CL_alpha, d1.CL_z, d1.Cm_alpha, d1.Cm_z))


def test_moment_reference_changes_HS_as_equation_4_says(clarky):
    # Moving the moment reference to x_r changes Cm_z and Cm_alpha by (x_r - 0.25) times the
    # corresponding normal-force derivatives; HS is then CL_z - Cm_z/Cm_alpha CL_alpha again.
    a, h = np.radians(3.0), 0.4
    d4 = section_derivatives(clarky, a, h_over_c=h)
    d0 = section_derivatives(clarky, a, h_over_c=h, moment_reference=(0.0, 0.0))
    assert d0.CL_alpha == d4.CL_alpha and d0.CL_z == d4.CL_z
    assert d0.Cm_alpha < d4.Cm_alpha < 0  # a forward reference is stiffer in pitch
    # The transfer by hand: the leading edge lies 0.25 c ahead of the quarter chord along the
    # chord, which is rotated nose-up by alpha, so Cm_0 = Cm_c4 - 0.25 (CL cos a + CD sin a).
    # The CD terms (inviscid CD ~ 1e-4) are dropped from the derivatives: tolerance 1e-4.
    CD = solve_section(clarky, a, h_over_c=h).CD_pressure[0]
    assert d0.Cm == pytest.approx(d4.Cm - 0.25 * (d4.CL * np.cos(a) + CD * np.sin(a)),
                                  rel=1e-9)
    assert d0.Cm_alpha == pytest.approx(
        d4.Cm_alpha - 0.25 * (d4.CL_alpha * np.cos(a) - d4.CL * np.sin(a)), rel=1e-4)
    assert d0.Cm_z == pytest.approx(d4.Cm_z - 0.25 * d4.CL_z * np.cos(a), rel=1e-4)
    assert d0.HS == pytest.approx(d0.CL_z - d0.Cm_z / d0.Cm_alpha * d0.CL_alpha)


def test_free_air_derivatives_have_no_height_terms(clarky):
    d = section_derivatives(clarky, np.radians(2.0))
    assert d.CL_z == 0.0 and d.Cm_z == 0.0 and d.h_over_c is None
    assert 6.5 < d.CL_alpha < 7.2  # 2 pi (1 + ~0.8 t/c), t/c = 11.7 %


def test_clarky_ram_effect_and_height_instability_as_in_the_paper(clarky):
    # Paper Fig. 3: "the ram effect prevails, and a gain of lift is obtained over a wide range
    # of angles of attack"; Eq. 5: C_Lz < 0; Eq. 4 with the moment: HS > 0 (unstable).
    from groundeffect.aero2d.sweeps import lift_curves

    alpha = np.radians(np.arange(1.0, 10.01, 1.0))
    free, low = lift_curves(clarky, alpha, [None, 0.25], n_panels=120)
    assert np.all(low.CL > free.CL)  # measured: gain from 0.75 to 10 deg at h/c = 0.25
    gain = low.CL - free.CL
    assert gain.max() > 0.08
    # Below ~0.5 deg the channel under the section sucks it down instead.
    neg_free, neg_low = lift_curves(clarky, np.radians([-4.0]), [None, 0.25], n_panels=120)
    assert neg_low.CL[0] < neg_free.CL[0] - 0.2
    for h in (0.5, 0.25, 0.15):
        d = section_derivatives(clarky, np.radians(4.0), h_over_c=h, n_panels=120)
        assert d.CL_z < 0 and d.Cm_z > 0 and d.Cm_alpha < 0 and d.HS > 0


def test_mismatched_height_and_alpha_lengths_are_input_errors(clarky):
    with pytest.raises(InputError, match="one height or one per alpha"):
        solve_section(clarky, np.radians([1.0, 2.0, 3.0]), h_over_c=[0.3, 0.4])


def test_open_contour_without_repanelling_is_refused(clarky):
    assert clarky.trailing_edge_gap > 1e-3  # the UIUC Clark-Y has a 0.12 % c gap
    with pytest.raises(GeometryError, match="trailing-edge gap"):
        solve_section(clarky, 0.0, repanel=False)
    closed = solve_section(clarky.with_closed_trailing_edge(), 0.0, repanel=False)
    assert np.isfinite(closed.CL[0])
