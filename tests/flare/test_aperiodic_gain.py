"""The printed Table B1's variant carried into the closed loop, and the first gain where a
closed-loop pair turns aperiodic (the paper's "about V_R = 0.035" at z = 10, Fig. 6)."""

from __future__ import annotations

import numpy as np
import pytest

from groundeffect.dynamics.linear import characteristic_polynomial
from groundeffect.errors import InputError
from groundeffect.flare.closed_loop import closed_loop_polynomial
from groundeffect.flare.law import FlareLaw
from groundeffect.flare.root_locus import first_aperiodic_gain, root_locus_gain


@pytest.mark.parametrize("z", [10.0, 1.0, 0.5])
def test_paper_table_variant_changes_C_R_by_the_open_loop_C_difference(paper_aircraft, z):
    """Another code path: the open-loop Table B1 variants differ in C by
    v0^2 C_Lalpha (C_mq - C_malphadot) l_y^2 (plus no C_D term), and that one product is what
    the closed loop's C_R carries; the other coefficients agree."""
    d, p = paper_aircraft.derivatives.at(z), paper_aircraft.parameters
    law = FlareLaw(0.03, 2.0)
    eq = closed_loop_polynomial(d, p, law)
    pt = closed_loop_polynomial(d, p, law, variant="paper-table")
    open_eq = characteristic_polynomial(d, p)
    open_pt = characteristic_polynomial(d, p, variant="paper-table")
    assert pt[2] - eq[2] == pytest.approx(open_pt[2] - open_eq[2], rel=1e-12)
    np.testing.assert_array_equal(np.delete(pt, 2), np.delete(eq, 2))
    with pytest.raises(InputError, match="variant"):
        closed_loop_polynomial(d, p, law, variant="printed")


def test_first_aperiodic_gain_is_the_root_locus_threshold(paper_aircraft):
    """The polynomial-root count against the eigenvalue tracker's root-found threshold."""
    d, p = paper_aircraft.derivatives.at(10.0), paper_aircraft.parameters
    locus = root_locus_gain(d, p, T_v=2.0, V_R_max=0.08)
    tracked = min(t.value for t in locus.thresholds
                  if t.kind == "aperiodic" and t.becomes == "aperiodic")
    assert first_aperiodic_gain(d, p, T_v=2.0, V_R_max=0.08) == pytest.approx(tracked, rel=1e-6)
    V_pt = first_aperiodic_gain(d, p, T_v=2.0, V_R_max=0.08, variant="paper-table")
    assert abs(V_pt / 0.035 - 1) < 0.2 < abs(tracked / 0.035 - 1)   # the figure's variant
    # just below and above it the pair is complex, then real
    for V, n in ((0.999 * V_pt, 4), (1.001 * V_pt, 2)):
        r = np.roots(closed_loop_polynomial(d, p, FlareLaw(V, 2.0), variant="paper-table"))
        assert int(np.sum(np.abs(r.imag) > 1e-12)) == n
    assert first_aperiodic_gain(d, p, T_v=2.0, V_R_max=0.02) is None
