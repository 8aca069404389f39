"""JSBSim as a peer: the exported paper aircraft flown in JSBSim against our nonlinear flare
simulation with the same aerodynamic model.

Tolerances: at dt = 5 ms the measured differences are ~1.4e-4 m in H, ~1e-5 m/s in V, ~2e-6 rad
in theta open loop and 1e-4 s / 3e-4 m/s at the closed-loop touchdown, first order in dt (JSBSim's
alpha_dot comes from the previous step). The bounds below are 0.1 % of the entry height, 1e-4 of
V0 and 1e-4 rad, ten to a hundred times those, and far below what a modelling slip gives (JSBSim's
own Earth: 1 m; its standard density: 6 m; see test_environment_matters)."""

import dataclasses
import math

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim", reason="JSBSim is the optional peer (pip install -e "
                                              "'.[jsbsim]')")

DT = 0.005


@pytest.fixture(scope="module")
def folder(paper_aircraft, tmp_path_factory):
    from groundeffect.export.jsbsim import build_jsbsim_export, write_jsbsim_folder

    root = tmp_path_factory.mktemp("jsbsim")
    export = build_jsbsim_export(paper_aircraft, paper_aircraft.derivatives,
                                 name="paper_aircraft")
    write_jsbsim_folder(export, root)
    return root, export


def _open_loop_case(aircraft, *, ground_effect, elevator_step=0.0, throttle="constant"):
    """Ours and JSBSim's open-loop descent (flare law off, elevator held) from 45 m."""
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.law import FlareLaw
    from groundeffect.simulation.flare import FlareInputs, simulate_flare, trim_entry

    model = build_coefficient_model(aircraft.derivatives, ground_effect=ground_effect)
    inputs = FlareInputs(parameters=aircraft.parameters, model=model,
                         law=FlareLaw(V_R=0.0, T_v=0.0), entry_height=45.0, throttle=throttle,
                         t_max=12.0)
    entry = trim_entry(inputs)
    entry = dataclasses.replace(entry, delta_Cm=entry.delta_Cm + elevator_step)
    return inputs, entry, simulate_flare(inputs, entry=entry)


def _fly(folder, aircraft, entry, **kw):
    from groundeffect.export.jsbsim import JSBSimInitial
    from groundeffect.export.jsbsim_run import fly_jsbsim

    root, export = folder
    return fly_jsbsim(root, export.name, flare_law=False,
                      initial=JSBSimInitial.from_entry(entry, aircraft.parameters), t_max=12.0,
                      dt=DT, **kw)


def _differences(ours, theirs):
    g, h = ours.history, theirs.history
    t = g.t[g.t <= min(g.t[-1], h.t[-1])]
    return {k: np.max(np.abs(np.interp(t, h.t, getattr(h, k)) - np.interp(t, g.t, getattr(g, k))))
            for k in ("H", "V", "theta")}, t[-1]


@pytest.mark.parametrize("throttle", ["constant", "auto"])
def test_open_loop_descent_through_ground_effect(folder, paper_aircraft, throttle):
    """45 m (z = 9) to the 3 m touchdown (z = 0.6), elevator held at the entry trim: ground
    effect pitches the aircraft down by ~2 deg and, at constant thrust, speeds it up by 1.5 m/s;
    JSBSim's H, V and theta histories equal ours."""
    inputs, entry, ours = _open_loop_case(paper_aircraft, ground_effect=True, throttle=throttle)
    run = _fly(folder, paper_aircraft, entry, ground_effect=True, throttle=throttle)
    assert ours.status == run.status == "touchdown"
    assert ours.touchdown.time > 10.0
    d, t_end = _differences(ours, run)
    V0 = inputs.V0
    assert d["H"] < 1e-3 * inputs.H0, d
    assert d["V"] < 1e-4 * V0, d
    assert d["theta"] < 1e-4, d
    # the run is not a trivial straight line: ground effect changed pitch (and speed)
    assert np.ptp(ours.history.theta) > math.radians(1.5)
    if throttle == "constant":
        assert np.ptp(ours.history.V) > 1.0
    else:
        # the autothrottle (D + W sin gamma along the path) holds V in JSBSim as in Eq. A1, and
        # the Euler start-up removes the first Adams-Bashforth step's 1.3e-3 m/s drop
        assert d["V"] < 1e-6, d
    assert run.touchdown.time == pytest.approx(ours.touchdown.time, abs=2e-3)
    assert run.touchdown.sink_rate == pytest.approx(ours.touchdown.sink_rate, abs=2e-3)


