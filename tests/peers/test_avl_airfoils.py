"""Cambered AVL decks (AFILE, AIRFOIL, NACA, X1 X2, CLAF) against AVL 3.40 itself (``optvl``).

Our lattice reads a ``.avl`` deck's airfoils by AVL's rule (geometry/avl_camber.py), so on the
same deck the two codes agree to the mesh tolerance: measured 5.7e-9 in C_L and C_m on every
deck here, at alpha = 0 and 2 deg in free air (AVL's body-axis trailing legs and component
core, trailing_legs="body") and on a planar deck in ground effect (iZsym = 1) at alpha = 0.
The rule's own tests against analytic mean lines are in tests/geometry/test_avl_camber.py.

The sections: the glider's Clark Y file as written, NACA 2412 as a coordinate file and as the
NACA keyword, a reflexed section and a cusped one (coordinates written here), at several
chordwise counts and Cspace values; a tapered wing blending two different files between its
sections; an X1 X2 range; inline AIRFOIL coordinates; a file repeating its leading-edge point
(AVL splits its spline there, our reader drops the copy: measured 1e-5 in C_L, 2e-5 in C_m);
CLAF factors; the glider as written (its components) and in one component. Lednicer files are
not compared: AVL reads their count line as a point.

Run: ``python -m pytest tests/peers/test_avl_airfoils.py -q``.
"""

from __future__ import annotations

import dataclasses
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from avl_cases import _one_component
from avl_peer import avl_skip_reason, solve_both

from groundeffect.aero3d.solver import solve_vlm
from groundeffect.config.geometry import camber_from_airfoil
from groundeffect.geometry.airfoil import naca_airfoil
from groundeffect.geometry.naca import naca_thickness

HERE = Path(__file__).resolve().parent
EXAMPLES = HERE.parents[1] / "examples"
REL = 5e-4  # the 0.05 %

pytestmark = pytest.mark.skipif(avl_skip_reason() is not None,
                                reason=str(avl_skip_reason()))


def _selig(name: str, x_upper_to_lower, z) -> str:
    return name + "\n" + "".join(f"{a:.6f} {b:.6f}\n" for a, b in zip(x_upper_to_lower, z))


def _vertical_section(name: str, zc_fn, yt_fn, n: int = 81) -> str:
    """Selig text of a section z = z_c(x) +- y_t(x) at n cosine-spaced x per side."""
    xc = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n)))
    zc, yt = zc_fn(xc), yt_fn(xc)
    x = np.concatenate([xc[::-1], xc[1:]])
    z = np.concatenate([(zc + yt)[::-1], (zc - yt)[1:]])
    return _selig(name, x, z)


def _reflexed() -> str:
    """Reflexed mean line z_c = 0.2 x (1 - x)(0.75 - x) (1.9 % camber at 0.3, negative aft of
    0.75), NACA 12 % thickness."""
    return _vertical_section("reflexed", lambda x: 0.2 * x * (1 - x) * (0.75 - x),
                             lambda x: naca_thickness(x, 0.12))


def _cusped() -> str:
    """Aft-loaded mean line z_c = 0.3 x^2 (1 - x) (4.4 % at 2/3), half thickness
    0.2 sqrt(x) (1 - x)^2 (11 % thick; the surfaces meet tangentially at the trailing edge:
    a cusp)."""
    return _vertical_section("cusped", lambda x: 0.3 * x**2 * (1 - x),
                             lambda x: 0.2 * np.sqrt(x) * (1 - x) ** 2, n=101)


def _naca2412() -> str:
    af = naca_airfoil("2412", n_points_per_side=61)
    return _selig("NACA 2412", af.x, af.z)


def _rect(section_lines: str, *, n_chord: int = 8, cspace: float = 1.0,
          header: str = "0 0 0") -> str:
    """AR 10 rectangular wing (chord 1, span 10), the same airfoil lines at root and tip;
    moments about x = 0.1 c (not the quarter chord, where one chordwise panel has none)."""
    return (f"rect\n0\n{header}\n10 1 10\n0.1 0 0\nSURFACE\nW\n{n_chord} {cspace} 12 1.0\n"
            f"YDUPLICATE\n0\nSECTION\n0 0 0 1 0\n{section_lines}SECTION\n0 5 0 1 0\n"
            f"{section_lines}")


