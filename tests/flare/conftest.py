"""Fixtures of the flare-law tests: the paper aircraft's coefficient models."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def ge_model(paper_aircraft):
    """The paper's table with ground effect."""
    from groundeffect.dynamics.coefficients import build_coefficient_model

    return build_coefficient_model(paper_aircraft.derivatives)


@pytest.fixture(scope="session")
def free_model(paper_aircraft):
    """The same aircraft without ground effect (z_max derivatives at every height)."""
    from groundeffect.dynamics.coefficients import build_coefficient_model

    return build_coefficient_model(paper_aircraft.derivatives, ground_effect=False)
