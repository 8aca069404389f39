"""Property: a mutated TOML, .avl or .dat file is either accepted with finite results one solve
downstream, or refused with InputError (ConfigError, GeometryError); never another exception,
a hang, a silent NaN or a stray warning (warnings are raised as errors here)."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
from _mutations import all_finite, fuzz_settings, mutated, warnings_are_errors
from hypothesis import given

from groundeffect.config import default_config_path, load_aircraft
from groundeffect.errors import InputError, SolverError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TOML = default_config_path().read_text(encoding="utf-8")
AVL = (EXAMPLES / "glider.avl").read_text(encoding="utf-8")
DAT = (EXAMPLES / "clarky.dat").read_text(encoding="utf-8")

#: Largest lattice solved downstream (larger ones are built, not solved: time, not safety).
SOLVE_PANELS = 400
#: Longest a load plus its downstream solve may take [s]: far above the 0.1 s they need.
SLOW = 20.0


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_bytes(text.encode("utf-8", "surrogatepass"))
    return path


def _downstream(aircraft) -> None:
    """One solve after the load; results must be finite or refused with our errors."""
    from groundeffect.aero3d import solve_vlm
    from groundeffect.dynamics.modes import identify_modes
    from groundeffect.geometry.lattice import build_lattice

    p = aircraft.parameters
    assert all_finite(p.mu, p.v_n, p.t_n, p.V_0, p.v_hat_0)
    if aircraft.derivatives is not None:
        table = aircraft.derivatives
        z = float(np.sqrt(table.z.min() * table.z.max()))
        d = table.at(z)
        # alpha_0 is NaN by design when the file gives none ("not known"), nothing else is
        assert all_finite({k: v for k, v in d.as_dict().items() if k != "alpha_0"})
        try:
            modes = identify_modes(d, p)
        except SolverError:
            pass
        else:
            assert all_finite([lam for m in modes for lam in m.eigenvalues])
    g = aircraft.geometry
    if g is not None:
        lattice = build_lattice(g)
        if lattice.n_panels <= SOLVE_PANELS:
            try:
                sol = solve_vlm(g, alpha=math.radians(2.0), H=2.0 * g.c_ref)
            except (InputError, SolverError):
                return
            assert all_finite(sol.CL, sol.CD, sol.Cm)


def _load_and_solve(path: Path) -> None:
    t0 = time.perf_counter()
    with warnings_are_errors():
        try:
            aircraft = load_aircraft(path)
        except InputError as exc:
            assert str(exc).count("\n") == 0 and len(str(exc)) < 700, str(exc)[:300]
            return
        try:
            _downstream(aircraft)
        except InputError:
            pass
    assert time.perf_counter() - t0 < SLOW


@fuzz_settings(150)
@given(text=mutated(TOML))
def test_mutated_toml_is_accepted_finite_or_refused(tmp_path_factory, text):
    """150 mutated copies of the embedded paper_aircraft.toml (derivative table and
    geometry) through load_aircraft, the modes at the table's middle height and a vortex-
    lattice solve at z = 2."""
    _load_and_solve(_write(tmp_path_factory.mktemp("toml"), "ac.toml", text))


@fuzz_settings(150)
@given(text=mutated(AVL))
def test_mutated_avl_is_accepted_finite_or_refused(tmp_path_factory, text):
    """150 mutated copies of examples/glider.avl (AFILE, CONTROL, SCALE, ANGLE, a fin)
    through load_aircraft and a vortex-lattice solve at z = 2."""
    folder = tmp_path_factory.mktemp("avl")
    (folder / "clarky.dat").write_text(DAT, encoding="utf-8")
    _load_and_solve(_write(folder, "glider.avl", text))


@fuzz_settings(150)
@given(text=mutated(DAT))
def test_mutated_dat_is_accepted_finite_or_refused(tmp_path_factory, text):
    """150 mutated copies of clarky.dat through read_dat, re-panelling (160 panels) and a
    panel solution at alpha = 4 deg, h/c = 0.5."""
    from groundeffect.aero2d.section import solve_section
    from groundeffect.geometry.airfoil import read_dat

    path = _write(tmp_path_factory.mktemp("dat"), "foil.dat", text)
    t0 = time.perf_counter()
    with warnings_are_errors():
        try:
            af = read_dat(path)
            af.repanel(160)
            sol = solve_section(af, math.radians(4.0), h_over_c=0.5, n_panels=80)
        except InputError as exc:
            assert str(exc).count("\n") == 0 and len(str(exc)) < 700, str(exc)[:300]
            return
        except SolverError:
            return
    assert all_finite(sol.CL, sol.Cm_c4)
    assert time.perf_counter() - t0 < SLOW
