"""JSBSim export without JSBSim: the files, the round trip of the height tables through the XML,
the unit conversions and the all-or-nothing write."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from groundeffect.errors import InputError


@pytest.fixture(scope="module")
def export(paper_aircraft):
    from groundeffect.export.jsbsim import build_jsbsim_export

    return build_jsbsim_export(paper_aircraft, paper_aircraft.derivatives, name="paper_aircraft")


def _aircraft_root(export):
    return ET.fromstring(export.files[export.aircraft_file])


def test_files_are_the_jsbsim_folder_and_parse_as_xml(export):
    names = set(export.files)
    assert names == {"aircraft/paper_aircraft/paper_aircraft.xml",
                     "aircraft/paper_aircraft/flare_entry.xml",
                     "aircraft/paper_aircraft/flare_entry_free_air.xml",
                     "aircraft/paper_aircraft/flat_earth.xml",
                     "aircraft/paper_aircraft/paper_aircraft-set.xml"}
    roots = {k: ET.fromstring(v).tag for k, v in export.files.items()}
    assert roots["aircraft/paper_aircraft/paper_aircraft.xml"] == "fdm_config"
    assert roots["aircraft/paper_aircraft/flare_entry.xml"] == "initialize"
    assert roots["aircraft/paper_aircraft/flat_earth.xml"] == "planet"
    root = _aircraft_root(export)
    for section in ("metrics", "mass_balance", "ground_reactions", "external_reactions",
                    "flight_control", "aerodynamics"):
        assert root.find(section) is not None, section
    text = root.find("fileheader/description").text
    assert "NOT MODELLED" in text and "MODELLED" in text and "symmetric" in text


def test_height_tables_round_trip_equal_the_derivative_table(export, paper_aircraft):
    """Parse the XML back: at the table's own heights (all breakpoints) the exported slopes
    equal Table A1's numbers; the top of the trim line is the table's free-air trim."""
    from groundeffect.export.jsbsim import read_height_tables

    table = paper_aircraft.derivatives
    z, tabs = read_height_tables(export.files[export.aircraft_file])
    for zk in table.z:
        k = int(np.argmin(abs(z - zk)))
        assert z[k] == pytest.approx(zk, rel=1e-15)
        for name in ("CL_alpha", "CD_alpha", "Cm_alpha", "Cm_alphadot", "Cm_q"):
            expected = float(table.columns[name][list(table.z).index(zk)])
            assert tabs[name][k] == pytest.approx(expected, rel=1e-12, abs=1e-14), (name, zk)
        assert tabs["CL_0"][k] == pytest.approx(1.8, rel=1e-12)
    # free air (z_max = 10): trim at alpha_ref = 0, C_D0 of the configuration, C_m0 = 0
    assert tabs["alpha_0"][-1] == pytest.approx(0.0, abs=1e-15)
    assert tabs["CD_0"][-1] == pytest.approx(paper_aircraft.parameters.CD_0, rel=1e-12)
    assert tabs["Cm_0"][-1] == pytest.approx(0.0, abs=1e-15)


def test_trim_line_tables_follow_its_differential_equation(export, paper_aircraft):
    """A separate path: d alpha_0/dz = -C_Lz/C_Lalpha and d C_m0/dz = C_malpha d alpha_0/dz +
    C_mz (Table A1 has a constant C_L0) from the table, against finite differences of the
    exported tables at mid-intervals (second order on the fine grid)."""
    table = paper_aircraft.derivatives
    z, t = export.z, export.tables
    zm = np.sqrt(z[1:] * z[:-1])
    dalpha = np.diff(t["alpha_0"]) / np.diff(z)
    dCm = np.diff(t["Cm_0"]) / np.diff(z)
    CLz, CLa = table.value("CL_z", zm), table.value("CL_alpha", zm)
    Cmz, Cma = table.value("Cm_z", zm), table.value("Cm_alpha", zm)
    expected_alpha = -CLz / CLa
    assert np.allclose(dalpha, expected_alpha, rtol=2e-3, atol=2e-6)
    assert np.allclose(dCm, Cma * expected_alpha + Cmz, rtol=2e-3, atol=2e-6)


def test_tables_between_breakpoints_match_the_model_linearly(export, paper_aircraft):
    """JSBSim interpolates linearly in z: at mid-points the error against our (cubic) model is
    what the fine grid allows, far below the differences ground effect makes."""
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.export.jsbsim import sample_height_tables

    model = build_coefficient_model(paper_aircraft.derivatives)
    z = export.z
    zm = 0.5 * (z[1:] + z[:-1])
    exact = sample_height_tables(model, zm)
    for name, values in export.tables.items():
        lin = np.interp(zm, z, values)
        scale = max(np.ptp(values), 1e-3 * max(abs(values).max(), 1e-12))
        assert np.max(np.abs(lin - exact[name])) < 1e-4 * scale + 1e-12, name


def test_mass_inertia_and_units_are_ours(export, paper_aircraft):
    """m = W/g, I_yy = m (c_bar/l_y)^2, wing area and chord, in JSBSim's units."""
    from groundeffect.export.jsbsim import FT, JSBSIM_SLUG_TO_LB, SLUG

    p = paper_aircraft.parameters
    root = _aircraft_root(export)
    S = float(root.find("metrics/wingarea").text) * FT ** 2
    assert S == pytest.approx(250.0, rel=1e-14)
    assert float(root.find("metrics/chord").text) * FT == pytest.approx(5.0, rel=1e-14)
    assert float(root.find("metrics/wingspan").text) * FT == pytest.approx(50.0, rel=1e-14)
    m = float(root.find("mass_balance/emptywt").text) / JSBSIM_SLUG_TO_LB * SLUG
    assert m * p.g == pytest.approx(p.wing_loading * S, rel=1e-13)
    Iyy = float(root.find("mass_balance/iyy").text) * SLUG * FT ** 2
    # mu l_y^2 / t_n^2 = W c_bar / I_yy: the pitch equation A3 in SI
    assert m * p.g * p.c_bar / Iyy == pytest.approx(p.mu * p.l_y ** 2 / p.t_n ** 2, rel=1e-12)
    assert float(root.find("mass_balance/ixz").text) == 0.0
    # the aerodynamic reference point is the c.g. (no moment transfer)
    rp = [float(root.find(f"metrics/location[@name='AERORP']/{a}").text) for a in "xyz"]
    cg = [float(root.find(f"mass_balance/location[@name='CG']/{a}").text) for a in "xyz"]
    assert rp == cg
    assert cg[0] / 12 * FT == pytest.approx(paper_aircraft.geometry.x_cg, rel=1e-14)


