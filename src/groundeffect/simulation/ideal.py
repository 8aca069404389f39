"""The ideal flare of Eq. 10 flown at constant speed V0: height, distance, vertical speed and the
pitch attitude an aircraft exactly on it would have, up to the ideal touchdown.

Horizontal distance at constant airspeed V0 [m/s] on H_id(t) = H0 exp(-t/t_F)::

    dx/dt = sqrt(V0^2 - H_dot_id^2),  x(t) = t_F [V0 artanh(w/V0) - w]  - (same at t = 0),
    w(t) = sqrt(V0^2 - H_dot_id(t)^2)

The attitude on the path: gamma_id = asin(H_dot_id / V0); Eq. A2 gives the lift coefficient that
turns the path, C_L = (v_hat dgamma/dtau + cos gamma) / v_hat^2, and the coefficient model the
angle of attack that gives it; theta_id = gamma_id + alpha.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from groundeffect.flare.law import (ideal_height, ideal_height_rate, ideal_pitch,
                                    ideal_touchdown_time)


@dataclass(frozen=True)
class TouchdownValues:
    """Touchdown time [s], horizontal distance from the flare entry [m], sink rate V_S = -H_dot
    [m/s, positive down] and pitch attitude theta [rad, nose up] at touchdown."""

    time: float
    distance: float
    sink_rate: float
    pitch: float


@dataclass(frozen=True)
class IdealFlare:
    """The ideal path sampled from the entry to the ideal touchdown (arrays in SI, rad)."""

    t: np.ndarray
    x: np.ndarray
    H: np.ndarray
    H_dot: np.ndarray
    theta: np.ndarray
    touchdown: TouchdownValues


def ideal_distance(t, *, H0: float, t_F: float, V0: float):
    """Horizontal distance [m] flown on the ideal path at airspeed V0 [m/s] by time t [s]."""
    def primitive(tt):
        w = np.sqrt(V0 ** 2 - ideal_height_rate(tt, H0=H0, t_F=t_F) ** 2)
        return t_F * (V0 * np.arctanh(w / V0) - w)

    out = primitive(np.asarray(t, dtype=float)) - primitive(np.asarray(0.0))
    return float(out) if np.ndim(out) == 0 else out


def ideal_flare(*, H0: float, H_touchdown: float, t_F: float, V0: float, v_hat: float,
                t_n: float, model, c_bar: float, n: int = 201) -> IdealFlare:
    """The ideal flare from H0 [m] to H_touchdown [m], ``n`` samples, and its touchdown values."""
    t_td = ideal_touchdown_time(H0=H0, H_touchdown=H_touchdown, t_F=t_F)
    t = np.linspace(0.0, t_td, int(n))
    kw = dict(H0=H0, t_F=t_F, V0=V0)
    theta = ideal_pitch(t, v_hat=v_hat, t_n=t_n, model=model, c_bar=c_bar, **kw)
    td = TouchdownValues(time=t_td, distance=ideal_distance(t_td, **kw),
                         sink_rate=H_touchdown / t_F, pitch=float(theta[-1]))
    return IdealFlare(t=t, x=ideal_distance(t, **kw), H=ideal_height(t, H0=H0, t_F=t_F),
                      H_dot=ideal_height_rate(t, H0=H0, t_F=t_F), theta=theta, touchdown=td)


__all__ = ["IdealFlare", "TouchdownValues", "ideal_distance", "ideal_flare", "ideal_pitch"]