def test_open_loop_without_ground_effect(folder, paper_aircraft):
    """Free-air tables at every height, a nose-up elevator step of dC_m = 0.004 at the entry:
    short-period and phugoid response over 12 s (H from 45 m down to ~5 m and back up)."""
    inputs, entry, ours = _open_loop_case(paper_aircraft, ground_effect=False,
                                          elevator_step=0.004)
    run = _fly(folder, paper_aircraft, entry, ground_effect=False, throttle="constant")
    assert ours.status == run.status == "no_touchdown"
    d, t_end = _differences(ours, run)
    assert t_end == pytest.approx(12.0, abs=DT)
    assert d["H"] < 1e-3 * inputs.H0, d
    assert d["V"] < 1e-4 * inputs.V0, d
    assert d["theta"] < 1e-4, d
    assert np.ptp(ours.history.V) > 0.3 and np.ptp(ours.history.theta) > math.radians(0.3)


@pytest.mark.parametrize("ground_effect", [True, False])
def test_closed_loop_flare_touches_down_with_ours(folder, paper_aircraft, ground_effect):
    """The paper's law in JSBSim's FCS from the exported flare-entry IC file (its free-air twin
    without ground effect): touchdown time within 2 ms and sink rate within 2 mm/s of our
    simulation (measured 0.1 ms, 0.3 mm/s), and the differences shrink with the time step."""
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.export.jsbsim_run import fly_jsbsim
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    root, export = folder
    model = build_coefficient_model(paper_aircraft.derivatives, ground_effect=ground_effect)
    ours = simulate_flare(FlareInputs(parameters=paper_aircraft.parameters, model=model))
    assert ours.touched_down
    errs = []
    for dt in (2 * DT, DT):
        run = fly_jsbsim(root, export.name, dt=dt, ground_effect=ground_effect)
        assert run.status == "touchdown"
        errs.append((abs(run.touchdown.time - ours.touchdown.time),
                     abs(run.touchdown.sink_rate - ours.touchdown.sink_rate)))
    assert errs[-1][0] < 2e-3 and errs[-1][1] < 2e-3, errs
    assert errs[1][1] < errs[0][1] and errs[1][0] < errs[0][0], errs
    d, _ = _differences(ours, run)
    assert d["H"] < 1e-3 * ours.inputs.H0 and d["theta"] < 1e-4, d
    # the FCS law is the paper's: our FlareLaw at JSBSim's own (t, H, H_dot) gives its command
    h = run.history
    law = ours.inputs.law
    expected = law.commanded_pitch_acceleration(h.t, h.H, h.H_dot, H0=ours.inputs.H0)
    assert np.allclose(h.theta_ddot_R[:-1], expected[:-1], rtol=1e-9, atol=1e-9)
    # the law worked in JSBSim as in ours: touchdown well before the free glide's
    assert run.touchdown.sink_rate < 0.5 * 3.49


def test_ic_file_is_the_trimmed_entry_and_flight_stays_symmetric(folder, paper_aircraft):
    """JSBSim reads the IC file as our entry state and finds it steady (accelerations ~0); after
    the flare the lateral state is still exactly zero."""
    from groundeffect.export.jsbsim import FT, IC_NAME
    from groundeffect.export.jsbsim_run import open_fdm

    root, export = folder
    ini = export.initial
    fdm = open_fdm(root, export.name, dt=DT)
    assert fdm.load_ic(IC_NAME, True)
    fdm.run_ic()
    # positions on the 6.4e8 m planet resolve to ~1e-7 m (double precision of the radius)
    assert fdm["position/h-agl-ft"] * FT == pytest.approx(ini.H, abs=1e-6)
    assert fdm["velocities/vt-fps"] * FT == pytest.approx(ini.V, rel=1e-12)
    assert fdm["aero/alpha-rad"] == pytest.approx(ini.alpha, rel=1e-9)
    assert fdm["flight-path/gamma-rad"] == pytest.approx(ini.gamma, rel=1e-9)
    assert fdm["accelerations/gravity-ft_sec2"] * FT == pytest.approx(paper_aircraft.parameters.g,
                                                                      rel=1e-6)
    fdm["fcs/flare-law/engaged"] = 0.0
    fdm.run_ic()
    g = paper_aircraft.parameters.g
    assert abs(fdm["accelerations/udot-ft_sec2"] * FT) < 1e-6 * g
    assert abs(fdm["accelerations/wdot-ft_sec2"] * FT) < 1e-5 * g
    assert abs(fdm["accelerations/qdot-rad_sec2"]) < 1e-6
    fdm["fcs/flare-law/engaged"] = 1.0
    for _ in range(1000):
        fdm.run()
    for key in ("velocities/p-rad_sec", "velocities/r-rad_sec", "aero/beta-rad",
                "attitude/phi-rad", "velocities/v-fps"):
        assert abs(fdm[key]) < 1e-12, key


