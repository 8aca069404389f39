"""The claims inventory: every check holds on an example and does not hold on a counterexample
(so a check removed, or a criterion loosened to always hold, fails here), scopes, the doc."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from groundeffect.report import claims as C

NaN = math.nan


def _law(sink_rate, distance, max_root_real, *, no_ge=NaN):
    """A compared law's evidence for the flare_laws claims."""
    return {"sink_rate": sink_rate, "distance": distance, "max_root_real": max_root_real,
            "no_ge_sink_rate": no_ge, "no_ge_own_sink_rate": no_ge}

#: For each claim: (evidence that holds, evidence that does not hold). The counterexamples sit
#: just past each criterion's limit where it has one.
CASES: dict[str, tuple[dict, dict]] = {
    "ram_effect": ({"spans": {1.0: None, 0.1: (2.0, 7.0)}},
                   {"spans": {1.0: (0.0, 12.0), 0.1: (2.0, 6.9)}}),
    "clarky_CLz_negative": (
        {"CL_z": np.array([[-0.1, -0.2], [-0.5, np.nan]]), "alpha_deg": (2.0, 7.0),
         "heights": [1.0, 0.1]},
        {"CL_z": np.array([[-0.1, 0.001], [-0.5, -1.0]]), "alpha_deg": (2.0, 7.0),
         "heights": [1.0, 0.1]}),
    "clarky_unstable_above_CL_0p5": (
        {"CL": np.array([0.2, 0.6, 1.2]), "HS": np.array([-0.1, 0.01, 0.3])},
        {"CL": np.array([0.2, 0.6, 1.2]), "HS": np.array([0.1, -0.01, 0.3])}),
    "hs_cg_invariant_section": (
        {"HS": np.array([[0.1, -0.2], [0.3, -0.1]]), "h_cg": [0.0, 0.2]},
        {"HS": np.array([[0.1, -0.2], [-0.3, -0.1]]), "h_cg": [0.0, 0.2]}),
    "hs_row": ({"row": [0.0, 0.01, 0.06, 0.16, 0.17]}, {"row": [0.0, 0.01, 0.06, 0.17, 0.17]}),
    "table_A2_units": ({"mu": 163.15, "v_hat_0": 0.7454}, {"mu": 163.6, "v_hat_0": 0.745}),
    "eq7_constant_margin_hs_zero": ({"HS": np.array([0.0, 4e-19]), "scale": 0.08},
                                    {"HS": np.array([0.0, 2e-9]), "scale": 0.08}),
    "hs_cg_invariant_aircraft": (
        {"HS": np.array([[0.01, 0.2], [0.02, 0.1]]), "h_cg": [-0.3, 0.2]},
        {"HS": np.array([[0.01, 0.2], [-0.02, 0.1]]), "h_cg": [-0.3, 0.2]}),
    "x113_hs": ({"HS": -0.021}, {"HS": 0.001}),
    "eq9_F_zero": (
        {"F_rel": {"equations": 0.0, "paper-table": 1e-13}, "root_gap": 1e-15, "F_rel_CDz": 1.0},
        {"F_rel": {"equations": 0.0, "paper-table": 1e-11}, "root_gap": 1e-15,
         "F_rel_CDz": 1.0}),
    "z10_out_of_ground": ({"differences": {"alpha": 0.0, "P": 0.058}},
                          {"differences": {"alpha": 0.0, "P": 0.101}}),
    "P_unstable_below_z": ({"z_P": 6.04, "description": ""}, {"z_P": 7.1, "description": ""}),
    "alpha_height_slight": ({"change": 0.15, "z_range": (10.0, 0.5)},
                            {"change": 0.21, "z_range": (10.0, 0.5)}),
    "aperiodic_stable": ({"max_real_per_s": -0.008}, {"max_real_per_s": 0.001}),
    "z10_P_frequency_up": ({"omega_lo": 0.4, "omega_hi": 1.5, "V_lo": 0.01, "V_hi": 0.08},
                           {"omega_lo": 0.4, "omega_hi": 0.79, "V_lo": 0.01, "V_hi": 0.08}),
    "z10_P_damping_slight": ({"zeta": np.array([0.2, 0.275, -0.1])},
                             {"zeta": np.array([0.2, 0.31, -0.1])}),
    "z10_P_unstable_high_gain": ({"V_R": 0.045, "found": "{V_R}", "absent": "none"},
                                 {"V_R": None, "found": "{V_R}", "absent": "none"}),
    "z10_alpha_damping_up": ({"zeta": np.array([0.64, 0.8, 1.0])},
                             {"zeta": np.array([0.64, 0.9, 0.8])}),
    "z10_aperiodic_gain": ({"V_R": {"equations": 0.041, "paper-table": 0.0323}},
                           {"V_R": {"equations": 0.0446, "paper-table": 0.0323}}),
    "z1_P_stabilised": ({"V_R": 0.0156, "found": "{V_R}", "absent": "none"},
                        {"V_R": None, "found": "{V_R}", "absent": "none"}),
    "z1_P_damped_low_frequency": (
        {"zeta_1": np.array([0.8, 0.9, NaN]), "zeta_10": np.array([0.2, 0.3, 0.1]),
         "omega_1": np.array([0.3, 0.5, NaN]), "omega_10": np.array([0.9, 1.1, 1.3])},
        {"zeta_1": np.array([0.8, 0.9, NaN]), "zeta_10": np.array([0.2, 0.3, 0.1]),
         "omega_1": np.array([0.3, 1.2, NaN]), "omega_10": np.array([0.9, 1.1, 1.3])}),
    "z1_alpha_destabilised": ({"V_R": 0.071, "found": "{V_R}", "absent": "none"},
                              {"V_R": None, "found": "{V_R}", "absent": "none"}),
    "flare_free_near_ideal": (
        {"touched_down": True, "t": 8.38, "sink_rate": 0.89, "t_ideal": 8.8,
         "sink_rate_ideal": 0.6},
        {"touched_down": True, "t": 7.9, "sink_rate": 0.89, "t_ideal": 8.8,
         "sink_rate_ideal": 0.6}),
    "flare_ground_early_hard": (
        {"t_free": 8.38, "sink_free": 0.89, "t_ground": 5.44, "sink_ground": 1.55},
        {"t_free": 8.38, "sink_free": 0.89, "t_ground": 6.8, "sink_ground": 1.55}),
    "flare_gain_no_fix": (
        {"touched_down": True, "t": 6.63, "sink_rate": 1.05, "t_ideal": 8.8,
         "sink_rate_ideal": 0.6, "expect_near": False},
        {"touched_down": True, "t": 8.5, "sink_rate": 0.9, "t_ideal": 8.8,
         "sink_rate_ideal": 0.6, "expect_near": False}),
    "flare_gain_oscillation": (
        {"V_R": (0.03, 0.08), "gamma_pp_deg": (1.67, 2.1), "z_P_unstable_top": (None, 10.0)},
        {"V_R": (0.03, 0.08), "gamma_pp_deg": (1.67, 1.8), "z_P_unstable_top": (None, 10.0)}),
    # worst errors with ground effect [m/s, m], root real part [1/s], without ground effect
    "flare_law_soft_landing": (
        {"laws": {"paper": _law(1.04, 226.0, -0.145), "lqr": _law(0.199, 29.9, -0.8)}},
        {"laws": {"paper": _law(1.04, 226.0, -0.145), "lqr": _law(0.201, 0.1, -0.8),
                  "attitude": _law(0.01, 30.1, -0.6), "stiff": _law(0.0, 0.0, 0.001)}}),
    "flare_law_without_ground_effect": (
        {"laws": {"lqr": _law(0.0, 0.0, -0.8, no_ge=0.299),
                  "paper": _law(1.0, 200.0, -0.1, no_ge=0.1)}},
        {"laws": {"lqr": _law(0.0, 0.0, -0.8, no_ge=0.301),
                  "paper": _law(1.0, 200.0, -0.1, no_ge=0.1)}}),
    "flare_paper_law_misses": (
        {"paper": {"V_R=0.03": _law(0.201, 10.0, -0.1), "V_R=0.08": _law(0.1, 30.1, 0.2)}},
        {"paper": {"V_R=0.03": _law(1.04, 226.0, -0.1), "V_R=0.08": _law(0.2, 30.0, 0.2)}}),
    "vlm_hs_positive_near_ground": ({"z": [2.0, 1.0], "HS": [0.2, 0.38]},
                                    {"z": [2.0, 1.0], "HS": [0.2, -0.01]}),
    "vlm_trends": ({"z": [0.5, 1.0, 10.0], "CL_alpha": [4.3, 5.0, 5.8],
                    "Cm_alpha": [-2.5, -2.2, -1.7]},
                   {"z": [0.5, 1.0, 10.0], "CL_alpha": [4.3, 5.9, 5.8],
                    "Cm_alpha": [-2.5, -2.2, -1.7]}),
    "hs_crossing_CL_1p3": (
        {"sweeps": {"vlm": [C.HSCrossing(1.0, 1.25, (0.6, 2.1), False)]},
         "single_points": {"paper": (1.8, [0.16, 0.17])}},
        {"sweeps": {"vlm": [C.HSCrossing(1.0, 1.25, (0.6, 2.1), False),
                            C.HSCrossing(0.5, None, (0.6, 2.1), True)]},
         "single_points": {}}),
    "finite_wing_induced_angle": (
        {"z": [10.0, 1.0, 0.5], "alpha_i": [0.055, 0.03, 0.019], "CL_alpha": 4.4},
        {"z": [10.0, 1.0, 0.5], "alpha_i": [0.055, 0.03, 0.031], "CL_alpha": 4.4}),
    "tail_downwash_drop": (
        {"z": (10.0, 0.5), "downwash": (0.116, 0.022), "tail_Cm": (-0.16, -0.55),
         "tail_CL": (0.048, 0.16)},
        {"z": (10.0, 0.5), "downwash": (0.116, 0.082), "tail_Cm": (-0.16, -0.55),
         "tail_CL": (0.048, 0.16)}),
    "wig_example_height_stable": ({"z": 0.5, "HS": -0.078}, {"z": 0.5, "HS": 0.013}),
}


