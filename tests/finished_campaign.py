"""A finished small campaign for tests that tamper with a results folder: run once per module, copied
fresh for each test."""

from __future__ import annotations

import shutil
import textwrap
from pathlib import Path

import pytest

from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

OPTS = RunOptions(jobs=1, quiet=True, progress=False)


def finished_campaign(root: Path, study_text: str) -> Path:
    """``root`` holding ``study.yaml`` (``study_text``) and its finished ``results`` folder."""
    study = root / "study.yaml"
    study.write_text(textwrap.dedent(study_text), encoding="utf-8")
    run_pipeline(load_study(study), root / "results", OPTS)
    return root


def campaign_copy(base: Path, folder: Path) -> tuple[Path, Path]:
    """A fresh copy of ``base``'s study file and results folder in ``folder``: (study, results)."""
    shutil.copy(base / "study.yaml", folder / "study.yaml")
    shutil.copytree(base / "results", folder / "results")
    return folder / "study.yaml", folder / "results"


def campaign_fixtures(label: str, study_text: str):
    """The pytest fixtures ``base`` (the finished campaign of ``study_text``, run once per module) and
    ``campaign`` (a fresh copy of it per test: (study, results)); assign both at module level."""
    @pytest.fixture(scope="module")
    def base(tmp_path_factory):
        return finished_campaign(tmp_path_factory.mktemp(label), study_text)

    @pytest.fixture()
    def campaign(base, tmp_path):
        return campaign_copy(base, tmp_path)

    return base, campaign
