"""The airfoil and streamlines commands: contract keys, agreement with the library, errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from groundeffect.aero2d.section import solve_section
from groundeffect.geometry.airfoil import load_section


def test_airfoil_json_keys_and_values_match_the_library(run_cli):
    code, out, err = run_cli("airfoil", "naca2412", "--alpha-deg", "-2:6:4", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["alpha_deg"] == [-2.0, 2.0, 6.0]
    assert data["height_over_chord"] is None
    lib = solve_section(load_section("naca2412"), np.radians([-2.0, 2.0, 6.0]))
    np.testing.assert_allclose(data["CL"], lib.CL, rtol=1e-12)
    np.testing.assert_allclose(data["Cm_c4"], lib.Cm_c4, rtol=1e-12)


def test_airfoil_in_ground_effect_with_pivot_and_panels(run_cli, tmp_path):
    code, out, err = run_cli("airfoil", "clarky", "--alpha-deg", "4", "--height-over-chord",
                             "0.2", "--pivot", "0.5", "--panels", "120", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["height_over_chord"] == 0.2 and data["panels"] == 120
    lib = solve_section(load_section("clarky"), np.radians(4.0), h_over_c=0.2,
                        pivot=0.5, n_panels=120)
    assert data["CL"][0] == pytest.approx(lib.CL[0], rel=1e-12)
    # The ram effect at this condition: more lift than in free air.
    free = json.loads(run_cli("airfoil", "clarky", "--alpha-deg", "4", "--json")[1])
    assert data["CL"][0] > free["CL"][0]


def test_airfoil_reads_a_dat_file_and_prints_a_table(run_cli, tmp_path):
    af = load_section("naca0012")
    path = tmp_path / "foil.dat"
    path.write_text("my foil\n" + "\n".join(f"{x:.8f} {z:.8f}" for x, z in zip(af.x, af.z)))
    code, out, err = run_cli("airfoil", str(path), "--alpha-deg", "0:2:1")
    assert code == 0, err
    rows = [line.split() for line in out.splitlines()[2:]]
    assert [float(r[0]) for r in rows] == [0.0, 1.0, 2.0]
    assert float(rows[0][1]) == pytest.approx(0.0, abs=1e-5)


@pytest.mark.parametrize("args, fragment", [
    (("clarky", "--alpha-deg", "8", "--height-over-chord", "0.05"), "reaches the ground"),
    (("clarky", "--alpha-deg", "1:0:1"), "step must be nonzero"),
    (("clarky", "--alpha-deg", "abc"), "must be a number"),
    (("clarky", "--alpha-deg", "2", "--panels", "7"), "even integer"),
    (("clarky", "--alpha-deg", "2", "--height-over-chord", "-1"), "--height-over-chord = -1 is outside"),
    (("clarky", "--alpha-deg", "2", "--height-over-chord", "inf"), "--height-over-chord must be a finite number"),
    (("nosuchfoil", "--alpha-deg", "2"), "unknown section"),
    (("missing.dat", "--alpha-deg", "2"), "no such airfoil file"),
])
def test_airfoil_bad_input_exits_2_with_one_line(run_cli, args, fragment):
    code, out, err = run_cli("airfoil", *args)
    assert code == 2
    assert fragment in err and len(err.strip().splitlines()) == 1


def test_malformed_dat_file_names_file_and_line(run_cli, tmp_path):
    path = tmp_path / "bad.dat"
    path.write_text("bad\n1 0\n0.5 0.1\nx y\n")
    code, _, err = run_cli("airfoil", str(path), "--alpha-deg", "2")
    assert code == 2 and "bad.dat, line 4" in err


def test_streamlines_writes_a_png(run_cli, tmp_path):
    out = tmp_path / "s.png"
    code, _, err = run_cli("streamlines", "naca2412", "--alpha-deg", "4",
                           "--height-over-chord", "0.3", "--panels", "60", "--out", str(out))
    assert code == 0, err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, _, err = run_cli("streamlines", "naca2412", "--alpha-deg", "4", "--out",
                           str(tmp_path / "s.txt"))
    assert code == 2 and ".png" in err
    assert not (tmp_path / "s.txt").exists()
    # far above the ground the one-scale window (ground to section) shows nothing: refused
    code, _, err = run_cli("streamlines", "naca2412", "--alpha-deg", "4",
                           "--height-over-chord", "1e6", "--out", str(tmp_path / "far.png"))
    assert code == 2 and "h/c must be at most 2" in err and "omit the option" in err
    assert not (tmp_path / "far.png").exists()


def test_airfoil_derivatives_match_the_library_and_equation_4(run_cli):
    from groundeffect.aero2d.section import section_derivatives

    code, out, err = run_cli("airfoil", "clarky", "--alpha-deg", "3", "--height-over-chord",
                             "0.3", "--derivatives", "--moment-ref", "0.1", "--panels", "100",
                             "--json")
    assert code == 0, err
    data = json.loads(out)
    d = section_derivatives(load_section("clarky"), np.radians(3.0), h_over_c=0.3,
                            n_panels=100, moment_reference=(0.1, 0.0))
    for key in ("CL_alpha", "CL_z", "Cm_alpha", "Cm_z", "HS"):
        assert data[key][0] == pytest.approx(getattr(d, key), rel=1e-12)
    assert data["HS"][0] == pytest.approx(
        data["CL_z"][0] - data["Cm_z"][0] / data["Cm_alpha"][0] * data["CL_alpha"][0])


def test_streamlines_in_free_air(run_cli, tmp_path):
    out = tmp_path / "free.svg"
    code, _, err = run_cli("streamlines", "naca0012", "--alpha-deg", "3", "--panels", "40",
                           "--out", str(out))
    assert code == 0, err
    assert out.read_text().lstrip().startswith("<?xml")