def test_no_lateral_axes(export):
    axes = {a.get("name") for a in _aircraft_root(export).iter("axis")}
    assert axes == {"LIFT", "DRAG", "PITCH"}


def test_planet_has_our_gravity_and_no_rotation(export, paper_aircraft):
    from groundeffect.export.jsbsim import FT

    root = ET.fromstring(export.files["aircraft/paper_aircraft/flat_earth.xml"])
    R = float(root.find("semimajor_axis").text)
    assert float(root.find("semiminor_axis").text) == R
    assert float(root.find("rotation_rate").text) == 0.0 and float(root.find("J2").text) == 0.0
    assert float(root.find("GM").text) / R ** 2 * FT == pytest.approx(paper_aircraft.parameters.g,
                                                                     rel=1e-14)


def test_entry_is_our_trimmed_flare_entry(export, paper_aircraft):
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.export.jsbsim import FT
    from groundeffect.simulation.flare import FlareInputs, trim_entry

    p = paper_aircraft.parameters
    e = trim_entry(FlareInputs(parameters=p,
                               model=build_coefficient_model(paper_aircraft.derivatives)))
    root = ET.fromstring(export.files["aircraft/paper_aircraft/flare_entry.xml"])
    assert float(root.find("altitudeAGL").text) * FT == pytest.approx(e.x0[4] * p.c_bar,
                                                                      rel=1e-14)
    assert float(root.find("vt").text) * FT == pytest.approx(e.x0[0] * p.v_n, rel=1e-14)
    assert float(root.find("gamma").text) == pytest.approx(-math.radians(3.0), rel=1e-14)
    assert float(root.find("theta").text) == pytest.approx(e.x0[2], rel=1e-14)


def test_write_folder_is_all_or_nothing(export, tmp_path, monkeypatch):
    from groundeffect.export import jsbsim as mod

    files = mod.write_jsbsim_folder(export, tmp_path / "out")
    assert [f.read_text() for f in files] == list(export.files.values())
    # a failure while writing the third file leaves no new file and no temporary behind
    calls = {"n": 0}
    real = type(tmp_path).write_text

    def failing(self, *a, **k):
        calls["n"] += 1
        if calls["n"] == 3:
            raise OSError("disk full")
        return real(self, *a, **k)

    monkeypatch.setattr(type(tmp_path), "write_text", failing)
    with pytest.raises(OSError):
        mod.write_jsbsim_folder(export, tmp_path / "fresh")
    assert not (tmp_path / "fresh").exists()


def test_bad_name_and_heights_are_input_errors(paper_aircraft):
    from groundeffect.export.jsbsim import build_jsbsim_export

    with pytest.raises(InputError, match="name"):
        build_jsbsim_export(paper_aircraft, paper_aircraft.derivatives, name="../evil")
    with pytest.raises(InputError, match="n_heights"):
        build_jsbsim_export(paper_aircraft, paper_aircraft.derivatives, name="a", n_heights=1)


def test_without_geometry_the_cg_is_the_quarter_chord(paper_aircraft):
    """A configuration with a derivative table but no geometry: the c.g. (and reference point)
    go to the quarter chord of a root at x = 0, and the name to a generic one."""
    import dataclasses

    from groundeffect.export.jsbsim import FT, build_jsbsim_export, default_name

    bare = dataclasses.replace(paper_aircraft, geometry=None, source=None)
    e = build_jsbsim_export(bare, bare.derivatives, name=default_name(bare))
    assert e.name == "groundeffect_aircraft"
    root = ET.fromstring(e.files[e.aircraft_file])
    x = float(root.find("mass_balance/location[@name='CG']/x").text) / 12 * FT
    assert x == pytest.approx(0.25 * paper_aircraft.parameters.c_bar, rel=1e-14)
