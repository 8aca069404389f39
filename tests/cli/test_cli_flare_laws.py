"""Command line: flare --law, tune-flare and flare-laws (keys, values against the library,
bad input one line and exit 2)."""

from __future__ import annotations

import json
import math

import pytest

from groundeffect.flare.law import LAW_NAMES


def test_flare_help_lists_every_law(run_cli):
    code, out, _ = run_cli("flare", "--help")
    assert code == 0
    flat = " ".join(out.split())
    for name in LAW_NAMES:
        assert f"'{name}'" in flat, name


@pytest.mark.parametrize("name", ["scheduled", "lqr"])
def test_flare_law_json_equals_the_library(run_cli, paper_aircraft, name):
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.laws import make_law
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    code, out, err = run_cli("flare", "--law", name, "--json", "--glide-deg", "3.5")
    assert code == 0, err
    data = json.loads(out)
    for key in ("touchdown_time_s", "touchdown_distance_m", "sink_rate_m_s", "pitch_deg",
                "ideal", "status", "message", "gain", "Tv", "law", "law_parameters"):
        assert key in data, key
    assert data["law"] == name and data["gain"] is None
    model = build_coefficient_model(paper_aircraft.derivatives)
    law = make_law(name, parameters=paper_aircraft.parameters, model=model)
    r = simulate_flare(FlareInputs(parameters=paper_aircraft.parameters, model=model, law=law,
                                   glide_angle=math.radians(3.5)))
    assert data["law_parameters"] == pytest.approx(law.tunable())
    assert data["sink_rate_m_s"] == pytest.approx(r.touchdown.sink_rate, rel=1e-12)


def test_flare_law_param_changes_the_law(run_cli):
    code, out, err = run_cli("flare", "--law", "attitude", "--law-param", "k_H=0.5", "--json")
    assert code == 0, err
    assert json.loads(out)["law_parameters"]["k_H"] == 0.5


@pytest.mark.parametrize("args, needle", [
    (("flare", "--law", "pid"), "--law 'pid' is unknown"),
    (("flare", "--law", "lqr", "--law-param", "k_H"), "NAME=VALUE"),
    (("flare", "--law", "lqr", "--law-param", "u_scale=nan"), "--law-param 'u_scale' must be a finite number"),
    (("flare", "--law", "lqr", "--law-param", "V_R=1"), "no parameter V_R"),
    (("flare", "--law", "attitude", "--law-param", "k_q=-1"), "k_q must be >= 0"),
    (("tune-flare", "--max-evaluations", "0"), "--max-evaluations must be between"),
    (("tune-flare", "--workers", "0"), "--workers must be between"),
    (("tune-flare", "--law", "x"), "--law 'x' is unknown"),
    (("flare-laws", "--workers", "0"), "--workers must be between"),
])
def test_bad_input_one_line_exit_2(run_cli, args, needle):
    code, out, err = run_cli(*args)
    assert code == 2
    assert needle in err and len(err.strip().splitlines()) == 1
    assert out == ""


def test_tune_flare_json(run_cli):
    code, out, err = run_cli("tune-flare", "--law", "paper", "--max-evaluations", "3",
                             "--workers", "2", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["cost"] <= data["initial_cost"]
    assert len(data["tuning"]) == 9 and len(data["validation"]) == 12
    assert data["wall_time_s"] > 0 and data["workers"] == 2
    assert set(data["terms"]) == {"sink_rate", "distance", "path", "pitch", "effort"}


def test_laws_run_on_the_vortex_lattice_table(run_cli):
    """--source vlm: the LQR law, designed on the VLM table's model, lands within 0.2 m/s of the
    ideal sink rate and 30 m of the ideal point; the paper's law on the same table does not."""
    code, out, err = run_cli("flare", "--law", "lqr", "--source", "vlm", "--json")
    assert code == 0, err
    lqr = json.loads(out)
    assert abs(lqr["sink_rate_m_s"] - lqr["ideal"]["sink_rate_m_s"]) < 0.2
    assert abs(lqr["touchdown_distance_m"] - lqr["ideal"]["touchdown_distance_m"]) < 30.0
    code, out, err = run_cli("flare", "--source", "vlm", "--json")
    assert code == 0, err
    paper = json.loads(out)
    assert abs(paper["sink_rate_m_s"] - paper["ideal"]["sink_rate_m_s"]) > 0.2
