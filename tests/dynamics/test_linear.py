"""Linear model: closed-form Table B1 vs sympy, vs eig(A), the classic 4th-order limit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from groundeffect.aircraft import AircraftParameters
from groundeffect.derivatives.table import DerivativeSet
from groundeffect.dynamics.linear import (build_linear_model, characteristic_polynomial,
                                          polynomial_roots)
from groundeffect.errors import InputError


def _random_case(rng):
    """A random but trimmed aircraft: parameters with a given mu and l_y, and derivatives."""
    mu, l_y, CL0 = rng.uniform(20, 300), rng.uniform(0.5, 2), rng.uniform(0.3, 2.5)
    # mu = 2 (W/S) / (rho g c_bar): with rho = g = c_bar = 1, W/S = mu / 2
    params = AircraftParameters(name="random", wing_loading=mu / 2, c_bar=1.0, aspect_ratio=8,
                                tail_volume=1, c_bar_over_i_y=l_y, static_margin=0.2, CL_0=CL0,
                                CD_0=0.1, rho=1.0, g=1.0)
    d = DerivativeSet(z=rng.uniform(0.3, 10), CL_alpha=rng.uniform(3, 6),
                      CL_z=rng.normal(0, 0.05), CD_alpha=rng.uniform(0, 1),
                      CD_z=rng.normal(0, 0.05), Cm_alpha=rng.uniform(-3, -0.3),
                      Cm_z=rng.normal(0, 0.05), Cm_alphadot=rng.uniform(-6, 0),
                      Cm_q=rng.uniform(-20, -2), CL_0=CL0, CD_0=rng.uniform(0.02, 0.3))
    return params, d


def _substitute(mod, d, params):
    S = mod.SYMBOLS
    values = {S[n]: getattr(d, n) for n in ("CL_alpha", "CL_z", "CD_alpha", "CD_z", "Cm_alpha",
                                             "Cm_z", "Cm_alphadot", "Cm_q", "CD_0", "CL_0")}
    values[S["mu"]] = params.mu
    values[S["l_y"]] = params.l_y
    values[S["v0"]] = 1 / math.sqrt(d.CL_0)
    return values


def test_closed_form_equals_the_sympy_derivation(derivation):
    derived = derivation.derive_open_loop()
    printed = derivation.printed_table_B1()
    rng = np.random.default_rng(1)
    for _ in range(5):
        params, d = _random_case(rng)
        vals = _substitute(derivation, d, params)
        want = np.array([float(c.subs(vals)) for c in derived])
        got = characteristic_polynomial(d, params, variant="equations")
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.max(np.abs(want)))
        want_p = np.array([float(c.subs(vals)) for c in printed])
        got_p = characteristic_polynomial(d, params, variant="paper-table")
        np.testing.assert_allclose(got_p, want_p, rtol=1e-12,
                                   atol=1e-12 * np.max(np.abs(want_p)))


def test_printed_table_differs_from_the_equations_exactly_where_documented(derivation):
    """docs/stability.md: C, D have C_malphadot in place of C_mq in products; E has one extra
    term 2 C_D0 mu C_Lz C_malphadot l_y^2 v0^4; A, B, F agree."""
    import sympy as sp

    S = derivation.SYMBOLS
    v0, l2 = S["v0"], S["l_y"] ** 2
    CL0 = S["CL_0"]
    derived = derivation.derive_open_loop()
    printed = [sp.expand(c.subs(CL0, 1 / v0 ** 2)) for c in derivation.printed_table_B1()]
    dm = S["Cm_alphadot"] - S["Cm_q"]
    expected = [0, 0,
                -v0 ** 2 * S["CL_alpha"] * l2 * dm,
                -2 * v0 ** 3 * l2 * dm * (S["CD_0"] * S["CL_alpha"] - S["CD_alpha"] / v0 ** 2),
                2 * v0 ** 4 * S["CD_0"] * S["mu"] * S["CL_z"] * S["Cm_alphadot"] * l2,
                0]
    for p, d, e in zip(printed, derived, expected):
        assert sp.expand(p - d - e) == 0


@pytest.mark.parametrize("z", [10.0, 7.0, 5.0, 3.0, 2.0, 1.5, 1.0, 0.7, 0.5])
def test_polynomial_roots_equal_eigenvalues_of_A(paper_aircraft, z):
    model = build_linear_model(paper_aircraft.derivatives.at(z), paper_aircraft.parameters)
    roots = polynomial_roots(model.characteristic_polynomial())
    eig = model.eigenvalues()
    # pair each eigenvalue with its nearest root; the roots are simple here
    for lam in eig:
        nearest = roots[np.argmin(np.abs(roots - lam))]
        assert abs(nearest - lam) <= 1e-9 * max(abs(lam), 1.0)
    # and the monic polynomial is exactly det(sI - A) via numpy.poly
    np.testing.assert_allclose(np.poly(model.A), model.characteristic_polynomial(),
                               rtol=1e-9, atol=1e-9)


def _textbook_roots_per_second(d: DerivativeSet, p: AircraftParameters) -> np.ndarray:
    """Classic 4th-order longitudinal model in stability axes, SI (Etkin & Reid form),
    states (u, w, q, theta), z down, constant thrust along the flight path, no height terms."""
    S = 100.0  # any wing area: it cancels
    m = p.wing_loading * S / p.g
    c = p.c_bar
    I_y = m * (c / p.l_y) ** 2
    u0 = (1 / math.sqrt(d.CL_0)) * p.v_n
    qS = 0.5 * p.rho * u0 ** 2 * S
    X_u = -2 * qS * d.CD_0 / u0                 # drag grows with u^2, thrust constant
    X_w = qS * (d.CL_0 - d.CD_alpha) / u0       # lift tilts forward with alpha
    Z_u = -2 * qS * d.CL_0 / u0
    Z_w = -qS * d.CL_alpha / u0                 # thrust along V: no D0 term
    M_w = qS * c * d.Cm_alpha / u0
    M_wdot = qS * c * d.Cm_alphadot * (c / u0) / u0
    M_q = qS * c * d.Cm_q * (c / u0)
    A = np.array([
        [X_u / m, X_w / m, 0.0, -p.g],
        [Z_u / m, Z_w / m, u0, 0.0],
        [M_wdot * Z_u / (m * I_y), (M_w + M_wdot * Z_w / m) / I_y, (M_q + M_wdot * u0) / I_y,
         0.0],
        [0.0, 0.0, 1.0, 0.0],
    ])
    return np.linalg.eigvals(A)


@pytest.mark.parametrize("z", [10.0, 2.0, 0.5])
def test_without_height_derivatives_the_model_is_the_classic_fourth_order_one(paper_aircraft, z):
    p = paper_aircraft.parameters
    d = paper_aircraft.derivatives.at(z).without_ground_effect()
    coeffs = characteristic_polynomial(d, p)
    assert coeffs[-1] == 0.0                                   # F = 0
    model = build_linear_model(d, p)
    eig = model.eigenvalues()
    zero = eig[np.argmin(np.abs(eig))]
    assert abs(zero) < 1e-12 * np.max(np.abs(eig))            # one root at 0 (neutral height)
    rest = np.sort_complex(np.delete(eig, np.argmin(np.abs(eig))) / p.t_n)
    textbook = np.sort_complex(_textbook_roots_per_second(d, p))
    np.testing.assert_allclose(rest, textbook, rtol=1e-9)
    # the quartic A..E is the textbook characteristic polynomial (per tau)
    quartic_roots = np.sort_complex(np.roots(coeffs[:5]) / p.t_n)
    np.testing.assert_allclose(quartic_roots, textbook, rtol=1e-9)


def test_state_space_export_has_the_same_poles(paper_aircraft):
    model = build_linear_model(paper_aircraft.derivatives.at(1.0), paper_aircraft.parameters)
    sys = model.to_state_space()
    np.testing.assert_allclose(np.sort_complex(sys.poles()), np.sort_complex(model.eigenvalues()),
                               rtol=1e-10)
    assert sys.ninputs == 2 and sys.noutputs == 5
    # a pitching-moment step moves q first: B column scales as mu l_y^2 v0^2
    p = paper_aircraft.parameters
    assert sys.B[3, 0] == pytest.approx(p.mu * p.l_y ** 2 / p.CL_0)


def test_bad_inputs(paper_aircraft):
    d = paper_aircraft.derivatives.at(1.0)
    with pytest.raises(InputError, match="variant"):
        characteristic_polynomial(d, paper_aircraft.parameters, variant="printed")
    with pytest.raises(InputError, match="DerivativeSet"):
        build_linear_model({"z": 1.0}, paper_aircraft.parameters)
    with pytest.raises(InputError, match="finite"):
        d.replace(CL_z=float("nan"))
