"""Flare-controller closed loop: ideal autothrottle and the two-term law (Eqs. 11, B2-B5).

Modelling choice (the paper says only that the controller "commands pitching angular
accelerations"): the elevator supplies the commanded angular acceleration

    theta_ddot_R = -V_R (dH + T_v dH_dot)        [rad/s^2],  V_R [rad/s^2/m], T_v [s]

*in addition to* the aerodynamic pitching moment of Eq. A3, i.e. it is a pitching-moment
increment delta_Cm = theta_ddot_R i_y^2 / (q_dyn S c_bar / m). The ideal autothrottle holds
v_hat = v0 (Eq. B2), so the speed equation A1 drops out and the state is
``[dgamma, dtheta, dq_hat, dz]`` (per tau). In tau units, with dH = c_bar dz and
dH_dot = c_bar dz' / t_n, the law reads

    dq_hat' += -K_hat v0^2 l_y^2 (dz + tau_v dz'),     dz' = mu v0 dgamma,
    K_hat = V_R mu c_bar^2 / (g v0^2 l_y^2)   (Eq. B5),   tau_v = T_v / t_n,

which is Eq. B5 *with* mu = 2W/(rho S g c_bar) (= v_n^2/(g c_bar) = t_n^2 g / c_bar): with the
printed nomenclature's mu = W/(rho S g c_bar) the formula would give half the gain. The
characteristic polynomial (Eq. B4, our Table B2, derived in
``tools/derive_characteristic_polynomials.py``)::

    A_R = 1
    B_R = v0 [C_Lalpha - (C_malphadot + C_mq) l_y^2]
    C_R = v0^2 [-C_Lalpha C_mq l_y^2 - mu (C_Lz + C_malpha l_y^2)]
    D_R = v0^3 mu l_y^2 [C_Lz (C_malphadot + C_mq) + K_hat tau_v v0 C_Lalpha]
    E_R = v0^4 mu l_y^2 [K_hat C_Lalpha + mu (C_Lz C_malpha - C_Lalpha C_mz)]

C_D0, C_Dalpha and C_Dz drop out with the speed equation. Without the controller
E_R = v0^4 mu^2 l_y^2 C_malpha HS: with an ideal autothrottle, static height instability
(HS > 0) is a real root in the right half plane, and the gain needs
K_hat > -mu C_malpha HS / C_Lalpha to remove it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from groundeffect.aircraft import AircraftParameters
from groundeffect.derivatives.table import DerivativeSet
from groundeffect.dynamics.linear import (POLYNOMIAL_VARIANTS, LinearSystemAtHeight,
                                          build_linear_model)
from groundeffect.errors import InputError
from groundeffect.validation import require_finite

#: State of the closed loop (the speed is held by the autothrottle).
CLOSED_LOOP_STATE_NAMES: tuple[str, ...] = ("gamma", "theta", "q_hat", "z")


@dataclass(frozen=True)
class FlareController:
    """The two-term law theta_ddot_R = -V_R (dH + T_v dH_dot).

    V_R: gain [rad/s^2/m] (>= 0). T_v: time constant [s] (>= 0).
    """

    V_R: float
    T_v: float

    def __post_init__(self) -> None:
        for name, value, unit in (("V_R", self.V_R, "rad/s^2/m"), ("T_v", self.T_v, "s")):
            try:
                v = float(value)
            except (TypeError, ValueError):
                raise InputError(f"controller {name} must be a number, got {value!r}") from None
            if not math.isfinite(v):
                raise InputError(f"controller {name} = {value!r} [{unit}] must be finite; give "
                                 "a number")
            if v < 0:
                raise InputError(f"controller {name} = {v:g} {unit} must be >= 0; a negative "
                                 "value reverses the feedback")

    def K_hat(self, parameters: AircraftParameters, v_hat_0: float) -> float:
        """Nondimensional gain of Eq. B5, K_hat = V_R mu c_bar^2 / (g v0^2 l_y^2) [-]."""
        p = parameters
        return self.V_R * p.mu * p.c_bar ** 2 / (p.g * v_hat_0 ** 2 * p.l_y ** 2)

    def tau_v(self, parameters: AircraftParameters) -> float:
        """tau_v = T_v / t_n [-]."""
        return self.T_v / parameters.t_n


@dataclass(frozen=True)
class ClosedLoopModel(LinearSystemAtHeight):
    """Linear closed loop at one height (state :data:`CLOSED_LOOP_STATE_NAMES`, per tau).

    A: 4x4 closed-loop matrix. plant_A, plant_B, plant_C: the open loop with the autothrottle,
    input u = commanded dq_hat' (pitch acceleration in tau units), output
    y = dz + tau_v dz'; the loop is u = -K_tau y with K_tau = K_hat v0^2 l_y^2 = V_R c_bar t_n^2.
    """

    A: np.ndarray
    plant_A: np.ndarray
    plant_B: np.ndarray
    plant_C: np.ndarray
    K_tau: float
    K_hat: float
    tau_v: float
    controller: FlareController
    derivatives: DerivativeSet
    parameters: AircraftParameters
    v_hat_0: float

    def characteristic_polynomial(self) -> np.ndarray:
        """[A_R, B_R, C_R, D_R, E_R] of Eq. B4 (closed form, Table B2), per tau."""
        return closed_loop_polynomial(self.derivatives, self.parameters, self.controller)

    def plant_state_space(self):
        """The open loop as ``control.StateSpace`` (time unit tau), input u, output y."""
        import control

        return control.ss(self.plant_A, self.plant_B, self.plant_C, np.zeros((1, 1)),
                          states=list(CLOSED_LOOP_STATE_NAMES), inputs=["q_hat_dot_cmd"],
                          outputs=["dz_plus_tau_v_dz_dot"])

    def to_state_space(self):
        """The closed loop as ``control.StateSpace`` through ``control.feedback``."""
        import control

        return control.feedback(self.plant_state_space(), self.K_tau, sign=-1)


def build_closed_loop(derivatives: DerivativeSet, parameters: AircraftParameters,
                      controller: FlareController) -> ClosedLoopModel:
    """Closed loop of the linear model with ideal autothrottle and the two-term controller."""
    if not isinstance(controller, FlareController):
        raise InputError("controller must be a FlareController(V_R=..., T_v=...)")
    open_loop = build_linear_model(derivatives, parameters)
    v0 = open_loop.v_hat_0
    keep = [1, 2, 3, 4]                       # drop dv (autothrottle)
    A4 = np.array(open_loop.A)[np.ix_(keep, keep)]
    mu, l2 = parameters.mu, parameters.l_y ** 2
    K_hat = controller.K_hat(parameters, v0)
    tau_v = controller.tau_v(parameters)
    K_tau = K_hat * v0 ** 2 * l2
    B = np.zeros((4, 1))
    B[2, 0] = 1.0
    C = np.array([[tau_v * mu * v0, 0.0, 0.0, 1.0]])     # dz + tau_v dz', dz' = mu v0 dgamma
    with np.errstate(over="ignore", invalid="ignore"):
        A_cl = A4 - K_tau * B @ C
    if not np.all(np.isfinite(A_cl)):
        raise InputError(f"controller V_R = {controller.V_R:g} rad/s^2/m with T_v = "
                         f"{controller.T_v:g} s overflows the closed-loop matrix (K_hat = "
                         f"{K_hat:g}, tau_v = {tau_v:g}); give gains of the paper's order, "
                         "V_R <= 0.1 and T_v of a few seconds")
    for arr in (A_cl, A4, B, C):
        arr.setflags(write=False)
    return ClosedLoopModel(A=A_cl, plant_A=A4, plant_B=B, plant_C=C, K_tau=K_tau, K_hat=K_hat,
                           tau_v=tau_v, controller=controller, derivatives=derivatives,
                           parameters=parameters, v_hat_0=v0)


def closed_loop_polynomial(derivatives: DerivativeSet, parameters: AircraftParameters,
                           controller: FlareController, *,
                           variant: str = "equations") -> np.ndarray:
    """[A_R, B_R, C_R, D_R, E_R] of Eq. B4 (module docstring), highest power first, per tau.

    ``variant="paper-table"`` carries the printed Table B1's reading into the closed loop: its
    C_malphadot in place of C_mq in the product with C_Lalpha (the one such product that
    survives the autothrottle, in C_R); the other differences of the print hold C_D terms,
    which drop out with the speed equation.
    """
    if variant not in POLYNOMIAL_VARIANTS:
        raise InputError(f"polynomial variant {variant!r} is unknown; use one of "
                         f"{', '.join(POLYNOMIAL_VARIANTS)}")
    d = derivatives
    require_finite("C_L0", d.CL_0)
    if d.CL_0 <= 0:
        raise InputError(f"C_L0 = {d.CL_0:g} must be > 0 at z = {d.z:g}")
    v0 = 1.0 / math.sqrt(d.CL_0)
    mu, l2 = parameters.mu, parameters.l_y ** 2
    K = controller.K_hat(parameters, v0)
    tv = controller.tau_v(parameters)
    rates = d.Cm_alphadot + d.Cm_q
    A_R = 1.0
    B_R = v0 * (d.CL_alpha - rates * l2)
    Cm_prod = d.Cm_alphadot if variant == "paper-table" else d.Cm_q
    C_R = v0 ** 2 * (-d.CL_alpha * Cm_prod * l2 - mu * (d.CL_z + d.Cm_alpha * l2))
    D_R = v0 ** 3 * mu * l2 * (d.CL_z * rates + K * tv * v0 * d.CL_alpha)
    E_R = v0 ** 4 * mu * l2 * (K * d.CL_alpha + mu * (d.CL_z * d.Cm_alpha - d.CL_alpha * d.Cm_z))
    return np.array([A_R, B_R, C_R, D_R, E_R], dtype=float)


def height_stabilising_gain(derivatives: DerivativeSet, parameters: AircraftParameters) -> float:
    """V_R [rad/s^2/m] at which E_R = 0 (a real closed-loop root crosses s = 0); below it, with
    HS > 0, the closed loop has a real unstable root. Negative when HS < 0."""
    d = derivatives
    v0 = 1.0 / math.sqrt(d.CL_0)
    p = parameters
    K_hat = -p.mu * (d.CL_z * d.Cm_alpha - d.CL_alpha * d.Cm_z) / d.CL_alpha
    return K_hat * p.g * v0 ** 2 * p.l_y ** 2 / (p.mu * p.c_bar ** 2)
