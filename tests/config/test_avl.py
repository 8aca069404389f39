"""AVL geometry files: the examples against hand-computed geometry, and clear refusals."""

import math
import re
from pathlib import Path

import numpy as np
import pytest

from groundeffect.config import load_aircraft
from groundeffect.config.avl import parse_avl
from groundeffect.errors import ConfigError, GeometryError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_glider_hand_computed():
    a = load_aircraft(EXAMPLES / "glider.avl")
    g = a.geometry
    info = a.raw["avl"]
    assert (g.S_ref, g.c_ref, g.b_ref, g.x_cg, g.z_cg) == (10.5, 0.7, 15.0, 0.30, 0.0)
    assert info["CDp"] == 0.012 and info["ground_height_m"] is None
    # the fin is kept (it was once dropped): in the plane y = 0, not duplicated
    assert info["ignored_surfaces"] == [] and info["centreline_surfaces"] == ["Fin"]
    wing, stab, fin = g.surfaces
    assert fin.vertical and not fin.symmetric and fin.area() == 0.0
    assert [(s.y, s.z_le, s.chord) for s in fin.sections] == [(0.0, 0.0, 0.8), (0.0, 1.1, 0.5)]
    assert wing.name == "Wing" and stab.name == "Stab"
    # wing: two trapezoids per half, (0.9 + 0.7)/2 * 4 + (0.7 + 0.4)/2 * 3.5 = 5.125 m^2
    assert wing.area() == pytest.approx(2 * 5.125)
    assert [s.z_le for s in wing.sections] == [0.0, 0.14, 0.55]
    # ANGLE 2 deg is added to every section's Ainc (0, 0, -1.5)
    assert [math.degrees(s.twist) for s in wing.sections] == pytest.approx([2.0, 2.0, 0.5])
    assert wing.n_chord == 10 and wing.n_span == 12 + 8      # Nspan summed over sections
    # spacings kept as AVL defines them (its parameter), per-SECTION counts per interval
    assert wing.chord_spacing == 1.0 and wing.span_intervals == ((12, 1.0), (8, 1.0))
    assert wing.incidence_rule == "normals" and not wing.split_at_hinge  # AVL's rules
    (flap,) = wing.controls
    assert (flap.name, flap.chord_fraction, flap.y_start, flap.y_end) == ("flap", pytest.approx(0.25), 0.0, 4.0)
    # the aileron (SgnDup = -1: opposite deflections left and right) has no lift or pitching
    # moment in symmetric flight; it was once kept and deflected alike on both sides (a flap)
    assert info["ignored_controls"] == ["Wing.aileron"]
    # Clark Y from AFILE: about 3.5-4 % camber
    assert 0.03 < wing.sections[0].camber.z_over_c.max() < 0.045
    # stab: SCALE 2 then TRANSLATE (4.2, 0, 1.1): chords 0.5, 0.3 at y = 0, 1.5
    assert [s.chord for s in stab.sections] == pytest.approx([0.5, 0.3])
    assert [s.y for s in stab.sections] == pytest.approx([0.0, 1.5])
    assert [s.x_le for s in stab.sections] == pytest.approx([4.2, 4.3])
    assert [s.z_le for s in stab.sections] == pytest.approx([1.1, 1.1])
    assert math.degrees(stab.sections[0].twist) == pytest.approx(-1.0)
    assert stab.area() == pytest.approx(1.2)
    assert stab.span_spacing == 0.0 and stab.n_span == 6
    assert stab.controls[0].chord_fraction == pytest.approx(0.4)
    assert np.allclose(stab.sections[0].camber.z_over_c, 0.0, atol=1e-12)   # NACA 0012
    # parameters an AVL file lacks: c_bar = Cref, A = Bref^2/Sref
    assert a.parameters.c_bar == 0.7
    assert a.parameters.aspect_ratio == pytest.approx(15.0**2 / 10.5)


