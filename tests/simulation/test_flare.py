"""Nonlinear flare simulation: exact solutions, the linear model of the other code path, a fixed
-step integrator written here, and the paper's three claims for Figs. 8-10."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from groundeffect.dynamics.coefficients import build_coefficient_model
from groundeffect.dynamics.linear import build_linear_model
from groundeffect.errors import InputError
from groundeffect.flare.law import FlareLaw
from groundeffect.simulation.flare import (EntryTrim, FlareInputs, FlareSystem,
                                           build_flare_system, simulate_flare)


def _inputs(aircraft, *, ground_effect=True, V_R=0.03, T_v=2.0, **kw):
    model = build_coefficient_model(aircraft.derivatives, ground_effect=ground_effect)
    return FlareInputs(parameters=aircraft.parameters, model=model,
                       law=FlareLaw(V_R=V_R, T_v=T_v), **kw)


# ------------------------------------------------------------------ exact solutions
def test_uncontrolled_glide_without_ground_effect_is_a_straight_line(paper_aircraft):
    """V_R = 0, no ground effect: the trimmed glide never changes, so touchdown comes at
    (H0 - H_td) / (V0 sin 3 deg) over a distance V0 cos(3 deg) t, sinking at V0 sin 3 deg."""
    inp = _inputs(paper_aircraft, ground_effect=False, V_R=0.0, T_v=0.0)
    r = simulate_flare(inp)
    V0, g = paper_aircraft.parameters.V_0, math.radians(3.0)
    t_exact = (inp.H0 - 3.0) / (V0 * math.sin(g))
    assert r.status == "touchdown", r.message
    assert r.touchdown.time == pytest.approx(t_exact, rel=1e-9)
    assert r.touchdown.distance == pytest.approx(V0 * math.cos(g) * t_exact, rel=1e-9)
    assert r.touchdown.sink_rate == pytest.approx(V0 * math.sin(g), rel=1e-9)
    assert inp.H0 == pytest.approx(5.0 * V0 * math.sin(g), rel=1e-15)  # tangent entry


def test_entry_is_trimmed_and_autothrottle_holds_speed(paper_aircraft):
    """At the entry dv/dtau = dgamma/dtau = dq/dtau = 0 (ground effect included); with the
    autothrottle the speed stays at v_hat_0 for the whole flare."""
    inp = _inputs(paper_aircraft)
    system = build_flare_system(inp)
    d = system.rhs(0.0, system.y0)
    np.testing.assert_allclose(d[[0, 1, 3]], 0.0, atol=1e-13)
    assert d[2] == 0.0  # q = 0
    r = simulate_flare(inp)
    np.testing.assert_allclose(r.history.V, paper_aircraft.parameters.V_0, rtol=1e-9)
    # the constant-thrust option lets the speed change
    rc = simulate_flare(_inputs(paper_aircraft, throttle="constant"))
    assert np.ptp(rc.history.V) > 0.1


# ------------------------------------------------------------------ linear model (other path)
@pytest.mark.parametrize("z", [1.0, 2.0])
def test_small_perturbation_open_loop_follows_linear_model(paper_aircraft, level_flight, z):
    """Constant thrust, no controller, level trim at z; a 1e-5 disturbance in theta and z.
    Tolerance: each state within 0.5 % of its peak over 15 s, and the error is second order
    (halving the disturbance halves the relative error, 1.8-2.2x)."""
    system, model = level_flight.system(paper_aircraft, z, FlareLaw(V_R=0.0, T_v=0.0, t_F=1e12),
                                  "constant")
    A = build_linear_model(model.derivatives_at(z), paper_aircraft.parameters).A
    e1 = level_flight.max_rel_error(system, A, np.array([0, 0, 1e-5, 0, 1e-5]), 15.0)
    e2 = level_flight.max_rel_error(system, A, np.array([0, 0, 5e-6, 0, 5e-6]), 15.0)
    assert e1 < 5e-3
    assert 1.8 < e1 / e2 < 2.2


def test_small_perturbation_closed_loop_follows_linear_closed_loop(paper_aircraft, level_flight):
    """Autothrottle and Eq. 11 at V_R = 0.03, T_v = 2 s about level flight at z = 1: the linear
    closed loop of flare.closed_loop (another engineer's code, state gamma, theta, q_hat, z)
    predicts the nonlinear run to 0.5 % of each state's peak over 20 s."""
    from groundeffect.flare.closed_loop import build_closed_loop

    p = paper_aircraft.parameters
    V_R, T_v, z = 0.03, 2.0, 1.0
    system, model = level_flight.system(paper_aircraft, z, FlareLaw(V_R=V_R, T_v=T_v, t_F=1e12), "auto")
    A4 = build_closed_loop(model.derivatives_at(z), p, FlareLaw(V_R=V_R, T_v=T_v)).A
    A = np.zeros((5, 5))  # embed with dv = 0 (the autothrottle holds the speed)
    A[1:, 1:] = A4
    e = level_flight.max_rel_error(system, A, np.array([0, 1e-5, 0, 0, 1e-5]), 20.0)
    assert e < 5e-3


# ------------------------------------------------------------------ fixed-step integrator
def _rk4_touchdown(system, z_td, dt):
    """Classic RK4 at step dt [s]; touchdown time from cubic Hermite interpolation of z."""
    h = dt / system.t_n
    tau, y = 0.0, system.y0.copy()
    f = system.rhs(tau, y)
    while True:
        k1 = f
        k2 = system.rhs(tau + h / 2, y + h / 2 * k1)
        k3 = system.rhs(tau + h / 2, y + h / 2 * k2)
        k4 = system.rhs(tau + h, y + h * k3)
        y_new = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        f_new = system.rhs(tau + h, y_new)
        if y_new[4] <= z_td:
            # Hermite cubic through (z, dz/dtau) at both ends; root by bisection
            z0, z1, d0, d1 = y[4], y_new[4], f[4] * h, f_new[4] * h
            lo, hi = 0.0, 1.0
            for _ in range(60):
                s = 0.5 * (lo + hi)
                zs = ((2 * s ** 3 - 3 * s ** 2 + 1) * z0 + (s ** 3 - 2 * s ** 2 + s) * d0
                      + (-2 * s ** 3 + 3 * s ** 2) * z1 + (s ** 3 - s ** 2) * d1)
                lo, hi = (s, hi) if zs > z_td else (lo, s)
            return (tau + 0.5 * (lo + hi) * h) * system.t_n
        tau, y, f = tau + h, y_new, f_new


def test_touchdown_event_agrees_with_fine_fixed_step_rk4(paper_aircraft):
    """RK4 converges at its order (log-log slope of the touchdown-time error over dt = 0.08,
    0.04, 0.02, 0.01 s against dt = 0.005 s: measured 3.8, accepted 3.4-4.6) and at dt = 0.005 s
    (error ~1e-11 s) agrees with the event's time to 1e-7 s (measured 1.7e-9 s; solver
    rtol = 1e-9)."""
    inp = _inputs(paper_aircraft)
    r = simulate_flare(inp)
    system = build_flare_system(inp)
    z_td = inp.touchdown_height / paper_aircraft.parameters.c_bar
    t_ref = _rk4_touchdown(system, z_td, 0.005)
    dts = np.array([0.08, 0.04, 0.02, 0.01])
    errs = np.array([abs(_rk4_touchdown(system, z_td, dt) - t_ref) for dt in dts])
    order = np.polyfit(np.log(dts), np.log(errs), 1)[0]
    assert 3.4 < order < 4.6
    assert r.touchdown.time == pytest.approx(t_ref, abs=1e-7)


# ------------------------------------------------------------------ the paper's three claims
def test_paper_claims_for_figures_8_to_10(paper_aircraft):
    """Fig. 8: without ground effect (V_R = 0.03, T_v = 2 s) touchdown is near the ideal;
    Fig. 9: with ground effect much earlier and at a clearly higher sink rate;
    Fig. 10: V_R = 0.08 with ground effect still far from the ideal."""
    no_ge = simulate_flare(_inputs(paper_aircraft, ground_effect=False))
    ge = simulate_flare(_inputs(paper_aircraft))
    ge_hi = simulate_flare(_inputs(paper_aircraft, V_R=0.08))
    ideal = ge.ideal.touchdown
    assert all(r.status == "touchdown" for r in (no_ge, ge, ge_hi))
    # the ideal is the same path in both (same entry, same t_F)
    assert no_ge.ideal.touchdown.time == ideal.time
    # Fig. 8: within 10 % of the ideal time and distance, within 0.5 m/s of its sink rate
    assert abs(no_ge.touchdown.time - ideal.time) < 0.10 * ideal.time
    assert abs(no_ge.touchdown.distance - ideal.distance) < 0.10 * ideal.distance
    assert abs(no_ge.touchdown.sink_rate - ideal.sink_rate) < 0.5
    # Fig. 9: at least 25 % earlier than the ideal, sink rate over twice the ideal and 1.5x
    # the run without ground effect
    assert ge.touchdown.time < 0.75 * ideal.time
    assert ge.touchdown.sink_rate > 2.0 * ideal.sink_rate
    assert ge.touchdown.sink_rate > 1.5 * no_ge.touchdown.sink_rate
    # Fig. 10: the higher gain still lands at least 15 % early and 50 % harder than the ideal
    assert ge_hi.touchdown.time < 0.85 * ideal.time
    assert ge_hi.touchdown.sink_rate > 1.5 * ideal.sink_rate


# ------------------------------------------------------------------ statuses and bad input
def test_no_touchdown_within_t_max_is_a_status(paper_aircraft):
    r = simulate_flare(_inputs(paper_aircraft, t_max=2.0))
    assert r.status == "no_touchdown" and "t_max = 2 s" in r.message
    assert math.isnan(r.touchdown.time)
    assert r.history.t[-1] == pytest.approx(2.0)


def test_stall_is_a_status(paper_aircraft):
    r = simulate_flare(_inputs(paper_aircraft, max_alpha_deviation=math.radians(0.5)))
    assert r.status == "stall" and "angle of attack" in r.message
    dev = r.history.alpha[-1] - r.inputs.model.trim(r.history.H[-1] / 5.0).alpha_0
    assert abs(dev) == pytest.approx(math.radians(0.5), rel=1e-6)


@pytest.mark.parametrize("kw, needle", [
    ({"touchdown_height": 20.0}, "not below the flare entry height"),
    ({"touchdown_height": 2.0}, "below the derivative table's lowest height"),
    ({"glide_angle": 0.0}, "glide angle must be > 0"),
    ({"glide_angle": -0.05}, "glide angle"),
    ({"glide_angle": float("nan")}, "glide angle must be finite"),
    ({"entry_height": 60.0}, "above the derivative table's highest height"),
    ({"touchdown_height": float("inf")}, "touchdown height must be finite"),
    ({"throttle": "max"}, "throttle 'max' is unknown"),
])
def test_bad_inputs_are_refused(paper_aircraft, kw, needle):
    with pytest.raises(InputError, match=needle):
        _inputs(paper_aircraft, **kw)


def test_climbing_out_of_the_table_is_a_status(paper_aircraft):
    """A table that ends at z = 3.05 and an entry climbing at 1 deg from z = 3: the run ends at
    the table's top with status left_table_range, located by the event (z = 3.05 exactly)."""
    from groundeffect.derivatives.table import DerivativeTable

    table = paper_aircraft.derivatives
    sub = DerivativeTable.from_sets([table.at(z) for z in (0.5, 1.0, 2.0, 3.05)])
    model = build_coefficient_model(sub)
    p = paper_aircraft.parameters
    inp = FlareInputs(parameters=p, model=model, law=FlareLaw(V_R=0.0, T_v=0.0),
                      entry_height=15.0)
    tp = model.trim(3.0)
    g = math.radians(1.0)
    entry = EntryTrim(x0=np.array([p.v_hat_0, g, tp.alpha_0 + g, 0.0, 3.0]), delta_Cm=-tp.Cm_0,
                      thrust_over_weight=tp.CD_0 * p.v_hat_0 ** 2 + math.sin(g))
    r = simulate_flare(inp, entry=entry)
    assert r.status == "left_table_range", r.message
    assert "climbed out of the derivative table" in r.message
    assert r.history.H[-1] == pytest.approx(3.05 * p.c_bar, rel=1e-9)
    with pytest.raises(InputError, match="entry state must be 5 finite numbers"):
        simulate_flare(inp, entry=EntryTrim(x0=np.array([1.0, 0, 0, 0]), delta_Cm=0.0,
                                            thrust_over_weight=0.0))


def test_alpha_reference_only_shifts_the_attitude(paper_aircraft):
    """Invariance: the trim alpha at z_max (unknown for Table A1) shifts theta and alpha by a
    constant and leaves the path, the speed and the touchdown unchanged."""
    law = FlareLaw(V_R=0.03, T_v=2.0)
    runs = [simulate_flare(FlareInputs(parameters=paper_aircraft.parameters, law=law,
                                       model=build_coefficient_model(paper_aircraft.derivatives,
                                                                     alpha_ref=a)))
            for a in (0.0, math.radians(7.0))]
    a, b = runs
    # tolerance: the solver's rtol = 1e-9 acts on a theta of another size, so the step
    # sequences differ; measured 2.6e-9 relative in the touchdown time
    assert b.touchdown.time == pytest.approx(a.touchdown.time, rel=1e-7)
    np.testing.assert_allclose(b.history.H, a.history.H, rtol=1e-7)
    np.testing.assert_allclose(b.history.theta - a.history.theta, math.radians(7.0), atol=1e-8)
    assert b.ideal.touchdown.pitch - a.ideal.touchdown.pitch == pytest.approx(math.radians(7.0))
