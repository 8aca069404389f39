"""Root-locus figures of the paper: Fig. 5 (vs height), Figs. 6 and 7 (vs controller gain).

Plot functions take a :class:`groundeffect.flare.root_locus.RootLocus` and draw it; they never
compute roots. Axes are per second (roots per tau divided by t_n), the imaginary axis (the
stability boundary) is drawn, arrows point along the increasing parameter (decreasing height
for Fig. 5, increasing gain V_R for Figs. 6 and 7), branches are labelled by mode. A second
panel zooms on the slow roots near the origin.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from groundeffect.files import save_figure
from groundeffect.report.claims import Claim, verdicts
from groundeffect.report.figure_output import FigureOutput

MODE_STYLE = {
    "alpha": {"color": "#1f77b4", "label": "alpha (short period)"},
    "P": {"color": "#d62728", "label": "P (phugoid)"},
    "aperiodic": {"color": "#2ca02c", "label": "aperiodic"},
}
_MARK_OFFSET = {"alpha": (5, 4), "P": (5, 5), "aperiodic": (3, -12)}


def _figure():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 5.4), gridspec_kw={"width_ratios": [1.15, 1]})
    return fig, axes


def _arrows(ax, xy: np.ndarray, color: str, count: int = 3) -> None:
    """Arrowheads along a branch, in the direction of the path."""
    n = len(xy)
    if n < 3:
        return
    seglen = np.hypot(*np.diff(xy, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seglen)])
    if cum[-1] == 0:
        return
    for frac in np.linspace(0.2, 0.8, count):
        k = int(np.searchsorted(cum, frac * cum[-1]))
        k = min(max(k, 1), n - 1)
        if seglen[k - 1] == 0:
            continue
        ax.annotate("", xy=xy[k], xytext=xy[k - 1],
                    arrowprops=dict(arrowstyle="-|>", color=color, lw=0, mutation_scale=14))


def _draw_branches(ax, locus, marks: dict[float, str], *, zoom: bool) -> None:
    roots = locus.roots_per_s
    par = locus.parameter
    for name in locus.mode_names:
        style = MODE_STYLE[name]
        cols = [j for j, lab in enumerate(locus.labels) if lab == name]
        for i, j in enumerate(cols):
            xy = np.column_stack([roots[:, j].real, roots[:, j].imag])
            ax.plot(xy[:, 0], xy[:, 1], color=style["color"], lw=1.8,
                    label=style["label"] if i == 0 else None)
            _arrows(ax, xy, style["color"])
            ax.plot(*xy[0], "o", color=style["color"], ms=6, mfc="white", mew=1.5)
            ax.plot(*xy[-1], "s", color=style["color"], ms=5)
        # parameter marks on the upper root of the branch
        for value, text in marks.items():
            k = int(np.argmin(np.abs(par - value)))
            top = max(cols, key=lambda jj: roots[k, jj].imag)
            pt = roots[k, top]
            ax.plot(pt.real, pt.imag, ".", color="k", ms=5)
            ax.annotate(text, (pt.real, pt.imag), textcoords="offset points",
                        xytext=_MARK_OFFSET.get(name, (4, 4)),
                        fontsize=7.5, color="0.25")
    ax.axvline(0.0, color="k", lw=1.0, ls="--")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel(r"Re $\lambda$ [1/s]   (dashed: stability boundary, unstable to the right)")
    ax.set_ylabel(r"Im $\lambda$ [rad/s]")
    ax.grid(True, alpha=0.3)


def _legend(fig, ax, note: str) -> None:
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9,
               title=note, title_fontsize=8.5, frameon=False, bbox_to_anchor=(0.5, 0.0))


def _zoom_limits(ax, locus, names) -> None:
    pts = np.concatenate([locus.branch(n).ravel() for n in names]) / locus.t_n
    re, im = pts.real, pts.imag
    pad_x = 0.1 * (re.max() - re.min() + 1e-3)
    pad_y = 0.1 * (im.max() - im.min() + 1e-3)
    ax.set_xlim(min(re.min(), -pad_x) - pad_x, max(re.max(), pad_x) + pad_x)
    ax.set_ylim(im.min() - pad_y, im.max() + pad_y)


def plot_root_locus_height(locus, *, title_suffix: str = ""):
    """Paper Fig. 5: root-locus branches as z = H/c_bar decreases; returns the Figure."""
    fig, (ax, axz) = _figure()
    zs = [z for z in (10.0, 5.0, 2.0, 1.0, 0.5)
          if locus.parameter.min() <= z <= locus.parameter.max()]
    marks = {z: f"z={z:g}" for z in zs}
    _draw_branches(ax, locus, marks, zoom=False)
    _draw_branches(axz, locus, marks, zoom=True)
    slow = [n for n in ("P", "aperiodic") if n in locus.mode_names]
    _zoom_limits(axz, locus, slow)
    zc = [t for t in locus.thresholds if t.mode == "P" and t.kind == "stability"]
    for t in zc:
        axz.annotate(f"P crosses at z = {t.value:.2f}", (0.0, 0.0), xytext=(0.03, 0.05),
                     textcoords="axes fraction", fontsize=8.5, color=MODE_STYLE["P"]["color"])
    ax.set_title("all branches")
    axz.set_title("zoom: P and aperiodic branches")
    _legend(fig, ax, f"o start (z = {locus.parameter[0]:g})   ■ end (z = {locus.parameter[-1]:g})"
                     "   arrows: z decreasing")
    fig.suptitle(f"Fig. 5  Root-locus branches vs height, z = H/c̄ from "
                 f"{locus.parameter[0]:g} to {locus.parameter[-1]:g} (open loop, Eq. B1"
                 f"{', ' + locus.variant if locus.variant != 'equations' else ''}){title_suffix}",
                 fontsize=11.5)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig


def plot_root_locus_gain(locus, *, figure_number: str | None = None, title_suffix: str = ""):
    """Paper Figs. 6 (z = 10) and 7 (z = 1): closed-loop roots as V_R increases."""
    fig, (ax, axz) = _figure()
    vmax = float(locus.parameter.max())
    marks = {v: f"{v:g}" for v in np.round(np.linspace(0.0, vmax, 5), 4)}
    _draw_branches(ax, locus, marks, zoom=False)
    _draw_branches(axz, locus, marks, zoom=True)
    _zoom_limits(axz, locus, ["P"])
    lines = [f"{t.mode}: {t.becomes} at V_R = {t.value:.4g}" for t in locus.thresholds]
    if lines:
        axz.text(0.02, 0.02, "\n".join(lines), transform=axz.transAxes, fontsize=8,
                 va="bottom", bbox=dict(fc="white", ec="0.7", alpha=0.9))
    ax.set_title("all branches (marks: V_R in rad/s²/m)")
    axz.set_title("zoom: P branch")
    _legend(fig, ax, "o V_R = 0   ■ V_R max   arrows: V_R increasing")
    if figure_number is None:
        figure_number = {10.0: "6", 1.0: "7"}.get(round(locus.z, 6), "")
    label = f"Fig. {figure_number}  " if figure_number else ""
    fig.suptitle(f"{label}Root loci with flare controller, z = {locus.z:g}, T_v = {locus.T_v:g} s,"
                 f" V_R = 0 to {vmax:g} rad/s²/m (closed loop, Eq. B4){title_suffix}",
                 fontsize=11.5)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig


def save_png_svg(fig, out_dir: str | Path, stem: str) -> list[Path]:
    """Write ``stem.png`` and ``stem.svg`` into ``out_dir`` (atomically); return the paths."""
    out_dir = Path(out_dir)
    paths = [save_figure(fig, out_dir / f"{stem}.png", dpi=150),
             save_figure(fig, out_dir / f"{stem}.svg")]
    import matplotlib.pyplot as plt

    plt.close(fig)
    return paths


#: The claims each root-locus figure checks, by the paper's figure number.
FIGURE_CLAIMS = {
    5: ("P_unstable_below_z", "alpha_height_slight", "aperiodic_stable"),
    6: ("z10_P_frequency_up", "z10_P_damping_slight", "z10_P_unstable_high_gain",
        "z10_alpha_damping_up", "z10_aperiodic_gain"),
    7: ("z1_P_stabilised", "z1_P_damped_low_frequency", "z1_alpha_destabilised"),
}


def report_figures(*, height, gain, z_P, V_R_max: float, claims: Sequence[Claim]
                   ) -> tuple[FigureOutput, ...]:
    """Figs. 5 (``height`` locus) and 6, 7 (the ``gain`` loci at z = 10 and 1; other heights
    get unnumbered figures) with their captions."""
    figs = [FigureOutput(
        "fig05_rootlocus_height", 5, "Root-locus branches vs height",
        plot_root_locus_height(height),
        shows="Roots of the open-loop characteristic equation (Eq. B1) per second as the height "
              f"z = H/c_bar falls from {height.parameter[0]:g} to {height.parameter[-1]:g}, "
              "branches tracked by continuity and labelled alpha, P and aperiodic; the "
              "imaginary axis is the stability boundary"
              + (f"; the P branch crosses it at z = {z_P:.2f}." if z_P is not None else "."),
        checks=verdicts(claims, FIGURE_CLAIMS[5]))]
    for g in gain:
        number = {10.0: 6, 1.0: 7}.get(round(float(g.z), 6))
        figs.append(FigureOutput(
            f"fig{number:02d}_rootlocus_gain_z{g.z:g}" if number else f"rootlocus_gain_z{g.z:g}",
            number, f"Root loci with flare controller at z = {g.z:g}", plot_root_locus_gain(g),
            shows="Closed-loop roots (Eq. B4: ideal autothrottle and the two-term controller) "
                  f"per second as the gain V_R rises from 0 to {V_R_max:g} rad/s^2/m at "
                  f"T_v = {g.T_v:g} s and z = {g.z:g}; thresholds root-found.",
            checks=verdicts(claims, FIGURE_CLAIMS.get(number, ()))))
    return tuple(figs)
