"""Figure of the trim and WIG criteria vs height (takes
:func:`groundeffect.craft.criteria.height_criteria`'s result, computes nothing)."""

from __future__ import annotations

import math

import numpy as np


def plot_criteria(criteria, *, title: str = ""):
    """Four panels vs z = H/c_bar (log): trim alpha and elevator; C_L, C_D and L/D; the centres
    x_alpha, x_z and Irodov's margin with HS; the c.g. band (c.g. positions from the MAC leading
    edge both statically stable and stable in height, shaded). Returns the Figure."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    c = sorted(criteria, key=lambda k: k.z)
    z = np.array([k.z for k in c])

    def col(f):
        return np.array([f(k) for k in c], dtype=float)

    fig, axes = plt.subplots(2, 2, figsize=(11.5, 8.0))
    ax = axes[0, 0]
    ax.semilogx(z, np.degrees(col(lambda k: k.alpha_0)), "o-", label="trim alpha [deg]")
    if np.any(np.isfinite(col(lambda k: k.elevator))):
        ax.semilogx(z, np.degrees(col(lambda k: k.elevator)), "s--", label="elevator [deg]")
    ax.set_title("trim")
    ax.legend(fontsize=8)
    ax = axes[0, 1]
    ax.semilogx(z, col(lambda k: k.CL), "o-", label="C_L")
    ax.semilogx(z, 10 * col(lambda k: k.CD), "s-", label="10 C_D")
    ax.semilogx(z, col(lambda k: k.L_over_D) / 10, "^-", label="L/D / 10")
    ax.set_title("lift, drag, lift-to-drag ratio")
    ax.legend(fontsize=8)
    ax = axes[1, 0]
    ax.semilogx(z, col(lambda k: k.x_alpha), "o-", label="x_alpha = -C_malpha/C_Lalpha")
    ax.semilogx(z, col(lambda k: k.x_z), "s-", label="x_z = -C_mz/C_Lz")
    ax.semilogx(z, col(lambda k: k.irodov_margin), "^-", label="Irodov margin x_z - x_alpha")
    ax.semilogx(z, col(lambda k: k.HS), "k.--", label="HS (Eq. 4; < 0 stable)")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_title("centres from the c.g. [c_bar, + aft]")
    ax.legend(fontsize=7.5)
    finite = np.concatenate([col(lambda k: k.x_alpha), col(lambda k: k.HS)])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        span = max(1.0, float(np.max(np.abs(finite))))
        ax.set_ylim(-2.0 * span, 2.0 * span)
    ax = axes[1, 1]
    h_n, h_z, h_cg = col(lambda k: k.h_n), col(lambda k: k.h_z), col(lambda k: k.h_cg)
    ax.semilogx(z, h_n, "o-", label="neutral point h_n")
    ax.semilogx(z, h_z, "s-", label="height centre h_z")
    ax.semilogx(z, h_cg, "k--", label="c.g. h_cg")
    lo = np.nanmin(np.concatenate([h_n, h_cg])) - 0.5 if np.any(np.isfinite(h_n)) else -1.0
    for k, zk in enumerate(z):
        band = c[k].cg_band
        if band is None:
            continue
        left = z[k - 1] if k > 0 else zk / 1.15
        right = z[k + 1] if k + 1 < len(z) else zk * 1.15
        ax.fill_between([math.sqrt(left * zk), math.sqrt(zk * right)], lo, band[1],
                        color="tab:green", alpha=0.2, lw=0)
    ax.fill_between([], [], [], color="tab:green", alpha=0.2,
                    label="c.g. stable statically and in height")
    ax.set_title("c.g. band [c_bar from the MAC leading edge]")
    ax.legend(fontsize=7.5)
    for a in axes.flat:
        a.set_xlabel("z = H/c̄ [-]")
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle(title or "Trim and WIG criteria vs height", fontsize=11.5)
    fig.tight_layout()
    return fig
