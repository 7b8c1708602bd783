"""The mirror-split tangency solve (simulators/rotorcraft/fuselage/mirror_solve.py) against the full
N x N solve of the same mesh (the reference: the same equations factorised whole), on ROBIN with
sideslip, on a sphere with panels on the plane of symmetry, and its refusal of an asymmetric mesh."""

import numpy as np
import pytest

from simulators.rotorcraft.fuselage.mesh import PanelMesh
from simulators.rotorcraft.fuselage.robin import robin_mesh
from simulators.rotorcraft.fuselage.shapes import cube_sphere
from simulators.rotorcraft.fuselage.solve import PanelSolver


def _onset(alpha_deg: float, beta_deg: float) -> np.ndarray:
    a, b = np.radians(alpha_deg), np.radians(beta_deg)
    return 28.65 * np.array([np.cos(a) * np.cos(b), -np.sin(b), np.sin(a) * np.cos(b)])


@pytest.fixture(scope="module")
def robin():
    mesh = robin_mesh(30, 24)
    return mesh, PanelSolver(mesh), PanelSolver(mesh, symmetry=False)


def test_robin_with_sideslip_equals_the_full_solve(robin):
    mesh, split, full = robin
    assert split.symmetric and not full.symmetric
    onset = _onset(-0.5, 8.0)
    sigma, reference = split.solve(onset).sigma, full.solve(onset).sigma
    assert np.abs(sigma - reference).max() <= 1e-10 * np.abs(reference).max()
    # tangency of the split solution checked with the full self-influence (outside the split code)
    assert np.abs(split.solve(onset).normal_residual_m_s).max() < 1e-9 * 28.65
    # a per-panel onset with no symmetry at all (a wake on one side) is solved exactly too
    rng = np.random.default_rng(3)
    ragged = onset + rng.normal(0.0, 3.0, (mesh.n_panels, 3))
    sigma, reference = split.solve(ragged).sigma, full.solve(ragged).sigma
    assert np.abs(sigma - reference).max() <= 1e-10 * np.abs(reference).max()


def test_the_adjoint_response_equals_the_full_one(robin):
    mesh, split, full = robin
    field = np.random.default_rng(5).normal(size=(7, mesh.n_panels))
    reference = full.response(field)
    assert np.abs(split.response(field) - reference).max() <= 1e-10 * np.abs(reference).max()


def test_zero_sideslip_factorises_only_the_symmetric_half():
    mesh = robin_mesh(20, 16)
    split = PanelSolver(mesh)
    sigma = split.solve(_onset(-3.0, 0.0)).sigma
    assert not split.mirror_factors.antisymmetric_factorised
    reference = PanelSolver(mesh, symmetry=False).solve(_onset(-3.0, 0.0)).sigma
    assert np.abs(sigma - reference).max() <= 1e-10 * np.abs(reference).max()
    split.solve(_onset(-3.0, 4.0))
    assert split.mirror_factors.antisymmetric_factorised


def test_panels_on_the_plane_of_symmetry():
    mesh = cube_sphere(7)  # odd: a row of panels on each face straddles y = 0 and is its own image
    split = PanelSolver(mesh)
    onset = np.array([1.0, -0.3, 0.2])
    sigma = split.solve(onset).sigma
    assert split.symmetric and len(split.mirror_factors.selfs) == 4 * 7
    reference = PanelSolver(mesh, symmetry=False).solve(onset).sigma
    assert np.abs(sigma - reference).max() <= 1e-10 * np.abs(reference).max()


def test_an_asymmetric_mesh_is_detected_and_solved_whole():
    base = robin_mesh(20, 16)
    t = np.radians(4.0)  # rolled 4 deg about x: no longer mirror-symmetric about y = 0
    roll = np.array([[1, 0, 0], [0, np.cos(t), -np.sin(t)], [0, np.sin(t), np.cos(t)]])
    rolled = PanelMesh(base.corners_m @ roll.T)
    solver = PanelSolver(rolled)
    assert not solver.symmetric
    solution = solver.solve(_onset(-0.5, 8.0))
    assert np.abs(solution.normal_residual_m_s).max() < 1e-9 * 28.65
    # one panel scaled by 1e-6 on an otherwise symmetric mesh: detected too
    corners = base.corners_m.copy()
    corners[0] *= 1.0 + 1e-6
    assert not PanelSolver(PanelMesh(corners)).symmetric
