"""``derivatives --source vlm --plot DIR``: the report's vortex-lattice figures, drawn by the
same function from the same figure data."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")


def test_plot_writes_the_reports_vlm_figures(run_cli, tmp_path, monkeypatch):
    import groundeffect.report.figures_vlm as F

    built = []
    real = F.vlm_figures

    def spy(data, **kw):
        figs = real(data, **kw)
        built.append((data, [f.key for f in figs]))
        return figs

    monkeypatch.setattr(F, "vlm_figures", spy)
    import matplotlib.pyplot as plt

    open_before = set(plt.get_fignums())
    out = tmp_path / "plots"
    code, stdout, err = run_cli("derivatives", "--source", "vlm", "--heights", "10,1",
                                "--plot", str(out))
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == [
        "fig4_vlm.png", "hs_vs_cl_vlm.png", "spanwise_loading_vlm.png", "table_A1_vs_vlm.png"]
    for p in out.iterdir():
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    (data, keys), = built
    assert keys == ["fig04_vlm_lift_moment", "fig04b_vlm_hs_vs_cl", "vlm_spanwise_loading",
                    "tableA1_vlm_vs_paper"]
    # the report's sweep: free air and z = 2, 1, 0.5, alpha -4..12 deg, HS at every height
    assert data.sweep.z[0] != data.sweep.z[0] and data.sweep.z[1:].tolist() == [2.0, 1.0, 0.5]
    assert (data.sweep.HS[1:] == data.sweep.HS[1:]).all()
    assert set(plt.get_fignums()) <= open_before  # the command closes the figures it drew
