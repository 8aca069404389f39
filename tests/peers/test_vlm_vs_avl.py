"""Our vortex lattice on AVL decks against AVL 3.40 itself (``optvl``) on the same decks.

Both codes build the same mesh from a deck (AVL's SPACER/CSPACER rules, Ainc tilting the
normals, the control panels keeping their spacing) and, for ``.avl`` decks, solve the same
model: trailing legs along the body x axis in free air (``trailing_legs="avl"``) and AVL's
Leishman core between COMPONENTs (``component_core``, VRCOREW = 2 strip widths, on the AIC and
at the force points). The decks (tests/peers/avl_cases.py) are compared as written, each
SURFACE its own component unless the deck says otherwise: free air at alpha = 2 deg, ground
effect (iZsym = 1) at alpha = 0. Measured (``PYTHONPATH=src python tools/avl_parity.py``):
C_L and C_m agree to 5.8e-9 on every deck, the whole difference being AVL's 1/(4 pi) =
0.079577472 (5.7e-9 above the exact value). The near-field (Kutta-Joukowski) drag equals
AVL's CDi to the same 5.7e-9 and, with AVL's Trefftz rule (``trefftz_rule="control_station"``:
each strip's normal velocity at its control-point station, in the plane normal to the legs),
the Trefftz-plane CDi equals AVL's CDff to 1.1e-8. The tests assert the issue's 0.05 %.

Where the models still differ (not compared here):
- ground effect at alpha != 0: AVL tilts the freestream and keeps the images reflected about
  a body-axes plane (the ground condition on the horizontal ground fails at O(alpha)); here
  the geometry rotates above a horizontal ground, the ground condition holds and the legs
  leave the trailing edge parallel to the ground (docs/vlm_solver.md says why);
- (AFILE camber is AVL's rule too; the cambered decks and the glider with its AFILE are
  compared in test_avl_airfoils.py. Here the glider has flat sections: its dihedral, Ainc,
  SCALE/TRANSLATE, fin and T-tail, components as written, kept.)

With our TOML model instead (legs along the freestream, no core) the same decks differ by
+1.7e-4 (flat), +8.4e-4 (cambered, cranked_sections.avl) in C_L at 2 deg, and on
examples/paper_aircraft.avl as written by -13 % in C_m at alpha = 0 in ground effect
(``tools/avl_parity.py`` prints both); the tests below show that each of the two model
options moves the answer by more than the tolerance, so agreeing with AVL tests them.

Run: ``python -m pytest tests/peers -q`` (optvl from the ``test`` extra; see avl_peer.py for
how its wheel is loaded).
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from avl_cases import SPACINGS, cases, spacing_name
from avl_peer import avl_skip_reason, run_avl

from groundeffect.aero3d.solver import solve_vlm
from groundeffect.config.avl import parse_avl

REL = 5e-4  # the 0.05 %

pytestmark = pytest.mark.skipif(avl_skip_reason() is not None,
                                reason=str(avl_skip_reason()))


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    decks = cases(tmp_path_factory.mktemp("avl_decks"))
    avl = run_avl(list(decks.values()))
    out = {}
    for (name, (deck, alpha)), ref in zip(decks.items(), avl):
        g, info = parse_avl(deck)
        ours = solve_vlm(g, alpha=math.radians(alpha), H=info["ground_height_m"])
        out[name] = (ours, ref, dict(info, geometry=g))
    return out


NAMES = [spacing_name(s, c) for s, c in SPACINGS] + [
    "tip_to_root", "cranked", "cranked_alpha0", "cranked_ground", "rect_incidence_ground",
    "wing_high_tail", "wing_high_tail_one_component", "paper_aircraft",
    "paper_aircraft_one_component", "paper_aircraft_free", "paper_aircraft_free_one_component",
    "paper_aircraft_free_core_chord",
    "glider_flat", "endplates", "endplates_components", "endplates_alpha0", "endplates_ground",
    "endplates_components_ground", "endplates_off", "twin_fins", "twin_fins_components",
    "twin_fins_ground"]


@pytest.mark.parametrize("name", NAMES)
def test_lattice_reproduces_avl_on_the_same_deck(compared, name):
    ours, ref, _ = compared[name]
    assert ours.CL == pytest.approx(ref["CL"], rel=REL), (name, ours.CL, ref["CL"])
    assert ours.Cm == pytest.approx(ref["Cm"], rel=REL), (name, ours.Cm, ref["Cm"])


@pytest.mark.parametrize("name", NAMES)
def test_drag_is_avls(compared, name):
    """The forces on the bound vortices are AVL's in every component: the near-field
    (Kutta-Joukowski) drag is AVL's CDi (its near-field induced drag), measured 5.7e-9; and
    with AVL's Trefftz rule (``trefftz_rule="control_station"``) our CDi is AVL's
    Trefftz-plane CDff, measured 1.1e-8 (twice the 1/(4 pi) offset: the drag goes as Gamma^2)."""
    ours, ref, _ = compared[name]
    assert ours.CD_near_field == pytest.approx(ref["CDi"], rel=REL)
    assert ours.CDi == pytest.approx(ref["CDff"], rel=REL)


def test_ground_decks_are_solved_in_ground_effect(compared):
    """The ground comparisons are really near the ground (iZsym = 1 read as H), and the ground
    changes C_L by far more than the tolerance (so the agreement tests the images)."""
    g_ours, g_ref, info = compared["cranked_ground"]
    f_ours, f_ref, _ = compared["cranked_alpha0"]
    assert info["ground_height_m"] == pytest.approx(0.45)
    assert g_ref["CL"] / f_ref["CL"] - 1 > 0.1 and g_ours.CL / f_ours.CL - 1 > 0.1


def test_spacings_change_the_answer(compared):
    """The spacing variants are different meshes (AVL's C_L moves by more than 0.05 % between
    them), so agreeing with each one tests the spacing rule, not a common answer."""
    cl = [compared[spacing_name(s, 1.0)][1]["CL"] for s in (1.0, 2.0, -2.0, 0.5)]
    assert max(cl) / min(cl) - 1 > 10 * REL


def test_endplates_are_solved_and_matter(compared):
    """The endplates (vertical, on the tips, mirrored, with ground images) are in the lattice,
    carry a side load, and raise the lift by far more than the tolerance (AVL and we agree on
    both decks, so on the endplates' effect)."""
    on, ref_on, info = compared["endplates"]
    off, ref_off, _ = compared["endplates_off"]
    assert "Endplate" in on.lattice.surface_names
    assert ref_on["CL"] / ref_off["CL"] - 1 > 0.05
    assert on.CL / off.CL - 1 == pytest.approx(ref_on["CL"] / ref_off["CL"] - 1, rel=1e-3)
    ground, _, ginfo = compared["endplates_ground"]
    free0, _, _ = compared["endplates_alpha0"]
    assert ginfo["ground_height_m"] == pytest.approx(0.4) and ground.CL > 1.2 * free0.CL
    m = on.lattice.surface_index == on.lattice.surface_names.index("Endplate")
    assert abs(on.lattice.normal_geometric[m, 1]).min() > 0.999   # normals along y
    assert abs(on.Gamma[m]).max() > 0.1 * abs(on.Gamma).max()     # loaded


def test_centreline_fin_carries_no_load_in_symmetric_flight(compared):
    """A fin in the plane y = 0 is solved (both halves) and, by symmetry, carries nothing."""
    fins, _, info = compared["twin_fins"]
    assert info["centreline_surfaces"] == ["Ventral"] and not fins.lattice.symmetric
    lat = fins.lattice
    ventral = lat.surface_index == lat.surface_names.index("Ventral")
    twin = lat.surface_index == lat.surface_names.index("Fins")
    assert abs(fins.Gamma[ventral]).max() < 1e-12 * abs(fins.Gamma).max()
    assert abs(fins.Gamma[twin]).max() > 0.01 * abs(fins.Gamma).max()


def test_every_case_is_compared(compared):
    assert sorted(NAMES) == sorted(compared)


def test_a_core_line_is_read_and_matters(compared):
    """CORE 0.3 1.0 (a core of 0.3 strip chords, larger than 1 strip width here) moves C_m by
    far more than the tolerance from AVL's default core, in AVL and in ours alike."""
    ours, ref, info = compared["paper_aircraft_free_core_chord"]
    base, ref0, _ = compared["paper_aircraft_free"]
    assert info["geometry"].component_core == (0.3, 1.0)
    assert abs(ref["Cm"] / ref0["Cm"] - 1.0) > 20 * REL
    assert ours.Cm / base.Cm - 1.0 == pytest.approx(ref["Cm"] / ref0["Cm"] - 1.0, rel=1e-3)


@pytest.mark.parametrize("written,one", [("paper_aircraft", "paper_aircraft_one_component"),
                                         ("paper_aircraft_free",
                                          "paper_aircraft_free_one_component"),
                                         ("wing_high_tail", "wing_high_tail_one_component"),
                                         ("endplates_components", "endplates")])
def test_the_component_core_matters(compared, written, one):
    """The decks as written (several components) and with one COMPONENT differ by far more
    than the tolerance in AVL and in ours, by the same amount: the agreement above tests the
    inter-component core, not a common answer."""
    (o_w, r_w, _), (o_1, r_1, _) = compared[written], compared[one]
    d_avl = r_w["Cm"] / r_1["Cm"] - 1.0
    d_ours = o_w.Cm / o_1.Cm - 1.0
    assert abs(d_avl) > 20 * REL
    assert d_ours == pytest.approx(d_avl, rel=1e-3)
    assert o_w.lattice.n_panels == o_1.lattice.n_panels


@pytest.mark.parametrize("name", ["cranked", "wing_high_tail", "paper_aircraft_free"])
def test_the_trailing_leg_convention_matters(compared, name):
    """At alpha = 2 deg our freestream legs (the TOML model) would miss AVL by more than the
    tolerance on these decks; AVL's convention (the .avl default) reproduces it."""
    ours, ref, info = compared[name]
    assert info["geometry"].trailing_legs == "avl" and ours.alpha > 0.03
    other = solve_vlm(dataclasses.replace(info["geometry"], trailing_legs="freestream"),
                      alpha=ours.alpha, H=info["ground_height_m"])
    miss = max(abs(other.CL / ref["CL"] - 1.0), abs(other.Cm / ref["Cm"] - 1.0))
    assert miss > REL
