"""Stage ``derivatives``: the derivative table of the dynamics and static height stability
(Table A1, Table A2, Eqs. 4, 6-8)."""

from __future__ import annotations

from typing import Mapping

import numpy as np

from groundeffect.derivatives import DerivativeTable, height_stability
from groundeffect.errors import InputError
from groundeffect.pipeline.records import ReportInputs, StageOutput, fmt
from groundeffect.report import claims as C
from groundeffect.report import tables

#: c.g. shifts of the invariance claim: from this far forward [fraction of c_bar] ...
CG_SHIFT_FORWARD = 0.3
#: ... to this far ahead of the neutral point.
CG_SHIFT_MARGIN = 0.02


def _cg_shifts(table: DerivativeTable) -> dict:
    """HS at every height for c.g. shifts dh (aft positive, fraction of c_bar) that keep the
    table statically stable: C_malpha + C_Lalpha dh < 0, C_mz + C_Lz dh."""
    col = table.columns
    CLa, CLz, Cma, Cmz = (np.asarray(col[n], float) for n in ("CL_alpha", "CL_z", "Cm_alpha",
                                                              "Cm_z"))
    dh_max = float(np.min(-Cma / CLa)) - CG_SHIFT_MARGIN
    shifts = np.linspace(-CG_SHIFT_FORWARD, dh_max, 7)
    HS = np.array([height_stability(CLa, CLz, Cma + CLa * dh, Cmz + CLz * dh) for dh in shifts])
    return {"HS": HS, "h_cg": shifts.tolist()}


def _constant_margin(table: DerivativeTable, static_margin: float) -> dict:
    """HS with the moment of Eq. 6, C_m = C_m0 - C_L (h_n - h): C_malpha = -C_Lalpha (h_n - h)
    and C_mz = -C_Lz (h_n - h) at every height."""
    CLa = np.asarray(table.columns["CL_alpha"], float)
    CLz = np.asarray(table.columns["CL_z"], float)
    HS = height_stability(CLa, CLz, -CLa * static_margin, -CLz * static_margin)
    return {"HS": np.atleast_1d(HS), "scale": float(np.max(np.abs(CLz)))}


#: Stages whose result carries an HS-vs-C_L sweep (``.data.sweep``: an AlphaSweep), by the
#: aerodynamic source they use (:data:`groundeffect.report.claims.HS_SOURCES`).
HS_SWEEP_STAGES: dict[str, str] = {"vlm": "vlm", "panel": "panel"}


def _hs_sources(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> dict:
    """Evidence of the Fig. 4 crossing claim from every aerodynamic source of this run: the
    sweeps of the stages in :data:`HS_SWEEP_STAGES` that ran, at heights z <= 1, and the
    configuration's table (one C_L per height)."""
    sweeps = {}
    for source, stage in HS_SWEEP_STAGES.items():
        out = done.get(stage)
        if out is not None:
            sw = out.data.sweep
            sweeps[source] = [C.crossing_at(float(z), sw.CL[i], sw.HS[i])
                              for i, z in enumerate(sw.z) if np.isfinite(z) and z <= 1 + 1e-12]
    single = {}
    own = inputs.aircraft.derivatives
    if own is not None:
        near = own.z <= 1 + 1e-12
        single["paper"] = (inputs.aircraft.parameters.CL_0,
                           np.asarray(own.HS, float)[near][::-1].tolist())
    return {"sweeps": sweeps, "single_points": single}


def stage_derivatives(inputs: ReportInputs, done: Mapping[str, StageOutput]
                      ) -> StageOutput[DerivativeTable]:
    """The derivative table used by the dynamics (the configuration's, else the vortex
    lattice's), HS at each height (Eq. 4), and the claims of Table A1/A2 and Eqs. 6-8."""
    vlm = done.get("vlm")
    if inputs.aircraft.derivatives is not None:
        table = inputs.aircraft.derivatives
    elif vlm is not None:
        table = vlm.data.table
    else:
        raise InputError("the configuration has neither a [derivatives] table nor geometry for "
                         "the vortex lattice; add one of them (see docs/configuration.md)")
    hs = np.asarray(table.HS, dtype=float)
    ctx = inputs.claim_context
    params = inputs.aircraft.parameters
    claims = (
        C.judge_in("hs_row", ctx, lambda: {"row": [round(float(v), 2) + 0.0
                                                   for v in hs[::-1]]}),
        C.judge_in("table_A2_units", ctx, lambda: {"mu": params.mu,
                                                   "v_hat_0": params.v_hat_0}),
        C.judge_in("eq7_constant_margin_hs_zero", ctx,
                   lambda: _constant_margin(table, params.static_margin)),
        C.judge_in("hs_cg_invariant_aircraft", ctx, lambda: _cg_shifts(table)),
        C.judge_in("x113_hs", ctx, lambda: {"HS": float(height_stability(**C.X113))}),
        C.judge_in("hs_crossing_CL_1p3", ctx, lambda: _hs_sources(inputs, done)),
    )
    unstable = [float(z) for z, v in zip(table.z, hs) if v > 0]
    where = ("every height" if len(unstable) == table.z.size else
             "no height" if not unstable else "z = " + ", ".join(fmt(z) for z in unstable[::-1]))
    summary = (f"{table.source or 'table'}: {table.z.size} heights z = {fmt(table.z_max)} .. "
               f"{fmt(table.z_min)}; HS from {fmt(float(hs.min()), 2)} to "
               f"{fmt(float(hs.max()), 2)}, > 0 (unstable in height) at {where}")
    return StageOutput(
        data=table, summary=summary, claims=claims,
        tables=(tables.derivative_table(table, name="derivatives",
                                        title=f"Derivatives vs height ({table.source or 'table'})"),
                tables.hs_table(table)))
