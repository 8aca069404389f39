"""TOML geometry tables -> AircraftGeometry: hand-checked values and clear refusals."""

import math

import numpy as np
import pytest

from groundeffect.config import load_aircraft
from groundeffect.config.geometry import check_surfaces_apart, parse_geometry
from groundeffect.errors import ConfigError, GeometryError

BASE = """
[aircraft]
wing_loading_N_m2 = 5000.0
c_bar_m = 5.0
aspect_ratio = 10.0
tail_volume = 1.0
c_bar_over_i_y = 1.0
static_margin = 0.3
[trim]
CL_0 = 1.8
CD_0 = 0.12
"""

GEOM = """
[geometry]
h_cg = 0.4
[wing]
airfoil = "NACA 2412"
n_chord = 6
n_span = 12
sections = [ { y_m = 0.0, chord_m = 6.0, x_le_m = 0.0 },
             { y_m = 20.0, chord_m = 3.0, x_le_m = 1.0, z_le_m = 1.0, twist_deg = -3.0 } ]
[[wing.flaps]]
y_end_m = 14.0
chord_fraction = 0.25
deflection_deg = 20.0
[tail]
x_m = 20.0
z_m = 2.5
incidence_deg = -2.0
sections = [ { y_m = 0.0, chord_m = 3.0, x_le_m = 0.0 }, { y_m = 7.5, chord_m = 3.0, x_le_m = 0.0 } ]
[tail.elevator]
chord_fraction = 0.3
"""


def _load(tmp_path, text):
    p = tmp_path / "ac.toml"
    p.write_text(BASE + text)
    return load_aircraft(p)


def test_tapered_wing_and_tail_hand_computed(tmp_path):
    g = _load(tmp_path, GEOM).geometry
    wing, tail = g.surfaces
    # trapezoid: S = 2 * (6 + 3)/2 * 20 = 180 m^2
    assert wing.area() == pytest.approx(180.0)
    assert g.S_ref == pytest.approx(180.0) and g.b_ref == pytest.approx(40.0)
    # MAC of a linear taper: (2/3) c_r (1 + l + l^2)/(1 + l), l = 0.5 -> 4.6667 m
    lam = 0.5
    mac = 2 / 3 * 6 * (1 + lam + lam**2) / (1 + lam)
    assert g.c_ref == pytest.approx(mac, rel=1e-3)
    # MAC leading edge at y_mac = b/6 (1 + 2 l)/(1 + l) -> x_le = y_mac/20 (linear sweep of 1 m)
    y_mac = 40 / 6 * (1 + 2 * lam) / (1 + lam)
    assert g.x_cg == pytest.approx(y_mac / 20 * 1.0 + 0.4 * mac, rel=1e-3)
    assert wing.sections[1].twist == pytest.approx(math.radians(-3))
    assert wing.sections[1].z_le == 1.0
    assert wing.controls[0].name == "flap" and wing.controls[0].y_end == 14.0
    assert wing.controls[0].deflection == pytest.approx(math.radians(20))
    assert wing.n_chord == 6 and wing.n_span == 12
    # NACA 2412: maximum camber 2 % at 40 % chord
    cam = wing.sections[0].camber
    assert cam.z_over_c.max() == pytest.approx(0.02, abs=2e-4)
    assert cam.x_over_c[np.argmax(cam.z_over_c)] == pytest.approx(0.4, abs=0.03)
    assert tail.sections[0].x_le == 20.0 and tail.sections[0].z_le == 2.5
    assert tail.incidence == pytest.approx(math.radians(-2))
    assert tail.controls[0].name == "elevator" and tail.controls[0].y_end == 7.5


def test_airfoil_file_relative_to_config(tmp_path):
    import shutil
    from groundeffect.geometry.airfoil import builtin_section_path

    shutil.copy(builtin_section_path("clarky"), tmp_path / "myfoil.dat")
    g = _load(tmp_path, GEOM.replace('"NACA 2412"', '"myfoil.dat"')).geometry
    cam = g.wing.sections[0].camber
    assert 0.03 < cam.z_over_c.max() < 0.045  # Clark Y: about 3.5-4 % camber


@pytest.mark.parametrize("old, new, needle", [
    ("chord_m = 3.0, x_le_m = 1.0", "chord_m = 0.0, x_le_m = 1.0",
     "wing.sections[1].chord_m' = 0 m: a chord must be > 0"),
    ("chord_m = 6.0", "chord_m = -6.0", "wing.sections[0].chord_m' = -6"),
    ("y_m = 20.0", "y_m = 0.0", "must increase strictly"),
    ("chord_fraction = 0.25", "chord_fraction = 1.2", "wing.flaps[0].chord_fraction' = 1.2 must be in (0, 1)"),
    ("chord_fraction = 0.3", "chord_fraction = 0.0", "tail.elevator.chord_fraction' = 0 must be in (0, 1)"),
    ("y_end_m = 14.0", "y_end_m = 30.0", "spans y = 0 .. 30 m"),
    ("h_cg = 0.4", "h_cg = 0.4\nx_cg_m = 1.0", "exactly one of 'h_cg'"),
    ("n_chord = 6", "n_chord = 0", "wing.n_chord' must be a whole number >= 1"),
    ("incidence_deg = -2.0", "incidence_deg = nan", "tail.incidence_deg' must be finite"),
    ("deflection_deg = 20.0", "deflection_deg = 120.0",
     "wing.flaps[0].deflection_deg' = 120 deg must be between -90 and 90 deg"),
    ("incidence_deg = -2.0", "incidence_deg = 95.0",
     "tail.incidence_deg' = 95 deg must be between -90 and 90 deg"),
    ('airfoil = "NACA 2412"', 'airfoil = "nosuchfoil"', "wing.sections[0].airfoil' = 'nosuchfoil'"),
    ("[tail.elevator]", "[tail.elevatr]", "unknown key(s) elevatr in [tail]"),
])
def test_bad_geometry_names_file_key_value(tmp_path, old, new, needle):
    assert old in GEOM
    with pytest.raises(ConfigError) as info:
        _load(tmp_path, GEOM.replace(old, new, 1))
    msg = str(info.value)
    assert str(tmp_path / "ac.toml") in msg and needle in msg, msg


