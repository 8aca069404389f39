"""Flare figures in the paper's style (Figs. 8-10): height vs distance, vertical speed and pitch
attitude vs time, the ideal flare against the controlled paths. Plot functions take
:class:`~groundeffect.simulation.flare.FlareResult` objects and draw; they never simulate.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from groundeffect.conventions import rad2deg
from groundeffect.files import save_figure
from groundeffect.report.claims import Claim, verdicts
from groundeffect.report.figure_output import FigureOutput

_COLORS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def _label(result, label: str | None) -> str:
    if label is not None:
        return label
    law = result.inputs.law
    ge = "with" if result.inputs.model.ground_effect else "without"
    if law.name == "paper":
        return (f"controlled, {ge} ground effect, $V_R$ = {law.V_R:g} rad/s²/m, "
                f"$T_v$ = {law.T_v:g} s")
    return f"{law.name} law, {ge} ground effect"


def _td_text(td) -> str:
    return (f"(touchdown t = {td.time:.2f} s, x = {td.distance:.0f} m, "
            f"$V_S$ = {td.sink_rate:.2f} m/s)")


def plot_flare(results: Sequence, *, labels: Sequence[str | None] | None = None,
               title: str = "Flare maneuver"):
    """A figure with height vs distance (top) and vertical speed and pitch attitude vs time,
    the ideal flare of the first result in black dashes and each result in colour. Touchdown
    points are marked. Returns the matplotlib Figure."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    results = list(results)
    if not results:
        raise ValueError("plot_flare needs at least one FlareResult")
    labels = list(labels) if labels is not None else [None] * len(results)
    fig = plt.figure(figsize=(10.0, 8.0), layout="constrained")
    gs = fig.add_gridspec(2, 2, height_ratios=(1.1, 1.0))
    ax_h = fig.add_subplot(gs[0, :])
    ax_v = fig.add_subplot(gs[1, 0])
    ax_p = fig.add_subplot(gs[1, 1])

    ideal = results[0].ideal
    td_h = results[0].inputs.touchdown_height
    it = ideal.touchdown
    kw_ideal = dict(color="black", ls="--", lw=1.6)
    ax_h.plot(ideal.x, ideal.H, label=f"ideal flare $\\dot H = -H/t_F$ {_td_text(it)}",
              **kw_ideal)
    ax_v.plot(ideal.t, ideal.H_dot, **kw_ideal)
    ax_p.plot(ideal.t, rad2deg(ideal.theta), **kw_ideal)
    ax_h.plot(ideal.x[-1], ideal.H[-1], "o", mfc="white", mec="black", ms=7)
    ax_v.plot(ideal.t[-1], ideal.H_dot[-1], "o", mfc="white", mec="black", ms=7)

    for k, (r, lab) in enumerate(zip(results, labels)):
        c = _COLORS[k % len(_COLORS)]
        h = r.history
        if r.touched_down:
            name = f"{_label(r, lab)} {_td_text(r.touchdown)}"
        else:
            name = f"{_label(r, lab)} ({r.status.replace('_', ' ')} at t = {h.t[-1]:.2f} s)"
        ax_h.plot(h.x, h.H, color=c, lw=1.8, label=name)
        ax_v.plot(h.t, h.H_dot, color=c, lw=1.8)
        ax_p.plot(h.t, rad2deg(h.theta), color=c, lw=1.8)
        marker = "o" if r.touched_down else "x"
        ax_h.plot(h.x[-1], h.H[-1], marker, color=c, ms=7)
        ax_v.plot(h.t[-1], h.H_dot[-1], marker, color=c, ms=7)
        ax_p.plot(h.t[-1], rad2deg(h.theta[-1]), marker, color=c, ms=7)

    ax_h.axhline(td_h, color="0.5", lw=0.8, ls=":")
    ax_h.text(0.0, td_h, f" touchdown height {td_h:g} m", va="bottom", fontsize=8, color="0.35")
    ax_h.set_xlabel("horizontal distance from flare entry x [m]")
    ax_h.set_ylabel("height of the wing H [m]")
    ax_h.set_ylim(bottom=0.0)
    ax_h.set_xlim(left=0.0)
    ax_h.legend(loc="upper right", fontsize=8, framealpha=0.95)
    ax_v.set_xlabel("time t [s]")
    ax_v.set_ylabel("vertical speed $\\dot H$ [m/s] (up positive)")
    ax_p.set_xlabel("time t [s]")
    if results[0].inputs.model.alpha_ref == 0.0:
        ax_p.set_ylabel("pitch attitude $\\vartheta$ [deg] (nose up,\nfrom the level trim "
                        f"attitude at z = {results[0].inputs.model.z_max:g})")
    else:
        ax_p.set_ylabel("pitch attitude $\\vartheta$ [deg] (nose up)")
    for ax in (ax_h, ax_v, ax_p):
        ax.grid(True, lw=0.4, alpha=0.6)
    t_end = max([ideal.t[-1]] + [r.history.t[-1] for r in results])
    ax_v.set_xlim(0.0, t_end * 1.02)
    ax_p.set_xlim(0.0, t_end * 1.02)
    inp = results[0].inputs
    thr = "ideal autothrottle" if inp.throttle == "auto" else "constant thrust"
    fig.suptitle(f"{title}\nentry H0 = {inp.H0:.2f} m on a {np.degrees(inp.glide_angle):g}° "
                 f"glide, V0 = {inp.V0:.1f} m/s, $t_F$ = {inp.law.t_F:g} s, {thr}", fontsize=11)
    return fig


