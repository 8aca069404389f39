"""The two camber-slope rules (AVL's for .avl decks, ours for TOML) against the exact mean line.

A NACA 4-digit section written as coordinates (thickness laid off vertically, so that the mean
line halfway between the surfaces is exactly the analytic one; 81 points per side, 6 decimals)
is read by both rules; the lattice of an AR 10 wing (16 chordwise panels) with each is compared
with the lattice whose sections carry the analytic mean line at 4001 points. Both rules come
within 3e-3 in C_L and C_m (measured up to 2.5e-3, neither better on every section: that is why
TOML configurations keep their own rule; docs/vlm_solver.md "Camber slopes"). The figures:
``python -m pytest tests/aero3d/test_camber_rules.py -q -s``.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from groundeffect.aero3d.solver import solve_vlm
from groundeffect.config.avl import parse_avl
from groundeffect.config.geometry import camber_from_airfoil
from groundeffect.geometry.naca import naca4_camber, naca_thickness
from groundeffect.geometry.planform import CamberLine

DECK = ("r\n0\n0 0 0\n10 1 10\n0.25 0 0\nSURFACE\nW\n16 1.0 12 1.0\nYDUPLICATE\n0\n"
        "SECTION\n0 0 0 1 0\nAFILE\na.dat\nSECTION\n0 5 0 1 0\nAFILE\na.dat\n")


def _with_camber(g, cam):
    w = dataclasses.replace(g.wing, sections=tuple(dataclasses.replace(s, camber=cam)
                                                    for s in g.wing.sections))
    return dataclasses.replace(g, surfaces=(w,))


@pytest.mark.parametrize("m,p", [(0.02, 0.4), (0.04, 0.4), (0.06, 0.3)])
def test_both_rules_give_the_exact_mean_lines_coefficients(tmp_path, m, p):
    xc = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, 81)))
    zc, _ = naca4_camber(xc, m, p)
    yt = naca_thickness(xc, 0.12)
    x = np.concatenate([xc[::-1], xc[1:]])
    z = np.concatenate([(zc + yt)[::-1], (zc - yt)[1:]])
    (tmp_path / "a.dat").write_text("a\n" + "".join(f"{a:.6f} {b:.6f}\n" for a, b in zip(x, z)))
    (tmp_path / "r.avl").write_text(DECK)
    g, _ = parse_avl(tmp_path / "r.avl")          # AVL's rule
    xs = np.linspace(0.0, 1.0, 4001)
    exact = solve_vlm(_with_camber(g, CamberLine(xs, naca4_camber(xs, m, p)[0], "exact")),
                      alpha=0.0, H=None)
    avl = solve_vlm(g, alpha=0.0, H=None)
    toml = solve_vlm(_with_camber(g, camber_from_airfoil(str(tmp_path / "a.dat"))),
                     alpha=0.0, H=None)
    rel = {name: (s.CL / exact.CL - 1.0, s.Cm / exact.Cm - 1.0)
           for name, s in (("avl", avl), ("toml", toml))}
    print(f"NACA m={m} p={p}: " + ", ".join(f"{k} dCL {a:+.1e} dCm {b:+.1e}"
                                           for k, (a, b) in rel.items()))
    for name, (dcl, dcm) in rel.items():
        assert abs(dcl) < 3e-3 and abs(dcm) < 3e-3, (name, dcl, dcm)
    # the rules are different (the comparison is not of one rule with itself)
    assert abs(avl.Cm / toml.Cm - 1.0) > 1e-4
