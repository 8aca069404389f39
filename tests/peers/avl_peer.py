"""AVL 3.40 through ``optvl``, run in a subprocess (a test-only peer).

optvl's wheel copies its compiled extension into a fresh package under the system temporary
folder and imports it from there, so (1) the process must find the wheel's bundled Fortran
runtime: ``LD_LIBRARY_PATH`` must hold ``site-packages/optvl.libs`` *before* the process
starts (the dynamic loader reads it once), and (2) the temporary folder itself must not be on
``sys.path`` (the working directory of ``python -c`` is; a working directory equal to the
temporary folder makes optvl fail with "tmp directory collision"). Hence a child process with
that environment, run in the deck's own folder (AVL opens AFILEs relative to it).

``run_avl(cases)`` returns AVL's total forces for each ``(deck, alpha_deg)`` (``CL``, ``Cm``;
``CDi`` AVL's near-field induced drag, from the forces on the bound vortices; ``CDff`` its
Trefftz-plane drag); ``solve_both(cases)`` puts our lattice's solution of each deck beside them;
``avl_skip_reason()`` says why the peer cannot run here (None when it can).
"""

from __future__ import annotations

import functools
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

_MARK = "OPTVL_RESULT "

_CHILD = r"""
import json, os, sys
from optvl import OVLSolver
out = []
for deck, alpha in json.loads(sys.argv[1]):
    os.chdir(os.path.dirname(deck))
    s = OVLSolver(geo_file=os.path.basename(deck))
    s.set_variable("alpha", float(alpha))
    s.execute_run()
    f = s.get_total_forces()
    out.append({k: float(f[k]) for k in ("CL", "Cm", "CDi", "CDff")})
    del s
sys.stdout.flush()
print("%s" + json.dumps(out), flush=True)
""" % _MARK


def _libs_dir() -> Path | None:
    spec = importlib.util.find_spec("optvl")
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0]).parent / "optvl.libs"


def _env() -> dict:
    env = dict(os.environ)
    libs = _libs_dir()
    if libs is not None and libs.is_dir():
        env["LD_LIBRARY_PATH"] = os.pathsep.join(
            [str(libs)] + [p for p in env.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p])
    return env


def run_avl(cases: list[tuple[Path, float]]) -> list[dict]:
    """AVL's ``CL``, ``Cm``, ``CDi``, ``CDff`` for each (deck path, alpha [deg]), one child
    process."""
    payload = json.dumps([(str(Path(d).resolve()), float(a)) for d, a in cases])
    cwd = Path(__file__).resolve().parent  # never the temporary folder itself
    proc = subprocess.run([sys.executable, "-c", _CHILD, payload], env=_env(), cwd=cwd,
                          capture_output=True, text=True, timeout=300)
    for line in proc.stdout.splitlines()[::-1]:
        if line.startswith(_MARK):
            return json.loads(line[len(_MARK):])
    raise RuntimeError(f"optvl child failed (exit {proc.returncode}): "
                       f"{(proc.stderr or proc.stdout)[-2000:]}")


@functools.lru_cache(maxsize=1)
def avl_skip_reason() -> str | None:
    """None when optvl runs here, else why not (for ``pytest.skip``)."""
    if importlib.util.find_spec("optvl") is None:
        return "optvl (AVL 3.40) is not installed: pip install -e '.[test]'"
    deck = Path(tempfile.mkdtemp(prefix="ge_avl_probe_")) / "probe.avl"
    deck.write_text("probe\n0\n0 0 0\n10 1 10\n0.25 0 0\nSURFACE\nW\n4 1 8 1\nYDUPLICATE\n0\n"
                    "SECTION\n0 0 0 1 0\nSECTION\n0 5 0 1 0\n")
    try:
        run_avl([(deck, 2.0)])
    except Exception as exc:  # the wheel cannot load here
        return f"optvl's AVL extension cannot load here ({str(exc).splitlines()[-1][:200]})"
    return None


def solve_both(cases: dict) -> dict:
    """{name: (our VLMSolution, AVL's forces, geometry, parse info)} for ``cases`` = {name:
    (deck path, alpha [deg])}: AVL in one child process, ours at the deck's ground height."""
    import math

    from groundeffect.aero3d.solver import solve_vlm
    from groundeffect.config.avl import parse_avl

    out = {}
    for (name, (deck, alpha)), ref in zip(cases.items(), run_avl(list(cases.values()))):
        g, info = parse_avl(deck)
        out[name] = (solve_vlm(g, alpha=math.radians(alpha), H=info["ground_height_m"]), ref, g,
                     info)
    return out
