"""Design parameters reshape the geometry to the asked value (checked from the TOML numbers,
not with the code that applies them)."""

import tomllib

import pytest

from groundeffect.config.loader import parse_aircraft
from groundeffect.sweeps.parameters import apply_values

from sweep_files import EXAMPLES


@pytest.fixture
def base():
    return tomllib.loads((EXAMPLES / "wig_craft.toml").read_text())


def test_aspect_ratio_stretches_the_span(base):
    data = apply_values(base, {"aspect_ratio": 3.0})
    sections = data["wing"]["sections"]
    b = 2 * sections[-1]["y_m"]
    S = 2 * sections[-1]["y_m"] * sections[0]["chord_m"]  # rectangular wing
    assert b * b / S == pytest.approx(3.0, rel=1e-12)
    assert data["aircraft"]["aspect_ratio"] == 3.0
    assert base["wing"]["sections"][-1]["y_m"] == 3.0  # the base is not modified


def test_tail_volume_moves_the_tail(base):
    data = apply_values(base, {"tail_volume": 2.5})
    # rectangular wing (c = 3 m, b = 6 m) and tail (c = 2.4 m, b = 5 m); quarter chords
    S, c, S_t = 18.0, 3.0, 12.0
    l_t = (data["tail"]["x_m"] + 0.25 * 2.4) - 0.25 * 3.0
    assert S_t * l_t / (S * c) == pytest.approx(2.5, rel=1e-9)
    parse_aircraft(data)  # still a valid configuration


def test_dotted_path_sets_the_number(base):
    data = apply_values(base, {"tail.z_m": 4.0, "wing.flaps.0.deflection_deg": 10.0})
    assert data["tail"]["z_m"] == 4.0
    assert data["wing"]["flaps"][0]["deflection_deg"] == 10.0