AIRFOILS = {"clarky": "AFILE\nclarky.dat\n", "naca2412_file": "AFILE\nnaca2412.dat\n",
            "naca2412": "NACA\n2412\n", "reflexed": "AFILE\nreflexed.dat\n",
            "cusped": "AFILE\ncusped.dat\n"}
CHORDWISE = [(1, 1.0), (4, 1.0), (8, 1.0), (8, 0.0), (8, -2.0), (12, 2.0), (16, 0.5), (24, 1.0)]

TAPERED = """tapered, swept, dihedral: Clark Y root, reflexed tip
0
0 0 0
3.6 0.9 6.0
0.3 0 0
SURFACE
W
10 1.0
YDUPLICATE
0
SECTION
0 0 0 1.2 1.0 10 -2.0
AFILE
clarky.dat
SECTION
0.4 3.0 0.3 0.6 -2.0 6 1.0
AFILE
reflexed.dat
"""


def _cases(tmp: Path) -> dict[str, tuple[Path, float]]:
    """name -> (deck, alpha [deg])."""
    shutil.copy(EXAMPLES / "clarky.dat", tmp / "clarky.dat")
    (tmp / "naca2412.dat").write_text(_naca2412())
    (tmp / "reflexed.dat").write_text(_reflexed())
    (tmp / "cusped.dat").write_text(_cusped())
    cases = {}

    def put(name, text, free_air=True):
        """The deck at alpha = 0 (``name``) and, in free air, at 2 deg (``name@2``)."""
        p = tmp / f"{name}.avl"
        p.write_text(text)
        cases[name] = (p, 0.0)
        if free_air:
            cases[f"{name}@2"] = (p, 2.0)

    for af, lines in AIRFOILS.items():
        for n, cs in CHORDWISE:
            put(f"{af}_N{n}_C{cs:+g}", _rect(lines, n_chord=n, cspace=cs))
    put("flat", _rect(""))
    put("clarky_ground", _rect(AIRFOILS["clarky"], header="0 1 -0.3"), free_air=False)
    put("clarky_range", _rect("AFILE 0.1 0.9\nclarky.dat\n"))
    put("naca_range", _rect("NACA 0.0 0.8\n4412\n"))
    coords = (EXAMPLES / "clarky.dat").read_text().splitlines()[1:]
    put("clarky_inline", _rect("AIRFOIL\n" + "\n".join(coords) + "\n"))
    # the leading-edge point repeated: AVL makes a corner of it, our reader drops the copy
    pts = [c for c in coords if c.strip()]
    k = min(range(len(pts)), key=lambda i: float(pts[i].split()[0]))
    (tmp / "clarky_repeated.dat").write_text("CLARK Y\n" + "\n".join(pts[:k + 1] + pts[k:]))
    put("clarky_repeated_le", _rect("AFILE\nclarky_repeated.dat\n"))
    # the same Clark Y as a Lednicer file (a count line, then each surface from the nose)
    up, lo = pts[:k + 1][::-1], pts[k:]
    (tmp / "clarky_lednicer.dat").write_text(f"CLARK Y\n{len(up)}. {len(lo)}.\n\n"
                                             + "\n".join(up) + "\n\n" + "\n".join(lo) + "\n")
    put("clarky_lednicer", _rect("AFILE\nclarky_lednicer.dat\n"), free_air=False)
    put("claf", _rect("AFILE\nclarky.dat\nCLAF\n1.15\n").replace(
        "SECTION\n0 5 0 1 0\nAFILE\nclarky.dat\nCLAF\n1.15\n",
        "SECTION\n0 5 0 1 0\nAFILE\nclarky.dat\nCLAF\n0.85\n"))
    put("tapered", TAPERED)
    glider = (EXAMPLES / "glider.avl").read_text()
    put("glider", glider)
    put("glider_one_component", _one_component(glider))
    return cases


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    folder = tmp_path_factory.mktemp("avl_airfoils")
    return {name: (ours, ref, g, folder / f"{name}.avl")
            for name, (ours, ref, g, _) in solve_both(_cases(folder)).items()}


NAMES = ([f"{af}_N{n}_C{cs:+g}" for af in AIRFOILS for n, cs in CHORDWISE]
         + ["clarky_range", "naca_range", "clarky_inline", "clarky_repeated_le", "claf",
            "tapered", "glider", "glider_one_component"])
NAMES = NAMES + [f"{n}@2" for n in NAMES] + ["clarky_ground"]


