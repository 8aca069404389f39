"""Shared fixtures."""

from __future__ import annotations

import importlib.util
import os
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