def test_paper_aircraft_avl_has_ground_plane():
    a = load_aircraft(EXAMPLES / "paper_aircraft.avl")
    g = a.geometry
    # ground at Zsym = -10 m below the wing (z_le = 0): H = 10 m, z = H/c = 2
    assert a.raw["avl"]["ground_height_m"] == pytest.approx(10.0)
    assert g.wing.area() == pytest.approx(250.0) and g.wing.span == pytest.approx(50.0)
    assert g.height_reference == pytest.approx((1.25, 0.0))
    assert g.wing.controls[0].y_end == 17.5
    assert g.wing.sections[0].camber.name.upper().replace(" ", "") == "NACA2412"
    assert g.tails[0].sections[0].x_le == pytest.approx(17.8051)
    assert g.tails[0].sections[0].z_le == pytest.approx(5.0)
    assert g.x_cg == pytest.approx(2.239)
    # tail volume from the geometry: S_t l_t / (S c) with l_t between the quarter chords
    S_t = 2 * 9.4491 * 3.7796
    l_t = 17.8051 + 3.7796 / 4 - 1.25
    assert a.parameters.tail_volume == pytest.approx(S_t * l_t / 1250, rel=1e-9)
    assert a.parameters.tail_volume == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("z", [None, 1.0])
def test_avl_and_toml_of_the_same_aircraft_solve_alike(paper_aircraft, z):
    """examples/paper_aircraft.avl describes the default TOML configuration (flap deflection set
    at solve time, as AVL does): two parsers, one lattice, the same coefficients once the TOML
    surfaces take AVL's control rule (the panels keep their spacing across the hinge; the TOML
    default makes the hinge a panel edge: with the 20 deg flap on 8 chordwise panels that gives
    C_L 2 % higher in free air at 7 deg, see docs/vlm_solver.md), AVL's trailing legs and its
    core between the two components (wing, tail: each its own, as in the deck and in TOML)
    and its Trefftz rule."""
    import dataclasses

    from groundeffect.aero3d import solve_vlm

    a = load_aircraft(EXAMPLES / "paper_aircraft.avl")
    H = None if z is None else z * 5.0
    g = paper_aircraft.geometry
    g = dataclasses.replace(g, surfaces=tuple(
        dataclasses.replace(s, split_at_hinge=False, incidence_rule="normals")
        for s in g.surfaces), trailing_legs="avl", component_core=(0.0, 2.0),
        trefftz_rule="control_station")
    ref = solve_vlm(g, alpha=math.radians(7), H=H)
    avl = solve_vlm(a.geometry, alpha=math.radians(7), H=H,
                    control_deflections={"flap": math.radians(20)})
    assert avl.lattice.n_panels == ref.lattice.n_panels
    for key in ("CL", "Cm", "CDi"):
        assert getattr(avl, key) == pytest.approx(getattr(ref, key), rel=1e-10, abs=1e-12)


def _avl(tmp_path, body, header="0\n0 0 0\n10 1 10\n0.25 0 0\n"):
    p = tmp_path / "x.avl"
    p.write_text("test\n" + header + body)
    return p


WING = """SURFACE
W
4 1.0 6 1.0
YDUPLICATE
0.0
SECTION
0 0 0 1 0
SECTION
0 5 0 1 0
"""


def test_minimal_and_comments(tmp_path):
    g, info = parse_avl(_avl(tmp_path, "# a comment\n" + WING.replace("0 5 0 1 0", "0 5 0 1 0 ! tip")))
    assert g.wing.area() == pytest.approx(10.0) and g.wing.symmetric
    assert info["iZsym"] == 0


