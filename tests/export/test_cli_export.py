"""Command line: groundeffect export jsbsim and fly-jsbsim (files, JSON keys, exit 2 on bad
input with nothing written, the install hint when jsbsim is missing)."""

import json
import sys

import numpy as np
import pytest


def test_export_writes_the_folder_and_json(run_cli, tmp_path):
    out = tmp_path / "jsb"
    code, stdout, err = run_cli("export", "jsbsim", "--out", str(out), "--json")
    assert code == 0, err
    data = json.loads(stdout)
    for key in ("name", "folder", "files", "source", "n_heights", "entry_height_m",
                "touchdown_height_m", "elevator_authority_dCm", "mass_kg", "I_yy_kg_m2"):
        assert key in data, key
    assert data["name"] == "paper_aircraft"
    assert sorted(p.name for p in (out / "aircraft" / "paper_aircraft").iterdir()) == [
        "flare_entry.xml", "flare_entry_free_air.xml", "flat_earth.xml", "paper_aircraft-set.xml", "paper_aircraft.xml"]
    assert data["mass_kg"] == pytest.approx(5000.0 * 250.0 / 9.80665, rel=1e-12)


def test_export_with_plot_and_positional_config(run_cli, tmp_path):
    from groundeffect.config import default_config_path

    out = tmp_path / "jsb"
    code, stdout, err = run_cli("export", "jsbsim", str(default_config_path()), "--out",
                                str(out), "--name", "ge_test", "--plot", str(out / "t.png"),
                                "--n-heights", "41")
    assert code == 0, err
    assert (out / "t.png").stat().st_size > 1000
    assert (out / "aircraft" / "ge_test" / "ge_test.xml").is_file()
    assert "wrote" in stdout


@pytest.mark.parametrize("args, needle", [
    (("--source", "bogus"), "bogus"),
    (("--gain", "-1"), "gain V_R"),
    (("--Tv", "nan"), "T_v"),
    (("--touchdown-height", "30"), "touchdown height"),
    (("--name", "../x"), "name"),
    (("--n-heights", "1"), "--n-heights"),
    (("--glide-deg", "0"), "glide angle"),
    (("--glide-deg", "45"), "glide angle"),
])
def test_export_bad_input_exits_2_and_writes_nothing(run_cli, tmp_path, args, needle):
    out = tmp_path / "jsb"
    code, stdout, err = run_cli("export", "jsbsim", "--out", str(out), *args)
    assert code == 2
    assert needle in err and "Traceback" not in err and err.count("\n") == 1
    assert not (out / "aircraft").exists()


def test_export_needs_out_and_refuses_a_file(run_cli, tmp_path):
    code, _, err = run_cli("export", "jsbsim")
    assert code == 2 and "--out" in err
    f = tmp_path / "file"
    f.write_text("x")
    code, _, err = run_cli("export", "jsbsim", "--out", str(f))
    assert code == 2 and "is a file" in err


def test_fly_jsbsim_csv_and_json(run_cli, tmp_path):
    pytest.importorskip("jsbsim", reason="JSBSim is the optional peer")
    out = tmp_path / "jsb"
    assert run_cli("export", "jsbsim", "--out", str(out))[0] == 0
    code, stdout, err = run_cli("fly-jsbsim", str(out))
    assert code == 0, err
    lines = stdout.strip().splitlines()
    assert lines[0].startswith("t_s,x_m,H_m,H_dot_m_per_s,V_m_per_s")
    table = np.array([[float(v) for v in row.split(",")] for row in lines[1:]])
    assert table[0, 2] == pytest.approx(17.4453, abs=1e-3)       # entry height
    assert table[-1, 2] == pytest.approx(3.0, abs=1e-9)           # ends at touchdown
    code, stdout, err = run_cli("fly-jsbsim", str(out), "--json", "--open-loop",
                                "--no-ground-effect")
    assert code == 0, err
    data = json.loads(stdout)
    for key in ("touchdown_time_s", "touchdown_distance_m", "sink_rate_m_s", "pitch_deg",
                "status", "history", "dt_s"):
        assert key in data, key
    assert data["flare_law"] is False and data["ground_effect"] is False
    # open loop in free air from the free-air trim: the glide continues, sink rate V0 sin(3 deg)
    assert data["sink_rate_m_s"] == pytest.approx(66.6667 * np.sin(np.radians(3)), rel=1e-3)
    assert len(data["history"]["t_s"]) == len(data["history"]["H_m"]) > 100
    csv = tmp_path / "h.csv"
    code, stdout, err = run_cli("fly-jsbsim", str(out), "--out", str(csv), "--gain", "0.05")
    assert code == 0, err
    assert csv.read_text().startswith("t_s,") and "touchdown" in stdout


def test_fly_jsbsim_bad_input(run_cli, tmp_path):
    pytest.importorskip("jsbsim", reason="JSBSim is the optional peer")
    code, _, err = run_cli("fly-jsbsim", str(tmp_path))
    assert code == 2 and "no exported aircraft" in err
    code, _, err = run_cli("fly-jsbsim", str(tmp_path), "--dt", "1")
    assert code == 2 and "--dt" in err
    code, _, err = run_cli("fly-jsbsim", str(tmp_path), "--name", "nope")
    assert code == 2 and "does not exist" in err


def test_fly_jsbsim_without_jsbsim_says_how_to_install(run_cli, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "jsbsim", None)
    code, stdout, err = run_cli("fly-jsbsim", str(tmp_path))
    assert code == 2 and stdout == ""
    assert "pip install jsbsim" in err and err.count("\n") == 1
