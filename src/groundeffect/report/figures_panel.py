"""Panel-method figures: chordwise C_p at a span station beside the 2D section at the same
height, and C_p over the planform (top and bottom). Plot functions take results and draw; they
never solve."""

from __future__ import annotations

import numpy as np


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def plot_strip_cp(strip, *, section=None, title: str | None = None):
    """-C_p against x/c on the upper and lower surfaces of a
    :class:`~groundeffect.aero3d.panel_sections.StripPressure`, with an optional 2D
    :class:`~groundeffect.aero2d.section.SectionSolution` (first condition) beside it."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.8), constrained_layout=True)
    for sel, name, col in ((strip.upper, "upper", "tab:blue"), (~strip.upper, "lower",
                                                                "tab:red")):
        o = np.argsort(strip.x_over_c[sel])
        ax.plot(strip.x_over_c[sel][o], -strip.Cp[sel][o], "o-", ms=3, color=col,
                label=f"3D panel, {name} (y = {strip.y:.2f} m)")
    if section is not None:
        ax.plot(section.x_body, -section.Cp[0], "k--", lw=1.0, label="2D section, same h/c")
    ax.set_xlabel("x/c")
    ax.set_ylabel("-C_p")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "Chordwise pressure")
    return fig


def plot_planform_cp(solution, *, title: str | None = None):
    """C_p over the planform, upper (left) and lower (right) surfaces, both halves, panel
    centroids coloured by C_p (body axes x aft, y right); tip caps left out."""
    from groundeffect.aero3d.panel_kernels import panel_geometry

    plt = _pyplot()
    mesh = solution.system.mesh
    body = panel_geometry(mesh.corners)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True, sharey=True)
    lo, hi = np.percentile(solution.Cp, [1, 99])
    for ax, up, name in ((axes[0], True, "upper"), (axes[1], False, "lower")):
        sel = ((body.n[:, 2] > 0) == up) & (mesh.strip_index >= 0)  # tip caps left out
        x, y = body.center[sel, 0], body.center[sel, 1]
        cp = solution.Cp[sel]
        if mesh.symmetric:
            x, y, cp = np.concatenate([x, x]), np.concatenate([y, -y]), np.concatenate([cp, cp])
        sc = ax.scatter(y, x, c=cp, s=6, cmap="RdBu_r", vmin=lo, vmax=hi)
        ax.set_title(f"{name} surface")
        ax.set_xlabel("y [m]")
        ax.invert_yaxis()
    axes[0].set_ylabel("x [m] (aft down)")
    fig.colorbar(sc, ax=axes, label="C_p")
    fig.suptitle(title or "C_p over the planform")
    return fig


def plot_hs_vs_cl(sweeps: dict, *, paper_crossing: float | None = 1.3,
                  title: str | None = None):
    """HS (Eq. 4) against C_L at each sweep height, one line style per method: ``sweeps``
    maps a label ('vortex lattice', 'panel method') to an
    :class:`~groundeffect.derivatives.vlm_table.AlphaSweep` computed with ``with_hs=True``;
    the paper's crossing C_L is marked."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.8), constrained_layout=True)
    colors = ("tab:blue", "tab:green", "tab:red", "tab:purple")
    styles = ("--", "-", ":")
    for m, (label, sw) in enumerate(sweeps.items()):
        for i, z in enumerate(sw.z):
            if np.isnan(z):
                continue
            ax.plot(sw.CL[i], sw.HS[i], styles[m % 3], marker="o", ms=3,
                    color=colors[i % len(colors)], label=f"{label}, z = {z:g}")
    ax.axhline(0.0, color="k", lw=0.8)
    if paper_crossing is not None:
        ax.axvline(paper_crossing, color="gray", lw=0.8, ls="-.",
                   label=f"paper: HS = 0 at C_L = {paper_crossing:g}")
    ax.set_xlabel("C_L")
    ax.set_ylabel("HS (> 0: unstable in height)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(title or "Height stability against lift coefficient")
    return fig
