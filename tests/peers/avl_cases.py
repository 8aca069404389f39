"""The decks on which our lattice is compared with AVL 3.40 (tests/peers/test_vlm_vs_avl.py and
tools/avl_parity.py): ``cases(folder) -> {name: (deck path, alpha [deg])}``.

Decks are compared as written (each SURFACE its own AVL COMPONENT unless the deck says
otherwise), in free air at alpha = 2 deg and in ground effect (iZsym = 1) at alpha = 0.
Variants made here: spacing parameters on the rectangular wing, a ground plane put into a
free-air deck (``_header``), all surfaces put into one component (``_one_component``, to show
that the inter-component core matters), the endplates in a component of their own, and the
glider with flat sections (its AFILE camber: test_avl_airfoils.py).
"""

from __future__ import annotations

import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
DECKS = HERE / "decks"
EXAMPLES = HERE.parents[1] / "examples"

#: Free-air angle of attack of the comparison [deg] (AVL rotates the freestream by it, we
#: rotate the geometry; with AVL's trailing-leg convention the two are the same flow).
ALPHA_FREE = 2.0

SPACINGS = [(s, 1.0) for s in (1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 0.5, -1.5, 2.5)] + \
           [(-2.0, c) for c in (0.0, -1.0, 2.0, -2.0, 3.0, 0.75, -2.5)]


def spacing_name(ss: float, cs: float) -> str:
    return f"rect_S{ss:+g}_C{cs:+g}"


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
    text = re.sub(r"^(COMPONENT|INDEX)\s*\n[^\n]*\n", "", text, flags=re.M)
    return re.sub(r"^(SURFACE\s*\n[^\n]*\n(?:#[^\n]*\n)*[^\n]*\n)", r"\1COMPONENT\n1\n", text,
                  flags=re.M)


def _no_components(text: str) -> str:
    """The deck's COMPONENT lines removed: each SURFACE its own component (AVL's default)."""
    return re.sub(r"^(COMPONENT|INDEX)\s*\n[^\n]*\n", "", text, flags=re.M)


def _flat_sections(text: str) -> str:
    return re.sub(r"^AFILE\s*\n[^\n]*\n", "", text, flags=re.M)


def cases(folder: Path) -> dict[str, tuple[Path, float]]:
    """name -> (deck written into ``folder``, alpha [deg])."""
    out: dict[str, tuple[Path, float]] = {}

    def put(name, text, alpha):
        p = folder / f"{name}.avl"
        p.write_text(text)
        out[name] = (p, alpha)

    rect = (DECKS / "rect_ar10.avl").read_text()
    for ss, cs in SPACINGS:
        put(spacing_name(ss, cs), rect.replace("8  1.0  20  -2.0", f"8  {cs}  20  {ss}"),
            ALPHA_FREE)
    put("tip_to_root", (DECKS / "tip_to_root.avl").read_text(), ALPHA_FREE)
    cranked = (DECKS / "cranked_sections.avl").read_text()
    put("cranked", cranked, ALPHA_FREE)
    put("cranked_alpha0", cranked, 0.0)
    put("cranked_ground", _header(cranked, "0 1 -0.45"), 0.0)
    put("rect_incidence_ground",
        _header(rect.replace("YDUPLICATE", "ANGLE\n2.0\nYDUPLICATE"), "0 1 -0.25"), 0.0)
    tail = (DECKS / "wing_high_tail.avl").read_text()
    put("wing_high_tail", tail, ALPHA_FREE)
    put("wing_high_tail_one_component", _one_component(tail), ALPHA_FREE)
    paper = (EXAMPLES / "paper_aircraft.avl").read_text()
    put("paper_aircraft", paper, 0.0)
    put("paper_aircraft_one_component", _one_component(paper), 0.0)
    put("paper_aircraft_free", _header(paper, "0 0 0"), ALPHA_FREE)
    put("paper_aircraft_free_one_component", _header(_one_component(paper), "0 0 0"),
        ALPHA_FREE)
    # AVL's CORE line: a chord-based core (VRCOREC) that exceeds the width-based one
    put("paper_aircraft_free_core_chord", _header(paper, "0 0 0").replace(
        "#====", "CORE\n0.3 1.0 1.0\n#====", 1), ALPHA_FREE)
    put("glider_flat", _flat_sections((EXAMPLES / "glider.avl").read_text()), ALPHA_FREE)
    # vertical surfaces: endplates on the tips, twin fins and a centreline ventral fin
    endplates = (DECKS / "endplate_wing.avl").read_text()
    put("endplates", endplates, ALPHA_FREE)
    put("endplates_components", _no_components(endplates), ALPHA_FREE)
    put("endplates_alpha0", endplates, 0.0)
    put("endplates_ground", _header(endplates, "0 1 -0.4"), 0.0)
    put("endplates_components_ground", _header(_no_components(endplates), "0 1 -0.4"), 0.0)
    put("endplates_off", re.sub(r"SURFACE\nEndplate.*", "", endplates, flags=re.S), ALPHA_FREE)
    fins = (DECKS / "twin_fins.avl").read_text()
    put("twin_fins", fins, ALPHA_FREE)
    put("twin_fins_components", _no_components(fins), ALPHA_FREE)
    put("twin_fins_ground", _header(fins, "0 1 -0.6"), 0.0)
    return out