@pytest.mark.parametrize("body, header, needle", [
    (WING.replace("0 5 0 1 0", "0 5 0 -1 0"), None, "SECTION Chord = -1 m is outside"),
    (WING.replace("YDUPLICATE\n0.0", "YDUPLICATE\n1.0"), None, "only duplication about y = 0"),
    (WING.replace("SECTION\n0 5 0 1 0\n", ""), None, "has 1 SECTION(s)"),
    (WING + "NACA\n23012\n", None, "only 4-digit"),
    (WING + "AFILE\nmissing.dat\n", None, "AFILE 'missing.dat' is not a file"),
    (WING + "CONTROL\nslat 1 -0.2 0 0 0 1\n", None, "only trailing-edge controls"),
    (WING.replace("4 1.0 6 1.0", "4 1.0"), None, "give Nspan Sspace"),
    (WING, "0.3\n0 0 0\n10 1 10\n0.25 0 0\n", "Mach = 0.3"),
    (WING, "0\n0 -1 0\n10 1 10\n0.25 0 0\n", "iZsym = -1"),
    (WING, "0\n0 2 0\n10 1 10\n0.25 0 0\n", "iZsym = 2 must be 0 or 1"),
    (WING, "0\n0.5 0 0\n10 1 10\n0.25 0 0\n", "iYsym = 0.5 must be 0 or 1"),
    (WING, "0\n0 1 0.5\n10 1 10\n0.25 0 0\n", "ground plane Zsym = 0.5"),
    (WING, "0\n0 0 0\n-10 1 10\n0.25 0 0\n", "Sref = -10 must be > 0"),
    (WING, "0\n0 0 0\n10 1 ten\n0.25 0 0\n", "header Bref must be a number"),
    (WING.replace("4 1.0 6 1.0", "4.5 1.0 6 1.0"), None, "Nchord = 4.5 must be a whole"),
    (WING.replace("4 1.0 6 1.0", "4 1.0 6.5 1.0"), None, "Nspan = 6.5 must be a whole"),
    (WING.replace("0 5 0 1 0", "0 5 0 1 95"), None, "SECTION Ainc = 95 deg is outside"),
    (WING.replace("YDUPLICATE", "ANGLE\n-91\nYDUPLICATE"), None, "ANGLE dAinc = -91 deg is outside"),
    ("FOO\n", None, "expected SURFACE or BODY"),
    (WING + WING.replace("SURFACE\nW", "SURFACE\nT"), None, "lies inside"),
])
def test_bad_avl_refused(tmp_path, body, header, needle):
    args = (body,) if header is None else (body, header)
    with pytest.raises(ConfigError) as info:
        load_aircraft(_avl(tmp_path, *args))
    assert needle in str(info.value) and "x.avl" in str(info.value), str(info.value)


def test_control_gain_scales_the_deflection_and_antisymmetric_controls_are_left_out(tmp_path):
    """AVL turns a control's panels by gain x the control variable; SgnDup = -1 on a duplicated
    surface is an aileron (no symmetric load)."""
    from groundeffect.aero3d import solve_vlm

    def wing(gain, sgn):
        body = WING.replace("SECTION\n0 0 0 1 0\n",
                            f"SECTION\n0 0 0 1 0\nCONTROL\nflap {gain} 0.7 0 1 0 {sgn}\n")
        return body.replace("SECTION\n0 5 0 1 0\n",
                            f"SECTION\n0 5 0 1 0\nCONTROL\nflap {gain} 0.7 0 1 0 {sgn}\n")

    g1, _ = parse_avl(_avl(tmp_path, wing(1.0, 1.0)))
    g2, _ = parse_avl(_avl(tmp_path, wing(2.0, 1.0)))
    a = np.radians(2.0)
    one = solve_vlm(g1, alpha=a, H=None, control_deflections={"flap": np.radians(6.0)})
    two = solve_vlm(g2, alpha=a, H=None, control_deflections={"flap": np.radians(3.0)})
    assert two.CL == pytest.approx(one.CL, rel=1e-12) and two.Cm == pytest.approx(one.Cm,
                                                                                  rel=1e-12)
    assert one.CL > solve_vlm(g1, alpha=a, H=None).CL + 0.1
    with pytest.raises(GeometryError, match=r"gain 2 x deflection 50 deg turns its panels by "
                                            r"100 deg"):
        solve_vlm(g2, alpha=a, H=None, control_deflections={"flap": np.radians(50.0)})
    g3, info = parse_avl(_avl(tmp_path, wing(1.0, -1.0)))
    assert g3.wing.controls == () and info["ignored_controls"] == ["W.flap"]