def test_tail_inside_wing_refused(tmp_path):
    with pytest.raises(ConfigError, match=r"'tail' lies inside 'wing'.*move the tail aft"):
        _load(tmp_path, GEOM.replace("x_m = 20.0\nz_m = 2.5", "x_m = 1.0\nz_m = 0.2"))
    # the same tail 2.5 m above the wing is a (strange) biplane, not an overlap
    g = _load(tmp_path, GEOM.replace("x_m = 20.0", "x_m = 1.0")).geometry
    assert len(g.surfaces) == 2


def test_unknown_table_refused(tmp_path):
    with pytest.raises(ConfigError, match=r"unknown table\(s\) wnig"):
        _load(tmp_path, GEOM.replace("[wing]", "[wnig]").replace("[[wing.flaps]]", "[[wnig.flaps]]"))


def test_check_surfaces_apart_direct():
    g = parse_geometry({"wing": {"sections": [{"y_m": 0.0, "chord_m": 2.0, "x_le_m": 0.0},
                                              {"y_m": 5.0, "chord_m": 2.0, "x_le_m": 0.0}]},
                        "geometry": {"h_cg": 0.25}})
    with pytest.raises(GeometryError):
        check_surfaces_apart((g.wing, g.wing))


def test_spacing_may_be_avl_parameter(tmp_path):
    """A spacing is a name or AVL's parameter in [-3, 3]; "cosine" on a half span is AVL's -2,
    so the two spellings build the same lattice."""
    from groundeffect.config import load_aircraft
    from groundeffect.config.loader import default_config_path
    from groundeffect.errors import ConfigError
    from groundeffect.geometry.lattice import build_lattice

    text = default_config_path().read_text()
    assert text.count("n_span = 16\n") == 1
    p = tmp_path / "a.toml"
    p.write_text(text.replace("n_span = 16\n", "n_span = 16\nspan_spacing = -2.0\n"))
    a, b = load_aircraft(p).geometry, load_aircraft(None).geometry
    assert a.wing.span_spacing == -2.0
    np.testing.assert_array_equal(build_lattice(a).collocation, build_lattice(b).collocation)
    p.write_text(text.replace("n_span = 16\n", "n_span = 16\nspan_spacing = 3.5\n"))
    with pytest.raises(ConfigError, match=r"span_spacing.*3\.5.*\[-3, 3\]"):
        load_aircraft(p)


def test_fin_and_endplates_tables(tmp_path):
    """[endplates] puts flat vertical plates on the wing tips (the tip height a strip edge);
    [fin] is a vertical surface (not mirrored by default); both reach the lattice."""
    from groundeffect.aero3d import solve_vlm
    from groundeffect.config import load_aircraft
    from groundeffect.config.loader import default_config_path

    text = default_config_path().read_text()
    extra = ("\n[endplates]\nheight_m = 1.0\ndepth_m = 0.5\n\n[fin]\nx_m = 16.0\n"
             "sections = [ { y_m = 0.0, chord_m = 4.0, x_le_m = 0.0, z_le_m = 0.0 },\n"
             "             { y_m = 0.0, chord_m = 3.0, x_le_m = 1.0, z_le_m = 5.0 } ]\n")
    p = tmp_path / "ep.toml"
    p.write_text(text + extra)
    g = load_aircraft(p).geometry
    names = [s.name for s in g.surfaces]
    assert names == ["wing", "tail", "fin", "endplates"]
    ep = g.surfaces[3]
    assert ep.vertical and ep.symmetric
    assert [(s.y, s.z_le, s.chord) for s in ep.sections] == [(25.0, -0.5, 5.0), (25.0, 0.0, 5.0),
                                                            (25.0, 1.0, 5.0)]
    assert g.surfaces[2].vertical and not g.surfaces[2].symmetric
    base = load_aircraft(None).geometry
    a = np.radians(6.0)
    with_plates = solve_vlm(g, alpha=a, height=5.0)
    assert with_plates.CL > solve_vlm(base, alpha=a, height=5.0).CL * 1.01
    p.write_text(text + "\n[endplates]\nheight_m = -1.0\n")
    with pytest.raises(ConfigError, match=r"\[endplates\] height_m = -1"):
        load_aircraft(p)
