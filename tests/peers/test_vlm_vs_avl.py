"""Our vortex lattice on AVL decks against AVL 3.40 itself (``optvl``) on the same decks.

Both codes build the same mesh from a deck (AVL's SPACER/CSPACER rules, Ainc tilting the
normals, the control panels keeping their spacing), so the coefficients agree to 0.05 %
(measured: 1e-7 .. 1e-4 at alpha -> 0) where the two models coincide:

- free air, flat planar decks, alpha = 2 deg: our trailing legs leave the trailing edge
  along the freestream, AVL's run along the body x axis; on a flat wing that differs at
  O(alpha^2) (measured +1.8e-4 in C_L at 2 deg, +1.1e-3 at 5 deg). On a cambered wing the
  difference is O(alpha) (the camber load's wake tilts by alpha): those decks are compared at
  alpha = 0;
- ground effect (iZsym = 1), planar decks at alpha = 0: AVL tilts the freestream and keeps
  the images where they are, which violates the ground condition at O(alpha); at alpha = 0 the
  two conventions are the same flow;
- several surfaces: AVL gives a vortex acting on another COMPONENT a core of 2 strip widths
  (Leishman's model, its default VRCOREW = 2); ours have none. Decks whose surfaces share one
  COMPONENT are compared (measured on examples/paper_aircraft.avl as written, with the
  default components: C_L +0.27 %, C_m -13 % at alpha -> 0 in ground effect: the model's
  difference, not the mesh's).
- AFILE camber: AVL splines the airfoil's mean line its own way; NACA sections agree, the
  glider's Clark Y file moves C_m by 1.6 % (docs/vlm_solver.md), so the glider is compared with
  flat sections (its dihedral, Ainc, SCALE/TRANSLATE, fin and T-tail kept).

Run: ``python -m pytest tests/peers -q`` (optvl from the ``test`` extra; see avl_peer.py for
how its wheel is loaded).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from avl_peer import avl_skip_reason, run_avl

from groundeffect.aero3d.solver import solve_vlm
from groundeffect.config.avl import parse_avl

HERE = Path(__file__).resolve().parent
DECKS = HERE / "decks"
EXAMPLES = HERE.parents[1] / "examples"
REL = 5e-4  # the 0.05 %

pytestmark = pytest.mark.skipif(avl_skip_reason() is not None,
                                reason=str(avl_skip_reason()))


def _header(text: str, sym: str) -> str:
    """Replace the 'iYsym iZsym Zsym' line (the third significant line) by ``sym``."""
    lines, k = text.splitlines(), 0
    for i, line in enumerate(lines):
        if line.split("!")[0].split("#")[0].strip():
            k += 1
            if k == 3:
                lines[i] = sym
                break
    return "\n".join(lines) + "\n"


def _one_component(text: str) -> str:
    """Every SURFACE in COMPONENT 1 (AVL then uses no core between them)."""
    return re.sub(r"^(SURFACE\s*\n[^\n]*\n(?:#[^\n]*\n)*[^\n]*\n)", r"\1COMPONENT\n1\n", text,
                  flags=re.M)


def _flat_sections(text: str) -> str:
    return re.sub(r"^AFILE\s*\n[^\n]*\n", "", text, flags=re.M)


RECT = (DECKS / "rect_ar10.avl").read_text()
SPACINGS = [(s, 1.0) for s in (1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 0.5, -1.5, 2.5)] + \
           [(-2.0, c) for c in (0.0, -1.0, 2.0, -2.0, 3.0, 0.75, -2.5)]


def _cases(tmp: Path) -> dict[str, tuple[Path, float]]:
    """name -> (deck, alpha [deg])."""
    cases = {}

    def put(name, text, alpha):
        p = tmp / f"{name}.avl"
        p.write_text(text)
        cases[name] = (p, alpha)

    for ss, cs in SPACINGS:
        put(f"rect_S{ss:+g}_C{cs:+g}",
            RECT.replace("8  1.0  20  -2.0", f"8  {cs}  20  {ss}"), 2.0)
    put("tip_to_root", (DECKS / "tip_to_root.avl").read_text(), 2.0)
    cranked = (DECKS / "cranked_sections.avl").read_text()
    put("cranked", cranked, 0.0)
    put("cranked_ground", _header(cranked, "0 1 -0.45"), 0.0)
    put("rect_incidence_ground",
        _header(RECT.replace("YDUPLICATE", "ANGLE\n2.0\nYDUPLICATE"), "0 1 -0.25"), 0.0)
    put("wing_high_tail", _one_component((DECKS / "wing_high_tail.avl").read_text()), 0.0)
    put("paper_aircraft", _one_component((EXAMPLES / "paper_aircraft.avl").read_text()), 0.0)
    put("paper_aircraft_free", _header(
        _one_component((EXAMPLES / "paper_aircraft.avl").read_text()), "0 0 0"), 0.0)
    put("glider_flat", _flat_sections(_one_component((EXAMPLES / "glider.avl").read_text())),
        0.0)
    # vertical surfaces: endplates on the tips, twin fins and a centreline ventral fin
    endplates = (DECKS / "endplate_wing.avl").read_text()
    put("endplates", endplates, 0.0)
    put("endplates_ground", _header(endplates, "0 1 -0.4"), 0.0)
    put("endplates_off", re.sub(r"SURFACE\nEndplate.*", "", endplates, flags=re.S), 0.0)
    fins = (DECKS / "twin_fins.avl").read_text()
    put("twin_fins", fins, 0.0)
    put("twin_fins_ground", _header(fins, "0 1 -0.6"), 0.0)
    return cases


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    cases = _cases(tmp_path_factory.mktemp("avl_decks"))
    avl = run_avl(list(cases.values()))
    out = {}
    for (name, (deck, alpha)), ref in zip(cases.items(), avl):
        g, info = parse_avl(deck)
        ours = solve_vlm(g, alpha=math.radians(alpha), height=info["ground_height_m"])
        out[name] = (ours, ref, info)
    return out


@pytest.mark.parametrize("name", [f"rect_S{s:+g}_C{c:+g}" for s, c in SPACINGS]
                         + ["tip_to_root", "cranked", "cranked_ground", "rect_incidence_ground",
                            "wing_high_tail", "paper_aircraft", "paper_aircraft_free",
                            "glider_flat", "endplates", "endplates_ground", "endplates_off",
                            "twin_fins", "twin_fins_ground"])
def test_lattice_reproduces_avl_on_the_same_deck(compared, name):
    ours, ref, _ = compared[name]
    assert ours.CL == pytest.approx(ref["CL"], rel=REL), (name, ours.CL, ref["CL"])
    assert ours.Cm == pytest.approx(ref["Cm"], rel=REL), (name, ours.Cm, ref["Cm"])


def test_ground_decks_are_solved_in_ground_effect(compared):
    """The ground comparisons are really near the ground (iZsym = 1 read as H), and the ground
    changes C_L by far more than the tolerance (so the agreement tests the images)."""
    g_ours, g_ref, info = compared["cranked_ground"]
    f_ours, f_ref, _ = compared["cranked"]
    assert info["ground_height_m"] == pytest.approx(0.45)
    assert g_ref["CL"] / f_ref["CL"] - 1 > 0.1 and g_ours.CL / f_ours.CL - 1 > 0.1


def test_spacings_change_the_answer(compared):
    """The spacing variants are different meshes (AVL's C_L moves by more than 0.05 % between
    them), so agreeing with each one tests the spacing rule, not a common answer."""
    cl = [compared[f"rect_S{s:+g}_C+1"][1]["CL"] for s in (1.0, 2.0, -2.0, 0.5)]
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
    assert ginfo["ground_height_m"] == pytest.approx(0.4) and ground.CL > 1.2 * on.CL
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
