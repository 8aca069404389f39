"""Linear longitudinal model with height as a state (paper Eqs. A1-A5, Table B1).

Linearisation of :func:`groundeffect.dynamics.equations.longitudinal_rates` about level trimmed
flight at constant thrust: gamma_0 = 0, q_0 = 0, v_hat_0 = 1/sqrt(C_L0) (Eq. A2),
T/W = C_D0 v0^2 (Eq. A1) and C_m0 = 0. The state is the perturbation
``x = [dv_hat, dgamma, dtheta, dq_hat, dz]`` (order of
:data:`groundeffect.dynamics.equations.STATE_NAMES`); time is tau = t / t_n, so eigenvalues of
:attr:`LinearModel.A` are per tau (divide by t_n for per second). With alpha = theta - gamma::

    dv'     = -2 C_D0 v0 dv - v0^2 (C_Dalpha dalpha + C_Dz dz) - dgamma
    dgamma' =  2 C_L0 dv + v0 (C_Lalpha dalpha + C_Lz dz)           (cos(0)/v0^2 = C_L0)
    dtheta' =  dq
    dq'     =  mu l_y^2 v0^2 (C_malpha dalpha + C_mz dz)
               + l_y^2 v0 (C_malphadot dalpha' + C_mq dq)          (Eq. A5c, alpha' = q - gamma')
    dz'     =  mu v0 dgamma

The closed-form characteristic polynomial (:func:`characteristic_polynomial`) comes in two
variants: ``"equations"`` (what the equations above give, derived with sympy in
``tools/derive_characteristic_polynomials.py``) and ``"paper-table"`` (the coefficients as
printed in Table B1, with the errata's readings C_mq-dot = C_mq and sigma_y = l_y). See
``docs/stability.md`` for where they differ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from groundeffect.aircraft import AircraftParameters
from groundeffect.derivatives.table import DerivativeSet
from groundeffect.dynamics.equations import STATE_NAMES
from groundeffect.errors import InputError

#: Variants of the closed-form characteristic polynomial.
POLYNOMIAL_VARIANTS: tuple[str, ...] = ("equations", "paper-table")

#: Inputs of :meth:`LinearModel.to_state_space`: a pitching-moment increment and thrust/weight.
INPUT_NAMES: tuple[str, ...] = ("delta_Cm", "delta_T_over_W")


#: Time units of :meth:`LinearModel.to_state_space`.
TIME_UNITS: tuple[str, ...] = ("tau", "s")


def system_name(prefix: str, z: float, time_unit: str = "tau") -> str:
    """A python-control system name for height z: letters, digits and '_' only (python-control
    refuses '.'), e.g. ``longitudinal_z0p26`` or ``longitudinal_z0p26_per_s``."""
    text = f"{z:g}".replace(".", "p").replace("-", "m").replace("+", "")
    return f"{prefix}_z{text}" + ("_per_s" if time_unit == "s" else "")


class LinearSystemAtHeight:
    """What every linear model at one height offers (mixed into frozen dataclasses that hold
    ``A``, ``derivatives`` and ``parameters``): its height, unit of time and eigenvalues."""

    @property
    def z(self) -> float:
        """Height of the linearisation point, z = H / c_bar [-]."""
        return float(self.derivatives.z)

    @property
    def t_n(self) -> float:
        """Unit of time [s]: eigenvalues per second are eigenvalues per tau divided by t_n."""
        return self.parameters.t_n

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A per tau (complex, sorted by real part then imaginary part)."""
        return sorted_roots(np.linalg.eigvals(self.A))

    def eigenvalues_per_s(self) -> np.ndarray:
        """Eigenvalues per second [1/s]: the eigenvalues per tau divided by t_n."""
        return self.eigenvalues() / self.t_n