def plot_fig8(result):
    """Fig. 8: the ideal flare and the controlled path without ground effect."""
    return plot_flare([result], title="Fig. 8 — Flare maneuver without ground effect")


def plot_fig9(result):
    """Fig. 9: the ideal flare and the controlled path with ground effect."""
    return plot_flare([result], title="Fig. 9 — Flare maneuver with ground effect")


def plot_fig10(results: Sequence):
    """Fig. 10: with ground effect at several gains V_R (one result per gain)."""
    labels = [f"with ground effect, $V_R$ = {r.inputs.law.V_R:g} rad/s²/m, "
              f"$T_v$ = {r.inputs.law.T_v:g} s" for r in results]
    return plot_flare(results, labels=labels,
                      title="Fig. 10 — Flare maneuver with ground effect at various control gains")


def save_png_svg(fig, stem: str | Path) -> list[Path]:
    """Write ``fig`` as ``stem.png`` (150 dpi) and ``stem.svg``, each atomically."""
    stem = Path(stem)
    return [save_figure(fig, stem.with_suffix(".png"), dpi=150),
            save_figure(fig, stem.with_suffix(".svg"))]


def report_figures(*, free, ground, gains, V_R: float, T_v: float, claims: Sequence[Claim]
                   ) -> tuple[FigureOutput, ...]:
    """Figs. 8-10 of the report with their captions: ``free`` and ``ground`` at the nominal
    gain ``V_R``, ``gains`` the (V_R, result) pairs of Fig. 10."""
    law = f"V_R = {V_R:g} rad/s^2/m, T_v = {T_v:g} s"
    return (
        FigureOutput("fig08_flare_no_ground_effect", 8, "Flare maneuver without ground effect",
                     plot_fig8(free),
                     shows=f"The ideal exponential flare (dashed) and the controlled path "
                           f"({law}) without ground effect: height vs distance, vertical speed "
                           "and pitch attitude vs time, touchdown at H = 3 m marked.",
                     checks="Fig. 8: " + verdicts(claims, ("flare_free_near_ideal",))),
        FigureOutput("fig09_flare_ground_effect", 9, "Flare maneuver with ground effect",
                     plot_fig9(ground),
                     shows=f"The same flare and controller ({law}) with the height-dependent "
                           "coefficients of the derivative table.",
                     checks="Fig. 9: " + verdicts(claims, ("flare_ground_early_hard",))),
        FigureOutput("fig10_flare_gains", 10,
                     "Flare maneuver with ground effect at various control gains",
                     plot_fig10([r for _, r in gains]),
                     shows="The flare with ground effect at V_R = "
                           f"{', '.join(f'{v:g}' for v, _ in gains)} rad/s^2/m (T_v = {T_v:g} s).",
                     checks="Fig. 10: " + verdicts(claims, ("flare_gain_no_fix",
                                                            "flare_gain_oscillation"))),
    )
