"""Configuration loading: the embedded paper aircraft and clear errors for bad files."""

import math

import pytest

from groundeffect.config import load_aircraft
from groundeffect.config.loader import default_config_path
from groundeffect.errors import ConfigError


def test_paper_units_match_printed_mu_and_v0(paper_aircraft):
    """Table A2 prints mu = 163 and v0 = 0.745; both follow from the SI inputs."""
    p = paper_aircraft.parameters
    assert round(p.mu) == 163
    assert round(p.v_hat_0, 3) == 0.745
    # mu = v_n^2 / (g c_bar): the definition that makes Eqs. A3 and A4 consistent
    assert p.mu == pytest.approx(p.v_n**2 / (p.g * p.c_bar), rel=1e-12)
    assert p.v_n == pytest.approx(math.sqrt(5000 / 0.625), rel=1e-12)
    assert p.CL_0 * p.v_hat_0**2 == pytest.approx(1.0)


def test_C_mq_errata_applied(paper_aircraft):
    assert set(paper_aircraft.derivatives.columns["Cm_q"]) == {-14.4}


def _write(tmp_path, text):
    p = tmp_path / "ac.toml"
    p.write_text(text)
    return p


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="no such configuration file"):
        load_aircraft(tmp_path / "nope.toml")


def test_bad_toml(tmp_path):
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_aircraft(_write(tmp_path, "[aircraft\nx=1"))


def test_non_finite_and_unknown_keys(tmp_path):
    base = default_config_path().read_text()
    with pytest.raises(ConfigError, match="trim.CD_0' must be a finite number"):
        load_aircraft(_write(tmp_path, base.replace("CD_0 = 0.", "CD_0 = nan #")))
    with pytest.raises(ConfigError, match=r"unknown key\(s\) wingloading"):
        load_aircraft(_write(tmp_path, base.replace("wing_loading_N_m2", "wingloading")))
    with pytest.raises(ConfigError, match="must be a list of 5 numbers"):
        load_aircraft(_write(tmp_path, base.replace("CL_z        = [0.001,", "CL_z = [")))


def test_negative_chord_refused(tmp_path):
    base = default_config_path().read_text()
    with pytest.raises(ConfigError, match=r"c_bar_m' = -5 m is outside \[1e-06, 100000\] m"):
        load_aircraft(_write(tmp_path, base.replace("c_bar_m = 5.0", "c_bar_m = -5.0")))