def test_every_claim_of_the_inventory_has_a_case_here():
    assert sorted(CASES) == sorted(s.key for s in C.INVENTORY)


@pytest.mark.parametrize("key", [s.key for s in C.INVENTORY])
def test_check_holds_on_its_example_and_not_on_its_counterexample(key):
    good, bad = CASES[key]
    assert C.judge(key, **good).verdict == "holds"
    assert C.judge(key, **bad).verdict == "does not hold"


@pytest.mark.parametrize("key, evidence", [
    ("ram_effect", {"spans": {}}),
    ("alpha_height_slight", {"change": None, "z_range": (10.0, 0.5)}),
    ("z10_alpha_damping_up", {"zeta": np.array([np.nan, 0.5])}),
    ("hs_crossing_CL_1p3", {"sweeps": {}, "single_points": {"paper": (1.8, [0.16])}}),
    ("flare_ground_early_hard", {"t_free": 8.0, "sink_free": 0.9, "t_ground": NaN,
                                 "sink_ground": NaN}),
    ("flare_law_soft_landing", {"laws": {}}),
    ("flare_paper_law_misses", {"paper": {"V_R=0.03": _law(1.0, 200.0, -0.1)}}),
])
def test_evidence_that_cannot_decide_is_not_judged(key, evidence):
    assert C.judge(key, **evidence).verdict == "not judged"


def test_aperiodic_gain_names_the_variant_the_figure_matches():
    c = C.judge("z10_aperiodic_gain", V_R={"equations": 0.0446, "paper-table": 0.0323})
    assert c.holds is False and c.note == "the paper's figure matches the paper-table variant"


def test_scopes_decide_what_a_configuration_can_judge():
    own = C.Context(paper_aircraft=False, section="naca4412")
    paper = C.Context(paper_aircraft=True, section="clarky")
    assert C.applies("hs_row", paper) is None and "paper's aircraft" in C.applies("hs_row", own)
    assert "Clark Y" in C.applies("ram_effect", own)
    assert C.applies("eq9_F_zero", own) is None and C.applies("x113_hs", own) is None
    called = []
    c = C.judge_in("hs_row", own, lambda: called.append(1) or {})
    assert c.holds is None and not called          # evidence not computed when not judged


def test_docs_claims_md_is_the_generated_inventory():
    path = Path(__file__).resolve().parents[2] / "docs" / "claims.md"
    assert path.read_text(encoding="utf-8") == C.markdown(), \
        "docs/claims.md is stale: run python tools/claims_doc.py"
