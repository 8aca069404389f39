"""Flare laws compared on one aircraft: touchdown against the ideal across glide angles, with and
without ground effect, on entry conditions not used for tuning, on tables with the height
derivatives scaled by 1 +- 20 %, and the closed-loop roots vs height. Compute only; the figures
are drawn by :mod:`groundeffect.report.figures_flare_laws`.

Each law is designed (its reference and feedforward, and the LQR's designs) on the nominal
ground-effect model and then flown unchanged on the other models: "no ground effect" and the
+-20 % tables are model errors the law does not know of. ``no_ge_own`` is the same law built on
the aircraft it flies without ground effect.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from groundeffect.aircraft import AircraftParameters
from groundeffect.derivatives.table import DerivativeTable
from groundeffect.dynamics.coefficients import build_coefficient_model
from groundeffect.errors import InputError
from groundeffect.flare.closed_loop import build_closed_loop
from groundeffect.flare.law import FlareControlLaw, FlareLaw
from groundeffect.flare.laws import make_law
from groundeffect.simulation.tuner import (GLIDE_SWEEP, VALIDATION_CONDITIONS, CostWeights,
                                           FlareCase, FlareMetrics, evaluate_law,
                                           scale_height_derivatives, simulate_condition)

#: The laws compared by default: (label, law name, tunable values). The tuned values are the
#: outcome of ``groundeffect tune-flare --law NAME`` (docs/flare_laws.md); the paper's law also
#: at its published gains; "+no GE": tuned with ``--also-no-ground-effect`` (the cost also over
#: the flights without ground effect).
DEFAULT_LAWS: tuple[tuple[str, str, dict], ...] = (
    ("paper V_R=0.03", "paper", {"V_R": 0.03, "T_v": 2.0}),
    ("paper V_R=0.08", "paper", {"V_R": 0.08, "T_v": 2.0}),
    ("paper tuned", "paper", {"V_R": 0.0487, "T_v": 1.04}),
    ("scheduled tuned", "scheduled", {}),
    ("attitude tuned", "attitude", {}),
    ("lqr tuned", "lqr", {}),
    ("lqi tuned", "lqi", {}),
    ("lqr tuned +no GE", "lqr", {"H_scale": 0.0333, "H_dot_scale": 1.16, "theta_scale": 0.0570,
                                 "q_scale": 0.292, "u_scale": 0.0857}),
    ("lqi tuned +no GE", "lqi", {"H_scale": 0.334, "H_dot_scale": 0.733, "theta_scale": 0.0612,
                                 "q_scale": 0.224, "u_scale": 0.0511, "I_scale": 0.111}),
)


@dataclass(frozen=True)
class LawComparisonRow:
    """One law judged. label, name, parameters (its tunable values). glide: metrics on
    :data:`GLIDE_SWEEP` with ground effect; no_ge: without ground effect (law designed with
    it); no_ge_own: without, law built on the aircraft it flies; validation: on
    :data:`VALIDATION_CONDITIONS`; scaled: {factor: metrics on GLIDE_SWEEP with the height
    derivatives x factor}. z: heights of the roots; roots: (n, 4 + k) closed-loop roots per
    second at each z (k: the law's internal states, 1 for lqi); result_3deg: the 3 deg flare
    with ground effect (for the figures)."""

    label: str
    name: str
    parameters: dict
    glide: tuple[FlareMetrics, ...]
    no_ge: tuple[FlareMetrics, ...]
    no_ge_own: tuple[FlareMetrics, ...]
    validation: tuple[FlareMetrics, ...]
    scaled: dict
    z: np.ndarray
    roots: np.ndarray
    result_3deg: object

    @property
    def max_root_real(self) -> float:
        """Largest real part of the closed-loop roots over the heights [1/s]."""
        return float(np.max(self.roots.real))


def _worst(metrics, attr: str, *, target: float = 0.0) -> float:
    vals = [abs(getattr(m, attr) - target) if m.touched_down else math.inf for m in metrics]
    return float(max(vals)) if vals else float("nan")


def summary_of(row: LawComparisonRow) -> dict:
    """The comparison table's numbers for one law: worst |V_S - V_S,ideal| [m/s] and worst
    |x_td - x_td,ideal| [m] on each set, peak |q| [deg/s] on the glide sweep, and the largest
    real part of the closed-loop roots over the heights [1/s]."""
    out = {"label": row.label, "law": row.name, "parameters": dict(row.parameters),
           "sink_rate_m_s": [m.sink_rate for m in row.glide],
           "worst_sink_rate_error_m_s": _worst(row.glide, "sink_rate_error"),
           "worst_distance_error_m": _worst(row.glide, "distance_error"),
           "peak_pitch_rate_deg_s": math.degrees(max(m.peak_pitch_rate for m in row.glide)),
           "no_ge_worst_sink_rate_error_m_s": _worst(row.no_ge, "sink_rate_error"),
           "no_ge_worst_distance_error_m": _worst(row.no_ge, "distance_error"),
           "no_ge_own_worst_sink_rate_error_m_s": _worst(row.no_ge_own, "sink_rate_error"),
           "validation_worst_sink_rate_error_m_s": _worst(row.validation, "sink_rate_error"),
           "validation_worst_distance_error_m": _worst(row.validation, "distance_error"),
           "max_root_real_per_s": row.max_root_real}
    for f, ms in row.scaled.items():
        out[f"height_derivatives_x{f:g}_worst_sink_rate_error_m_s"] = _worst(ms, "sink_rate_error")
        out[f"height_derivatives_x{f:g}_worst_distance_error_m"] = _worst(ms, "distance_error")
    return out


def closed_loop_roots_vs_height(law: FlareControlLaw, model, parameters: AircraftParameters,
                                z) -> np.ndarray:
    """(n, 4 + k) closed-loop roots [1/s] of ``law`` (k internal states) linearised at each
    height of ``z`` on ``model``'s derivatives (sorted by real part)."""
    return np.array([build_closed_loop(model.derivatives_at(float(zz)), parameters, law)
                     .eigenvalues() / parameters.t_n for zz in z])


def flare_law_comparison(parameters: AircraftParameters, table: DerivativeTable, *,
                         laws=DEFAULT_LAWS, glides=GLIDE_SWEEP,
                         validation=VALIDATION_CONDITIONS, factors=(0.8, 1.2),
                         z=None) -> tuple[LawComparisonRow, ...]:
    """Judge each law of ``laws`` ((label, name, values) as in :data:`DEFAULT_LAWS`) on the
    aircraft ``parameters`` with derivative ``table`` (module docstring). ``z``: heights of the
    roots (default 60 heights from the touchdown z = 0.6 to 5.6, the highest flare entry of
    the tuner's conditions)."""
    if not isinstance(table, DerivativeTable):
        raise InputError("flare_law_comparison needs a DerivativeTable (aircraft.derivatives or "
                         "derivative_table(aircraft, source=...))")
    ge = build_coefficient_model(table)
    free = build_coefficient_model(table, ground_effect=False)
    zs = np.geomspace(max(0.6, ge.z_min), min(5.6, ge.z_max), 60) if z is None \
        else np.asarray(z, dtype=float)
    weights = CostWeights()
    case_ge = FlareCase(parameters=parameters, model=ge, weights=weights)
    case_free = FlareCase(parameters=parameters, model=free, weights=weights)
    scaled_cases = {f: FlareCase(parameters=parameters, weights=weights,
                                 model=build_coefficient_model(scale_height_derivatives(table, f)))
                    for f in factors}
    rows = []
    for label, name, values in laws:
        law = make_law(name, parameters=parameters, model=ge, **values)
        own = make_law(name, parameters=parameters, model=free, **law.tunable())
        three = [c for c in glides if abs(math.degrees(c.glide_angle) - 3.0) < 1e-9]
        rows.append(LawComparisonRow(
            label=label, name=name, parameters=dict(law.tunable()),
            glide=tuple(evaluate_law(law, case_ge, glides)),
            no_ge=tuple(evaluate_law(law, case_free, glides)),
            no_ge_own=tuple(evaluate_law(own, case_free, glides)),
            validation=tuple(evaluate_law(law, case_ge, validation)),
            scaled={f: tuple(evaluate_law(law, c, glides)) for f, c in scaled_cases.items()},
            z=zs, roots=closed_loop_roots_vs_height(law, ge, parameters, zs),
            result_3deg=simulate_condition(law, case_ge, three[0]) if three else None))
    return tuple(rows)


def paper_law_tracking_limit(parameters: AircraftParameters, table: DerivativeTable, *,
                             V_R: float, T_v: float = 2.0, z: float = 0.6,
                             z_entry: float = 3.49) -> dict:
    """Why the two-term law lands hard: it has no feedforward, so the change of the ground
    effect's trim pitching moment C_m0(z) from the entry (where the elevator trims it) to height
    z (nose down for HS > 0) is a disturbance it can only oppose with a height error. Held at
    height z, the command must cancel it: -V_R dH = -mu l_y^2 v0^2 dC_m0 / t_n^2 (a pitch
    acceleration [rad/s^2]), so dH = that / V_R [m] (negative: below the path). Returns
    dC_m0, the pitch acceleration, dH and the closed-loop roots at z [1/s]."""
    ge = build_coefficient_model(table)
    p = parameters
    Cm0 = ge.trim(z).Cm_0 - ge.trim(z_entry).Cm_0
    accel = p.mu * p.l_y ** 2 * p.v_hat_0 ** 2 * Cm0 / p.t_n ** 2
    law = FlareLaw(V_R=V_R, T_v=T_v)
    roots = build_closed_loop(ge.derivatives_at(z), p, law).eigenvalues() / p.t_n
    return {"z": z, "Cm_0": Cm0, "pitch_acceleration_rad_s2": accel,
            "steady_height_error_m": accel / V_R if V_R > 0 else math.inf, "roots_per_s": roots}


__all__ = ["DEFAULT_LAWS", "LawComparisonRow", "closed_loop_roots_vs_height",
           "flare_law_comparison", "paper_law_tracking_limit", "summary_of"]
