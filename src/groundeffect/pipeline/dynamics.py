"""Stages ``linear`` and ``modes``: the linear model with height as a state (Eqs. A1-A5, Eq. 9,
Table B1) and its modes at each height (Fig. 5's starting points)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from groundeffect.derivatives import DerivativeSet
from groundeffect.dynamics.linear import (POLYNOMIAL_VARIANTS, LinearModel, build_linear_model,
                                          characteristic_polynomial, polynomial_roots)
from groundeffect.dynamics.modes import Mode, identify_modes
from groundeffect.pipeline.records import ReportInputs, StageOutput, fmt, heights_in_table
from groundeffect.report import claims as C
from groundeffect.report import tables


@dataclass(frozen=True)
class ModesAtHeight:
    """The modes (alpha, P, aperiodic) of the linear model at one height z."""

    z: float
    modes: tuple[Mode, ...]


def _out_of_ground(sets: tuple[DerivativeSet, ...], parameters) -> dict:
    """Eq. 9 with the height derivatives zero, at every set: |F| / max |coefficient| by
    variant, the quartic's roots against eig of the model without the height state, and F with
    only C_Lz = C_mz = 0."""
    F_rel = {v: 0.0 for v in POLYNOMIAL_VARIANTS}
    gap = F_cdz = 0.0
    for d in sets:
        d0 = d.without_ground_effect()
        for v in POLYNOMIAL_VARIANTS:
            coef = characteristic_polynomial(d0, parameters, variant=v)
            F_rel[v] = max(F_rel[v], abs(coef[-1]) / np.abs(coef).max())
        coef = characteristic_polynomial(d0, parameters)
        quartic = polynomial_roots(coef[:-1])
        A4 = np.asarray(build_linear_model(d0, parameters).A)[:4, :4]   # drop the z state
        eig = np.linalg.eigvals(A4)
        gap = max(gap, float(np.abs(quartic[:, None] - eig[None, :]).min(axis=1).max()
                             / np.abs(eig).max()))
        c = characteristic_polynomial(d.replace(CL_z=0.0, Cm_z=0.0), parameters)
        F_cdz = max(F_cdz, abs(c[-1]) / np.abs(c).max())
    return {"F_rel": F_rel, "root_gap": gap, "F_rel_CDz": F_cdz}


def stage_linear(inputs: ReportInputs, done: Mapping[str, StageOutput]
                 ) -> StageOutput[tuple[LinearModel, ...]]:
    """The linear model at each mode height: Table B1 coefficients (both variants: the
    equations as written, the printed table), the eigenvalues per tau, and Eq. 9 out of ground
    effect."""
    table = done["derivatives"].data
    params = inputs.aircraft.parameters
    heights = heights_in_table(inputs.options.modes_heights, table)
    models = tuple(build_linear_model(table.at(z), params) for z in heights)
    rows = []
    worst = 0.0
    for m in models:
        eig = m.eigenvalues()
        for variant in POLYNOMIAL_VARIANTS:
            coef = m.characteristic_polynomial(variant)
            rows.append({"z": m.z, "variant": variant,
                         **{k: float(c) for k, c in zip("ABCDEF", coef)}})
            if variant == "equations":
                roots = polynomial_roots(coef)
                gap = np.abs(roots[:, None] - eig[None, :]).min(axis=1)
                worst = max(worst, float(gap.max() / np.abs(eig).max()))
    b1 = tables.records_table(
        rows, name="table_B1",
        title="Table B1: coefficients of Eq. B1 (A s^5 + ... + F, s per tau) at each height",
        note="variant 'equations': the polynomial of Eqs. A1-A5 as written (default); "
             "'paper-table': the coefficients as printed in Table B1. The 'equations' roots "
             f"match eig(A) to {worst:.1e} (largest relative difference over the heights).")
    claims = (C.judge_in("eq9_F_zero", inputs.claim_context,
                         lambda: _out_of_ground(tuple(m.derivatives for m in models), params)),)
    return StageOutput(data=models, tables=(b1,), claims=claims,
                       summary=f"linear model at z = {', '.join(fmt(m.z) for m in models)}; "
                               f"Table B1 roots vs eig(A): {worst:.1e}")


def _out_of_ground_frequencies(table, params) -> dict:
    """|omega_n(z = 10) / omega_n(z = 10, no height terms) - 1| for alpha and P."""
    d10 = table.at(10.0)
    with_ge = {m.name: m for m in identify_modes(d10, params)}
    free = {m.name: m for m in identify_modes(d10.without_ground_effect(), params)}
    return {"differences": {
        n: abs(with_ge[n].omega_n_rad_s / free[n].omega_n_rad_s - 1.0)
        for n in ("alpha", "P") if n in with_ge and n in free
        and math.isfinite(with_ge[n].omega_n_rad_s) and math.isfinite(free[n].omega_n_rad_s)}}


def stage_modes(inputs: ReportInputs, done: Mapping[str, StageOutput]
                ) -> StageOutput[tuple[ModesAtHeight, ...]]:
    """Modes (alpha, P, aperiodic) at each mode height, identified by continuity from the same
    derivatives without ground effect: eigenvalues, natural frequency, damping, period, time
    to half or double."""
    table = done["derivatives"].data
    params = inputs.aircraft.parameters
    heights = heights_in_table(inputs.options.modes_heights, table)
    by_height = tuple(ModesAtHeight(z, identify_modes(table.at(z), params)) for z in heights)
    rows = []
    for h in by_height:
        for m in h.modes:
            for k, (lam, lam_s) in enumerate(zip(m.eigenvalues, m.eigenvalues_per_s)):
                rows.append({"z": h.z, "mode": m.name, "root": k + 1,
                             "re_per_tau": lam.real, "im_per_tau": lam.imag,
                             "re_per_s": lam_s.real, "im_per_s": lam_s.imag,
                             "omega_n_rad_s": m.omega_n_rad_s, "zeta": m.zeta,
                             "period_s": m.period_s, "time_to_half_s": m.time_to_half_s,
                             "time_to_double_s": m.time_to_double_s, "stable": m.stable})
    unstable = [f"{m.name} at z = {fmt(h.z)}" for h in by_height for m in h.modes
                if not m.stable]
    table_out = tables.records_table(
        rows, name="modes", title="Modes of the linear model at each height",
        note="eigenvalues per tau = t/t_n and per second; omega_n [rad/s], zeta [-], period, "
             "time to half (stable) or double (unstable) amplitude [s]; a pair split into two "
             "real roots keeps its name")
    if table.z_max >= 10.0 - 1e-9:
        claim = C.judge_in("z10_out_of_ground", inputs.claim_context,
                           lambda: _out_of_ground_frequencies(table, params))
    else:
        claim = C.not_judged("z10_out_of_ground", f"the table stops at z = {table.z_max:g}")
    return StageOutput(data=by_height, tables=(table_out,), claims=(claim,),
                       summary=(f"modes at {len(by_height)} heights; unstable: "
                                f"{', '.join(unstable) if unstable else 'none'}"))
