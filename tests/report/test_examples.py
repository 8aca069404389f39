"""The shipped example configuration does what its comments say."""

from __future__ import annotations

from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "wig_craft.toml"


def test_wig_example_is_stable_in_height_at_cruise_and_not_above():
    from groundeffect.config import load_aircraft
    from groundeffect.derivatives.vlm_table import solve_vlm_derivatives

    aircraft = load_aircraft(EXAMPLE)
    assert aircraft.geometry is not None and aircraft.derivatives is None
    assert aircraft.parameters.aspect_ratio == pytest.approx(
        aircraft.geometry.b_ref ** 2 / aircraft.geometry.S_ref)
    table = solve_vlm_derivatives(aircraft, heights=[1.0, 0.5]).table
    hs = dict(zip(table.z.tolist(), table.HS.tolist()))
    assert hs[0.5] < 0 < hs[1.0]          # the comment's table: -0.068 and 0.015
    assert hs[0.5] == pytest.approx(-0.068, abs=0.005)
    # the low aspect ratio: lift rises toward the ground at constant alpha (C_Lz < 0)
    assert table.value("CL_z", 0.5) < 0
