"""The .avl airfoil keywords as the parser reads them: NACA / AFILE / AIRFOIL with AVL's
``X1 X2``, CLAF, and their refusals (one line naming the value). The slopes themselves are
tested in tests/geometry/test_avl_camber.py and against AVL in tests/peers/test_avl_airfoils.py.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from groundeffect.config.avl import parse_avl
from groundeffect.errors import ConfigError
from groundeffect.geometry.naca import naca4_camber

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _deck(tmp_path, root: str, tip: str = "") -> Path:
    shutil.copy(EXAMPLES / "clarky.dat", tmp_path / "clarky.dat")
    p = tmp_path / "w.avl"
    p.write_text("test\n0\n0 0 0\n10 1 10\n0.25 0 0\nSURFACE\nW\n4 1.0 6 1.0\nYDUPLICATE\n0\n"
                 f"SECTION\n0 0 0 1 0\n{root}SECTION\n0 5 0 1 0\n{tip}")
    return p


def test_naca_range_and_slope_table(tmp_path):
    g, _ = parse_avl(_deck(tmp_path, "NACA 0.1 0.8\n4412\n", "NACA\n2412\n"))
    root, tip = (s.camber for s in g.wing.sections)
    assert root.name == "NACA 4412" and tip.name == "NACA 2412"
    u, s = root.slope_table
    assert np.allclose(s, naca4_camber(0.1 + 0.7 * u, 0.04, 0.4)[1], atol=1e-15)
    assert np.allclose(tip.slope_table[1], naca4_camber(u, 0.02, 0.4)[1], atol=1e-15)
    # AVL clips the range to 0 .. 1
    g, _ = parse_avl(_deck(tmp_path, "NACA -0.5 1.5\n2412\n"))
    assert np.allclose(g.wing.sections[0].camber.slope_table[1], tip.slope_table[1])


def test_afile_and_inline_airfoil_read_the_same_contour(tmp_path):
    """AFILE and AIRFOIL of the same Clark Y coordinates give one slope table; a range moves
    it; the section without an airfoil stays flat."""
    coords = (EXAMPLES / "clarky.dat").read_text().splitlines()[1:]
    g1, _ = parse_avl(_deck(tmp_path, "AFILE\nclarky.dat\n"))
    g2, _ = parse_avl(_deck(tmp_path, "AIRFOIL\n" + "\n".join(coords) + "\n"))
    g3, _ = parse_avl(_deck(tmp_path, "AFILE 0.2 0.9\nclarky.dat\n"))
    a, b, c = (g.wing.sections[0].camber for g in (g1, g2, g3))
    assert np.allclose(a.slope_table[1], b.slope_table[1], atol=1e-12)
    assert not np.allclose(a.slope_table[1], c.slope_table[1], atol=1e-3)
    assert np.allclose(c.slope([0.0, 0.5, 1.0]), a.slope([0.2, 0.55, 0.9]), atol=2e-3)
    assert g1.wing.sections[1].camber.name == "flat"
    assert 0.03 < a.height(0.3) < 0.04  # Clark Y: 3.5 % camber near 0.3


def test_claf_is_read_per_section(tmp_path):
    g, _ = parse_avl(_deck(tmp_path, "CLAF\n1.2\n", "CLAF\n0.9\n"))
    assert [s.claf for s in g.wing.sections] == [1.2, 0.9]
    g, _ = parse_avl(_deck(tmp_path, ""))
    assert [s.claf for s in g.wing.sections] == [1.0, 1.0]


@pytest.mark.parametrize("root,match", [
    ("AFILE 0.9 0.2\nclarky.dat\n", r"line 13: 0.9 0.2 after AFILE: give 0 <= X1 < X2 <= 1"),
    ("NACA 0.5 0.5\n2412\n", r"0.5 0.5 after NACA"),
    ("AFILE 0.1 nan\nclarky.dat\n", r"line 13: AFILE X2"),
    ("AIRFOIL 0 1e400\n1 0\n0 0\n1 0\n", r"line 13: AIRFOIL X2"),
    ("CLAF\n2.5\n", r"line 14: CLAF 2.5 must be in \(0, 2\)"),
    ("CLAF\n0\n", r"CLAF 0 must be in \(0, 2\)"),
    ("NACA\n2012\n", r"NACA 2012: a cambered section needs the second digit"),
    ("AFILE\nnone.dat\n", r"line 14: AFILE .none.dat. is not a file"),
    ("AIRFOIL\n1 0\n0 0\n1 0\n", r"AIRFOIL needs at least 5 coordinate lines"),
])
def test_bad_airfoil_keywords_are_refused_in_one_line(tmp_path, root, match):
    with pytest.raises(ConfigError, match=match) as exc:
        parse_avl(_deck(tmp_path, root))
    assert "\n" not in str(exc.value)


def test_claf_before_a_section_is_refused(tmp_path):
    p = tmp_path / "c.avl"
    p.write_text("t\n0\n0 0 0\n10 1 10\n0.25 0 0\nSURFACE\nW\n4 1.0 6 1.0\nCLAF\n1.1\n"
                 "SECTION\n0 0 0 1 0\nSECTION\n0 5 0 1 0\n")
    with pytest.raises(ConfigError, match="CLAF before the first SECTION"):
        parse_avl(p)


def test_lednicer_afile_reads_as_its_selig_twin(tmp_path):
    """A Lednicer file (upper and lower surfaces from the leading edge, after a count line) is
    read by the package's reader and gives the Selig file's slopes (AVL itself would read the
    count line as a point; docs/vlm_solver.md)."""
    pts = [c for c in (EXAMPLES / "clarky.dat").read_text().splitlines()[1:] if c.strip()]
    k = min(range(len(pts)), key=lambda i: float(pts[i].split()[0]))
    up, lo = pts[:k + 1][::-1], pts[k:]
    (tmp_path / "led.dat").write_text(f"CLARK Y\n{len(up)}. {len(lo)}.\n\n" + "\n".join(up)
                                      + "\n\n" + "\n".join(lo) + "\n")
    g1, _ = parse_avl(_deck(tmp_path, "AFILE\nclarky.dat\n"))
    g2, _ = parse_avl(_deck(tmp_path, "AFILE\nled.dat\n"))
    a, b = (g.wing.sections[0].camber.slope_table[1] for g in (g1, g2))
    assert np.allclose(a, b, atol=1e-12)
