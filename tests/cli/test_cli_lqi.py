"""Command line for the LQI law and the tuner's --also-no-ground-effect: values against the
library, bad input one line and exit 2."""

from __future__ import annotations

import json
import math

import pytest


def test_flare_lqi_json_equals_the_library(run_cli, paper_aircraft):
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.laws import make_law
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    code, out, err = run_cli("flare", "--law", "lqi", "--no-ground-effect", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["law"] == "lqi" and set(data["law_parameters"]) == {
        "H_scale", "H_dot_scale", "theta_scale", "q_scale", "u_scale", "I_scale"}
    model = build_coefficient_model(paper_aircraft.derivatives, ground_effect=False)
    law = make_law("lqi", parameters=paper_aircraft.parameters, model=model)
    r = simulate_flare(FlareInputs(parameters=paper_aircraft.parameters, model=model, law=law,
                                   glide_angle=math.radians(3.0)))
    assert data["sink_rate_m_s"] == pytest.approx(r.touchdown.sink_rate, rel=1e-12)


def test_flare_help_lists_lqi(run_cli):
    code, out, _ = run_cli("flare", "--help")
    assert code == 0 and "'lqi'" in " ".join(out.split())


def test_bad_input_both_ground_effect_flags(run_cli):
    code, out, err = run_cli("tune-flare", "--no-ground-effect", "--also-no-ground-effect")
    assert code == 2 and out == ""
    assert "drop one of --no-ground-effect and --also-no-ground-effect" in err
    assert len(err.strip().splitlines()) == 1


def test_tune_flare_also_no_ground_effect_json(run_cli):
    code, out, err = run_cli("tune-flare", "--law", "paper", "--max-evaluations", "2",
                             "--workers", "1", "--also-no-ground-effect", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["also_no_ground_effect"] is True
    assert len(data["tuning"]) == 9 and len(data["tuning_no_ground_effect"]) == 9
    costs = [m["cost"] for m in data["tuning"] + data["tuning_no_ground_effect"]]
    assert data["cost"] == pytest.approx(sum(costs) / len(costs), rel=1e-12)
