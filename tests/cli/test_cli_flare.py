"""Command line: groundeffect flare (JSON keys, files written whole, bad input exits 2)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

KEYS = ("touchdown_time_s", "touchdown_distance_m", "sink_rate_m_s", "pitch_deg")


def test_flare_json_keys_and_values(run_cli, paper_aircraft):
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.law import FlareLaw
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    code, out, err = run_cli("flare", "--json", "--gain", "0.05", "--Tv", "1.5")
    assert code == 0, err
    data = json.loads(out)
    for key in KEYS + ("ideal", "status", "message"):
        assert key in data, key
    assert set(KEYS) <= set(data["ideal"])
    r = simulate_flare(FlareInputs(parameters=paper_aircraft.parameters,
                                   model=build_coefficient_model(paper_aircraft.derivatives),
                                   law=FlareLaw(V_R=0.05, T_v=1.5)))
    assert data["status"] == "touchdown"
    assert data["touchdown_time_s"] == pytest.approx(r.touchdown.time, rel=1e-12)
    assert data["pitch_deg"] == pytest.approx(math.degrees(r.touchdown.pitch), rel=1e-12)
    assert data["ideal"]["sink_rate_m_s"] == pytest.approx(0.6, rel=1e-12)


def test_no_ground_effect_and_glide_flags(run_cli, paper_aircraft):
    code, out, _ = run_cli("flare", "--json", "--no-ground-effect", "--glide-deg", "2.5",
                           "--touchdown-height", "4")
    assert code == 0
    data = json.loads(out)
    V0 = paper_aircraft.parameters.V_0
    assert data["entry_height_m"] == pytest.approx(5.0 * V0 * math.sin(math.radians(2.5)))
    assert data["ideal"]["touchdown_time_s"] == pytest.approx(
        5.0 * math.log(data["entry_height_m"] / 4.0))
    assert data["ground_effect"] is False


def test_no_touchdown_is_reported_not_raised(run_cli):
    code, out, err = run_cli("flare", "--json", "--t-max", "1")
    assert code == 0, err
    data = json.loads(out)
    assert data["status"] == "no_touchdown" and data["touchdown_time_s"] is None


def test_out_writes_csv_png_svg(run_cli, tmp_path):
    folder = tmp_path / "run"
    code, out, err = run_cli("flare", "--out", str(folder), "--json")
    assert code == 0, err
    data = json.loads(out)
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["flare.png", "flare.svg", "flare_history.csv"]  # no temporary leftovers
    arr = np.loadtxt(folder / "flare_history.csv", delimiter=",", skiprows=1)
    header = (folder / "flare_history.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["t_s", "x_m", "H_m"]
    assert arr[-1, 0] == pytest.approx(data["touchdown_time_s"], rel=1e-9)
    assert arr[-1, 2] == pytest.approx(3.0, rel=1e-8)
    assert (folder / "flare.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in (folder / "flare.svg").read_text()[:2000]


def test_user_config(run_cli, tmp_path):
    from groundeffect.config import default_config_path

    text = default_config_path().read_text().replace("wing_loading_N_m2 = 5000.0",
                                                     "wing_loading_N_m2 = 4000.0")
    cfg = tmp_path / "light.toml"
    cfg.write_text(text)
    code, out, err = run_cli("flare", "--config", str(cfg), "--json")
    assert code == 0, err
    V0 = math.sqrt(4000.0 / (0.5 * 1.25)) / math.sqrt(1.8)
    assert json.loads(out)["entry_height_m"] == pytest.approx(5 * V0 * math.sin(math.radians(3)))


@pytest.mark.parametrize("args, needle", [
    (("--gain", "-0.01"), "--gain = -0.01 rad/s^2/m is outside"),
    (("--Tv", "-2"), "--Tv = -2 s is outside"),
    (("--gain", "nan"), "--gain must be a finite number"),
    (("--Tv", "inf"), "--Tv must be a finite number"),
    (("--glide-deg", "0"), "--glide-deg = "),
    (("--glide-deg", "-3"), "--glide-deg = "),
    (("--glide-deg", "nan"), "--glide-deg must be a finite number"),
    (("--touchdown-height", "20"), "touchdown height 20 m is not below the flare entry height"),
    (("--touchdown-height", "nan"), "--touchdown-height must be a finite number"),
    (("--touchdown-height", "1"), "below the derivative table's lowest height"),
    (("--gain", "abc"), "--gain"),
    (("--config", "/nonexistent.toml"), "no such configuration file"),
])
def test_bad_input_exits_2_with_one_line(run_cli, tmp_path, args, needle):
    code, out, err = run_cli("flare", *args, "--out", str(tmp_path / "o"))
    assert code == 2, (out, err)
    assert err.count("\n") == 1 and needle in err, err
    assert not (tmp_path / "o").exists() or not any(Path(tmp_path / "o").iterdir())


def test_human_output_and_options(run_cli):
    code, out, err = run_cli("flare", "--constant-thrust", "--entry-height", "15")
    assert code == 0, err
    assert "status: touchdown" in out and "entry H0 = 15.00 m" in out
    lines = {ln.split()[0]: ln.split()[1:] for ln in out.splitlines()
             if ln.startswith(("controlled", "ideal"))}
    assert float(lines["ideal"][0]) == pytest.approx(5.0 * math.log(15.0 / 3.0), abs=1e-3)
    code, out, _ = run_cli("flare", "--json", "--constant-thrust")
    assert json.loads(out)["throttle"] == "constant"