@dataclass(frozen=True)
class LinearModel(LinearSystemAtHeight):
    """The linearised longitudinal motion at one height.

    A: 5x5 state matrix, d x / d tau = A x, state order :data:`STATE_NAMES` [per tau].
    B: 5x2 input matrix for the inputs :data:`INPUT_NAMES` (delta_Cm [-], delta T/W [-]).
    derivatives, parameters: what the model was built from. v_hat_0 = 1/sqrt(C_L0) [-].
    """

    A: np.ndarray
    B: np.ndarray
    derivatives: DerivativeSet
    parameters: AircraftParameters
    v_hat_0: float

    def characteristic_polynomial(self, variant: str = "equations") -> np.ndarray:
        """Coefficients [A, B, C, D, E, F] of Eq. B1, highest power of s (per tau) first."""
        return characteristic_polynomial(self.derivatives, self.parameters, variant=variant)

    def to_state_space(self, time_unit: str = "tau"):
        """A ``control.StateSpace`` with inputs :data:`INPUT_NAMES` and the full state as
        output. ``time_unit``: ``"tau"`` (d/dtau, the paper's) or ``"s"`` (d/dt = (1/t_n)
        d/dtau: A and B divided by t_n, so poles are per second)."""
        import control

        if time_unit not in TIME_UNITS:
            raise InputError(f"time_unit {time_unit!r} is unknown; use one of "
                             f"{', '.join(TIME_UNITS)}")
        scale = 1.0 if time_unit == "tau" else 1.0 / self.t_n
        return control.ss(self.A * scale, self.B * scale, np.eye(5), np.zeros((5, 2)),
                          inputs=list(INPUT_NAMES), outputs=list(STATE_NAMES),
                          states=list(STATE_NAMES),
                          name=system_name("longitudinal", self.z, time_unit))


def _trim_speed(derivatives: DerivativeSet) -> float:
    return 1.0 / math.sqrt(derivatives.CL_0)


def _check_parameters(derivatives: DerivativeSet, parameters: AircraftParameters) -> None:
    if not isinstance(derivatives, DerivativeSet):
        raise InputError(f"derivatives must be a DerivativeSet, got {type(derivatives).__name__}; "
                         "take one from a DerivativeTable with .at(z)")
    if not isinstance(parameters, AircraftParameters):
        raise InputError(f"parameters must be AircraftParameters, got "
                         f"{type(parameters).__name__}; load them with load_aircraft()")
    if derivatives.CL_0 <= 0 or derivatives.CD_0 <= 0:
        raise InputError(f"the trim coefficients must be positive, got C_L0 = {derivatives.CL_0:g}"
                         f", C_D0 = {derivatives.CD_0:g} at z = {derivatives.z:g}; fix [trim]")


def state_matrix(derivatives: DerivativeSet, parameters: AircraftParameters) -> np.ndarray:
    """The 5x5 state matrix A (per tau) of the module docstring."""
    d = derivatives
    mu, l2 = parameters.mu, parameters.l_y ** 2
    v0 = _trim_speed(d)
    # rows of dv' and dgamma' (columns v, gamma, theta, q, z); dalpha = dtheta - dgamma
    row_v = np.array([-2.0 * d.CD_0 * v0, -1.0 + v0 ** 2 * d.CD_alpha, -v0 ** 2 * d.CD_alpha,
                      0.0, -v0 ** 2 * d.CD_z])
    row_g = np.array([2.0 * d.CL_0, -v0 * d.CL_alpha, v0 * d.CL_alpha, 0.0, v0 * d.CL_z])
    M_alpha = mu * l2 * v0 ** 2 * d.Cm_alpha
    M_z = mu * l2 * v0 ** 2 * d.Cm_z
    M_alphadot = l2 * v0 * d.Cm_alphadot
    M_q = l2 * v0 * d.Cm_q
    e = np.eye(5)
    alpha = e[2] - e[1]
    alpha_dot = e[3] - row_g
    row_q = M_alpha * alpha + M_z * e[4] + M_alphadot * alpha_dot + M_q * e[3]
    row_z = mu * v0 * e[1]
    return np.vstack([row_v, row_g, e[3], row_q, row_z])


