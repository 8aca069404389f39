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
