"""`study run`'s overrides held to the study file's own limits: `--samples 99999999999` used to end
in a traceback (a 745 GiB plan), `--samples 60000` (maximin) in the out-of-memory killer, and
`--timeout inf` stored every design as failed (the alarm's time_t overflowed), exit 0. Each is now one
line, exit 2, before anything runs."""

from __future__ import annotations

import pytest

from tests.one_line_errors import assert_one_line_error
from tests.workflows.test_workflows_cli_guards import TINY
from workflows.cli import main


@pytest.mark.parametrize("option, value, words", [
    ("--samples", "99999999999", ["--samples", "an integer in [1, 1e+06]", "99999999999"]),
    ("--samples", "30000", ["--samples", "at most 20000 samples with criterion maximin", "30000"]),
    ("--timeout", "inf", ["--timeout", "finite", "inf"]),
    ("--timeout", "1e400", ["--timeout", "finite"]),
], ids=["samples-huge", "samples-maximin", "timeout-inf", "timeout-overflow"])
def test_an_override_beyond_the_limits_is_refused_before_anything_runs(tmp_path, write_study, capsys,
                                                                      option, value, words):
    path = write_study(TINY)
    code = main(["run", str(path), option, value, "--results", str(tmp_path / "r"), "--no-progress"])
    assert_one_line_error(capsys, code, *words)
    assert not (tmp_path / "r" / "campaign.sqlite").exists()


def test_a_center_plan_may_have_more_samples_than_a_maximin_one(write_study):
    from workflows.pipeline import with_samples
    from workflows.study import load_study

    center = TINY.replace("samples: 4, seed: 1", "samples: 4, criterion: center, seed: 1")
    study = load_study(write_study(center))
    assert with_samples(study, 30000).step("doe").options.samples == 30000
