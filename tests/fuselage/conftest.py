"""Fixtures shared by the fuselage tests."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def small_geometry_file(tmp_path_factory):
    """The shipped Bo105 fuselage geometry file with a coarser ROBIN mesh (24 x 20 panels instead of
    40 x 32): the coupling tests check frames, signs and convergence, not the panel count."""
    path = tmp_path_factory.mktemp("geo") / "bo105-small.yaml"
    text = (ROOT / "studies/aircraft/bo105-fuselage.yaml").read_text()
    path.write_text(text.replace("panels_along: 40", "panels_along: 24").replace("panels_around: 32",
                                                                                   "panels_around: 20"))
    return path
