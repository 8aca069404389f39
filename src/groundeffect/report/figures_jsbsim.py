"""Figures of the JSBSim export: the exported height tables (as JSBSim-style ground-effect
factors against H/c_bar and h/b) and a flight in JSBSim against our simulation. Plot functions
take results and draw; they never compute a model or fly."""

from __future__ import annotations

import numpy as np

_FACTORS = (("CL_alpha", r"$C_{L\alpha}$"), ("CD_0", r"$C_{D0}$ (trim line)"),
            ("CD_alpha", r"$C_{D\alpha}$"), ("Cm_alpha", r"$C_{m\alpha}$"),
            ("Cm_alphadot", r"$C_{m\dot\alpha}$"), ("Cm_q", r"$C_{mq}$"))


def plot_jsbsim_tables(export, *, b_over_c: float, table=None):
    """Four panels against z = H/c_bar (log axis, h/b on top): height factors k(z) = X(z) /
    X(z_max) of the slopes and the trim-line drag, the trim line alpha_0(z) [deg], C_m0(z), and
    lift and drag at a fixed alpha over their free-air values (JSBSim's kCLge, kCDge).
    ``table``: a DerivativeTable whose own heights are marked and whose own slopes are drawn as
    dots on the factors. Returns the matplotlib Figure."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    z, tab = export.z, export.tables
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    ax = axes[0, 0]
    for key, label in _FACTORS:
        ref = tab[key][-1]
        if ref != 0:
            line, = ax.plot(z, tab[key] / ref, label=label)
            if table is not None and key in table.columns and key != "CD_0":
                col = np.asarray(table.columns[key], dtype=float)   # the table's own numbers
                ax.plot(table.z, col / col[-1], "o", ms=4, color=line.get_color())
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set_ylabel(r"factor $k(z) = X(z)/X(z_{max})$")
    ax.legend(fontsize=8, ncol=2)
    panels = ((axes[0, 1], np.degrees(tab["alpha_0"]), r"trim line $\alpha_0$ [deg]"),
              (axes[1, 0], tab["Cm_0"], r"$C_{m0}$ on the trim line (elevator trims it)"))
    for a, y, label in panels:
        a.plot(z, y, color="tab:blue")
        a.set_ylabel(label)
    # JSBSim's kCLge / kCDge: lift and drag at a fixed angle of attack (alpha = 0 of the tables,
    # the free-air trim) relative to free air.
    ax = axes[1, 1]
    for coef, label in (("CL", r"$k_{CL}$"), ("CD", r"$k_{CD}$")):
        at_ref = tab[f"{coef}_0"] - tab[f"{coef}_alpha"] * tab["alpha_0"]
        ax.plot(z, at_ref / at_ref[-1], label=label)
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set_ylabel(r"lift, drag at fixed $\alpha$ / free air")
    ax.legend(fontsize=8)
    for a in axes.flat:
        a.set_xscale("log")
        a.grid(True, which="both", alpha=0.3)
        if table is not None:
            for zk in np.asarray(table.z, dtype=float):
                a.axvline(zk, color="0.8", lw=0.6, zorder=0)
    for a in axes[1]:
        a.set_xlabel(r"$z = H/\bar c$ of the c.g.")
    for a in axes[0]:
        top = a.secondary_xaxis("top", functions=(lambda x: x / b_over_c,
                                                  lambda x: x * b_over_c))
        top.set_xlabel("h/b")
    fig.suptitle(f"JSBSim export '{export.name}': {z.size} breakpoints, linear between them")
    fig.tight_layout()
    return fig


def plot_jsbsim_comparison(ours, jsbsim_run, *, title: str = "Flare: JSBSim against ours"):
    """Height, speed and pitch attitude vs time of our FlareResult ``ours`` and a JSBSimRun,
    with their difference on a second axis. Returns the matplotlib Figure."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    g, h = ours.history, jsbsim_run.history
    t_end = min(g.t[-1], h.t[-1])
    tt = g.t[g.t <= t_end]
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    rows = (("H", 1.0, "H [m]"), ("V", 1.0, "V [m/s]"), ("theta", 180 / np.pi, r"$\theta$ [deg]"))
    for ax, (key, scale, label) in zip(axes, rows):
        ax.plot(g.t, getattr(g, key) * scale, color="tab:blue", label="groundeffect")
        ax.plot(h.t, getattr(h, key) * scale, color="tab:red", ls="--", label="JSBSim")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
        d = ax.twinx()
        diff = (np.interp(tt, h.t, getattr(h, key)) - np.interp(tt, g.t, getattr(g, key))) * scale
        d.plot(tt, diff, color="0.4", lw=0.8)
        d.set_ylabel("JSBSim - ours", color="0.4")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig
