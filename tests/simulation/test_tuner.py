"""Flare tuner: cost terms recomputed from their definitions, pool = serial, the tuner never
returns a worse law, and the height-derivative scaling of the robustness check."""

from __future__ import annotations

import math

import numpy as np
import pytest

from groundeffect.dynamics.coefficients import build_coefficient_model
from groundeffect.flare.law import FlareLaw
from groundeffect.simulation.tuner import (COST_SCALES, FAILURE_COST, CostWeights,
                                           EntryCondition, FlareCase, evaluate_law,
                                           flare_metrics, make_pool, mean_cost,
                                           scale_height_derivatives, simulate_condition,
                                           tune_law)


@pytest.fixture(scope="module")
def case(paper_aircraft):
    return FlareCase(parameters=paper_aircraft.parameters,
                     model=build_coefficient_model(paper_aircraft.derivatives))


def test_cost_terms_follow_their_definitions(case):
    """Each weighted term recomputed from the FlareResult's own fields and the stated scales
    (0.2 m/s, 30 m, 1 m, 1 deg, 0.1 rad/s^2)."""
    cond = EntryCondition(math.radians(3.0), 1.1)
    r = simulate_condition(FlareLaw(0.03, 2.0), case, cond)
    w = CostWeights(sink_rate=1.0, distance=2.0, path=0.5, pitch=0.25, effort=3.0)
    m = flare_metrics(r, condition=cond, weights=w)
    td, it, h = r.touchdown, r.ideal.touchdown, r.history
    assert r.inputs.H0 == pytest.approx(1.1 * 5.0 * r.inputs.V0 * math.sin(math.radians(3)))
    want = {"sink_rate": 1.0 * ((td.sink_rate - 0.6) / 0.2) ** 2,
            "distance": 2.0 * ((td.distance - it.distance) / 30.0) ** 2,
            "path": 0.5 * np.mean((h.H - h.H_ideal) ** 2) / 1.0,
            "pitch": 0.25 * (math.degrees(td.pitch - it.pitch)) ** 2,
            "effort": 3.0 * np.mean(h.theta_ddot_R ** 2) / 0.01}
    for k, v in want.items():
        assert m.terms[k] == pytest.approx(v, rel=1e-10), k
    assert m.cost == pytest.approx(sum(want.values()), rel=1e-12)
    assert set(m.terms) == set(COST_SCALES)
    # a law that stalls costs the failure constant
    bad = flare_metrics(simulate_condition(FlareLaw(0.5, 2.0), case, cond), condition=cond,
                        weights=w)
    assert bad.status == "stall" and bad.cost == FAILURE_COST


def test_pool_evaluation_equals_serial(case):
    law = FlareLaw(0.05, 1.5)
    conds = [EntryCondition(math.radians(g), f) for g, f in ((2.5, 1.0), (4.0, 0.8))]
    serial = evaluate_law(law, case, conds)
    with make_pool(FlareLaw(), case, 2) as pool:
        parallel = evaluate_law(law, case, conds, pool=pool)
    for a, b in zip(serial, parallel):
        assert a.cost == b.cost and a.sink_rate == b.sink_rate


def test_tuner_lowers_the_cost_and_reports_it(case):
    """Nelder-Mead on one condition from the paper's gains: the cost falls, the reported cost
    is the mean cost of the tuned law re-evaluated, and the count and time are reported."""
    cond = (EntryCondition(math.radians(3.0), 1.0),)
    res = tune_law(FlareLaw(0.03, 2.0), case, conditions=cond, max_evaluations=10)
    assert res.cost < res.initial_cost
    again, terms = mean_cost(evaluate_law(res.law, case, cond))
    assert res.cost == pytest.approx(again, rel=1e-12)
    assert res.terms == pytest.approx(terms)
    assert res.n_evaluations >= 10 and res.wall_time_s > 0
    assert set(res.parameters) == {"V_R", "T_v"}


def test_scale_height_derivatives(paper_aircraft):
    t = paper_aircraft.derivatives
    s = scale_height_derivatives(t, 1.2)
    for name in t.columns:
        want = np.array(t.columns[name]) * (1.2 if name in ("CL_z", "CD_z", "Cm_z") else 1.0)
        np.testing.assert_allclose(s.columns[name], want, rtol=1e-15, equal_nan=True)
    np.testing.assert_allclose(scale_height_derivatives(t, 1.0).columns["Cm_z"],
                               t.columns["Cm_z"], rtol=0)


def test_extra_cases_enter_the_cost_as_a_mean(paper_aircraft, case):
    """With the aircraft without ground effect as an extra case, the tuner's cost is the mean
    over both cases' flares, recomputed here from evaluate_law on each; pool = serial."""
    free = FlareCase(parameters=paper_aircraft.parameters,
                     model=build_coefficient_model(paper_aircraft.derivatives,
                                                   ground_effect=False))
    cond = (EntryCondition(math.radians(3.0), 1.0),)
    law = FlareLaw(0.03, 2.0)
    res = tune_law(law, case, conditions=cond, max_evaluations=3, extra_cases=(free,))
    both = evaluate_law(law, case, cond) + evaluate_law(law, free, cond)
    assert res.initial_cost == pytest.approx(np.mean([m.cost for m in both]), rel=1e-12)
    assert len(res.metrics) == 2
    again = evaluate_law(res.law, case, cond) + evaluate_law(res.law, free, cond)
    assert res.cost == pytest.approx(mean_cost(again)[0], rel=1e-12)
    par = tune_law(law, case, conditions=cond, max_evaluations=3, extra_cases=(free,),
                   workers=2)
    assert par.parameters == res.parameters and par.cost == res.cost
    with pytest.raises(Exception, match="extra_cases must be FlareCase"):
        tune_law(law, case, conditions=cond, max_evaluations=1, extra_cases=(1.0,))