@pytest.mark.parametrize("name", NAMES)
def test_cambered_decks_reproduce_avl(compared, name):
    ours, ref, _, _ = compared[name]
    assert ours.CL == pytest.approx(ref["CL"], rel=REL), (name, ours.CL, ref["CL"])
    assert ours.Cm == pytest.approx(ref["Cm"], rel=REL), (name, ours.Cm, ref["Cm"])


def test_camber_and_its_details_move_the_answer(compared):
    """The comparisons test the camber rule: at alpha = 0 the flat wing has no lift, the
    sections move AVL's C_m, and the range, CLAF and the chordwise count its C_L or C_m, each
    by far more than the tolerance."""
    flat_ours, flat_ref, _, _ = compared["flat"]
    assert abs(flat_ref["CL"]) < 1e-9 and abs(flat_ours.CL) < 1e-9
    cm = {n: compared[n][1]["Cm"] for n in ("clarky_N8_C+0", "naca2412_N8_C+0",
                                            "reflexed_N8_C+0", "cusped_N8_C+0")}
    vals = sorted(cm.values())
    assert min(abs(b / a - 1) for a, b in zip(vals[:-1], vals[1:])) > 20 * REL, cm
    base = compared["clarky_N8_C+1"][1]
    for other in ("clarky_range", "claf", "clarky_N1_C+1"):
        ref = compared[other][1]
        assert max(abs(ref[k] / base[k] - 1) for k in ("CL", "Cm")) > 20 * REL, other
    # the reflexed section pitches nose up about its quarter chord, the others nose down
    assert compared["reflexed_N8_C+0"][1]["Cm"] > compared["clarky_N8_C+0"][1]["Cm"]


def _toml_rule(g):
    """The geometry with every AFILE section's camber by our TOML rule instead of AVL's."""
    def sec(s):
        if not s.camber.name.endswith(".dat"):
            return s
        return dataclasses.replace(s, camber=camber_from_airfoil(s.camber.name))
    return dataclasses.replace(g, surfaces=tuple(
        dataclasses.replace(w, sections=tuple(sec(s) for s in w.sections)) for w in g.surfaces))


def test_our_toml_rule_differs_from_avl_on_the_same_files(compared):
    """The TOML rule (mean line halfway between the surfaces, 41 points, linear slopes) on the
    same Clark Y deck misses AVL's C_m by far more than the tolerance (measured +0.22 %), so
    the peer comparison can tell the two rules apart. Figures: run with ``-s``."""
    for name in ("clarky_N8_C+1", "naca2412_file_N8_C+1", "glider"):
        _, ref, g, _ = compared[name]
        sol = solve_vlm(_toml_rule(g), alpha=0.0, H=None)
        print(f"TOML rule on {name}: C_L {sol.CL / ref['CL'] - 1:+.2e}, "
              f"C_m {sol.Cm / ref['Cm'] - 1:+.2e} against AVL")
        if name != "naca2412_file_N8_C+1":
            assert abs(sol.Cm / ref["Cm"] - 1) > 4 * REL, (name, sol.Cm, ref["Cm"])


def test_ground_deck_is_in_ground_effect(compared):
    g_ours, g_ref, _, _ = compared["clarky_ground"]
    f_ours, f_ref, _, _ = compared["clarky_N8_C+1"]
    assert g_ref["CL"] / f_ref["CL"] - 1 > 0.1 and g_ours.CL / f_ours.CL - 1 > 0.1


def test_lednicer_file_is_read_as_meant_where_avl_misreads_it(compared):
    """A Lednicer AFILE: we read it as its Selig twin (the same C_L and C_m to 1e-12); AVL
    takes its count line for a coordinate and gets another section (measured C_L -0.136
    against +0.292). Not an agreement test: the reason the rule reads files our way."""
    ours, ref, _, _ = compared["clarky_lednicer"]
    selig, selig_ref, _, _ = compared["clarky_N8_C+1"]
    assert ours.CL == pytest.approx(selig.CL, rel=1e-12)
    assert ours.Cm == pytest.approx(selig.Cm, rel=1e-12)
    print(f"Lednicer Clark Y: AVL C_L {ref['CL']:+.4f}, ours {ours.CL:+.4f} "
          f"(Selig file: AVL {selig_ref['CL']:+.4f})")
    assert abs(ref["CL"] / selig_ref["CL"] - 1) > 0.1
