"""Fixtures of the own-aircraft tests: the example WIG boat (examples/wig_boat.toml)."""

from __future__ import annotations

from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
WIG_BOAT = EXAMPLES / "wig_boat.toml"


@pytest.fixture(scope="session")
def wig_boat():
    from groundeffect.config import load_aircraft

    return load_aircraft(WIG_BOAT)
