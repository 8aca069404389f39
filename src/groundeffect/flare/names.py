"""The flare laws' names (standard library only: the command line's ``--law`` help is built
from them when the command modules load, before numpy)."""

#: Names of the flare laws (``--law``; built by ``flare.laws.make_law``), the paper's first
#: (the default), with one line each.
LAW_NAMES: dict[str, str] = {
    "paper": "the paper's two-term law, -V_R (dH + T_v dH_dot) (Eq. 11)",
    "scheduled": "the two-term law with V_R and T_v scheduled on height (ln H)",
    "attitude": "height, height-rate, pitch-attitude and pitch-rate feedback + feedforward",
    "lqr": "LQR state feedback designed on the linear model at 13 heights + feedforward",
    "lqi": "the LQR law with integral action on the height error (LQI, anti-windup clamp)",
}
