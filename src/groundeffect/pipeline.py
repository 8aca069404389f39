"""The report pipeline: the only place where the stages are chained.

Flow: configuration -> 2D sections -> vortex lattice (when the configuration has geometry) ->
derivative table and height stability -> linear modes vs height -> closed loop and root loci
vs gain -> nonlinear flare simulations -> :class:`ReportResult`.

Each :class:`Stage` is a function ``run(inputs, done) -> StageOutput`` of the typed
:class:`ReportInputs` and of the outputs of the stages before it (``done``, by stage name). A
stage returns data, figures (matplotlib figures with what they show and which paper claim they
check), tables and claims; it never writes files (:func:`groundeffect.report.html.write_report`
does). A stage whose optional module is not part of this build, or which does not apply to the
configuration (no geometry: no vortex lattice), is recorded as skipped with the reason; a stage
that fails stops the run with its error.
"""

from __future__ import annotations

import hashlib
import importlib
import math
import time
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Protocol, Sequence

import numpy as np

from groundeffect.aircraft import Aircraft
from groundeffect.config import default_config_path, load_aircraft
from groundeffect.errors import GroundEffectError, InputError, SolverError
from groundeffect.validation import require_positive

# ----------------------------------------------------------------------------- typed data


@dataclass(frozen=True)
class ReportOptions:
    """What the report computes.

    modes_heights: heights z = H/c_bar for the mode table (inside the derivative table).
    section, section_alpha_deg (start, stop, step), section_heights (h/c of the quarter
    chord; free air is always added): the 2D sweep of Fig. 3. streamline_alpha_deg,
    streamline_heights: the streamline panels of Fig. 2 (free air added). vlm_alpha_deg,
    vlm_sweep_heights: the vortex-lattice sweep of Fig. 4 (free air added; heights below the
    lowest table height are left out). vlm_heights: heights of the vortex-lattice derivative
    table (None: Table A1's 10, 5, 2, 1, 0.5). aero_source: the 3D aerodynamics of that table
    and sweep, 'vlm' (vortex lattice, default) or 'panel' (3D panel method with thickness).
    locus_heights: heights z of the root loci vs gain (the paper's Figs. 6 and 7: 10 and 1).
    V_R_max: largest controller gain of the root loci [rad/s^2/m]. T_v: controller lead [s].
    flare_V_R: the nominal flare gain [rad/s^2/m] (Figs. 8, 9); flare_gains: the gains of
    Fig. 10 [rad/s^2/m].
    """

    modes_heights: tuple[float, ...] = (10.0, 5.0, 2.0, 1.0, 0.5)
    locus_heights: tuple[float, ...] = (10.0, 1.0)
    V_R_max: float = 0.08
    T_v: float = 2.0
    flare_V_R: float = 0.03
    flare_gains: tuple[float, ...] = (0.03, 0.05, 0.08)
    section: str = "clarky"
    section_alpha_deg: tuple[float, float, float] = (-4.0, 12.0, 1.0)
    section_heights: tuple[float, ...] = (1.0, 0.5, 0.3, 0.2, 0.1)
    streamline_alpha_deg: float = 6.0
    streamline_heights: tuple[float, ...] = (1.0, 0.5, 0.2)
    vlm_alpha_deg: tuple[float, float, float] = (-4.0, 12.0, 2.0)
    vlm_sweep_heights: tuple[float, ...] = (2.0, 1.0, 0.5)
    vlm_heights: Optional[tuple[float, ...]] = None
    aero_source: str = "vlm"

    def __post_init__(self) -> None:
        if self.aero_source not in ("vlm", "panel"):
            raise InputError(f"--source {self.aero_source!r} is unknown for the report's 3D "
                             "aerodynamics; use vlm or panel")
        for name in ("modes_heights", "locus_heights", "flare_gains", "section_heights",
                     "streamline_heights", "vlm_sweep_heights"):
            values = getattr(self, name)
            if not values:
                raise InputError(f"report option {name} is empty; give at least one value")
            for v in values:
                require_positive(name, v)
        require_positive("V_R_max", self.V_R_max, unit="rad/s^2/m")
        require_positive("T_v", self.T_v, unit="s")
        require_positive("flare_V_R", self.flare_V_R, unit="rad/s^2/m")
        if self.vlm_heights is not None:
            if len(self.vlm_heights) < 2:
                raise InputError(f"--heights needs at least 2 heights for a table, got "
                                 f"{list(self.vlm_heights)}; write e.g. --heights 10,5,2,1")
            for v in self.vlm_heights:
                require_positive("vortex-lattice height z", v)


@dataclass(frozen=True)
class ReportInputs:
    """The aircraft, where it came from (path or the embedded default, content hash) and the
    options of the run."""

    aircraft: Aircraft
    config_label: str
    config_sha256: str
    options: ReportOptions = field(default_factory=ReportOptions)
    config_text: str = field(default="", repr=False)


@dataclass(frozen=True)
class FigureOutput:
    """A figure of the report. ``key`` is the file stem (``fig05_rootlocus_height``);
    ``paper_figure`` the paper's figure number (None for figures the paper does not have);
    ``shows`` says what is drawn, ``checks`` which paper claim it checks. ``figure`` is a
    matplotlib Figure (closed after it is written)."""

    key: str
    paper_figure: Optional[int]
    title: str
    figure: Any
    shows: str
    checks: str


@dataclass(frozen=True)
class Claim:
    """One of the paper's claims, checked with the numbers of this run.

    ``paper`` is what the paper states, ``computed`` what this run gives (formatted from the
    stage results), ``holds`` True/False (None when the claim cannot be judged on this
    configuration, with the reason in ``note``)."""

    key: str
    source: str
    statement: str
    paper: str
    computed: str
    holds: Optional[bool]
    note: str = ""

    def __post_init__(self) -> None:
        if self.holds is not None:  # numpy booleans from comparisons -> bool
            object.__setattr__(self, "holds", bool(self.holds))


@dataclass(frozen=True)
class StageOutput:
    """What a stage returns: its typed result (``data``), figures, tables, claims and a one-line
    summary for the console."""

    data: Any
    summary: str
    figures: tuple[FigureOutput, ...] = ()
    tables: tuple[Any, ...] = ()  # groundeffect.report.tables.Table
    claims: tuple[Claim, ...] = ()


@dataclass(frozen=True)
class StageRecord:
    """How one stage went: ``status`` is "ran" or "skipped"; ``seconds`` its wall time."""

    name: str
    title: str
    status: str
    seconds: float
    summary: str


@dataclass(frozen=True)
class Stage:
    """A pipeline stage. ``needs``: modules of this package the stage imports (absent from the
    build -> skipped); ``skip_reason(inputs)``: a reason not to run on this configuration, or
    None; ``run(inputs, done)``: the computation, ``done`` the outputs of earlier stages."""

    name: str
    title: str
    run: Callable[[ReportInputs, Mapping[str, StageOutput]], StageOutput]
    needs: tuple[str, ...] = ()
    skip_reason: Callable[[ReportInputs], Optional[str]] = lambda inputs: None


@dataclass(frozen=True)
class ReportResult:
    """Everything a report shows: inputs, stage records, figures, tables and claims."""

    inputs: ReportInputs
    records: tuple[StageRecord, ...]
    outputs: Mapping[str, StageOutput]
    version: str
    started_utc: str
    wall_s: float

    @property
    def figures(self) -> tuple[FigureOutput, ...]:
        return tuple(f for o in self.outputs.values() for f in o.figures)

    @property
    def tables(self) -> tuple:
        return tuple(t for o in self.outputs.values() for t in o.tables)

    @property
    def claims(self) -> tuple[Claim, ...]:
        return tuple(c for o in self.outputs.values() for c in o.claims)

    def stages_ran(self) -> list[str]:
        return [r.name for r in self.records if r.status == "ran"]


