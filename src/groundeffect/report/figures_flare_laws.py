"""Figures and the table comparing flare laws. They take the rows of
:func:`groundeffect.simulation.law_comparison.flare_law_comparison` and draw; they never
simulate.

- :func:`plot_flare_law_paths`: the 3 deg flare of each law against the ideal (Fig. 9 style).
- :func:`plot_touchdown_vs_glide`: touchdown sink rate and distance error vs glide angle, with
  the +-0.2 m/s and +-30 m bands of issue 10.
- :func:`plot_roots_vs_height`: the largest real part of the closed-loop roots vs height, and
  the roots in the s-plane coloured by law.
- :func:`flare_law_table`: the comparison table as Markdown.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

_COLORS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown",
           "tab:olive", "tab:cyan", "tab:pink", "tab:gray")


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def plot_flare_law_paths(rows: Sequence):
    """Height vs distance, vertical speed and pitch vs time of each law's 3 deg flare with
    ground effect against the ideal (figures_flare.plot_flare)."""
    from groundeffect.report.figures_flare import plot_flare

    rows = [r for r in rows if r.result_3deg is not None]
    return plot_flare([r.result_3deg for r in rows], labels=[r.label for r in rows],
                      title="Flare laws with ground effect, 3 deg glide")


def plot_touchdown_vs_glide(rows: Sequence):
    """Touchdown sink rate (left) and distance error (right) vs glide angle, with ground
    effect (solid) and without it (dashed, law designed with it)."""
    plt = _plt()
    fig, (ax_v, ax_x) = plt.subplots(1, 2, figsize=(11.0, 4.5), layout="constrained")
    for k, r in enumerate(rows):
        c = _COLORS[k % len(_COLORS)]
        g = [math.degrees(m.condition.glide_angle) for m in r.glide]
        ax_v.plot(g, [m.sink_rate for m in r.glide], "o-", color=c, label=r.label)
        ax_v.plot(g, [m.sink_rate for m in r.no_ge], "x--", color=c, lw=0.9)
        ax_x.plot(g, [m.distance_error for m in r.glide], "o-", color=c, label=r.label)
    ideal = rows[0].glide[0].sink_rate - rows[0].glide[0].sink_rate_error if rows else 0.6
    ax_v.axhspan(ideal - 0.2, ideal + 0.2, color="0.9", zorder=0)
    ax_v.axhline(ideal, color="black", ls="--", lw=1.0)
    ax_x.axhspan(-30.0, 30.0, color="0.9", zorder=0)
    ax_x.axhline(0.0, color="black", ls="--", lw=1.0)
    ax_v.set_xlabel("glide angle [deg]")
    ax_v.set_ylabel("touchdown sink rate $V_S$ [m/s]")
    ax_v.set_title("sink rate (solid: ground effect; dashed: without)", fontsize=10)
    ax_x.set_xlabel("glide angle [deg]")
    ax_x.set_ylabel("touchdown point - ideal [m]")
    ax_x.set_title("touchdown point error, ground effect (band: ±30 m)", fontsize=10)
    ax_v.legend(fontsize=7)
    for ax in (ax_v, ax_x):
        ax.grid(alpha=0.3)
    return fig


def plot_roots_vs_height(rows: Sequence):
    """Largest real part of the closed-loop roots vs height (left) and the roots in the
    s-plane [1/s] at every height (right), one colour per law."""
    plt = _plt()
    fig, (ax_r, ax_s) = plt.subplots(1, 2, figsize=(11.0, 4.5), layout="constrained")
    for k, r in enumerate(rows):
        c = _COLORS[k % len(_COLORS)]
        ax_r.plot(r.z, r.roots.real.max(axis=1), color=c, label=r.label)
        ax_s.plot(r.roots.real.ravel(), r.roots.imag.ravel(), ".", ms=3, color=c)
    ax_r.axhline(0.0, color="black", lw=0.8)
    ax_r.set_xscale("log")
    ax_r.set_xlabel("height z = H / c̄")
    ax_r.set_ylabel("largest real part of the closed-loop roots [1/s]")
    ax_r.legend(fontsize=7)
    ax_s.axvline(0.0, color="black", lw=0.8)
    ax_s.set_xlabel("Re s [1/s]")
    ax_s.set_ylabel("Im s [1/s]")
    ax_s.set_title("closed-loop roots, z from touchdown to the highest entry", fontsize=10)
    for ax in (ax_r, ax_s):
        ax.grid(alpha=0.3)
    return fig


def plot_flare_law_comparison(rows: Sequence) -> list:
    """The three comparison figures (paths, touchdown vs glide, roots vs height)."""
    return [plot_flare_law_paths(rows), plot_touchdown_vs_glide(rows), plot_roots_vs_height(rows)]


def _fmt(v: float, spec: str) -> str:
    return "–" if not np.isfinite(v) else format(v, spec)


def flare_law_table(summaries: Sequence[dict]) -> str:
    """Markdown table of :func:`~groundeffect.simulation.law_comparison.summary_of` rows."""
    head = ("| law | worst \\|V_S − 0.6\\| [m/s] | worst \\|Δx_td\\| [m] | peak \\|q\\| [deg/s] "
            "| unseen entries: \\|ΔV_S\\|, \\|Δx\\| | height derivatives ×0.8 / ×1.2: \\|ΔV_S\\| "
            "| no ground effect \\|ΔV_S\\| (own design / GE design) "
            "| max Re(root), z 0.6–5.6 [1/s] |")
    lines = [head, "|" + "---|" * 8]
    for s in summaries:
        lines.append(
            f"| {s['label']} | {_fmt(s['worst_sink_rate_error_m_s'], '.3f')} "
            f"| {_fmt(s['worst_distance_error_m'], '.1f')} "
            f"| {_fmt(s['peak_pitch_rate_deg_s'], '.2f')} "
            f"| {_fmt(s['validation_worst_sink_rate_error_m_s'], '.3f')}, "
            f"{_fmt(s['validation_worst_distance_error_m'], '.1f')} "
            f"| {_fmt(s.get('height_derivatives_x0.8_worst_sink_rate_error_m_s', math.nan), '.3f')}"
            f" / {_fmt(s.get('height_derivatives_x1.2_worst_sink_rate_error_m_s', math.nan), '.3f')} "
            f"| {_fmt(s['no_ge_own_worst_sink_rate_error_m_s'], '.3f')} / "
            f"{_fmt(s['no_ge_worst_sink_rate_error_m_s'], '.3f')} "
            f"| {_fmt(s['max_root_real_per_s'], '.3f')} |")
    return "\n".join(lines) + "\n"


__all__ = ["flare_law_table", "plot_flare_law_comparison", "plot_flare_law_paths",
           "plot_roots_vs_height", "plot_touchdown_vs_glide"]
