"""Print our lattice against AVL 3.40 (optvl) on the comparison decks of tests/peers.

Run: ``PYTHONPATH=src python tools/avl_parity.py`` (optvl from the ``test`` extra). One row per
deck: alpha, AVL's C_L and C_m, and our relative differences with the ``.avl`` defaults (AVL's
trailing legs, inter-component core and Trefftz rule) in C_L, C_m, the near-field drag
(against AVL's CDi, its near-field induced drag) and the Trefftz drag (against CDff); then
C_L and C_m with our TOML model (legs along the freestream, no core, the midpoint Trefftz
rule), which shows what the model differences are worth; the worst last.
The test that asserts them is ``tests/peers/test_vlm_vs_avl.py`` (0.05 %).
"""

from __future__ import annotations

import dataclasses
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "peers"))

from avl_cases import cases  # noqa: E402
from avl_peer import avl_skip_reason, run_avl  # noqa: E402

from groundeffect.aero3d.solver import solve_vlm  # noqa: E402
from groundeffect.config.avl import parse_avl  # noqa: E402


def main() -> int:
    reason = avl_skip_reason()
    if reason is not None:
        print(f"AVL peer unavailable: {reason}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="ge_avl_parity_") as tmp:
        decks = cases(Path(tmp))
        refs = run_avl(list(decks.values()))
        print(f"{'deck':36s} {'alpha':>5s} {'ground':>6s} {'AVL C_L':>10s} {'AVL C_m':>10s} "
              f"{'dC_L/C_L':>10s} {'dC_m/C_m':>10s} {'dCDnf/CDi':>10s} {'dCDi/CDff':>10s} "
              f"{'TOML dC_L':>10s} "
              f"{'TOML dC_m':>10s}")
        worst = (0.0, 0.0, 0.0, 0.0)
        for (name, (deck, alpha)), ref in zip(decks.items(), refs):
            g, info = parse_avl(deck)
            s = solve_vlm(g, alpha=math.radians(alpha), H=info["ground_height_m"])
            dl, dm = s.CL / ref["CL"] - 1.0, s.Cm / ref["Cm"] - 1.0
            dd = s.CD_near_field / ref["CDi"] - 1.0  # AVL's CDi is its near-field drag
            dt = s.CDi / ref["CDff"] - 1.0  # ours (Trefftz) against AVL's Trefftz drag
            toml = solve_vlm(dataclasses.replace(g, trailing_legs="freestream",
                                                 component_core=None, trefftz_rule="midpoint"),
                             alpha=math.radians(alpha), H=info["ground_height_m"])
            tl, tm = toml.CL / ref["CL"] - 1.0, toml.Cm / ref["Cm"] - 1.0
            worst = (max(worst[0], abs(dl)), max(worst[1], abs(dm)), max(worst[2], abs(dd)),
                     max(worst[3], abs(dt)))
            gr = "yes" if info["ground_height_m"] is not None else "no"
            print(f"{name:36s} {alpha:5.1f} {gr:>6s} {ref['CL']:10.6f} {ref['Cm']:10.6f} "
                  f"{dl:+10.2e} {dm:+10.2e} {dd:+10.2e} {dt:+10.2e} {tl:+10.2e} {tm:+10.2e}")
        print(f"worst |dC_L/C_L| = {worst[0]:.2e}, |dC_m/C_m| = {worst[1]:.2e}, "
              f"|dCD_near_field/CDi| = {worst[2]:.2e}, |dCDi/CDff| = {worst[3]:.2e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
