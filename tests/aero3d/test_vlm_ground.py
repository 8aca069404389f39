"""Vortex lattice in ground effect: the image method against its definitions and against the
classical induced-drag formula; the ground check."""

from __future__ import annotations

import numpy as np
import pytest
from vlm_wings import rectangular, tapered

from groundeffect.aero3d import assemble_vlm, solve_assembled, solve_vlm
from groundeffect.aero3d.kernels import horseshoe_influence
from groundeffect.aero3d.solver import kutta_joukowski_forces, onset_velocity, solve_circulation
from groundeffect.errors import GeometryError, InputError
from groundeffect.geometry.planform import ControlSurface

ALPHA = np.radians(6.0)


@pytest.mark.parametrize("H", [0.3, 0.6, 1.5])
def test_zero_normal_velocity_on_the_ground_plane_at_incidence(H):
    """The solved lattice plus its images leaves w = 0 on z = 0 (alpha = 6 deg, the geometry
    rotated, the freestream parallel to the ground); the real lattice alone does not."""
    g = rectangular(n_span=12, tail=True)
    system = assemble_vlm(g, alpha=ALPHA, height=H)
    sol = solve_assembled(system, q_hat=0.03)
    p = system.placed
    xs, ys = np.meshgrid(np.linspace(-2.0, 8.0, 21), np.linspace(-4.0, 4.0, 17))
    pts = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    args = (p.a, p.b, p.a_next, p.b_next, p.lattice.next_index)
    w_all = horseshoe_influence(pts, *args, mirror_y=True, ground=True)[..., 2] @ sol.Gamma
    w_real = horseshoe_influence(pts, *args, mirror_y=True, ground=False)[..., 2] @ sol.Gamma
    assert np.max(np.abs(w_real)) > 1e-2
    assert np.max(np.abs(w_all)) < 1e-13


