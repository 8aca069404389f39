"""Closed loop with autothrottle and the two-term flare law: Table B2, Eq. B5, poles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from groundeffect.aircraft import AircraftParameters
from groundeffect.derivatives.table import DerivativeSet
from groundeffect.errors import InputError
from groundeffect.flare.law import FlareLaw
from groundeffect.flare.closed_loop import (build_closed_loop,
                                            closed_loop_polynomial, height_stabilising_gain)


def test_table_B2_closed_form_equals_the_sympy_derivation(derivation):
    derived = derivation.derive_closed_loop()
    S = derivation.SYMBOLS
    rng = np.random.default_rng(7)
    for _ in range(5):
        mu, l_y, CL0 = rng.uniform(20, 300), rng.uniform(0.5, 2), rng.uniform(0.3, 2.5)
        c_bar, g = rng.uniform(1, 8), rng.uniform(5, 12)
        rho = 2 * 5000 / (mu * g * c_bar)   # W/S = 5000 N/m^2 and the drawn mu
        p = AircraftParameters(name="r", wing_loading=5000, c_bar=c_bar, aspect_ratio=8,
                               tail_volume=1, c_bar_over_i_y=l_y, static_margin=0.2, CL_0=CL0,
                               CD_0=0.1, rho=rho, g=g)
        d = DerivativeSet(z=1.0, CL_alpha=rng.uniform(3, 6), CL_z=rng.normal(0, 0.05),
                          CD_alpha=rng.uniform(0, 1), CD_z=rng.normal(0, 0.05),
                          Cm_alpha=rng.uniform(-3, -0.3), Cm_z=rng.normal(0, 0.05),
                          Cm_alphadot=rng.uniform(-6, 0), Cm_q=rng.uniform(-20, -2),
                          CL_0=CL0, CD_0=rng.uniform(0.02, 0.3))
        ctl = FlareLaw(V_R=rng.uniform(0, 0.1), T_v=rng.uniform(0, 4))
        v0 = 1 / math.sqrt(CL0)
        vals = {S[n]: getattr(d, n) for n in ("CL_alpha", "CL_z", "CD_alpha", "CD_z",
                                               "Cm_alpha", "Cm_z", "Cm_alphadot", "Cm_q",
                                               "CD_0", "CL_0")}
        vals.update({S["mu"]: p.mu, S["l_y"]: l_y, S["v0"]: v0,
                     S["K_hat"]: ctl.K_hat(p, v0), S["tau_v"]: ctl.T_v / p.t_n})
        want = np.array([float(c.subs(vals)) for c in derived])
        got = closed_loop_polynomial(d, p, ctl)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.max(np.abs(want)))
        assert p.mu == pytest.approx(mu, rel=1e-12)


@pytest.mark.parametrize("z,V_R", [(10.0, 0.0), (10.0, 0.03), (10.0, 0.08), (1.0, 0.01),
                                   (1.0, 0.05), (0.5, 0.08)])
def test_closed_loop_roots_three_ways(paper_aircraft, z, V_R):
    """Roots of the closed-form quartic = eig of the closed-loop matrix = control.feedback."""
    cl = build_closed_loop(paper_aircraft.derivatives.at(z), paper_aircraft.parameters,
                           FlareLaw(V_R=V_R, T_v=2.0))
    eig = np.sort_complex(cl.eigenvalues())
    roots = np.sort_complex(np.roots(cl.characteristic_polynomial()))
    poles = np.sort_complex(cl.to_state_space().poles())
    scale = np.max(np.abs(eig))
    np.testing.assert_allclose(roots, eig, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(poles, eig, rtol=0, atol=1e-9 * scale)


def test_K_hat_is_the_dimensional_pitch_acceleration(paper_aircraft):
    """Eq. B5 with mu = 2W/(rho S g c_bar): the controller's q-row equals the pitching-moment
    increment delta_Cm = theta_ddot I_y / (q_dyn S c_bar) put through the open-loop B matrix,
    computed here in SI from scratch. With the printed mu (half) B5 would be off by 2."""
    p = paper_aircraft.parameters
    d = paper_aircraft.derivatives.at(2.0)
    V_R, T_v = 0.03, 2.0
    cl = build_closed_loop(d, p, FlareLaw(V_R, T_v))
    cl0 = build_closed_loop(d, p, FlareLaw(0.0, T_v))
    dq_row = np.array(cl.A[2]) - np.array(cl0.A[2])        # change of dq_hat' per state
    S = 123.0
    m = p.wing_loading * S / p.g
    I_y = m * (p.c_bar / p.l_y) ** 2
    V0 = p.V_0
    q_dyn = 0.5 * p.rho * V0 ** 2
    # a unit dz (dH = c_bar) with everything else at rest: theta_ddot = -V_R c_bar [rad/s^2]
    dCm = -V_R * p.c_bar * I_y / (q_dyn * S * p.c_bar)
    want_z = p.mu * p.l_y ** 2 * (1 / p.CL_0) * dCm        # B[3, 0] of the 5-state model
    assert dq_row[3] == pytest.approx(want_z, rel=1e-12)
    # a unit dgamma: dH_dot = V0 [m/s] and theta_ddot = -V_R T_v V0
    dCm_g = -V_R * T_v * V0 * I_y / (q_dyn * S * p.c_bar)
    assert dq_row[0] == pytest.approx(p.mu * p.l_y ** 2 / p.CL_0 * dCm_g, rel=1e-12)
    # Eq. B5 itself
    v0 = 1 / math.sqrt(p.CL_0)
    assert cl.K_hat == pytest.approx(V_R * p.mu * p.c_bar ** 2 / (p.g * v0 ** 2 * p.l_y ** 2))
    mu_printed = p.wing_loading / (p.rho * p.g * p.c_bar)
    assert cl.K_hat == pytest.approx(2 * V_R * mu_printed * p.c_bar ** 2
                                     / (p.g * v0 ** 2 * p.l_y ** 2))


def test_height_stabilising_gain_is_where_a_real_root_crosses_zero(paper_aircraft):
    d = paper_aircraft.derivatives.at(1.0)
    p = paper_aircraft.parameters
    assert d.HS > 0
    V = height_stabilising_gain(d, p)
    assert V > 0
    for V_R, sign in ((V * 0.99, 1), (V * 1.01, -1)):
        lam = build_closed_loop(d, p, FlareLaw(V_R, 2.0)).eigenvalues()
        real = lam[np.abs(lam.imag) < 1e-12]
        small = real[np.argmin(np.abs(real))]
        assert np.sign(small.real) == sign
    # without the controller, E_R = v0^4 mu^2 l_y^2 C_malpha HS
    E_R = closed_loop_polynomial(d, p, FlareLaw(0.0, 2.0))[-1]
    assert E_R == pytest.approx(p.mu ** 2 * p.l_y ** 2 * d.Cm_alpha * d.HS / p.CL_0 ** 2,
                                rel=1e-12)


@pytest.mark.parametrize("V_R,T_v", [(1e308, 2.0), (0.03, 1e308)])
def test_overflowing_gain_is_an_input_error(paper_aircraft, V_R, T_v):
    """Finite but absurd gains overflow K_hat or tau_v; the closed loop refuses them by name
    instead of handing NaN to eigvals (the CLI exited 1 with a LinAlgError before)."""
    with pytest.raises(InputError, match="overflows"):
        build_closed_loop(paper_aircraft.derivatives.at(1.0), paper_aircraft.parameters,
                          FlareLaw(V_R, T_v))
