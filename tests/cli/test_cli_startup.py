"""Start-up cost of the command line: the quick commands load none of the heavy libraries.

Each case runs in a fresh interpreter (the test process has them all loaded already), runs the
command through ``main`` and lists which heavy packages ended up in ``sys.modules``. Import
time is what makes ``groundeffect --version`` slow (docs/performance.md measures it with
``python -X importtime``), so this is the check that cannot drift with machine load.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

HEAVY = ("numpy", "scipy", "matplotlib", "numba", "control", "llvmlite", "rich")

_PROBE = """
import json, sys
from groundeffect.cli import main
try:
    main(sys.argv[1:])
except SystemExit as exc:
    code = exc.code
sys.stdout.flush()
heavy = sorted(m for m in {heavy!r} if m in sys.modules)
sys.stderr.write("\\nPROBE " + json.dumps({{"code": code, "heavy": heavy}}) + "\\n")
"""


def _probe(*args: str) -> dict:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    proc = subprocess.run([sys.executable, "-c", _PROBE.format(heavy=HEAVY), *args],
                          capture_output=True, text=True, env=env, timeout=120, check=False)
    line = [ln for ln in proc.stderr.splitlines() if ln.startswith("PROBE ")]
    assert line, proc.stderr
    return {**json.loads(line[-1][6:]), "stdout": proc.stdout}


@pytest.mark.parametrize("args", [
    ("--version",),
    ("--help",),
    (),
    ("config", "show"),
    ("config", "--help"),
    ("vlm", "--help"),
    ("hs", "--CL-alpha", "3.2", "--CL-z", "-0.035", "--Cm-alpha", "-0.7", "--Cm-z", "0.003"),
    ("hs", "--CL-alpha", "3.2", "--CL-z", "-0.035", "--Cm-alpha", "-0.7", "--Cm-z", "0.003",
     "--json"),
])
def test_quick_commands_import_no_heavy_library(args):
    r = _probe(*args)
    assert r["code"] in (0, None), r
    assert r["stdout"].strip(), "the command printed nothing"
    assert r["heavy"] == [], f"groundeffect {' '.join(args)} imported {r['heavy']}"


def test_hs_without_numpy_gives_the_numpy_result():
    """The scalar path of height_stability (no numpy) equals the array path to the bit."""
    import numpy as np

    from groundeffect.derivatives import height_stability

    args = ("--CL-alpha", "3.2", "--CL-z", "-0.035", "--Cm-alpha", "-0.7", "--Cm-z", "0.003")
    r = _probe("hs", *args, "--json")
    assert r["heavy"] == []
    hs = json.loads(r["stdout"])["HS"]
    assert hs == height_stability(np.float64(3.2), np.float64(-0.035), np.float64(-0.7),
                                  np.float64(0.003))
    assert hs == pytest.approx(-0.035 - (0.003 / -0.7) * 3.2, rel=0, abs=0)


def test_a_solver_command_still_loads_what_it_needs():
    """The check above can fail: the same probe sees numpy once a command computes."""
    r = _probe("derivatives", "--json")
    assert r["code"] in (0, None)
    assert "numpy" in r["heavy"]


@pytest.mark.parametrize("args, code", [
    (("vlm", "--alpha-deg", "4", "--json"), 0),
    (("vlm", "--alpha-deg", "4", "--height", "-1"), 2),
])
def test_a_solver_command_ends_at_once_with_its_status_and_whole_output(args, code):
    """After a command that loaded numba, the command ends with os._exit (no interpreter
    teardown): its exit status, its whole stdout and its one stderr line must survive that."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    proc = subprocess.run([sys.executable, "-m", "groundeffect", *args], capture_output=True,
                          text=True, env=env, timeout=300, check=False)
    assert proc.returncode == code, proc.stderr
    if code == 0:
        data = json.loads(proc.stdout)
        assert data["n_panels"] > 0 and data["alpha_deg"] == 4.0
        assert proc.stderr == ""
    else:
        assert proc.stdout == "" and proc.stderr.count("\n") == 1 and "--height" in proc.stderr