def test_image_solution_equals_explicit_mirror_wing_in_free_air():
    """Solve the two-wing free-air problem (the wing and its mirror image below z = 0, whose
    bound vortices keep the A -> B order, so its circulation comes out reversed) and compare
    with the image solution."""
    g = rectangular(n_span=10)
    H = 0.4
    system = assemble_vlm(g, alpha=ALPHA, height=H)
    img = solve_assembled(system)
    p = system.placed
    f = np.array([1.0, 1.0, -1.0])
    n = p.lattice.n_panels
    nxt = p.lattice.next_index
    a2 = np.concatenate([p.a, p.a * f])
    b2 = np.concatenate([p.b, p.b * f])
    an2 = np.concatenate([p.a_next, p.a_next * f])
    bn2 = np.concatenate([p.b_next, p.b_next * f])
    nxt2 = np.concatenate([nxt, np.where(nxt >= 0, nxt + n, -1)])
    col2 = np.concatenate([p.collocation, p.collocation * f])
    nrm = p.normals(p.lattice.control_default)
    n2 = np.concatenate([nrm, nrm * f])
    W = horseshoe_influence(col2, a2, b2, an2, bn2, nxt2, mirror_y=True, ground=False)
    gam = solve_circulation(W, n2, onset_velocity(col2, p.cg, 0.0, g.c_ref))
    np.testing.assert_allclose(gam[:n], img.Gamma, rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(gam[n:], -img.Gamma, rtol=1e-10, atol=1e-13)
    mid = p.lattice.force_points(p.a, p.b)  # where the solver takes the velocity
    Wm = horseshoe_influence(mid, a2, b2, an2, bn2, nxt2, mirror_y=True, ground=False)
    v = onset_velocity(mid, p.cg, 0.0, g.c_ref) + np.einsum("ijk,j->ik", Wm, gam)
    CL = 2 * kutta_joukowski_forces(p.a, p.b, gam[:n], v)[:, 2].sum() / (0.5 * g.S_ref)
    assert CL == pytest.approx(img.CL, rel=1e-10)


def test_large_height_recovers_free_air_as_inverse_square():
    g = rectangular(n_span=10)
    free = solve_vlm(g, alpha=ALPHA, height=None)
    H = np.array([20.0, 40.0, 80.0])
    dCL = np.array([solve_vlm(g, alpha=ALPHA, height=h).CL - free.CL for h in H])
    order = np.diff(np.log(np.abs(dCL))) / np.diff(np.log(H))
    np.testing.assert_allclose(order, -2.0, atol=0.1)  # far field of the image: a dipole-like
    far = solve_vlm(g, alpha=ALPHA, height=1e5)
    for name in ("CL", "CDi", "Cm"):
        assert getattr(far, name) == pytest.approx(getattr(free, name), rel=1e-7)


@pytest.mark.parametrize("h_over_b,tol", [(0.1, 0.03), (0.15, 0.02), (0.2, 0.02)])
def test_induced_drag_ratio_against_wieselsberger(h_over_b, tol):
    """Wieselsberger (1922), from Prandtl's biplane theory for elliptic loading:
    CDi_ground / CDi_free = 1 - sigma, sigma = (1 - 1.32 h/b) / (1.05 + 7.4 h/b), a fit
    quoted for about 0.033 < h/b < 0.25. Wing: AR 8, taper 0.4 (span efficiency 0.99 here),
    alpha 3 deg, drag ratios at equal CL (CDi / CL^2). Tolerance: 2 % (3 % at h/b = 0.1, where
    the loading departs further from elliptic in ground effect)."""
    g = tapered()
    a = np.radians(3.0)
    free = solve_vlm(g, alpha=a, height=None)
    ge = solve_vlm(g, alpha=a, height=h_over_b * g.b_ref)
    ratio = (ge.CDi / ge.CL ** 2) / (free.CDi / free.CL ** 2)
    sigma = (1 - 1.32 * h_over_b) / (1.05 + 7.4 * h_over_b)
    assert ratio == pytest.approx(1 - sigma, rel=tol)


def test_ground_raises_lift_of_a_flat_wing():
    g = rectangular(n_span=10)
    cl = [solve_vlm(g, alpha=ALPHA, height=h).CL for h in (0.25, 0.5, 1.0, 4.0)]
    assert np.all(np.diff(cl) < 0)


def test_point_below_the_ground_is_refused_with_a_clear_message():
    g = rectangular(n_span=6)
    # the trailing edge is 0.75 c behind the reference: at 20 deg it is 0.26 m lower
    with pytest.raises(GeometryError, match=r"surface 'wing': panel corner \(x, y, z\) = "
                                            r"\(.*\) m is at or below the ground at alpha = "
                                            r"20.00 deg, H = 0.2 m; increase H or reduce alpha"):
        solve_vlm(g, alpha=np.radians(20.0), height=0.2)
    # the tail is checked too: it is the lowest part at 20 deg
    with pytest.raises(GeometryError, match="surface 'tail'"):
        solve_vlm(rectangular(n_span=6, tail=True), alpha=np.radians(20.0), height=0.5)


def test_deflected_flap_that_reaches_the_ground_is_refused():
    """The ground check sees the deflected geometry: a 0.3 c flap at 40 deg drops its trailing
    edge by 0.3 sin 40 = 0.19 c, so at H = 0.05 c it is refused, undeflected it is not."""
    flap = ControlSurface("flap", 0.3, 0.0, 0.0, 3.0)
    g = rectangular(n_span=6, controls=(flap,))
    assert np.isfinite(solve_vlm(g, alpha=0.0, height=0.05).CL)
    with pytest.raises(GeometryError, match=r"control 'flap' \(deflected 40 deg\) point .* "
                                            r"or the deflection"):
        solve_vlm(g, alpha=0.0, height=0.05, control_deflections={"flap": np.radians(40.0)})


def test_ground_check_follows_the_deflections_actually_solved():
    """An assembly checked with the flap up must still refuse a solve with the flap down into
    the ground, and one assembled with it down-but-clear must check the default again."""
    flap = ControlSurface("flap", 0.3, 0.0, 0.0, 3.0)
    g = rectangular(n_span=6, controls=(flap,))
    system = assemble_vlm(g, alpha=0.0, height=0.05, control_deflections={"flap": -0.5})
    assert np.isfinite(solve_assembled(system, control_deflections={"flap": -0.5}).CL)
    assert np.isfinite(solve_assembled(system).CL)  # default 0: clear of the ground
    with pytest.raises(GeometryError, match="control 'flap'"):
        solve_assembled(system, control_deflections={"flap": np.radians(40.0)})
    g_down = rectangular(n_span=6, controls=(ControlSurface("flap", 0.3, np.radians(40.0), 0.0,
                                                            3.0),))
    system = assemble_vlm(g_down, alpha=0.0, height=0.05, control_deflections={"flap": 0.0})
    with pytest.raises(GeometryError, match="control 'flap'"):
        solve_assembled(system)  # the geometry's own 40 deg reaches the ground


def test_bad_inputs_are_input_errors():
    g = rectangular(n_span=4)
    with pytest.raises(InputError, match="alpha must be finite"):
        solve_vlm(g, alpha=float("nan"), height=1.0)
    with pytest.raises(InputError, match="height H = -1.0 m must be finite and > 0"):
        solve_vlm(g, alpha=0.1, height=-1.0)
    with pytest.raises(InputError, match="q_hat must be finite"):
        solve_vlm(g, alpha=0.1, height=1.0, q_hat=float("inf"))
    with pytest.raises(GeometryError, match="control 'flap' is not in the geometry"):
        solve_vlm(g, alpha=0.1, height=1.0, control_deflections={"flap": 0.1})


def test_ground_effect_solution_converges_under_refinement():
    """At H = 0.3 c, alpha = 4 deg (lift 1.6 times free air): spanwise refinement (n_span 10 ..
    80, 4 chordwise) converges at first order like the free-air lattice (measured 1.00, 1.00),
    chordwise refinement (n_chord 2 .. 16, 40 spanwise) at second order (measured 2.4, 2.0)."""
    a = np.radians(4.0)
    span = [solve_vlm(rectangular(n_span=n, span_spacing="uniform"), alpha=a, height=0.3).CL
            for n in (10, 20, 40, 80)]
    chord = [solve_vlm(rectangular(n_chord=n, n_span=40, span_spacing="uniform"), alpha=a,
                       height=0.3).CL for n in (2, 4, 8, 16)]
    for values, expected, tol in ((span, 1.0, 0.1), (chord, 2.0, 0.6)):
        d = np.abs(np.diff(values))
        np.testing.assert_allclose(np.log2(d[:-1] / d[1:]), expected, atol=tol)
