"""Vertical surfaces (endplates, fins) in the vortex lattice: geometry, ground images, symmetry.
AVL itself on the same decks: tests/peers/test_vlm_vs_avl.py (endplates and fins to 1e-8)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from groundeffect.aero3d import assemble_vlm, solve_assembled, solve_vlm
from groundeffect.aero3d.kernels import horseshoe_influence
from groundeffect.errors import GeometryError
from groundeffect.geometry.lattice import build_lattice
from groundeffect.geometry.planform import AircraftGeometry, LiftingSurface, WingSection


def _wing_with_endplates(depth=0.15, height=0.25, n=8):
    wing = LiftingSurface("wing", (WingSection(0.0, 1.0, 0.0), WingSection(2.0, 1.0, 0.0)),
                          n_chord=4, n_span=n, incidence=np.radians(2.0))
    plate = LiftingSurface("endplates", (WingSection(2.0, 1.0, 0.0, -depth),
                                         WingSection(2.0, 1.0, 0.0, 0.0),
                                         WingSection(2.0, 1.0, 0.0, height)),
                           n_chord=4, n_span=6, span_spacing=1.0)
    return AircraftGeometry((wing, plate), S_ref=4.0, c_ref=1.0, b_ref=4.0, x_cg=0.25)


def test_endplate_lattice_is_vertical_mirrored_and_meets_the_tip():
    g = _wing_with_endplates()
    lat = build_lattice(g, use_symmetry=False)
    m = lat.surface_index == 1
    assert np.allclose(np.abs(lat.normal_geometric[m, 1]), 1.0)
    assert np.allclose(np.abs(lat.collocation[m, 1]), 2.0)
    assert set(np.sign(lat.collocation[m, 1])) == {-1.0, 1.0}
    # the tip's height is a strip edge of the plate, and the plate spans -0.15 .. 0.25 m
    z_edges = np.unique(np.round(np.concatenate([lat.a[m, 2], lat.b[m, 2]]), 12))
    assert 0.0 in z_edges and z_edges.min() == pytest.approx(-0.15)
    assert z_edges.max() == pytest.approx(0.25)
    assert lat.area[m].sum() == pytest.approx(2 * 0.4, rel=1e-12)


@pytest.mark.parametrize("H", [0.3, 0.6])
def test_zero_normal_velocity_on_the_ground_with_endplates(H):
    """Endplates reaching towards the ground, alpha = 4 deg: the images cancel w on z = 0."""
    g = _wing_with_endplates()
    system = assemble_vlm(g, alpha=np.radians(4.0), height=H)
    sol = solve_assembled(system)
    p = system.placed
    xs, ys = np.meshgrid(np.linspace(-2.0, 6.0, 17), np.linspace(-3.0, 3.0, 13))
    pts = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    args = (p.a, p.b, p.a_next, p.b_next, p.lattice.next_index)
    sym = p.lattice.symmetric
    w_all = horseshoe_influence(pts, *args, mirror_y=sym, ground=True)[..., 2] @ sol.Gamma
    w_real = horseshoe_influence(pts, *args, mirror_y=sym, ground=False)[..., 2] @ sol.Gamma
    assert np.max(np.abs(w_real)) > 1e-2 and np.max(np.abs(w_all)) < 1e-13


def test_endplates_symmetric_solve_equals_both_halves():
    g = _wing_with_endplates()
    half = solve_vlm(g, alpha=np.radians(3.0), height=0.4)
    full = solve_vlm(g, alpha=np.radians(3.0), height=0.4, use_symmetry=False)
    assert half.lattice.symmetric and not full.lattice.symmetric
    for k in ("CL", "Cm", "CDi"):
        assert getattr(half, k) == pytest.approx(getattr(full, k), rel=1e-9)


def test_endplate_below_the_ground_is_refused():
    g = _wing_with_endplates(depth=0.3)
    with pytest.raises(GeometryError, match="'endplates'.*at or below the ground"):
        solve_vlm(g, alpha=0.0, height=0.25)


def test_centreline_fin_must_not_be_mirrored_and_carries_no_load():
    wing = LiftingSurface("wing", (WingSection(0.0, 1.0, 0.0), WingSection(3.0, 1.0, 0.0)),
                          n_chord=4, n_span=8)
    fin = (WingSection(0.0, 0.5, 0.6, 0.0), WingSection(0.0, 0.3, 0.8, 0.5))
    with pytest.raises(GeometryError, match="plane y = 0"):
        LiftingSurface("fin", fin, n_chord=3, n_span=4)
    fin_s = LiftingSurface("fin", fin, symmetric=False, n_chord=3, n_span=4)
    g = AircraftGeometry((wing, fin_s), S_ref=6.0, c_ref=1.0, b_ref=6.0, x_cg=0.25)
    r = solve_vlm(g, alpha=np.radians(4.0), height=0.5)
    alone = solve_vlm(dataclasses.replace(g, surfaces=(wing,)), alpha=np.radians(4.0),
                      height=0.5)
    on_fin = r.lattice.surface_index == 1
    assert np.abs(r.Gamma[on_fin]).max() < 1e-12
    assert r.CL == pytest.approx(alone.CL, rel=1e-9) and r.Cm == pytest.approx(alone.Cm,
                                                                                rel=1e-9)
