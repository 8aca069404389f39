"""The linear solve of the vortex lattice: one factorisation for several right-hand sides, and
a singular or nearly singular system is a SolverError, not a silent garbage Gamma."""

from __future__ import annotations

import math

import numpy as np
import pytest

from groundeffect.aero3d import solver as S
from groundeffect.errors import SolverError


def _system(n: int, seed: int = 0):
    """W_col (n, n, 3) with unit z normals, so A = W_col[..., 2]; onset (n, 3)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) + n * np.eye(n)
    W = np.zeros((n, n, 3))
    W[..., 2] = A
    normals = np.tile([0.0, 0.0, 1.0], (n, 1))
    onset = np.zeros((n, 3))
    onset[:, 2] = rng.normal(size=n)
    return W, normals, onset, A


def test_solution_solves_the_system_for_each_right_hand_side():
    W, nrm, onset, A = _system(40)
    onsets = np.stack([onset, 2.0 * onset, -onset])
    gam = S.solve_circulation(W, nrm, onsets)  # (N, K)
    assert gam.shape == (40, 3)
    for k, f in enumerate((1.0, 2.0, -1.0)):
        assert np.allclose(A @ gam[:, k], -f * onset[:, 2], rtol=0, atol=1e-12)


def test_two_coincident_panels_are_singular():
    W, nrm, onset, A = _system(30)
    W[:, 7] = W[:, 3]  # panel 7 induces what panel 3 does, at every point
    W[7] = W[3]  # and its collocation point is panel 3's
    onset[7] = onset[3]
    with pytest.raises(SolverError, match="singular"):
        S.solve_circulation(W, nrm, onset)


def test_a_nearly_singular_system_is_refused():
    W, nrm, onset, A = _system(30)
    W[7] = W[3] * (1.0 + 1e-15)  # two collocation points see the same velocities
    W[7, 0, 2] += 1e-13
    with pytest.raises(SolverError, match="singular"):
        S.solve_circulation(W, nrm, onset)


def test_non_finite_influence_is_refused():
    W, nrm, onset, _ = _system(10)
    W[2, 5, 2] = math.nan
    with pytest.raises(SolverError, match="non-finite"):
        S.solve_circulation(W, nrm, onset)


def test_zero_right_hand_side_gives_zero_circulation():
    W, nrm, onset, _ = _system(10)
    assert np.array_equal(S.solve_circulation(W, nrm, 0.0 * onset), np.zeros(10))


@pytest.mark.parametrize("path, z, growth_max", [(None, 0.5, 1e3),
                                                 ("examples/glider.avl", 2.0, 1e3)])
def test_real_lattices_are_far_from_the_singular_limit(path, z, growth_max):
    """The default configuration and the glider deck in ground effect (its fin hangs below the
    wing, so z = 2): a lower bound of the
    condition number, ||A|| ||Gamma|| / ||rhs||, is about 1e2 (the 4,000-vortex AR 10 deck's
    4e4), far from a singular system's 1e15."""
    from pathlib import Path

    from groundeffect.config import load_aircraft

    root = Path(__file__).resolve().parents[2]
    g = load_aircraft(None if path is None else root / path).geometry
    system = S.assemble_vlm(g, alpha=math.radians(4.0), height=z * g.c_ref)
    p = system.placed
    n = p.normals(system.checked_deflections)
    A = np.matmul(system.W_col, n[:, :, None])[:, :, 0]
    rhs = -np.sum(S.onset_velocity(p.collocation, p.cg, 0.0, g.c_ref) * n, axis=1)
    gam = np.linalg.solve(A, rhs)
    growth = np.max(np.sum(np.abs(A), axis=1)) * np.max(np.abs(gam)) / np.max(np.abs(rhs))
    assert growth < growth_max
