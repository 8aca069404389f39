"""Ground images of the 3D panel method: zero normal velocity on the ground at alpha != 0,
image solution = explicit mirror body, and the decay of the ground's effect with height."""

import numpy as np
import pytest

from groundeffect.aero3d.panel_solver import PanelReference, field_velocity, solve_panel
from groundeffect.errors import GeometryError
from groundeffect.geometry.surface_mesh import SurfaceMesh, ellipsoid_mesh

REF = PanelReference(S_ref=np.pi, c_ref=1.0, b_ref=2.0, cg=(0.0, 0.0),
                     height_reference=(0.0, 0.0))
ALPHA = np.radians(5.0)


@pytest.fixture(scope="module")
def body():
    return ellipsoid_mesh(3.0, 1.0, 0.5, n_theta=16, n_phi=16)


def test_no_flow_through_the_ground(body):
    s = solve_panel(body, REF, alpha=ALPHA, H=1.2)
    g = np.array([[x, y, 0.0] for x in np.linspace(-5, 5, 11) for y in np.linspace(-3, 3, 7)])
    v = field_velocity(s, g)
    assert np.abs(v).max() > 1e-2  # the body disturbs the flow there
    print(f"max |w| on the ground {np.abs(v[:, 2]).max():.1e} V (max |v| {np.abs(v).max():.3f})")
    assert np.abs(v[:, 2]).max() < 1e-10


def test_image_equals_explicit_mirror_body(body):
    s = solve_panel(body, REF, alpha=ALPHA, H=1.2)
    verts = s.system.vertices
    both = SurfaceMesh(vertices=np.concatenate([verts, verts * [1.0, 1.0, -1.0]]),
                       quads=np.concatenate([body.quads, body.quads[:, ::-1] + len(verts)]))
    s2 = solve_panel(both, REF, alpha=0.0, H=None)
    n = body.n_panels
    print(f"image vs explicit mirror: max |d mu| {np.abs(s2.mu[:n] - s.mu).max():.1e}")
    assert np.abs(s2.mu[:n] - s.mu).max() < 1e-8
    assert np.abs(s2.Cp[:n] - s.Cp).max() < 1e-8


def test_ground_effect_decays_like_image_dipoles(body):
    """A non-lifting body sees its image as a dipole at 2H: the moment change falls as H^-3,
    the lift (a dipole-dipole force) as H^-4, far from the ground."""
    free = solve_panel(body, REF, alpha=ALPHA, H=None)
    d = {H: solve_panel(body, REF, alpha=ALPHA, H=H) for H in (8.0, 16.0)}
    cm_order = np.log2((d[8.0].Cm - free.Cm) / (d[16.0].Cm - free.Cm))
    cl_order = np.log2((d[8.0].CL - free.CL) / (d[16.0].CL - free.CL))
    print(f"ground effect decay H = 8 -> 16: C_m order {cm_order:.2f}, C_L order {cl_order:.2f}")
    assert cm_order == pytest.approx(3.0, abs=0.3)
    assert cl_order == pytest.approx(4.0, abs=0.3)


def test_body_through_the_ground_is_refused(body):
    with pytest.raises(GeometryError, match="below the ground"):
        solve_panel(body, REF, alpha=ALPHA, H=0.4)
