"""Fixtures of the search tests: a loky pool of two workers shared by a test module."""

from __future__ import annotations

import pytest

from workflows.evaluator import Evaluator


@pytest.fixture(scope="module")
def pool():
    """The evaluator's loky pool of two workers (closed after the module)."""
    evaluator = Evaluator(None, jobs=2)
    yield evaluator
    evaluator.close()