def input_matrix(derivatives: DerivativeSet, parameters: AircraftParameters) -> np.ndarray:
    """5x2 input matrix for (delta_Cm, delta T/W): dq' += mu l_y^2 v0^2 delta_Cm, dv' += dT/W."""
    v0 = _trim_speed(derivatives)
    B = np.zeros((5, 2))
    B[3, 0] = parameters.mu * parameters.l_y ** 2 * v0 ** 2
    B[0, 1] = 1.0
    return B


def build_linear_model(derivatives: DerivativeSet, parameters: AircraftParameters) -> LinearModel:
    """Linearise Eqs. A1-A5 about level trimmed flight at constant thrust (T/W = C_D0 v0^2)."""
    _check_parameters(derivatives, parameters)
    A = state_matrix(derivatives, parameters)
    B = input_matrix(derivatives, parameters)
    A.setflags(write=False)
    B.setflags(write=False)
    return LinearModel(A=A, B=B, derivatives=derivatives, parameters=parameters,
                       v_hat_0=_trim_speed(derivatives))


def characteristic_polynomial(derivatives: DerivativeSet, parameters: AircraftParameters, *,
                              variant: str = "equations") -> np.ndarray:
    """Coefficients [A, B, C, D, E, F] of det(s I - A) (Eq. B1), highest power first, per tau."""
    _check_parameters(derivatives, parameters)
    if variant not in POLYNOMIAL_VARIANTS:
        raise InputError(f"polynomial variant {variant!r} is unknown; use one of "
                         f"{', '.join(POLYNOMIAL_VARIANTS)}")
    d = derivatives
    mu, l2 = parameters.mu, parameters.l_y ** 2
    v0 = _trim_speed(d)
    CL0, CD0 = d.CL_0, d.CD_0
    CLa, CLz, CDa, CDz = d.CL_alpha, d.CL_z, d.CD_alpha, d.CD_z
    Cma, Cmz, Cmad, Cmq = d.Cm_alpha, d.Cm_z, d.Cm_alphadot, d.Cm_q
    Cm_rates = Cmad + Cmq
    paper = variant == "paper-table"
    # The printed Table B1 has C_malphadot where the equations give C_mq in three products
    # (C_Lalpha C_m., and twice C_Dalpha/C_D0 C_Lalpha C_m. in D) and one extra term in E.
    Cm_prod = Cmad if paper else Cmq
    A = 1.0
    B = v0 * (CLa + 2.0 * CD0 - Cm_rates * l2)
    C = v0 ** 2 * (-mu * (CLz + Cma * l2) - CLa * Cm_prod * l2 - 2.0 * CD0 * Cm_rates * l2
                   + 2.0 * CL0 ** 2 + 2.0 * (CD0 * CLa - CL0 * CDa))
    D = v0 ** 3 * ((-2.0 * CL0 ** 2 + mu * CLz) * Cm_rates * l2
                   - 2.0 * CD0 * (CLa * Cm_prod * l2 + mu * (CLz + Cma * l2))
                   + 2.0 * CL0 * (mu * CDz + CDa * Cm_prod * l2))
    E = v0 ** 4 * (mu ** 2 * l2 * (CLz * Cma - CLa * Cmz) + 2.0 * CLz * mu * CD0 * Cm_rates * l2
                   - 2.0 * CL0 * (mu * CDz * Cm_rates * l2 + mu * CL0 * Cma * l2)
                   + (2.0 * CD0 * mu * CLz * Cmad * l2 if paper else 0.0))
    F = v0 ** 5 * 2.0 * l2 * mu ** 2 * (CD0 * (CLz * Cma - CLa * Cmz) + CL0 * (Cmz * CDa - Cma * CDz))
    return np.array([A, B, C, D, E, F], dtype=float)


def sorted_roots(roots) -> np.ndarray:
    """``roots`` as complex numbers sorted by real part, then imaginary part."""
    lam = np.asarray(roots).astype(complex)
    return lam[np.lexsort((lam.imag, lam.real))]


def polynomial_roots(coefficients) -> np.ndarray:
    """Roots of a polynomial (highest power first), sorted by real then imaginary part."""
    return sorted_roots(np.roots(np.asarray(coefficients, dtype=float)))