def test_inline_airfoil_matches_the_same_file(tmp_path):
    """AIRFOIL (inline coordinates, our own mean-line split) and AFILE (the section library)
    of the same Clark Y give the same mean line within 2e-4 c."""
    from groundeffect.geometry.airfoil import builtin_section_path

    dat = builtin_section_path("clarky").read_text().splitlines()[1:]
    inline = "AIRFOIL\n" + "\n".join(dat) + "\n"
    (tmp_path / "cy.dat").write_text(builtin_section_path("clarky").read_text())
    body_inline = WING.replace("0 0 0 1 0\n", "0 0 0 1 0\n" + inline, 1)
    body_file = WING.replace("0 0 0 1 0\n", "0 0 0 1 0\nAFILE\ncy.dat\n", 1)
    g1, _ = parse_avl(_avl(tmp_path, body_inline))
    g2, _ = parse_avl(_avl(tmp_path, body_file))
    c1, c2 = g1.wing.sections[0].camber, g2.wing.sections[0].camber
    x = np.linspace(0.02, 0.98, 49)
    assert np.max(np.abs(c1.height(x) - c2.height(x))) < 2e-4
    assert c1.height(0.3) > 0.03


def test_iysym_mirrors_and_body_is_skipped(tmp_path):
    body = WING.replace("YDUPLICATE\n0.0\n", "") + "BODY\nfuse\n12 1.0\nBFIL\nfuse.dat\n"
    g, info = parse_avl(_avl(tmp_path, body, header="0\n1 0 0\n10 1 10\n0.25 0 0\n"))
    assert g.wing.symmetric and g.wing.area() == pytest.approx(10.0)
    assert info["iYsym"] == 1
    g2, _ = parse_avl(_avl(tmp_path, WING.replace("YDUPLICATE\n0.0\n", "")))
    assert not g2.wing.symmetric and g2.wing.area() == pytest.approx(5.0)


TAIL = """SURFACE
T
3 1.0 4 1.0
YDUPLICATE
0.0
TRANSLATE
4.0 0.0 0.5
SECTION
0 0 0 0.5 0
SECTION
0 1.5 0 0.5 0
"""


def test_components_and_core_are_read(tmp_path):
    """AVL's rules: each SURFACE is its own component (its number in the file) unless
    COMPONENT/INDEX says otherwise; CORE (anywhere, the last one holds) sets VRCOREC, VRCOREW;
    an .avl geometry takes AVL's trailing legs and core."""
    g, _ = parse_avl(_avl(tmp_path, WING + TAIL))
    assert [s.component for s in g.surfaces] == [1, 2]
    assert g.trailing_legs == "avl" and g.component_core == (0.0, 2.0)
    assert g.component_indices().tolist() == [0, 1]
    g, _ = parse_avl(_avl(tmp_path, WING.replace("YDUPLICATE", "INDEX\n7\nYDUPLICATE")
                          + TAIL.replace("YDUPLICATE", "COMPONENT\n7\nYDUPLICATE")))
    assert [s.component for s in g.surfaces] == [7, 7] and g.component_indices().tolist() == [0, 0]
    g, _ = parse_avl(_avl(tmp_path, "CORE\n0.1 1.0 1.0\n" + WING
                          + TAIL.replace("YDUPLICATE", "CORE\n0.0 3.0 1.0\nYDUPLICATE")))
    assert g.component_core == (0.0, 3.0)


@pytest.mark.parametrize("body, needle", [
    (WING.replace("YDUPLICATE", "COMPONENT\n1.5\nYDUPLICATE"), "COMPONENT 1.5 must be a whole"),
    ("CORE\n0.0 -2.0 1.0\n" + WING, "VRCOREW = -2: give VRCOREC in [0, 5]"),
    ("CORE\n9.0 2.0 1.0\n" + WING, "VRCOREC = 9, VRCOREW = 2: give"),
    ("CORE\n0.0 2.0\n" + WING, "CORE VRCOREC VRCOREW SRCORE (3 numbers)"),
])
def test_bad_components_and_cores_refused(tmp_path, body, needle):
    with pytest.raises(ConfigError, match=re.escape(needle)):
        parse_avl(_avl(tmp_path, body))
