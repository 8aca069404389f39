"""VLM figures draw exactly the results they are given, with units and figure numbers."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from groundeffect.derivatives.vlm_table import sweep_alpha
from groundeffect.report import figures_vlm as F


@pytest.fixture(scope="module")
def small_sweep(paper_aircraft):
    return sweep_alpha(paper_aircraft.geometry, alphas=np.radians([2.0, 6.0]),
                       z=[None, 1.0], with_hs=True)


def test_sweep_matches_single_solves(paper_aircraft, small_sweep):
    from groundeffect.aero3d import solve_vlm

    g = paper_aircraft.geometry
    s = solve_vlm(g, alpha=math.radians(6.0), H=g.c_ref)
    assert small_sweep.CL[1, 1] == s.CL and small_sweep.Cm[1, 1] == s.Cm
    assert np.isnan(small_sweep.z[0]) and np.all(np.isnan(small_sweep.HS[0]))
    assert np.all(np.isfinite(small_sweep.HS[1]))


def test_fig4_plots_the_sweep(small_sweep):
    fig = F.plot_fig4(small_sweep)
    ax_cl, ax_cm = fig.axes
    assert "Fig. 4" in fig._suptitle.get_text()
    assert "[deg]" in ax_cl.get_xlabel() and "C_L" in ax_cl.get_ylabel()
    lines = ax_cl.get_lines()
    assert np.allclose(lines[0].get_xdata(), [2.0, 6.0])
    assert np.allclose(lines[1].get_ydata(), small_sweep.CL[1])
    assert np.allclose([l for l in ax_cm.get_lines() if len(l.get_xdata()) == 2][1].get_ydata(),
                       small_sweep.Cm[1])
    assert [t.get_text() for t in ax_cl.get_legend().get_texts()] == ["free air", "z = H/c̄ = 1"]
    plt.close(fig)


def test_hs_and_loading_and_table(small_sweep, paper_aircraft):
    fig = F.plot_hs_vs_cl(small_sweep)
    line = fig.axes[0].get_lines()[0]
    assert np.allclose(line.get_xdata(), small_sweep.CL[1])
    assert np.allclose(line.get_ydata(), small_sweep.HS[1])
    plt.close(fig)
    from groundeffect.aero3d import solve_vlm

    g = paper_aircraft.geometry
    sol = solve_vlm(g, alpha=0.1, H=None)
    fig = F.plot_spanwise_loading({"free air": sol})
    line = fig.axes[0].get_lines()[0]
    assert np.allclose(line.get_ydata(), sol.span_ccl["wing"])
    assert "[m]" in fig.axes[0].get_xlabel()
    plt.close(fig)
    cmp = {"HS": {"z": [10, 1], "vlm": [0.0, 0.3], "paper": [0.0, 0.16]}}
    fig = F.plot_table_comparison(cmp)
    assert np.allclose(fig.axes[0].get_lines()[1].get_ydata(), [0.0, 0.16])
    assert "Table A1" in fig._suptitle.get_text()
    plt.close(fig)
