"""AVL's model options of the lattice, independent of AVL: trailing legs along the body x axis
(``trailing_legs``) and the Leishman vortex core between components (``component_core``)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from groundeffect.aero3d.kernels import (horseshoe_influence, horseshoe_influence_reference,
                                         segment_influence, semi_infinite_influence)
from groundeffect.aero3d.solver import assemble_vlm, solve_assembled, solve_vlm
from groundeffect.errors import GeometryError, InputError
from groundeffect.geometry.planform import AVL_COMPONENT_CORE, AircraftGeometry

from vlm_wings import rectangular, two_strip_horseshoes

RNG = np.random.default_rng(11)


# --- kernels -------------------------------------------------------------------------------

def test_leishman_core_closed_forms():
    """|v| = plain x d^2 / sqrt(d^4 + r_c^4): 1/sqrt(2) of the plain leg at d = r_c, within
    1e-8 of it at d = 100 r_c; a segment with plain end distances (a leg) likewise."""
    x = np.array([1.0, 0.0, 0.0])
    rc = 0.05
    for d, ratio in ((rc, 2 ** -0.5), (100 * rc, 1 / math.sqrt(1 + 1e-8))):
        p = np.array([[0.3, d, 0.0]])
        cored = semi_infinite_influence(p, np.zeros((1, 3)), x, vortex_core=rc)[0, 0, 2]
        plain = semi_infinite_influence(p, np.zeros((1, 3)), x)[0, 0, 2]
        assert cored / plain == pytest.approx(ratio, rel=1e-12)
        seg = segment_influence(p, np.zeros((1, 3)), np.array([[1.0, 0, 0]]), vortex_core=rc,
                                cored_ends=False)[0, 0, 2]
        assert seg / segment_influence(p, np.zeros((1, 3)), np.array([[1.0, 0, 0]]))[0, 0, 2] \
            == pytest.approx(ratio, rel=1e-12)


def test_cored_leg_split_into_pieces_is_one_straight_leg():
    """Why the legs' pieces take plain end distances: a leg along the strip edge (segments
    through the panels behind) plus the free leg equals one semi-infinite leg from the bound
    end (AVL's horseshoe) with the same core, to rounding."""
    rc = 0.3
    p = RNG.normal(size=(40, 3)) * 0.4
    a0 = np.array([[0.0, 0.1, 0.0]])
    nodes = [a0 + [0.25 * k, 0.0, 0.0] for k in range(4)]
    pieces = sum(segment_influence(p, u, w, vortex_core=rc, cored_ends=False)
                 for u, w in zip(nodes[:-1], nodes[1:]))
    pieces = pieces + semi_infinite_influence(p, nodes[-1], [1.0, 0, 0], vortex_core=rc)
    one = semi_infinite_influence(p, a0, [1.0, 0, 0], vortex_core=rc)
    np.testing.assert_allclose(pieces, one, rtol=1e-10, atol=1e-13)


@pytest.mark.parametrize("mirror_y,ground", [(False, False), (True, False), (False, True),
                                             (True, True)])
def test_numba_kernel_equals_reference_with_tilted_legs_and_core(mirror_y, ground):
    """The fast kernel against the numpy reference built leg by leg, legs tilted by 5 deg
    (AVL's body axis at alpha = 5 deg); with a per-horseshoe Leishman core acting between
    groups only (each entry equals the cored or the plain reference)."""
    a, b, an, bn, nxt = two_strip_horseshoes()
    p = RNG.normal(size=(30, 3)) * 0.5 + [0.5, 0.5, 1.0]
    e = np.array([math.cos(0.087), 0.0, -math.sin(0.087)])
    kw = dict(mirror_y=mirror_y, ground=ground, leg_direction=e)
    plain = horseshoe_influence_reference(p, a, b, an, bn, nxt, **kw)
    np.testing.assert_allclose(horseshoe_influence(p, a, b, an, bn, nxt, **kw), plain,
                               rtol=1e-11, atol=1e-13)
    rc = np.array([0.1, 0.1, 0.1, 0.25, 0.25, 0.25])
    cored = horseshoe_influence_reference(p, a, b, an, bn, nxt, vortex_core=rc, **kw)
    ps, ss = np.arange(30) % 2, np.array([0, 0, 0, 1, 1, 1])
    got = horseshoe_influence(p, a, b, an, bn, nxt, vortex_core=rc, point_surface=ps,
                              panel_surface=ss, **kw)
    same = (ps[:, None] == ss[None, :])[..., None]
    np.testing.assert_allclose(got, np.where(same, plain, cored), rtol=1e-11, atol=1e-13)
    assert np.max(np.abs(cored - plain)) > 1e-2


def test_kernel_refuses_bad_options():
    a, b, an, bn, nxt = two_strip_horseshoes()
    p = np.zeros((2, 3))
    with pytest.raises(ValueError, match="x-z plane"):
        horseshoe_influence(p, a, b, an, bn, nxt, leg_direction=(0.6, 0.8, 0.0))
    with pytest.raises(ValueError, match="not both"):
        horseshoe_influence(p, a, b, an, bn, nxt, wake_core=0.1, vortex_core=np.ones(6))


# --- the solver's trailing legs ------------------------------------------------------------

def _cambered_wing_and_tail():
    from groundeffect.config.geometry import camber_from_airfoil

    g = rectangular(AR=8.0, n_chord=4, n_span=10, tail=True)
    cam = camber_from_airfoil("naca4412")
    wing = g.surfaces[0]
    wing = dataclasses.replace(wing, sections=tuple(dataclasses.replace(s, camber=cam)
                                                    for s in wing.sections))
    return dataclasses.replace(g, surfaces=(wing,) + g.surfaces[1:])


@pytest.mark.parametrize("H", [None, 0.5])
def test_body_legs_equal_freestream_legs_at_zero_alpha(H):
    """At alpha = 0 the body x axis is the freestream: the same lattice, to the last bit."""
    g = _cambered_wing_and_tail()
    f = solve_vlm(g, alpha=0.0, H=H, trailing_legs="freestream")
    b = solve_vlm(g, alpha=0.0, H=H, trailing_legs="body")
    assert np.array_equal(f.Gamma, b.Gamma) and f.CL == b.CL and f.Cm == b.Cm


def test_body_legs_move_a_cambered_wing_at_first_order_in_alpha():
    """The convention changes a cambered wing's C_L at first order in alpha (the camber load's
    wake tilts by alpha: halving a small alpha about halves the difference) and a flat wing's
    at third order (its C_L is O(alpha), the wake's tilt enters at O(alpha^2) relative)."""
    def diff(g, alpha):
        f = solve_vlm(g, alpha=alpha, H=None, trailing_legs="freestream").CL
        return solve_vlm(g, alpha=alpha, H=None, trailing_legs="body").CL - f

    cam = _cambered_wing_and_tail()
    cam = dataclasses.replace(cam, surfaces=cam.surfaces[:1])
    flat = rectangular(AR=8.0, n_chord=4, n_span=10)
    assert abs(diff(cam, 0.02)) > 1e-4
    assert diff(cam, 0.005) / diff(cam, 0.0025) == pytest.approx(2.0, rel=0.1)
    assert diff(flat, 0.01) / diff(flat, 0.005) == pytest.approx(8.0, rel=0.01)


def test_body_legs_keep_the_ground_condition():
    """With the legs along the body axis their ground images are reflected with them, so the
    solved lattice plus images still leaves w = 0 on z = 0 at alpha = 6 deg."""
    g = rectangular(n_span=12, tail=True)
    system = assemble_vlm(g, alpha=math.radians(6.0), H=0.6, trailing_legs="body")
    sol = solve_assembled(system, q_hat=0.03)
    p = system.placed
    xs, ys = np.meshgrid(np.linspace(-2.0, 8.0, 21), np.linspace(-4.0, 4.0, 17))
    pts = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    leg = p.rotation[:, 0]
    w = horseshoe_influence(pts, p.a, p.b, p.a_next, p.b_next, p.lattice.next_index,
                            mirror_y=True, ground=True, leg_direction=leg)[..., 2] @ sol.Gamma
    assert system.trailing_legs == "body" and leg[2] < -0.1
    assert np.max(np.abs(w)) < 1e-13


@pytest.mark.parametrize("legs", ["freestream", "body"])
def test_each_convention_tends_to_its_free_air_solution_far_from_the_ground(legs):
    """The geometry's convention is the solver's default, and with either one the ground
    solution tends to the free-air solution of the same convention as H -> infinity (so an
    .avl deck's height table ends on its AVL free-air solution)."""
    g = dataclasses.replace(rectangular(n_span=8, tail=True), trailing_legs=legs)
    assert assemble_vlm(g, alpha=0.07, H=None).trailing_legs == legs
    free = solve_vlm(g, alpha=0.07, H=None)
    far = solve_vlm(g, alpha=0.07, H=1e5)
    assert far.CL == pytest.approx(free.CL, rel=1e-7)
    assert far.Cm == pytest.approx(free.Cm, rel=1e-7)
    other = solve_vlm(g, alpha=0.07, H=None,
                      trailing_legs="body" if legs == "freestream" else "freestream")
    assert abs(other.Cm / free.Cm - 1.0) > 1e-5  # the conventions differ at alpha != 0


# --- the inter-component core --------------------------------------------------------------

def _with_core(g: AircraftGeometry, components=None) -> AircraftGeometry:
    surfaces = g.surfaces if components is None else tuple(
        dataclasses.replace(s, component=c) for s, c in zip(g.surfaces, components))
    return dataclasses.replace(g, surfaces=surfaces, component_core=AVL_COMPONENT_CORE)


def _moved_tail(g: AircraftGeometry, dx: float) -> AircraftGeometry:
    tail = g.surfaces[1]
    tail = dataclasses.replace(tail, sections=tuple(dataclasses.replace(s, x_le=s.x_le + dx)
                                                    for s in tail.sections))
    return dataclasses.replace(g, surfaces=(g.surfaces[0], tail))


def test_core_acts_between_components_only():
    """One component: no core, the plain lattice to the last bit; two: the tail's C_m moves
    by far more than rounding; a wing alone is unchanged."""
    g = rectangular(n_span=12, tail=True)
    plain = solve_vlm(g, alpha=0.05, H=0.6)
    one = solve_vlm(_with_core(g, (1, 1)), alpha=0.05, H=0.6)
    two = solve_vlm(_with_core(g), alpha=0.05, H=0.6)
    assert np.array_equal(one.Gamma, plain.Gamma) and one.Cm == plain.Cm
    assert abs(two.Cm_surface["tail"] / plain.Cm_surface["tail"] - 1.0) > 1e-3
    wing = rectangular(n_span=12)
    assert solve_vlm(_with_core(wing), alpha=0.05, H=None).CL == \
        solve_vlm(wing, alpha=0.05, H=None).CL


def test_core_fades_with_distance_between_components():
    """The core is a near-field model: its effect on the tail falls as (r_c / d)^4 relative
    to the interaction (about 1e-1 at 4 chords behind the wing here, < 1e-5 at 80 chords)."""
    g = rectangular(n_span=12, tail=True)

    def rel(dx):
        m = _moved_tail(g, dx)
        a = solve_vlm(m, alpha=0.05, H=None).Cm_surface["tail"]
        b = solve_vlm(_with_core(m), alpha=0.05, H=None).Cm_surface["tail"]
        return abs(b / a - 1.0)

    near, far = rel(0.0), rel(76.0)
    assert near > 1e-3 and far < 1e-5 * max(near, 1e-2) / 1e-2


def test_core_is_left_right_symmetric():
    """The halved system with y-images and the full lattice solved on both halves give the
    same circulation with the core (the images carry their horseshoe's core)."""
    g = _with_core(rectangular(n_span=10, tail=True))
    half = solve_vlm(g, alpha=0.06, H=0.5, q_hat=0.02)
    full = solve_vlm(g, alpha=0.06, H=0.5, q_hat=0.02, use_symmetry=False)
    assert full.CL == pytest.approx(half.CL, rel=1e-10)
    assert full.Cm == pytest.approx(half.Cm, rel=1e-10)
    assert full.CDi == pytest.approx(half.CDi, rel=1e-9)


def test_model_options_refuse_bad_values():
    g = rectangular(n_span=8, tail=True)
    with pytest.raises(GeometryError, match="trailing_legs"):
        dataclasses.replace(g, trailing_legs="wind")
    with pytest.raises(GeometryError, match="trefftz_rule"):
        dataclasses.replace(g, trefftz_rule="avl")
    with pytest.raises(GeometryError, match="component_core"):
        dataclasses.replace(g, component_core=(0.0, -1.0))
    with pytest.raises(GeometryError, match="component"):
        dataclasses.replace(g.surfaces[0], component=1.5)
    with pytest.raises(InputError, match="trailing_legs"):
        solve_vlm(g, alpha=0.0, H=None, trailing_legs="wind")
    with pytest.raises(InputError, match="wake_core"):
        solve_vlm(_with_core(g), alpha=0.0, H=None, wake_core=0.1)


def test_avl_rule_is_body_in_free_air_and_freestream_in_ground_effect():
    """The .avl default: AVL's legs in free air, ours near the ground (body legs would
    descend into the ground, docs/vlm_solver.md)."""
    g = dataclasses.replace(rectangular(n_span=8, tail=True), trailing_legs="avl")
    assert assemble_vlm(g, alpha=0.05, H=None).trailing_legs == "body"
    assert assemble_vlm(g, alpha=0.05, H=0.5).trailing_legs == "freestream"
    a = solve_vlm(g, alpha=0.05, H=0.5)
    b = solve_vlm(g, alpha=0.05, H=0.5, trailing_legs="freestream")
    assert a.CL == b.CL and a.Cm == b.Cm
    c = solve_vlm(g, alpha=0.05, H=None)
    assert c.Cm == solve_vlm(g, alpha=0.05, H=None, trailing_legs="body").Cm



def _span_efficiency(g, alpha=0.05):
    s = solve_vlm(g, alpha=alpha, H=None)
    return s.CL ** 2 / (math.pi * g.b_ref ** 2 / g.S_ref * s.CDi)


def test_avl_trefftz_rule_converges_at_ten_strips():
    """AVL's Trefftz rule (the normal velocity at each strip's control-point station, the
    middle of the strip in the spacing variable) gives a rectangular AR 6 wing's span
    efficiency converged at 10 strips (measured spread 1.3e-4 over 10 .. 40); at the strips'
    midpoints it converges at first order (3.4 % from 10 to 20 strips)."""
    e = {rule: [_span_efficiency(dataclasses.replace(rectangular(AR=6.0, n_span=n),
                                                     trefftz_rule=rule))
                for n in (10, 20, 40)] for rule in ("control_station", "midpoint")}
    assert max(e["control_station"]) - min(e["control_station"]) < 5e-4
    d = np.abs(np.diff(e["midpoint"]))
    assert d[0] > 0.02 and d[0] / d[1] == pytest.approx(2.0, rel=0.15)


@pytest.mark.parametrize("H", [None, 0.5])
def test_avl_trefftz_rule_is_left_right_symmetric(H):
    g = dataclasses.replace(_with_core(rectangular(n_span=10, tail=True)),
                            trefftz_rule="control_station",
                            trailing_legs="avl")
    half = solve_vlm(g, alpha=0.06, H=H)
    full = solve_vlm(g, alpha=0.06, H=H, use_symmetry=False)
    assert full.CDi == pytest.approx(half.CDi, rel=1e-9)
