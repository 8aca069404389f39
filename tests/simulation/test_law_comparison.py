"""The flare-law comparison's orchestration: the pool gives the serial numbers, a flare shared
by two sets (unseen entries, own design of a law without a design model) equals its own run,
and a table that does not reach the flare is named."""

from __future__ import annotations

import numpy as np
import pytest

from groundeffect.derivatives.table import DerivativeTable
from groundeffect.dynamics.coefficients import build_coefficient_model
from groundeffect.flare.laws import make_law
from groundeffect.simulation.law_comparison import (DEFAULT_LAWS, flare_law_comparison,
                                                    flare_range_problem, summary_of)
from groundeffect.simulation.tuner import (GLIDE_SWEEP, VALIDATION_CONDITIONS, FlareCase,
                                           evaluate_law)

#: A small comparison: the paper's law and the LQR law, two glides (2.75 and 3 deg), two
#: unseen entries (one of them also a glide of the sweep), one scaled table.
LAWS = (DEFAULT_LAWS[0], next(law for law in DEFAULT_LAWS if law[0] == "lqr tuned"))
GLIDES = GLIDE_SWEEP[1:3]
SMALL = dict(laws=LAWS, glides=GLIDES, validation=VALIDATION_CONDITIONS[:2],
             factors=(1.2,), z=np.geomspace(0.6, 5.6, 5))


def _numbers(rows):
    out = []
    for r in rows:
        sets = [r.glide, r.no_ge, r.no_ge_own, r.validation, *r.scaled.values()]
        out.append([(m.status, m.sink_rate, m.distance_error, m.peak_pitch_rate, m.cost)
                    for ms in sets for m in ms])
    return out


@pytest.fixture(scope="module")
def serial(paper_aircraft):
    return flare_law_comparison(paper_aircraft.parameters, paper_aircraft.derivatives, **SMALL)


@pytest.mark.parametrize("workers", [2, 3])
def test_pool_equals_serial(paper_aircraft, serial, workers):
    """workers = 2: one forked process and this one, which steals from the queue's end."""
    pooled = flare_law_comparison(paper_aircraft.parameters, paper_aircraft.derivatives,
                                  workers=workers, **SMALL)
    assert _numbers(pooled) == _numbers(serial)          # the same flights, bit for bit
    for a, b in zip(pooled, serial):
        assert np.array_equal(a.roots, b.roots)
        assert np.array_equal(a.result_3deg.history.H, b.result_3deg.history.H)
        assert summary_of(a) == summary_of(b)


def test_shared_flights_equal_their_own_runs(paper_aircraft, serial):
    p, table = paper_aircraft.parameters, paper_aircraft.derivatives
    ge, free = build_coefficient_model(table), build_coefficient_model(table, ground_effect=False)
    paper = make_law("paper", parameters=p, model=ge, **LAWS[0][2])
    lqr_own = make_law("lqr", parameters=p, model=free, **LAWS[1][2])
    row_paper, row_lqr = serial
    # the paper's law has no design model: its own design without ground effect is its run
    assert _numbers([row_paper])[0][4:6] == [
        (m.status, m.sink_rate, m.distance_error, m.peak_pitch_rate, m.cost)
        for m in evaluate_law(paper, FlareCase(parameters=p, model=free), GLIDES)]
    own = evaluate_law(lqr_own, FlareCase(parameters=p, model=free), GLIDES)
    assert [m.sink_rate for m in row_lqr.no_ge_own] == [m.sink_rate for m in own]
    # the unseen entry at the tangent height of 2.75 deg is the sweep's second glide
    assert VALIDATION_CONDITIONS[1] == GLIDE_SWEEP[1]
    unseen = evaluate_law(paper, FlareCase(parameters=p, model=ge), VALIDATION_CONDITIONS[:2])
    assert [m.sink_rate for m in row_paper.validation] == [m.sink_rate for m in unseen]
    assert row_paper.validation[1].sink_rate == row_paper.glide[0].sink_rate
    assert row_paper.result_3deg.touchdown.sink_rate == row_paper.glide[1].sink_rate


def test_a_table_that_does_not_reach_the_flare_is_named(paper_aircraft):
    p, table = paper_aircraft.parameters, paper_aircraft.derivatives
    assert flare_range_problem(p, table) is None
    keep = table.z >= 1.0                                 # touchdown at z = 0.6 is below it
    high = DerivativeTable(z=table.z[keep], columns={k: np.asarray(v)[keep] for k, v in
                                                    table.columns.items()})
    reason = flare_range_problem(p, high)
    assert "touchdown at z = 0.6" in reason and "z = 1 .. 10" in reason


def _fail_kept(task):
    """A pool task whose kept flare cannot come back (module level: it pickles by name)."""
    import groundeffect.simulation.law_comparison as L

    if task[0] == "kept":
        raise RuntimeError("cannot pickle this result")
    return L._run_task(L.worker_state(), task)


def test_a_piece_that_fails_in_the_pool_is_flown_here(paper_aircraft, serial, monkeypatch):
    """A result that cannot come back from the forked process (say a law whose flare does not
    pickle) is flown in this process instead: the same rows."""
    import groundeffect.simulation.law_comparison as L

    calls = []
    run_here = L._run_task
    monkeypatch.setattr(L, "_comparison_task", _fail_kept)
    monkeypatch.setattr(L, "_run_task", lambda state, task: calls.append(task[0]) or
                        run_here(state, task))
    rows = flare_law_comparison(paper_aircraft.parameters, paper_aircraft.derivatives,
                                workers=3, **SMALL)
    assert _numbers(rows) == _numbers(serial)
    assert rows[1].result_3deg.touchdown == serial[1].result_3deg.touchdown
    assert calls.count("kept") == len(LAWS)          # flown here after failing there
