"""Sweep files: cases listed deterministically, bad files refused with one ConfigError line."""

import math

import pytest

from groundeffect.errors import ConfigError
from groundeffect.sweeps.spec import case_id, load_sweep

from sweep_files import write_sweep


def test_grid_lists_every_combination_last_parameter_fastest(small_sweep):
    spec = load_sweep(small_sweep)
    cases = spec.cases()
    assert spec.n_cases == len(cases) == 4
    assert [tuple(c.values.values()) for c in cases] == [(1.5, 2.5), (1.5, 4.0), (2.5, 2.5),
                                                          (2.5, 4.0)]
    assert [c.index for c in cases] == [0, 1, 2, 3]
    assert len({c.case_id for c in cases}) == 4


def test_range_and_dotted_forms(tmp_path):
    spec = load_sweep(write_sweep(tmp_path, '[parameters]\n"geometry.h_cg" = { start = 0.4, '
                                            'stop = 0.6, num = 3 }\n'))
    assert spec.parameters[0].name == "geometry.h_cg"
    assert spec.parameters[0].values == pytest.approx((0.4, 0.5, 0.6))


def test_case_id_depends_on_values_not_on_order():
    assert case_id({"a": 1.0, "b": 2.0}) == case_id({"b": 2.0, "a": 1.0})
    assert case_id({"a": 1.0}) != case_id({"a": math.nextafter(1.0, 2.0)})


def test_latin_hypercube_is_reproducible_and_stratified(tmp_path):
    body = ('sampling = "lhs"\nsamples = 20\nseed = 7\n[parameters]\n'
            'tail_volume = { start = 1.0, stop = 3.0, num = 2 }\n'
            'tail.z_m = { start = 2.0, stop = 4.0, num = 2 }\n')
    a = load_sweep(write_sweep(tmp_path, body)).cases()
    b = load_sweep(write_sweep(tmp_path, body)).cases()
    assert [c.values for c in a] == [c.values for c in b]
    v = sorted(c.values["tail_volume"] for c in a)
    # one sample in each of the 20 equal strata of [1, 3]
    assert [int((x - 1.0) / 0.1) for x in v] == list(range(20))


@pytest.mark.parametrize("body, words", [
    ("[parameters]\nnot_a_key = [1.0]\n", "no key 'not_a_key'"),
    ("[parameters]\n\"wing.airfoil\" = [1.0]\n", "not a number"),
    ("[parameters]\ntail_volume = []\n", "1 to"),
    ("[parameters]\ntail_volume = [1.0, 1.0]\n", "repeats"),
    ("[parameters]\ntail_volume = { start = 1, stop = 2, num = 100000000 }\n", "num"),
    ("[parameters]\ntail_volume = [1e999]\n", "finite"),
    ("heights = [1.0]\n[parameters]\ntail_volume = [1.0]\n", "at least 2"),
    ("heights = [1.0, -1.0]\n[parameters]\ntail_volume = [1.0]\n", "heights"),
    ("heights = [1.0, 1.0]\n[parameters]\ntail_volume = [1.0]\n", "distinct"),
    ("heights = [1.0, 5e3]\n[parameters]\ntail_volume = [1.0]\n", "outside [0.001, 1000]"),
    ("sampling = \"sobol\"\n[parameters]\ntail_volume = [1.0]\n", "sampling"),
    ("outputs = [\"CL\"]\n[parameters]\ntail_volume = [1.0]\n", "outputs"),
    ("colour = 1\n[parameters]\ntail_volume = [1.0]\n", "unknown key"),
    ("source = \"paper\"\n[parameters]\ntail_volume = [1.0]\n", "from its geometry"),
    ("", "missing [parameters]"),
])
def test_bad_sweep_files_are_refused_with_the_reason(tmp_path, body, words):
    with pytest.raises(ConfigError) as err:
        load_sweep(write_sweep(tmp_path, body))
    assert words in str(err.value)
    assert "\n" not in str(err.value)


def test_too_many_cases_is_refused_before_any_work(tmp_path):
    body = ("[parameters]\ntail_volume = { start = 1, stop = 2, num = 400 }\n"
            "tail.z_m = { start = 2, stop = 4, num = 400 }\n")
    with pytest.raises(ConfigError, match="160000 cases, more than"):
        load_sweep(write_sweep(tmp_path, body))


def test_base_file_that_is_not_a_configuration_is_refused(tmp_path):
    bad = tmp_path / "base.toml"
    bad.write_text("[aircraft]\nname = 3\n")
    with pytest.raises(ConfigError):
        load_sweep(write_sweep(tmp_path, "[parameters]\ntail_volume = [1.0]\n", base=bad))
