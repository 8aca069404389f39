"""Spanwise convergence of the two mesh rules on the flat AR 10 wing (free air).

Prints a Markdown table of C_L_alpha [1/rad] for 10 .. 160 strips per half (sine spacing,
fine at the tip: AVL's Sspace -2, our TOML "cosine" on a half span; 8 chordwise panels,
cosine) with the control points at the strip's geometric middle ("midpoint", the classic rule)
and at its middle in the spacing variable ("avl", AVL's SPACER rule), each with its
difference from the 320-strip value of the AVL rule.

    PYTHONPATH=src python tools/mesh_convergence.py
"""

from __future__ import annotations

import numpy as np

from groundeffect.aero3d.solver import solve_vlm
from groundeffect.geometry.planform import AircraftGeometry, LiftingSurface, WingSection

STRIPS = (10, 20, 40, 80, 160)
ALPHA = np.radians(1.0)


def flat_ar10(n_span: int, mesh_rule: str) -> AircraftGeometry:
    wing = LiftingSurface("wing", (WingSection(0.0, 1.0, 0.0), WingSection(5.0, 1.0, 0.0)),
                          n_chord=8, n_span=n_span, chord_spacing="cosine",
                          span_spacing="cosine", mesh_rule=mesh_rule)
    return AircraftGeometry((wing,), S_ref=10.0, c_ref=1.0, b_ref=10.0, x_cg=0.25)


def lift_slope(n_span: int, mesh_rule: str) -> float:
    return solve_vlm(flat_ar10(n_span, mesh_rule), alpha=ALPHA, height=None).CL / ALPHA


def table(strips=STRIPS, reference_strips: int = 320) -> list[tuple[int, float, float]]:
    """(strips per half, C_L_alpha midpoint rule, C_L_alpha AVL rule) rows."""
    return [(n, lift_slope(n, "midpoint"), lift_slope(n, "avl")) for n in strips]


def main() -> None:
    ref = lift_slope(320, "avl")
    print(f"flat AR 10 wing, 8 x N per half, free air; reference C_L_alpha = {ref:.5f} "
          "(AVL rule, 320 strips per half)\n")
    print("| strips per half | midpoint rule C_Lα | error | AVL rule C_Lα | error |")
    print("|---|---|---|---|---|")
    for n, mid, avl in table():
        print(f"| {n} | {mid:.5f} | {100 * (mid / ref - 1):+.3f} % | {avl:.5f} | "
              f"{100 * (avl / ref - 1):+.3f} % |")


if __name__ == "__main__":
    main()
