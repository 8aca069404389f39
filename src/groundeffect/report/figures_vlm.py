"""Figures of the vortex-lattice stage (take results, draw, never compute).

- :func:`plot_fig4`: C_L and C_m vs alpha at several heights including free air (paper Fig. 4);
- :func:`plot_hs_vs_cl`: height stability HS (Eq. 4) vs C_L at several heights;
- :func:`plot_spanwise_loading`: c c_l / c_ref of the wing across the span, in and out of
  ground effect;
- :func:`plot_table_comparison`: the computed derivative table beside the paper's Table A1.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from groundeffect.report.claims import Claim, verdicts
from groundeffect.report.figure_output import FigureOutput

_NAMES_TEX = {
    "CL_alpha": r"$C_{L\alpha}$ [1/rad]", "CL_z": r"$C_{Lz}$", "CD_alpha": r"$C_{D\alpha}$ [1/rad]",
    "CD_z": r"$C_{Dz}$", "Cm_alpha": r"$C_{m\alpha}$ [1/rad]", "Cm_z": r"$C_{mz}$",
    "Cm_alphadot": r"$C_{m\dot\alpha}$", "Cm_q": r"$C_{mq}$", "HS": "HS (Eq. 4)",
}


def _figure(ncols: int, nrows: int = 1, size=(11.0, 4.6)):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(nrows, ncols, figsize=size, squeeze=False)
    return fig, axes


def _label(z: float) -> str:
    return "free air" if not np.isfinite(z) else f"z = H/c̄ = {z:g}"


def plot_fig4(sweep, *, title_note: str = ""):
    """C_L (left) and C_m about the c.g. (right) vs alpha [deg] for each height of an
    :class:`~groundeffect.derivatives.vlm_table.AlphaSweep`."""
    fig, axes = _figure(2)
    a_deg = np.degrees(sweep.alpha)
    for i, z in enumerate(sweep.z):
        style = dict(color="k", ls="--") if not np.isfinite(z) else {}
        axes[0, 0].plot(a_deg, sweep.CL[i], marker=".", label=_label(z), **style)
        axes[0, 1].plot(a_deg, sweep.Cm[i], marker=".", label=_label(z), **style)
    axes[0, 0].set_ylabel(r"$C_L$ [-]")
    axes[0, 1].set_ylabel(r"$C_m$ about the c.g. [-] (nose up +)")
    axes[0, 1].axhline(0.0, color="0.6", lw=0.8)
    for ax in axes[0]:
        ax.set_xlabel(r"angle of attack $\alpha$ [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Fig. 4: lift and pitching moment vs angle of attack and height "
                 f"(vortex lattice){' - ' + title_note if title_note else ''}")
    fig.tight_layout()
    return fig


def plot_hs_vs_cl(sweep, *, title_note: str = ""):
    """HS = C_Lz - (C_mz/C_malpha) C_Lalpha vs C_L at each height of a sweep made with
    ``with_hs=True`` (free-air rows are skipped)."""
    fig, axes = _figure(1, size=(7.0, 4.8))
    ax = axes[0, 0]
    for i, z in enumerate(sweep.z):
        if not np.isfinite(z):
            continue
        ax.plot(sweep.CL[i], sweep.HS[i], marker="o", ms=3, label=_label(z))
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axvline(1.3, color="0.5", ls=":", lw=1.0, label=r"paper: HS > 0 above $C_L \approx 1.3$")
    ax.set_xlabel(r"$C_L$ [-]")
    ax.set_ylabel("HS [-]  (> 0: unstable in height)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Static height stability vs lift coefficient (Eq. 4, vortex lattice)"
                 f"{' - ' + title_note if title_note else ''}", fontsize=10)
    fig.tight_layout()
    return fig


def plot_spanwise_loading(solutions: Mapping[str, object], *, surface: str | None = None,
                          title_note: str = ""):
    """c c_l / c_ref across the span of ``surface`` (default: the first surface, the wing) for
    each labelled VLMSolution."""
    fig, axes = _figure(1, size=(8.0, 4.6))
    ax = axes[0, 0]
    if surface is None:
        surface = next(iter(next(iter(solutions.values())).span_y))
    for label, sol in solutions.items():
        y = np.asarray(sol.span_y[surface])
        ax.plot(y, sol.span_ccl[surface], marker=".", ms=3,
                label=f"{label}: $C_L$ = {sol.CL:.3f}, α = {math.degrees(sol.alpha):.2f}°")
    ax.set_xlabel("spanwise position y [m]")
    ax.set_ylabel(r"$c\,c_l / \bar c$ [-]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Spanwise loading of the {surface} in and out of ground effect"
                 f"{' - ' + title_note if title_note else ''}", fontsize=10)
    fig.tight_layout()
    return fig


def plot_table_comparison(comparison: Mapping[str, Mapping[str, list]], *, CL_0: float = 1.8,
                          title_note: str = ""):
    """Each derivative vs z: vortex lattice (trimmed at ``CL_0``) and paper Table A1 (at
    C_L0 = 1.8), from :func:`groundeffect.derivatives.vlm_table.compare_with_paper`."""
    names = list(comparison)
    ncols = 3
    nrows = int(math.ceil(len(names) / ncols))
    fig, axes = _figure(ncols, nrows, size=(12.0, 3.0 * nrows))
    for k, name in enumerate(names):
        ax = axes[k // ncols, k % ncols]
        d = comparison[name]
        # the vortex lattice at the heights it was computed at: never extrapolated
        ax.semilogx(d.get("vlm_z", d["z"]), d.get("vlm_own", d["vlm"]), "o-",
                    label="vortex lattice")
        ax.semilogx(d["z"], d["paper"], "s--", label="paper Table A1")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_title(_NAMES_TEX.get(name, name), fontsize=10)
        ax.set_xlabel("z = H/c̄ [-]")
        ax.grid(True, alpha=0.3, which="both")
        if k == 0:
            ax.legend(fontsize=8)
    for k in range(len(names), nrows * ncols):
        axes[k // ncols, k % ncols].set_visible(False)
    fig.suptitle(f"Derivatives: vortex lattice at C_L0 = {CL_0:g} beside the paper's Table A1 "
                 "(C_L0 = 1.8)"
                 f"{' - ' + title_note if title_note else ''}")
    fig.tight_layout()
    return fig


#: Controls of the Fig. 4 sweep, for titles and captions.
FIG4_CONTROLS = "flaps and elevator fixed at the free-air trim"


def vlm_figures(data, *, wing: str, CL_0: float, claims: Sequence[Claim] = ()
                ) -> tuple[FigureOutput, ...]:
    """The vortex-lattice figures of ``derivatives --plot`` and of the report, with captions,
    from :func:`groundeffect.derivatives.vlm_table.figure_data` (``data``); ``wing`` names the
    surface of the spanwise loading, ``CL_0`` the trimmed lift of the comparison."""
    zs = [f"{z:g}" for z in data.sweep.z if np.isfinite(z)]
    heights = "in free air" + (f" and at z = {', '.join(zs)}" if zs else "")
    free_label, low_label = list(data.loading)[:2]
    figs = [
        FigureOutput("fig04_vlm_lift_moment", 4, "Lift and pitching moment vs angle of attack "
                     "and height (vortex lattice)", plot_fig4(data.sweep, title_note=FIG4_CONTROLS),
                     shows=f"C_L and C_m about the c.g. of the configuration's geometry against "
                           f"alpha {heights}, {FIG4_CONTROLS}.",
                     checks="Fig. 4: the lift and moment curves shift as the ground nears; "
                            + verdicts(claims, ("vlm_hs_positive_near_ground",))),
        FigureOutput("fig04b_vlm_hs_vs_cl", 4, "Static height stability vs lift coefficient "
                     "(vortex lattice)", plot_hs_vs_cl(data.sweep, title_note=FIG4_CONTROLS),
                     shows="HS (Eq. 4, local central differences of the lattice solution) "
                           "against C_L at each sweep height; HS > 0 is unstable in height.",
                     checks=verdicts(claims, ("hs_crossing_CL_1p3",))),
        FigureOutput("vlm_spanwise_loading", None, "Spanwise loading in and out of ground "
                     "effect", plot_spanwise_loading(data.loading, surface=wing),
                     shows=f"c c_l / c_bar of the {wing} across the span at the trimmed C_L0: "
                           f"{free_label} and {low_label}.",
                     checks="Not a figure of the paper: it shows the reduced induced angle near "
                            "the ground behind the finite-wing effects the paper discusses "
                            "after Eq. 7; " + verdicts(claims, ("finite_wing_induced_angle",
                                                                "tail_downwash_drop"))),
    ]
    if data.comparison is not None:
        figs.append(FigureOutput(
            "tableA1_vlm_vs_paper", None, "Derivatives vs height: vortex lattice beside Table "
            "A1", plot_table_comparison(data.comparison, CL_0=CL_0),
            shows="Each derivative of Table A1 against z, the paper's values and the vortex "
                  "lattice's on the default geometry (the paper's panel-method geometry is not "
                  "given; ours is documented in docs/paper_aircraft.md).",
            checks=verdicts(claims, ("vlm_trends",))))
    return tuple(figs)