class ProgressSink(Protocol):
    """Receives stage events (the CLI draws a rich progress display from them)."""

    def stage_started(self, stage: Stage, index: int, total: int) -> None: ...

    def stage_finished(self, record: StageRecord) -> None: ...


# ----------------------------------------------------------------------------- inputs


def make_inputs(config_path: str | Path | None = None,
                options: ReportOptions | None = None) -> ReportInputs:
    """Load the configuration (None: the embedded paper aircraft) and hash its bytes."""
    aircraft = load_aircraft(config_path)
    path = default_config_path() if config_path is None else Path(config_path)
    data = path.read_bytes()
    label = "embedded default (paper aircraft)" if config_path is None else str(path)
    return ReportInputs(aircraft=aircraft, config_label=label,
                        config_sha256=hashlib.sha256(data).hexdigest(),
                        options=options or ReportOptions(),
                        config_text=data.decode("utf-8", errors="replace"))


# ----------------------------------------------------------------------------- helpers


def _fmt(value: float, digits: int = 3) -> str:
    """A number for prose and tables (``n/a`` for NaN/None)."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    return f"{value:.{digits}g}"


def _optional(module: str):
    """The module, or None if it is not part of this build (figure modules land separately
    from the computations; a stage then reports its numbers without the figure)."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if exc.name == module:
            return None
        raise


def _is_paper_table(inputs: ReportInputs) -> bool:
    """True when the run uses the paper's Table A1 (the embedded default's table)."""
    table = inputs.aircraft.derivatives
    if table is None:
        return False
    paper = load_aircraft(None).derivatives
    if table.z.shape != paper.z.shape or not np.allclose(table.z, paper.z):
        return False
    return all(np.allclose(table.columns[n], paper.columns[n]) for n in paper.columns
               if n != "alpha_0")


def heights_in_table(heights: Sequence[float], table) -> tuple[float, ...]:
    """The requested heights that lie in the table's range; the table's own heights (high to
    low) when none does, so that a user's table with other heights still gets a report."""
    inside = tuple(float(z) for z in heights if table.z_min <= z <= table.z_max)
    return inside if inside else tuple(float(z) for z in table.z[::-1])


# ----------------------------------------------------------------------------- stages

#: The paper's printed HS row of Table A1 (z = 10, 5, 2, 1, 0.5), two decimals.
PAPER_HS_ROW: tuple[float, ...] = (0.00, 0.01, 0.06, 0.16, 0.17)
#: The paper's X-113 example (Eq. 8): derivatives at z = 1.
X113 = {"CL_alpha": 3.2, "CL_z": -0.035, "Cm_alpha": -0.7, "Cm_z": 0.003}


