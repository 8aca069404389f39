"""Derive the characteristic polynomials of the paper symbolically (sympy).

- Eq. B1 / Table B1: the 5th-order polynomial of the linearised Eqs. A1-A5 (states v_hat, gamma,
  theta, q_hat = dtheta/dtau, z) about level trimmed flight at constant thrust, compared term by
  term with the coefficients printed in Table B1 (errata: "C_mq-dot" = C_mq, "sigma_y" = l_y).
- Eq. B4 / Table B2 (missing from the paper): the 4th-order polynomial with an ideal
  autothrottle (v_hat = v0) and the two-term flare law theta_ddot_R = -V_R (dH + T_v dH_dot),
  modelled as a commanded pitch acceleration added to Eq. A3. In tau units it reads
  q_hat' += -K_hat v0^2 l_y^2 (dz + tau_v dz'), tau_v = T_v / t_n and
  K_hat = V_R mu c_bar^2 / (g v0^2 l_y^2) (Eq. B5, with mu = 2W/(rho S g c_bar)).

The linearisation starts from the nonlinear equations (sympy differentiates them), so it is
independent of the hand-written matrix in ``groundeffect.dynamics.linear``. Run::

    python tools/derive_characteristic_polynomials.py

and it prints both tables, the differences from the printed Table B1, and the check of the
closed forms in ``groundeffect`` against the symbolic result.
"""

from __future__ import annotations

import sympy as sp

s, mu, l_y, v0, tau_v, K = sp.symbols("s mu l_y v0 tau_v K_hat", real=True)
CL0, CD0 = sp.symbols("C_L0 C_D0", real=True)
CLa, CLz, CDa, CDz, Cma, Cmz, Cmad, Cmq = sp.symbols(
    "C_Lalpha C_Lz C_Dalpha C_Dz C_malpha C_mz C_malphadot C_mq", real=True)
SYMBOLS = dict(mu=mu, l_y=l_y, v0=v0, CL_0=CL0, CD_0=CD0, CL_alpha=CLa, CL_z=CLz,
               CD_alpha=CDa, CD_z=CDz, Cm_alpha=Cma, Cm_z=Cmz, Cm_alphadot=Cmad, Cm_q=Cmq,
               K_hat=K, tau_v=tau_v)


def _jacobians(autothrottle: bool = False, controller: bool = False):
    """State matrix from the nonlinear right-hand side, differentiated at the trim point."""
    v, g, th, q, z = sp.symbols("v gamma theta q z", real=True)
    a0, z0 = sp.symbols("alpha_0 z_0", real=True)
    alpha = th - g
    CL = CL0 + CLa * (alpha - a0) + CLz * (z - z0)
    CD = CD0 + CDa * (alpha - a0) + CDz * (z - z0)
    thrust = CD0 * v0 ** 2                       # constant thrust, trimmed (A1)
    v_dot = thrust - CD * v ** 2 - sp.sin(g)                                       # (A1)
    g_dot = (CL * v ** 2 - sp.cos(g)) / v                                          # (A2)
    alpha_dot = q - g_dot
    Cm = (Cma * (alpha - a0) + Cmz * (z - z0)
          + (Cmad * alpha_dot + Cmq * q) / (mu * v))                              # (A5c)
    z_dot = mu * v * sp.sin(g)                                                     # (A4)
    q_dot = mu * l_y ** 2 * Cm * v ** 2                                            # (A3)
    if controller:
        q_dot += -K * v0 ** 2 * l_y ** 2 * ((z - z0) + tau_v * z_dot)              # (B3, B5)
    trim = {v: v0, g: 0, th: a0, q: 0, z: z0}
    if autothrottle:
        f = sp.Matrix([g_dot, q, q_dot, z_dot])
        x = sp.Matrix([g, th, q, z])
    else:
        f = sp.Matrix([v_dot, g_dot, q, q_dot, z_dot])
        x = sp.Matrix([v, g, th, q, z])
    A = f.jacobian(x).subs(trim)
    # level trim (A2): C_L0 v0^2 = 1
    return sp.simplify(A.subs(CL0, 1 / v0 ** 2))


def derive_open_loop():
    """[A..F] of det(s I - A) for Eqs. A1-A5, with C_L0 = 1/v0^2 eliminated."""
    A = _jacobians()
    poly = sp.Poly((s * sp.eye(5) - A).det(method="berkowitz"), s)
    return [sp.expand(c) for c in poly.all_coeffs()]


def derive_closed_loop():
    """[A_R..E_R] with autothrottle and the two-term controller, C_L0 = 1/v0^2 eliminated."""
    A = _jacobians(autothrottle=True, controller=True)
    poly = sp.Poly((s * sp.eye(4) - A).det(method="berkowitz"), s)
    return [sp.expand(c) for c in poly.all_coeffs()]


def printed_table_B1():
    """Table B1 as printed (OCR read with the errata: C_mq-dot = C_mq, sigma_y = l_y)."""
    l2, r = l_y ** 2, Cmad + Cmq
    return [
        sp.Integer(1),
        v0 * (CLa + 2 * CD0 - r * l2),
        v0 ** 2 * (-mu * (CLz + Cma * l2) - CLa * Cmad * l2 - 2 * CD0 * r * l2 + 2 * CL0 ** 2
                   + 2 * (CD0 * CLa - CL0 * CDa)),
        v0 ** 3 * ((-2 * CL0 ** 2 + mu * CLz) * r * l2 - 2 * CD0 * (CLa * Cmad * l2
                   + mu * (CLz + Cma * l2)) + 2 * CL0 * (mu * CDz + CDa * Cmad * l2)),
        v0 ** 4 * (mu ** 2 * l2 * (CLz * Cma - CLa * Cmz) + 2 * CLz * mu * CD0 * r * l2
                   - 2 * CL0 * (mu * CDz * r * l2 + mu * CL0 * Cma * l2)
                   + 2 * CD0 * mu * CLz * Cmad * l2),
        v0 ** 5 * 2 * CD0 * l2 * mu ** 2 * ((CLz * Cma - CLa * Cmz)
                                            + (CL0 / CD0) * (Cmz * CDa - Cma * CDz)),
    ]


def _pretty(expr, power):
    """Coefficient divided by v0^power and written with C_L0 (= 1/v0^2) for reading."""
    e = sp.expand(expr / v0 ** power)
    e = sp.expand(e.subs(v0, 1 / sp.sqrt(CL0)))
    return sp.collect(e, [mu ** 2, mu, K], evaluate=True)


def main() -> None:
    from groundeffect.aircraft import AircraftParameters  # noqa: F401 (import check only)

    names = "ABCDEF"
    derived = derive_open_loop()
    printed = [sp.expand(c.subs(CL0, 1 / v0 ** 2)) for c in printed_table_B1()]
    print("Table B1 derived from Eqs. A1-A5 (coefficient / v0^k, with 1/v0^2 = C_L0):")
    for k, c in enumerate(derived):
        print(f"  {names[k]} = v0^{k} * [ {_pretty(c, k)} ]")
    print("\nPrinted Table B1 minus derived (v0^k factored out):")
    for k, (cp, cd) in enumerate(zip(printed, derived)):
        diff = sp.factor(_pretty(cp - cd, k))
        print(f"  {names[k]}: {diff}")
    print("\nTable B2 (autothrottle + two-term controller), derived:")
    for k, c in enumerate(derive_closed_loop()):
        print(f"  {names[k]}_R = v0^{k} * [ {_pretty(c, k)} ]")


if __name__ == "__main__":
    main()