def test_exported_tables_evaluated_by_jsbsim(folder, paper_aircraft):
    """JSBSim's own table lookup at the table heights returns Table A1's slopes; with
    groundeffect/ground-effect = 0 it returns the free-air ones at any height."""
    from groundeffect.export.jsbsim import FT
    from groundeffect.export.jsbsim_run import open_fdm

    root, export = folder
    table = paper_aircraft.derivatives
    c = paper_aircraft.parameters.c_bar
    fdm = open_fdm(root, export.name, dt=DT)
    fdm["ic/vt-fps"] = export.initial.V / FT
    for ge in (1.0, 0.0):
        for zk, CLa, Cma in zip(table.z, table.columns["CL_alpha"], table.columns["Cm_alpha"]):
            fdm["ic/h-agl-ft"] = zk * c / FT
            fdm.run_ic()
            fdm["groundeffect/ground-effect"] = ge
            fdm.run_ic()
            assert fdm["groundeffect/z"] == pytest.approx(zk, abs=1e-7)
            ref = (CLa, Cma) if ge else (table.columns["CL_alpha"][-1],
                                         table.columns["Cm_alpha"][-1])
            assert fdm["aero/ge/CL_alpha"] == pytest.approx(ref[0], rel=1e-8)
            assert fdm["aero/ge/Cm_alpha"] == pytest.approx(ref[1], rel=1e-8)


def test_environment_matters(folder, paper_aircraft):
    """The comparison set-up is needed: JSBSim's rotating WGS84 Earth (g = 9.78 m/s^2 at the
    equator) or its standard-day density (1.225 kg/m^3) move H by more than the tolerance."""
    inputs, entry, ours = _open_loop_case(paper_aircraft, ground_effect=True)
    for kw in ({"flat_earth": False}, {"jsbsim_density": True}):
        run = _fly(folder, paper_aircraft, entry, ground_effect=True, throttle="constant", **kw)
        d, _ = _differences(ours, run)
        assert d["H"] > 10 * 1e-3 * inputs.H0, (kw, d)


def test_flare_with_a_trim_angle_and_height_varying_lift(paper_aircraft, tmp_path):
    """A second table through the whole chain: alpha_0 = 8 deg out of ground effect (as the
    vortex lattice gives; Table A1 leaves it unknown, so alpha is measured from it there) and a
    C_L0 that changes with height. JSBSim and ours touch down together, with and without
    ground effect, at pitch attitudes of several degrees (the gear must not touch first)."""
    from groundeffect.derivatives.table import DerivativeTable
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.export.jsbsim import build_jsbsim_export, write_jsbsim_folder
    from groundeffect.export.jsbsim_run import fly_jsbsim
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    base = paper_aircraft.derivatives
    cols = {k: np.asarray(v, dtype=float) for k, v in base.columns.items()}
    cols["CL_0"] = np.array([1.70, 1.74, 1.77, 1.79, 1.80])      # z = 0.5 ... 10 (ascending)
    cols["alpha_0"] = np.full(5, math.radians(8.0))
    table = DerivativeTable(z=base.z, columns=cols, method=base.method, source="test table")
    write_jsbsim_folder(build_jsbsim_export(paper_aircraft, table, name="alpha8"), tmp_path)
    for ge in (True, False):
        ours = simulate_flare(FlareInputs(parameters=paper_aircraft.parameters,
                                          model=build_coefficient_model(table,
                                                                        ground_effect=ge)))
        run = fly_jsbsim(tmp_path, "alpha8", ground_effect=ge, dt=DT)
        assert ours.status == run.status == "touchdown"
        assert ours.touchdown.pitch > math.radians(3.0)
        assert abs(run.touchdown.time - ours.touchdown.time) < 2e-3
        assert abs(run.touchdown.sink_rate - ours.touchdown.sink_rate) < 2e-3
        assert abs(run.touchdown.pitch - ours.touchdown.pitch) < 1e-4
