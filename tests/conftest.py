"""Shared fixtures, and the ``slow`` mark.

``slow`` (registered in pyproject.toml) marks the end-to-end tests: every test that uses the
full default report (:func:`default_report`, run once per session and shared) is marked here
automatically, others by hand. The default run and CI include them; ``-m "not slow"`` leaves
them out for a quick check.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")
os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture(scope="session", autouse=True)
def _derivative_cache(tmp_path_factory):
    """Computed derivative tables are cached in a folder of this session, not the user's."""
    folder = tmp_path_factory.mktemp("groundeffect-cache")
    old = os.environ.get("GROUNDEFFECT_CACHE_DIR")
    os.environ["GROUNDEFFECT_CACHE_DIR"] = str(folder)
    yield folder
    if old is None:
        os.environ.pop("GROUNDEFFECT_CACHE_DIR", None)
    else:
        os.environ["GROUNDEFFECT_CACHE_DIR"] = old


@pytest.fixture(scope="session")
def paper_aircraft():
    """The embedded default: the paper's aircraft (Table A1/A2)."""
    from groundeffect.config import load_aircraft

    return load_aircraft()


@pytest.fixture
def run_cli(capsys):
    """Run the CLI in-process; return (exit_code, stdout, stderr)."""
    from groundeffect.cli import main

    def _run(*args: str):
        try:
            main(list(args))
            code = 0
        except SystemExit as exc:
            code = int(exc.code or 0)
        out = capsys.readouterr()
        return code, out.out, out.err

    return _run


@pytest.fixture(scope="session")
def derivation():
    """The sympy derivation in tools/ (it linearises the nonlinear equations itself)."""
    path = Path(__file__).resolve().parents[1] / "tools" / "derive_characteristic_polynomials.py"
    spec = importlib.util.spec_from_file_location("derive_cp", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="session")
def level_flight():
    """Small-perturbation helpers shared by the flare and flare-law tests:
    ``system(aircraft, z, law, throttle)`` is the flare system trimmed in level flight at
    height z (the law's ideal path frozen by its t_F = 1e12 s) and its coefficient model;
    ``max_rel_error(system, A, dx0, t_end)`` is the largest error of a nonlinear run from the
    trim + dx0 against exp(A tau) dx0 over t_end [s], relative to each state's peak."""
    from types import SimpleNamespace

    import numpy as np
    from scipy.integrate import solve_ivp
    from scipy.linalg import expm

    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.simulation.flare import EntryTrim, FlareInputs, FlareSystem

    def system(aircraft, z, law, throttle="auto"):
        p = aircraft.parameters
        model = build_coefficient_model(aircraft.derivatives)
        tp = model.trim(z)
        v = p.v_hat_0
        entry = EntryTrim(x0=np.array([v, 0.0, tp.alpha_0, 0.0, z]), delta_Cm=-tp.Cm_0,
                          thrust_over_weight=tp.CD_0 * v * v)
        inp = FlareInputs(parameters=p, model=model, law=law, entry_height=z * p.c_bar,
                          touchdown_height=0.5 * p.c_bar, throttle=throttle)
        return FlareSystem(inputs=inp, entry=entry, H0=z * p.c_bar), model

    def max_rel_error(flare_system, A, dx0, t_end):
        taus = np.linspace(0.0, t_end / flare_system.t_n, 41)
        y0 = flare_system.y0.copy()
        y0[:5] += dx0
        sol = solve_ivp(flare_system.rhs, (0.0, taus[-1]), y0, t_eval=taus, method="DOP853",
                        rtol=1e-11, atol=1e-15)
        x_nl = sol.y[:5] - flare_system.y0[:5, None]
        x_lin = np.array([expm(A * tau) @ dx0 for tau in taus]).T
        peak = np.abs(x_lin).max(axis=1)
        keep = peak > 0
        return float(np.max(np.abs(x_nl - x_lin).max(axis=1)[keep] / peak[keep]))

    return SimpleNamespace(system=system, max_rel_error=max_rel_error)


@pytest.fixture(scope="session")
def default_report(tmp_path_factory):
    """The README's first command as a user runs it, once per session: ``groundeffect report
    --out report --json`` in a fresh folder. Returns (report folder, its JSON summary, wall
    seconds)."""
    cwd = tmp_path_factory.mktemp("fresh")
    env = {**os.environ, "MPLBACKEND": "Agg"}
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "groundeffect", "report", "--out", "report",
                           "--json"], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=600)
    seconds = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr
    return Path(cwd) / "report", json.loads(proc.stdout), seconds


def pytest_collection_modifyitems(config, items):
    """Mark every test that needs the full report as ``slow``."""
    for item in items:
        if "default_report" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