def stage_derivatives(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """The derivative table used by the dynamics (the configuration's, else the vortex
    lattice's), HS at each height (Eq. 4), and the X-113 example (Eq. 8)."""
    from groundeffect.derivatives import height_stability
    from groundeffect.report import tables as T

    vlm = done.get("vlm")
    if inputs.aircraft.derivatives is not None:
        table = inputs.aircraft.derivatives
    elif vlm is not None:
        table = vlm.data.table
    else:
        raise InputError("the configuration has neither a [derivatives] table nor geometry for "
                         "the vortex lattice; add one of them (see docs/configuration.md)")
    hs = np.asarray(table.HS, dtype=float)
    claims = []
    if _is_paper_table(inputs):
        computed = [round(float(v), 2) + 0.0 for v in hs[::-1]]
        holds = bool(np.allclose(computed, PAPER_HS_ROW, atol=0.005 + 1e-12))
        claims.append(Claim(
            key="hs_row", source="Table A1, Eq. 4",
            statement="HS = C_Lz - (C_mz/C_malpha) C_Lalpha of Table A1 reproduces its printed "
                      "HS row (z = 10, 5, 2, 1, 0.5)",
            paper=", ".join(f"{v:.2f}" for v in PAPER_HS_ROW),
            computed=", ".join(f"{v:.2f}" for v in computed), holds=holds))
    hs_x113 = float(height_stability(**X113))
    claims.append(Claim(
        key="x113_hs", source="Eq. 8",
        statement="The X-113 WIG craft (aspect ratio 1.7) is stable in height at z = 1 (HS < 0)",
        paper="HS = -0.21 (a slip for -0.021)", computed=f"HS = {hs_x113:.4f}",
        holds=bool(hs_x113 < 0),
        note="the paper prints -0.035 + 0.014 = -0.21; the sum is -0.021"))
    unstable = [float(z) for z, v in zip(table.z, hs) if v > 0]
    where = ("every height" if len(unstable) == table.z.size else
             "no height" if not unstable else "z = " + ", ".join(_fmt(z) for z in unstable[::-1]))
    summary = (f"{table.source or 'table'}: {table.z.size} heights z = {_fmt(table.z_max)} .. "
               f"{_fmt(table.z_min)}; HS from {_fmt(float(hs.min()), 2)} to "
               f"{_fmt(float(hs.max()), 2)}, > 0 (unstable in height) at {where}")
    return StageOutput(
        data=table, summary=summary,
        tables=(T.derivative_table(table, name="derivatives",
                                   title=f"Derivatives vs height ({table.source or 'table'})"),
                T.hs_table(table)),
        claims=tuple(claims))


def stage_linear(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """The linear model at each mode height: Table B1 coefficients (both variants: the
    equations as written, the printed table) and the eigenvalues per tau."""
    from groundeffect.dynamics.linear import (POLYNOMIAL_VARIANTS, build_linear_model,
                                              polynomial_roots)
    from groundeffect.report import tables as T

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
    b1 = T.records_table(rows, name="table_B1", title="Table B1: coefficients of Eq. B1 "
                         "(A s^5 + ... + F, s per tau) at each height",
                         note="variant 'equations': the polynomial of Eqs. A1-A5 as written "
                              "(default); 'paper-table': the coefficients as printed in Table "
                              f"B1. The 'equations' roots match eig(A) to {worst:.1e} "
                              "(largest relative difference over the heights).")
    return StageOutput(data=models, tables=(b1,),
                       summary=f"linear model at z = {', '.join(_fmt(m.z) for m in models)}; "
                               f"Table B1 roots vs eig(A): {worst:.1e}")


def stage_modes(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """Modes (alpha, P, aperiodic) at each mode height, identified by continuity from the same
    derivatives without ground effect: eigenvalues, natural frequency, damping, period, time
    to half or double."""
    from groundeffect.dynamics.modes import identify_modes
    from groundeffect.report import tables as T

    table = done["derivatives"].data
    params = inputs.aircraft.parameters
    heights = heights_in_table(inputs.options.modes_heights, table)
    by_height = tuple((z, identify_modes(table.at(z), params)) for z in heights)
    rows = []
    for z, modes in by_height:
        for m in modes:
            for k, (lam, lam_s) in enumerate(zip(m.eigenvalues, m.eigenvalues_per_s)):
                rows.append({"z": z, "mode": m.name, "root": k + 1,
                             "re_per_tau": lam.real, "im_per_tau": lam.imag,
                             "re_per_s": lam_s.real, "im_per_s": lam_s.imag,
                             "omega_n_rad_s": m.omega_n_rad_s, "zeta": m.zeta,
                             "period_s": m.period_s, "time_to_half_s": m.time_to_half_s,
                             "time_to_double_s": m.time_to_double_s, "stable": m.stable})
    unstable = [f"{m.name} at z = {_fmt(z)}" for z, modes in by_height for m in modes
                if not m.stable]
    table_out = T.records_table(
        rows, name="modes", title="Modes of the linear model at each height",
        note="eigenvalues per tau = t/t_n and per second; omega_n [rad/s], zeta [-], period, "
             "time to half (stable) or double (unstable) amplitude [s]; a pair split into two "
             "real roots keeps its name")
    claims = []
    z_top = table.z_max
    if z_top >= 10.0 - 1e-9:
        d10 = table.at(10.0)
        with_ge = {m.name: m for m in identify_modes(d10, params)}
        free = {m.name: m for m in identify_modes(d10.without_ground_effect(), params)}
        diffs = {n: abs(with_ge[n].omega_n_rad_s / free[n].omega_n_rad_s - 1.0)
                 for n in ("alpha", "P") if n in with_ge and n in free
                 and math.isfinite(with_ge[n].omega_n_rad_s)
                 and math.isfinite(free[n].omega_n_rad_s)}
        if len(diffs) == 2:
            claims.append(Claim(
                "z10_out_of_ground", "Fig. 5", "z = 10 practically represents out-of-ground "
                "conditions", "practically out of ground",
                "omega_n at z = 10 against the same derivatives without height terms: "
                + ", ".join(f"{n} {v:.1%}" for n, v in diffs.items()),
                max(diffs.values()) <= 0.10,
                "criterion: alpha and P natural frequencies within 10 %"))
    return StageOutput(data=by_height, tables=(table_out,), claims=tuple(claims),
                       summary=(f"modes at {len(by_height)} heights; unstable: "
                                f"{', '.join(unstable) if unstable else 'none'}"))


@dataclass(frozen=True)
class RootLoci:
    """Root loci of the report: vs height (Fig. 5) and vs gain at each locus height (Figs. 6,
    7); ``P_unstable_below_z`` root-found on the height locus (None if P stays stable)."""

    height: Any  # groundeffect.flare.root_locus.RootLocus
    P_unstable_below_z: Optional[float]
    gain: tuple[Any, ...]


#: The paper's numbers read from its text, with the tolerance used to judge them.
PAPER_P_UNSTABLE_BELOW_Z = 6.0
PAPER_P_UNSTABLE_TOL_Z = 1.0          # the paper states "below z = 6" from a plot
PAPER_APERIODIC_GAIN_Z10 = 0.035      # "aperiodic roots at about V_R = 0.035" (z = 10)
PAPER_APERIODIC_GAIN_REL_TOL = 0.20   # "about": within 20 %
P_FREQUENCY_REF_FRACTION = 0.125      # P frequency compared from V_R = V_R_max / 8 upward


def _mode_series(locus, name: str):
    """omega_n [rad/s] and zeta of one (pair) branch along a locus (NaN where split)."""
    b = locus.branch(name) / locus.t_n
    if b.shape[1] != 2:
        return np.full(b.shape[0], np.nan), np.full(b.shape[0], np.nan)
    pair = np.abs(b[:, 0].imag) > 0
    wn = np.where(pair, np.abs(b[:, 0]), np.nan)
    zeta = np.where(pair, -b[:, 0].real / np.where(pair, np.abs(b[:, 0]), 1.0), np.nan)
    return wn, zeta


def _first(thresholds, mode: str, kind: str, becomes: str) -> Optional[float]:
    vals = [t.value for t in thresholds if t.mode == mode and t.kind == kind
            and t.becomes == becomes]
    return min(vals) if vals else None


def stage_root_loci(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """Root loci vs height (z from 10 to 0.5, or the table's range) and vs gain V_R (0 to
    V_R_max at T_v) at each locus height, with root-found thresholds; Table B2 coefficients."""
    from groundeffect.flare.closed_loop import FlareController, closed_loop_polynomial
    from groundeffect.flare.root_locus import P_unstable_below_z, root_locus_gain, \
        root_locus_height
    from groundeffect.report import tables as T

    opts = inputs.options
    table = done["derivatives"].data
    params = inputs.aircraft.parameters
    z_top, z_bottom = min(10.0, table.z_max), max(0.5, table.z_min)
    height = root_locus_height(table, params, z_start=z_top, z_end=z_bottom)
    z_P = P_unstable_below_z(height)
    loci_heights = tuple(min(max(z, table.z_min), table.z_max) for z in opts.locus_heights)
    gain = tuple(root_locus_gain(table.at(z), params, T_v=opts.T_v, V_R_max=opts.V_R_max)
                 for z in loci_heights)
    data = RootLoci(height=height, P_unstable_below_z=z_P, gain=gain)

    thr_rows = [{"locus": "height", "z": None, **t.as_dict()} for t in height.thresholds]
    for g in gain:
        thr_rows += [{"locus": "gain", "z": g.z, **t.as_dict()} for t in g.thresholds]
    thresholds = T.records_table(
        thr_rows, name="root_locus_thresholds",
        title="Root-locus thresholds (root-found): where a mode changes stability or character",
        note="height locus: value is z, 'becomes' for decreasing z; gain loci: value is V_R "
             f"[rad/s^2/m] at T_v = {opts.T_v:g} s, 'becomes' for increasing V_R",
        columns=("locus", "z", "mode", "kind", "value", "becomes"))
    b2_rows = []
    for z in loci_heights:
        for V_R in sorted(set((0.0,) + tuple(opts.flare_gains))):
            coef = closed_loop_polynomial(table.at(z), params, FlareController(V_R, opts.T_v))
            b2_rows.append({"z": z, "V_R_rad_s2_m": V_R, "T_v_s": opts.T_v,
                            **{k: float(c) for k, c in zip(("A_R", "B_R", "C_R", "D_R", "E_R"),
                                                           coef)}})
    b2 = T.records_table(b2_rows, name="table_B2",
                         title="Table B2: coefficients of Eq. B4 (closed loop, s per tau)",
                         note="ideal autothrottle and the two-term controller; derived here, "
                              "since the paper's Table B2 is missing from its text")

    claims = []
    P_start_unstable = bool(np.max(height.branch("P")[0].real) > 0)
    P_text = (f"P unstable below z = {z_P:.2f}" if z_P is not None else
              f"P unstable over the whole range z = {z_top:g} .. {z_bottom:g}"
              if P_start_unstable else f"P stable over z = {z_top:g} .. {z_bottom:g}")
    if z_P is None:
        claims.append(Claim("P_unstable_below_z", "Fig. 5", "The P mode becomes unstable at "
                            "heights below z = 6", f"z = {PAPER_P_UNSTABLE_BELOW_Z:g}",
                            P_text, False))
    else:
        claims.append(Claim(
            "P_unstable_below_z", "Fig. 5", "The P (phugoid) mode becomes unstable at heights "
            "below z = 6", f"z = {PAPER_P_UNSTABLE_BELOW_Z:g}", f"z = {z_P:.2f} (root-found)",
            abs(z_P - PAPER_P_UNSTABLE_BELOW_Z) <= PAPER_P_UNSTABLE_TOL_Z,
            f"criterion: within {PAPER_P_UNSTABLE_TOL_Z:g} of z = 6; depends on the chosen "
            f"C_D0 = {params.CD_0:g}"))
    wn_a, _ = _mode_series(height, "alpha")
    fin = wn_a[np.isfinite(wn_a)]
    if fin.size >= 2 and fin.size == wn_a.size:
        change = float(fin.max() / fin.min() - 1.0)
        claims.append(Claim(
            "alpha_height_slight", "Fig. 5", "The alpha branch is influenced only slightly by "
            "the ground", "slight",
            f"omega_n varies by {change:.0%} from z = {z_top:g} to {z_bottom:g}",
            change <= 0.2, "criterion: natural frequency within 20 % over the height range"))
    else:
        claims.append(Claim(
            "alpha_height_slight", "Fig. 5", "The alpha branch is influenced only slightly by "
            "the ground", "slight", "the alpha pair is split into real roots over part of the "
            "height range", None, "no natural frequency to compare where the pair is split"))
    aper = height.branch("aperiodic") / height.t_n
    claims.append(Claim(
        "aperiodic_stable", "Fig. 5", "The aperiodic (speed) mode is stable",
        "in general stable", f"largest real part {float(aper.real.max()):.3g} 1/s",
        bool(aper.real.max() < 0)))
    for g in gain:
        wn_P, _ = _mode_series(g, "P")
        _, zeta_al = _mode_series(g, "alpha")
        if np.isclose(g.z, 10.0):
            V_lo = P_FREQUENCY_REF_FRACTION * opts.V_R_max
            k_lo = int(np.argmin(np.abs(g.parameter - V_lo)))
            w_lo, w_hi = float(wn_P[k_lo]), float(wn_P[-1])
            judged = math.isfinite(w_lo) and math.isfinite(w_hi) and w_lo > 0
            claims.append(Claim(
                "z10_P_frequency_up", "Fig. 6", "At z = 10 the P frequency rises considerably "
                "with the gain", "considerably augmented",
                (f"omega_n {w_lo:.3f} rad/s at V_R = {g.parameter[k_lo]:.3g} -> {w_hi:.3f} "
                 f"rad/s at V_R = {g.parameter[-1]:.3g} (x{w_hi / w_lo:.1f})") if judged else
                "P not oscillatory at both ends", (w_hi / w_lo >= 2.0) if judged else None,
                f"criterion: at least doubled from V_R = {V_lo:.3g} to {opts.V_R_max:g}"))
            v_uns = _first(g.thresholds, "P", "stability", "unstable")
            claims.append(Claim(
                "z10_P_unstable_high_gain", "Fig. 6", "At z = 10 the P mode becomes unstable "
                "at higher gain", "unstable for higher gain",
                f"unstable above V_R = {v_uns:.4f}" if v_uns is not None else
                f"stable up to V_R = {opts.V_R_max:g}", v_uns is not None))
            ok = zeta_al[np.isfinite(zeta_al)]
            mono = bool(ok.size > 1 and np.all(np.diff(ok) >= -1e-9))
            claims.append(Claim(
                "z10_alpha_damping_up", "Fig. 6", "At z = 10 the alpha damping ratio rises "
                "continuously with the gain", "continuously augmented",
                (f"zeta from {ok[0]:.2f} to {ok[-1]:.2f}" + (" (monotone)" if mono else
                                                             " (not monotone)"))
                if ok.size > 1 else "the alpha pair is split into real roots",
                mono if ok.size > 1 else None,
                "" if ok.size > 1 else "no damping ratio where the pair is split"))
            v_ap = _first(g.thresholds, "alpha", "aperiodic", "aperiodic")
            v_ap_any = v_ap if v_ap is not None else min(
                (t.value for t in g.thresholds if t.kind == "aperiodic"
                 and t.becomes == "aperiodic"), default=None)
            claims.append(Claim(
                "z10_aperiodic_gain", "Fig. 6", "At z = 10 roots turn aperiodic at about "
                "V_R = 0.035", f"V_R = {PAPER_APERIODIC_GAIN_Z10:g}",
                f"V_R = {v_ap_any:.4f} (alpha pair splits)" if v_ap_any is not None else
                "no pair turns aperiodic", v_ap_any is not None and abs(
                    v_ap_any / PAPER_APERIODIC_GAIN_Z10 - 1) <= PAPER_APERIODIC_GAIN_REL_TOL,
                f"criterion: within {PAPER_APERIODIC_GAIN_REL_TOL:.0%}"))
        if np.isclose(g.z, 1.0):
            v_st = _first(g.thresholds, "P", "stability", "stable")
            claims.append(Claim(
                "z1_P_stabilised", "Fig. 7", "At z = 1 the unstable P mode is made stable by "
                "raising the gain", "stabilised by the gain",
                f"stable above V_R = {v_st:.4f}" if v_st is not None else "not stabilised",
                v_st is not None))
            v_al = _first(g.thresholds, "alpha", "stability", "unstable")
            claims.append(Claim(
                "z1_alpha_destabilised", "Fig. 7", "At z = 1 raising the gain destabilises the "
                "alpha mode", "alpha destabilised",
                f"alpha unstable above V_R = {v_al:.4f}" if v_al is not None else
                f"alpha stable up to V_R = {opts.V_R_max:g}", v_al is not None))
    summary = P_text + \
        f"; gain loci at z = {', '.join(_fmt(g.z) for g in gain)}, " \
        f"{sum(len(g.thresholds) for g in gain)} thresholds"
    return StageOutput(data=data, summary=summary, tables=(thresholds, b2),
                       claims=tuple(claims), figures=_root_locus_figures(data, claims, opts))


def _root_locus_figures(data: RootLoci, claims, opts: ReportOptions) -> tuple:
    F = _optional("groundeffect.report.figures_stability")
    if F is None:
        return ()
    said = {c.key: c for c in claims}

    def verdicts(*keys: str) -> str:
        parts = [f"{said[k].statement} ({said[k].computed}: "
                 f"{'holds' if said[k].holds else 'does not hold' if said[k].holds is False else 'not judged'})"
                 for k in keys if k in said]
        return "; ".join(parts) + "." if parts else "No claim of the paper is judged here."

    z_P = data.P_unstable_below_z
    figs = [FigureOutput(
        "fig05_rootlocus_height", 5, "Root-locus branches vs height",
        F.plot_root_locus_height(data.height),
        shows="Roots of the open-loop characteristic equation (Eq. B1) per second as the height "
              f"z = H/c_bar falls from {data.height.parameter[0]:g} to "
              f"{data.height.parameter[-1]:g}, branches tracked by continuity and labelled alpha, "
              "P and aperiodic; the imaginary axis is the stability boundary"
              + (f"; the P branch crosses it at z = {z_P:.2f}." if z_P is not None else "."),
        checks=verdicts("P_unstable_below_z", "alpha_height_slight", "aperiodic_stable"))]
    for g in data.gain:
        number = {10.0: 6, 1.0: 7}.get(round(float(g.z), 6))
        keys = (("z10_P_frequency_up", "z10_P_unstable_high_gain", "z10_alpha_damping_up",
                 "z10_aperiodic_gain") if number == 6 else
                ("z1_P_stabilised", "z1_alpha_destabilised") if number == 7 else ())
        figs.append(FigureOutput(
            f"fig{number:02d}_rootlocus_gain_z{g.z:g}" if number else
            f"rootlocus_gain_z{g.z:g}", number,
            f"Root loci with flare controller at z = {g.z:g}",
            F.plot_root_locus_gain(g),
            shows="Closed-loop roots (Eq. B4: ideal autothrottle and the two-term controller) "
                  f"per second as the gain V_R rises from 0 to {opts.V_R_max:g} rad/s^2/m at "
                  f"T_v = {g.T_v:g} s and z = {g.z:g}; thresholds root-found.",
            checks=verdicts(*keys)))
    return tuple(figs)


@dataclass(frozen=True)
class FlareRuns:
    """The flare simulations of the report: at the nominal gain without and with ground effect
    (Figs. 8, 9) and with ground effect at each gain of ``options.flare_gains`` (Fig. 10)."""

    free: Any  # groundeffect.simulation.flare.FlareResult
    ground: Any
    gains: tuple[tuple[float, Any], ...]


#: "Near the ideal" at touchdown (Fig. 8): time within this fraction of the ideal time ...
NEAR_IDEAL_TIME_FRACTION = 0.10
#: ... and sink rate within this many m/s of the ideal sink rate.
NEAR_IDEAL_SINK_M_S = 0.5


def _near_ideal(result) -> bool:
    td, ideal = result.touchdown, result.ideal.touchdown
    return bool(result.touched_down
            and abs(td.time - ideal.time) <= NEAR_IDEAL_TIME_FRACTION * ideal.time
            and abs(td.sink_rate - ideal.sink_rate) <= NEAR_IDEAL_SINK_M_S)


def _td_text(result) -> str:
    td = result.touchdown
    if not result.touched_down:
        return f"no touchdown ({result.status})"
    return f"t = {td.time:.2f} s, V_S = {td.sink_rate:.2f} m/s"


def stage_flare(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """Nonlinear flare simulations (Eqs. 10, 11, A1-A4) with the paper's controller, ideal
    autothrottle and -3 deg glide entry, touching down at H = 3 m."""
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.law import FlareLaw
    from groundeffect.report import tables as T
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    opts = inputs.options
    table = done["derivatives"].data
    params = inputs.aircraft.parameters
    free_model = build_coefficient_model(table, ground_effect=False)
    ground_model = build_coefficient_model(table, ground_effect=True)

    def run(model, V_R):
        try:
            return simulate_flare(FlareInputs(parameters=params, model=model,
                                              law=FlareLaw(V_R=V_R, T_v=opts.T_v)))
        except InputError as exc:
            if inputs.aircraft.derivatives is None and "table" in str(exc):
                raise _retyped(exc, f"{exc} (the report's vortex-lattice table: choose its "
                                    "heights with --heights)") from exc
            raise

    free = run(free_model, opts.flare_V_R)
    ground = run(ground_model, opts.flare_V_R)
    gains = tuple((float(v), ground if v == opts.flare_V_R else run(ground_model, v))
                  for v in opts.flare_gains)
    runs = FlareRuns(free=free, ground=ground, gains=gains)

    rows = []
    cases = [("without ground effect", False, opts.flare_V_R, free),
             ("with ground effect", True, opts.flare_V_R, ground)]
    cases += [(f"with ground effect, V_R = {v:g}", True, v, r) for v, r in gains
              if v != opts.flare_V_R]
    for label, ge, V_R, r in cases:
        td, ideal = r.touchdown, r.ideal.touchdown
        rows.append({"case": label, "ground_effect": ge, "V_R_rad_s2_m": V_R, "T_v_s": opts.T_v,
                     "status": r.status, "touchdown_time_s": td.time,
                     "touchdown_distance_m": td.distance, "sink_rate_m_s": td.sink_rate,
                     "pitch_deg": math.degrees(td.pitch), "ideal_time_s": ideal.time,
                     "ideal_distance_m": ideal.distance, "ideal_sink_rate_m_s": ideal.sink_rate,
                     "near_ideal": _near_ideal(r), "message": r.message})
    touchdown = T.records_table(
        rows, name="touchdown", title="Flare touchdown (H = 3 m) against the ideal flare",
        note=f"T_v = {opts.T_v:g} s, t_F = 5 s, ideal autothrottle, -3 deg glide entry at the "
             "tangent height; 'near ideal': touchdown time within "
             f"{NEAR_IDEAL_TIME_FRACTION:.0%} of the ideal and sink rate within "
             f"{NEAR_IDEAL_SINK_M_S:g} m/s of the ideal")

    criterion = (f"near = time within {NEAR_IDEAL_TIME_FRACTION:.0%} of the ideal and sink rate "
                 f"within {NEAR_IDEAL_SINK_M_S:g} m/s of it")
    ideal_td = free.ideal.touchdown
    claims = [Claim(
        key="flare_free_near_ideal", source="Fig. 8",
        statement=f"Without ground effect (V_R = {opts.flare_V_R:g}, T_v = {opts.T_v:g} s) "
                  "touchdown position and sink rate are near the ideal values",
        paper="near the ideal",
        computed=f"{_td_text(free)}; ideal t = {ideal_td.time:.2f} s, "
                 f"V_S = {ideal_td.sink_rate:.2f} m/s",
        holds=_near_ideal(free), note=criterion)]
    if free.touched_down and ground.touched_down:
        earlier = ground.touchdown.time / free.touchdown.time
        harder = ground.touchdown.sink_rate / free.touchdown.sink_rate
        claims.append(Claim(
            key="flare_ground_early_hard", source="Fig. 9",
            statement="With ground effect the aircraft touches down much earlier and at a "
                      "clearly higher sink rate than without",
            paper="much earlier, remarkably higher sink rate",
            computed=f"{_td_text(ground)}: {1 - earlier:.0%} earlier, sink rate x{harder:.2f}",
            holds=bool(earlier <= 0.8 and harder >= 1.3),
            note="criterion: at least 20 % earlier and at least 1.3 times the sink rate"))
    else:
        claims.append(Claim("flare_ground_early_hard", "Fig. 9",
                            "With ground effect the aircraft touches down much earlier and at "
                            "a clearly higher sink rate", "much earlier, higher sink rate",
                            f"without: {_td_text(free)}; with: {_td_text(ground)}", None,
                            "a run did not touch down"))
    top_gain, top = max(gains, key=lambda g: g[0])
    claims.append(Claim(
        key="flare_gain_no_fix", source="Fig. 10",
        statement=f"Raising the gain to V_R = {top_gain:g} does not bring the touchdown in "
                  "ground effect near the ideal",
        paper="deviation not satisfactory",
        computed=f"{_td_text(top)}; ideal t = {top.ideal.touchdown.time:.2f} s, "
                 f"V_S = {top.ideal.touchdown.sink_rate:.2f} m/s",
        holds=(not _near_ideal(top)), note=criterion))
    summary = (f"touchdown without ground effect {_td_text(free)}, with {_td_text(ground)} "
               f"(ideal t = {ideal_td.time:.2f} s, V_S = {ideal_td.sink_rate:.2f} m/s)")
    figures = []
    F = _optional("groundeffect.report.figures_flare")
    if F is not None:
        law = f"V_R = {opts.flare_V_R:g} rad/s^2/m, T_v = {opts.T_v:g} s"
        figures = [
            FigureOutput("fig08_flare_no_ground_effect", 8,
                         "Flare maneuver without ground effect", F.plot_fig8(free),
                         shows=f"The ideal exponential flare (dashed) and the controlled path "
                               f"({law}) without ground effect: height vs distance, vertical "
                               "speed and pitch attitude vs time, touchdown at H = 3 m marked.",
                         checks="Fig. 8: without ground effect the touchdown position and sink "
                                f"rate are near the ideal ({_td_text(free)}; ideal "
                                f"t = {ideal_td.time:.2f} s, V_S = {ideal_td.sink_rate:.2f} m/s)."),
            FigureOutput("fig09_flare_ground_effect", 9, "Flare maneuver with ground effect",
                         F.plot_fig9(ground),
                         shows=f"The same flare and controller ({law}) with the height-dependent "
                               "coefficients of the derivative table.",
                         checks="Fig. 9: in ground effect the aircraft touches down much earlier "
                                f"and harder ({_td_text(ground)})."),
            FigureOutput("fig10_flare_gains", 10,
                         "Flare maneuver with ground effect at various control gains",
                         F.plot_fig10([r for _, r in gains]),
                         shows="The flare with ground effect at V_R = "
                               f"{', '.join(f'{v:g}' for v, _ in gains)} rad/s^2/m "
                               f"(T_v = {opts.T_v:g} s).",
                         checks="Fig. 10: a higher gain does not bring the touchdown near the "
                                f"ideal (V_R = {top_gain:g}: {_td_text(top)})."),
        ]
    return StageOutput(data=runs, summary=summary, tables=(touchdown,), claims=tuple(claims),
                       figures=tuple(figures))


#: "A wide range of angles of attack" (Fig. 3): the lift gain spans at least this many degrees.
SECTION_GAIN_SPAN_DEG = 5.0


@dataclass(frozen=True)
class SectionResults:
    """2D panel-method results of the report: the lift curves of Fig. 3 (free air first) and
    the flow fields of Fig. 2 (free air first)."""

    curves: tuple[Any, ...]   # groundeffect.aero2d.sweeps.LiftCurve
    fields: tuple[Any, ...]   # groundeffect.aero2d.flowfield.FlowField


def _section_name(inputs: ReportInputs) -> str:
    """The section of the 2D stage: the paper's Clark-Y (``options.section``) for the embedded
    default, else the wing's airfoil of a user's configuration (a name or a file next to it)
    when it names one, else ``options.section``."""
    aircraft = inputs.aircraft
    if aircraft.source is None or inputs.config_label.startswith("embedded default"):
        return inputs.options.section
    wing = aircraft.raw.get("wing") if isinstance(aircraft.raw, dict) else None
    name = wing.get("airfoil") if isinstance(wing, dict) else None
    if not isinstance(name, str) or name.strip().lower() in ("", "flat", "flat plate", "plate"):
        return inputs.options.section
    candidate = Path(aircraft.source).parent / name
    return str(candidate) if candidate.is_file() else name


def stage_sections(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """2D sections in ground effect (Figs. 2, 3): lift and moment curves of the section at
    several heights and in free air, streamlines at several heights; the ram-effect claim."""
    from groundeffect.aero2d.flowfield import flow_field
    from groundeffect.aero2d.section import solve_section
    from groundeffect.aero2d.sweeps import lift_curves
    from groundeffect.geometry.airfoil import load_section
    from groundeffect.report import tables as T

    opts = inputs.options
    airfoil = load_section(_section_name(inputs))
    a0, a1, da = opts.section_alpha_deg
    alpha_deg = np.arange(a0, a1 + 0.5 * da, da)
    heights = (None,) + tuple(sorted(opts.section_heights, reverse=True))
    curves = tuple(lift_curves(airfoil, np.radians(alpha_deg), heights))
    fields = []
    for h in (None,) + tuple(sorted(opts.streamline_heights, reverse=True)):
        sol = solve_section(airfoil, np.radians([opts.streamline_alpha_deg]),
                            height_over_chord=None if h is None else np.array([h]))
        fields.append(flow_field(sol, 0, n_x=131, n_z=91))
    data = SectionResults(curves=curves, fields=tuple(fields))

    rows = []
    for c in curves:
        for a, CL, Cm, CLc, touch in zip(c.alpha, c.CL, c.Cm_c4, c.CL_circulation, c.touches):
            rows.append({"height_over_chord": c.height_over_chord,
                         "alpha_deg": round(math.degrees(float(a)), 10), "CL": CL,
                         "Cm_c4": Cm, "CL_circulation": CLc, "touches_ground": bool(touch)})
    table = T.records_table(rows, name="section_curves",
                            title=f"{curves[0].name}: C_L and C_m,c/4 vs alpha and height (Fig. 3)",
                            note="inviscid linear-vortex panel method with a mirror-image ground; "
                                 "height_over_chord: quarter-chord height h/c (empty: free air); "
                                 "CL by pressure integration, CL_circulation = -2 Gamma/(V c); "
                                 "no value where the section would touch the ground")
    free, low = curves[0], curves[-1]
    spans = []
    for c in curves[1:]:
        ok = np.isfinite(c.CL) & np.isfinite(free.CL)
        gain = ok & (c.CL > free.CL)
        a = np.degrees(c.alpha)
        spans.append((c.height_over_chord, (float(a[gain].min()), float(a[gain].max()))
                      if np.any(gain) else None))
    low_span = spans[-1][1]
    text = "; ".join(f"h/c = {h:g}: " + (f"{sp[0]:g} to {sp[1]:g} deg" if sp else "none")
                     for h, sp in spans)
    claims = (Claim(
        "ram_effect", "Fig. 3", f"For the moderately cambered {free.name} the ram effect raises "
        "C_L near the ground over a wide range of angles of attack",
        "gain of lift over a wide range of alpha", f"C_L above free air at {text}",
        bool(low_span is not None and low_span[1] - low_span[0] >= SECTION_GAIN_SPAN_DEG),
        f"criterion: at the lowest height the gain spans at least {SECTION_GAIN_SPAN_DEG:g} "
        f"deg of the solved alpha = {a0:g} to {a1:g} deg (angles where the section would touch "
        "the ground are not solved)"),)
    figures = []
    F = _optional("groundeffect.report.figures_airfoil")
    if F is not None:
        figures = [
            FigureOutput("fig02_streamlines", 2, "Streamlines around an airfoil at several "
                         "heights above the ground", F.plot_streamlines(list(fields)),
                         shows=f"Streamlines (equal flux between lines) around the {free.name} at "
                               f"alpha = {opts.streamline_alpha_deg:g} deg in free air and at "
                               "h/c = " + ", ".join(f"{h:g}" for h in
                                                    sorted(opts.streamline_heights, reverse=True))
                               + ", the ground as a mirror plane (image flow in grey).",
                         checks="Fig. 2: near the ground the streamlines below the section "
                                "spread (slower flow, higher pressure: the ram effect) and those "
                                "above straighten (less effective camber). A qualitative "
                                "picture; the numbers are in Fig. 3."),
            FigureOutput("fig03_section_lift_moment", 3, f"{free.name}: lift and pitching "
                         "moment vs angle of attack and height", F.plot_lift_moment_curves(
                             list(curves)),
                         shows=f"C_L and C_m about the quarter chord of the {free.name} against "
                               "alpha in free air and at h/c = " + ", ".join(
                                   f"{c.height_over_chord:g}" for c in curves[1:]) + ".",
                         checks=f"Fig. 3: the ram effect raises C_L near the ground over a wide "
                                f"range of alpha ({claims[0].computed}: "
                                f"{'holds' if claims[0].holds else 'does not hold'})."),
        ]
    return StageOutput(data=data, tables=(table,), claims=claims, figures=tuple(figures),
                       summary=f"{free.name} at {len(curves)} heights x {alpha_deg.size} angles, "
                               f"{len(fields)} flow fields; lift gain at h/c = {low.height_over_chord:g}: "
                               + (f"{low_span[0]:g} to {low_span[1]:g} deg" if low_span
                                  else "none"))


@dataclass(frozen=True)
class VLMResults:
    """Vortex-lattice results of the report: the derivative table computed from the geometry
    (``derivatives``, a VLMDerivatives, its ``.table`` a DerivativeTable) and the alpha sweep of
    Fig. 4 at ``sweep_heights`` (None: free air)."""

    derivatives: Any
    sweep: Any
    sweep_heights: tuple[Optional[float], ...]

    @property
    def table(self):
        return self.derivatives.table


#: The paper's Fig. 4 statement: near the ground HS > 0 for C_L above this value.
PAPER_HS_CL_CROSSING = 1.3
PAPER_HS_CL_TOL = 0.3


def _hs_crossing(CL: np.ndarray, HS: np.ndarray) -> Optional[float]:
    """C_L where HS changes sign from < 0 to > 0 with rising C_L (linear between points)."""
    ok = np.isfinite(CL) & np.isfinite(HS)
    CL, HS = CL[ok], HS[ok]
    order = np.argsort(CL)
    CL, HS = CL[order], HS[order]
    for k in range(CL.size - 1):
        if HS[k] < 0 <= HS[k + 1]:
            return float(CL[k] - HS[k] * (CL[k + 1] - CL[k]) / (HS[k + 1] - HS[k]))
    return None


def stage_vlm(inputs: ReportInputs, done: Mapping[str, StageOutput]) -> StageOutput:
    """Vortex lattice on the configuration's geometry: the Table-A1-style derivative table
    (trimmed to C_L0 at each height), beside the paper's Table A1, and the Fig. 4 sweep of
    C_L, C_m and HS against alpha at several heights."""
    from groundeffect.derivatives.vlm_table import solve_vlm_derivatives, sweep_alpha
    from groundeffect.report import tables as T

    from groundeffect.derivatives.aero_solver import solver_for

    opts = inputs.options
    aircraft = inputs.aircraft
    solver = solver_for(opts.aero_source, base_dir=None if aircraft.source is None
                        else Path(aircraft.source).parent)
    try:
        result = solve_vlm_derivatives(aircraft, heights=opts.vlm_heights, solver=solver)
    except GroundEffectError as exc:
        used = ("10, 5, 2, 1, 0.5" if opts.vlm_heights is None
                else ", ".join(f"{z:g}" for z in opts.vlm_heights))
        raise _retyped(exc, f"{exc} (the report's table heights z = {used}; choose others "
                            "with --heights)") from exc
    table = result.table
    heights = (None,) + tuple(z for z in sorted(opts.vlm_sweep_heights, reverse=True)
                              if z >= table.z_min - 1e-12)
    a0, a1, da = opts.vlm_alpha_deg
    alphas = np.radians(np.arange(a0, a1 + 0.5 * da, da))
    sweep = sweep_alpha(aircraft.geometry, alphas=alphas, heights=heights, with_hs=True,
                        solver=solver)
    data = VLMResults(derivatives=result, sweep=sweep, sweep_heights=heights)

    paper = load_aircraft(None).derivatives
    tables = [T.derivative_table(table, name="vlm_derivatives",
                                 title=f"Derivatives computed by the {solver.label} "
                                       f"({table.source})")]
    if inputs.config_label.startswith("embedded default"):
        tables.append(T.comparison_table(
            paper, table, name="table_A1_comparison",
            title="Table A1: the paper's derivatives against the vortex lattice's at the "
                  "paper's heights",
            note="paper: Table A1 (errata applied); computed: the default geometry, trimmed to "
                 "C_L0 at each height"))
    sweep_rows = []
    for i, z in enumerate(heights):
        for j, a in enumerate(alphas):
            sweep_rows.append({"z": z, "alpha_deg": round(math.degrees(float(a)), 10),
                               "CL": sweep.CL[i, j], "CD": sweep.CD[i, j], "Cm": sweep.Cm[i, j],
                               "HS": sweep.HS[i, j]})
    tables.append(T.records_table(sweep_rows, name="vlm_sweep",
                                  title="Vortex lattice: C_L, C_D, C_m (about the c.g.) and HS "
                                        "vs alpha and height (Fig. 4)",
                                  note="z = H/c_bar (empty: free air); HS by local central "
                                       "differences (Eq. 4), none in free air"))
    z_lo = table.z_min
    hs = np.asarray(table.HS)
    near = table.z <= 2.0 + 1e-12
    claims = [Claim(
        "vlm_hs_positive_near_ground", "Table A1, Fig. 4", "At the trimmed C_L0 = "
        f"{aircraft.parameters.CL_0:g} the configuration is unstable in height (HS > 0) near "
        "the ground (z <= 2)",
        "HS = " + ", ".join(f"{paper.value('HS', float(z)):.2f}" for z in table.z[near][::-1]),
        "HS = " + ", ".join(f"{v:.2f}" for v in hs[near][::-1]) + " (vortex lattice, z = "
        + ", ".join(f"{z:g}" for z in table.z[near][::-1]) + ")",
        bool(np.all(hs[near] > 0)))]
    CLa = table.columns["CL_alpha"]
    Cma = table.columns["Cm_alpha"]
    claims.append(Claim(
        "vlm_trends", "Table A1", "Toward the ground C_Lalpha falls and C_malpha grows more "
        "negative (ascending z order in the table)",
        f"C_Lalpha {paper.value('CL_alpha', paper.z_max):.2f} -> "
        f"{paper.value('CL_alpha', paper.z_min):.2f}, C_malpha "
        f"{paper.value('Cm_alpha', paper.z_max):.2f} -> {paper.value('Cm_alpha', paper.z_min):.2f}",
        f"C_Lalpha {CLa[-1]:.2f} -> {CLa[0]:.2f}, C_malpha {Cma[-1]:.2f} -> {Cma[0]:.2f} "
        f"(z = {table.z_max:g} -> {z_lo:g})",
        bool(np.all(np.diff(CLa) >= 0) and np.all(np.diff(Cma) >= 0)),
        "criterion: monotone in z over the table's heights"))
    crossings = []
    for i, z in enumerate(heights):
        if z is None or z > 1.0 + 1e-12:
            continue
        crossings.append((z, _hs_crossing(sweep.CL[i], sweep.HS[i]),
                          float(np.nanmin(sweep.CL[i])), float(np.nanmax(sweep.CL[i])),
                          bool(np.all(sweep.HS[i][np.isfinite(sweep.HS[i])] > 0))))
    if crossings:
        text = "; ".join(
            f"z = {z:g}: " + (f"HS = 0 at C_L = {c:.2f}" if c is not None else
                              (f"HS > 0 over C_L = {lo:.2f}..{hi:.2f}" if allpos else
                               f"no HS sign change over C_L = {lo:.2f}..{hi:.2f}"))
            for z, c, lo, hi, allpos in crossings)
        holds = all(c is not None and abs(c - PAPER_HS_CL_CROSSING) <= PAPER_HS_CL_TOL
                    for _, c, _, _, _ in crossings)
        claims.append(Claim(
            "vlm_hs_above_CL_1p3", "Fig. 4", "Near the ground HS > 0 (unstable in height) for "
            "C_L above about 1.3, HS < 0 below", f"crossing at C_L = {PAPER_HS_CL_CROSSING:g}",
            text, holds, f"criterion: HS changes sign at C_L within {PAPER_HS_CL_TOL:g} of "
                         f"{PAPER_HS_CL_CROSSING:g} at every sweep height z <= 1"))
    summary = (f"VLM table at z = {', '.join(f'{z:g}' for z in table.z[::-1])}: HS = "
               + ", ".join(f"{v:.2f}" for v in hs[::-1])
               + f"; sweep {len(heights)} heights x {alphas.size} angles")
    figures = _vlm_figures(data, claims, inputs)
    return StageOutput(data=data, summary=summary, tables=tuple(tables), claims=tuple(claims),
                       figures=figures)


def _vlm_figures(data: VLMResults, claims, inputs: ReportInputs) -> tuple:
    F = _optional("groundeffect.report.figures_vlm")
    if F is None:
        return ()
    said = {c.key: c for c in claims}

    def verdict(key: str) -> str:
        c = said.get(key)
        if c is None:
            return ""
        v = "holds" if c.holds else "does not hold" if c.holds is False else "not judged"
        return f"{c.statement} ({c.computed}: {v})."

    zs = [f"{z:g}" for z in data.sweep_heights if z is not None]
    heights = "in free air" + (f" and at z = {', '.join(zs)}" if zs else "")
    lowest = data.derivatives.heights[-1]
    wing_name = inputs.aircraft.geometry.surfaces[0].name  # the wing comes first
    figs = [
        FigureOutput("fig04_vlm_lift_moment", 4, "Lift and pitching moment vs angle of attack "
                     "and height (vortex lattice)", F.plot_fig4(data.sweep),
                     shows=f"C_L and C_m about the c.g. of the configuration's geometry against "
                           f"alpha {heights}, controls as configured (elevator not trimmed).",
                     checks="Fig. 4: the lift and moment curves shift as the ground nears; "
                            + verdict("vlm_hs_positive_near_ground")),
        FigureOutput("fig04b_vlm_hs_vs_cl", 4, "Static height stability vs lift coefficient "
                     "(vortex lattice)", F.plot_hs_vs_cl(data.sweep),
                     shows="HS (Eq. 4, local central differences of the lattice solution) "
                           "against C_L at each sweep height; HS > 0 is unstable in height.",
                     checks=verdict("vlm_hs_above_CL_1p3") or "Fig. 4's HS statement."),
        FigureOutput("vlm_spanwise_loading", None, "Spanwise loading in and out of ground "
                     "effect", F.plot_spanwise_loading(
                         {"free air, trimmed": data.derivatives.free_air.solution,
                          f"z = {lowest.z:g}, trimmed": lowest.trim.solution},
                         surface=wing_name),
                     shows=f"c c_l / c_bar of the {wing_name} across the span at the trimmed C_L0, in "
                           f"free air and at z = {lowest.z:g}.",
                     checks="Not a figure of the paper: it shows the reduced induced angle "
                            "near the ground behind the finite-wing effects the paper "
                            "discusses after Eq. 8."),
    ]
    if inputs.config_label.startswith("embedded default"):
        from groundeffect.derivatives.vlm_table import compare_with_paper

        figs.append(FigureOutput(
            "tableA1_vlm_vs_paper", None, "Derivatives vs height: vortex lattice beside Table "
            "A1", F.plot_table_comparison(
                compare_with_paper(data.derivatives, load_aircraft(None).derivatives)),
            shows="Each derivative of Table A1 against z, the paper's values and the vortex "
                  "lattice's on the default geometry (the paper's panel-method geometry is not "
                  "given; ours is documented in docs/paper_aircraft.md).",
            checks=verdict("vlm_trends")))
    return tuple(figs)


def _has_geometry(inputs: ReportInputs) -> Optional[str]:
    if inputs.aircraft.geometry is None:
        return "the configuration has no geometry ([wing], [tail])"
    return None


#: The stages, in order. Later stages read the outputs of earlier ones by name.
STAGES: tuple[Stage, ...] = (
    Stage("sections", "2D sections in ground effect (Figs. 2, 3)", stage_sections,
          needs=("groundeffect.aero2d.sweeps", "groundeffect.aero2d.flowfield",
                 "groundeffect.geometry.airfoil")),
    Stage("vlm", "Vortex lattice: derivative table from geometry and Fig. 4", stage_vlm,
          needs=("groundeffect.derivatives.vlm_table", "groundeffect.aero3d"),
          skip_reason=_has_geometry),
    Stage("derivatives", "Derivative table and height stability (Table A1, Eq. 4)",
          stage_derivatives, needs=("groundeffect.derivatives.table",)),
    Stage("linear", "Linear model with height as a state (Eqs. A1-A5, Table B1)",
          stage_linear, needs=("groundeffect.dynamics.linear",)),
    Stage("modes", "Modes at each height (alpha, P, aperiodic)", stage_modes,
          needs=("groundeffect.dynamics.modes",)),
    Stage("root_loci", "Root loci vs height and gain (Figs. 5-7, Table B2)", stage_root_loci,
          needs=("groundeffect.flare.root_locus", "groundeffect.flare.closed_loop")),
    Stage("flare", "Flare simulations with and without ground effect (Eqs. 10-11, A1-A4)",
          stage_flare, needs=("groundeffect.simulation.flare",)),
)


# ----------------------------------------------------------------------------- runner


def _missing_module(names: Sequence[str]) -> Optional[str]:
    for name in names:
        try:
            importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name and exc.name.startswith("groundeffect"):
                return exc.name
            raise
    return None


def _retyped(exc: GroundEffectError, message: str) -> GroundEffectError:
    """An error of the same kind as ``exc`` with another message."""
    try:
        return type(exc)(message)
    except Exception:  # noqa: BLE001 - an error type with another signature
        return SolverError(message)


def _stage_error(stage: Stage, exc: GroundEffectError) -> GroundEffectError:
    """The same kind of error, its message prefixed with the stage."""
    return _retyped(exc, f"report stage '{stage.name}' failed: {exc}")


def _close_figures(outputs) -> None:
    import matplotlib.pyplot as plt

    for out in outputs:
        for f in out.figures:
            plt.close(f.figure)


def run_pipeline(inputs: ReportInputs, *, stages: Sequence[Stage] | None = None,
                 progress: ProgressSink | None = None) -> ReportResult:
    """Run the stages (default :data:`STAGES`) in order and return the :class:`ReportResult`.

    A stage raising :class:`GroundEffectError` stops the run with that error, its message
    prefixed by the stage name (the figures of earlier stages are closed); nothing is written
    here.
    """
    stages = STAGES if stages is None else tuple(stages)
    from groundeffect import __version__

    started = datetime.now(timezone.utc).isoformat(timespec="seconds")
    t_start = time.perf_counter()
    outputs: dict[str, StageOutput] = {}
    records: list[StageRecord] = []
    for k, stage in enumerate(stages):
        if progress is not None:
            progress.stage_started(stage, k, len(stages))
        t0 = time.perf_counter()
        missing = _missing_module(stage.needs)
        reason = (f"module {missing} is not part of this build" if missing
                  else stage.skip_reason(inputs))
        if reason is not None:
            record = StageRecord(stage.name, stage.title, "skipped", 0.0, reason)
        else:
            try:
                out = stage.run(inputs, dict(outputs))
            except BaseException as exc:
                _close_figures(outputs.values())
                if isinstance(exc, GroundEffectError):
                    raise _stage_error(stage, exc) from exc
                raise
            outputs[stage.name] = out
            record = StageRecord(stage.name, stage.title, "ran", time.perf_counter() - t0,
                                 out.summary)
        records.append(record)
        if progress is not None:
            progress.stage_finished(record)
    return ReportResult(inputs=inputs, records=tuple(records), outputs=outputs,
                        version=__version__, started_utc=started,
                        wall_s=time.perf_counter() - t_start)
