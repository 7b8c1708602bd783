"""No orphans: kill -9 of a running study (``python`` and ``command`` adapters, loky pool of 2 workers), once
for each adapter and way of killing (the process group, the study alone) at a random point of its own
quarter of the first 2 s of evaluation (stratified, so the four kills spread over the window): no finished
evaluation lost, none evaluated twice, and no process of the study alive 5 s later (workers, loky's resource
tracker, the external programs, including one that would otherwise sleep far past its ``timeout_s``).

A study's processes are found by a tag in their environment, which every child inherits, so they are
found even after they were re-parented to init."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from tests.workflows import orphan_processes as op
from workflows.pipeline import RunOptions

ROOT, TAG = op.ROOT, op.TAG



def _study(folder: Path, adapter: str) -> Path:
    return op.orphan_study(folder, adapter, prefix="orphan", hangs="a < 0.08", sleep="b", timeout_s=2,
                        samples=40)    # a few programs hang far past timeout_s


def _tagged(tag: str) -> dict[int, str]:
    """Live processes whose environment holds ``TAG=tag``: pid -> command line."""
    needle = f"{TAG}={tag}".encode()
    return op.live_processes(lambda environ, _cmdline: needle in environ)


@pytest.mark.slow
@pytest.mark.timeout(400)
@op.needs_proc
def test_kill_9_of_a_running_study_leaves_nothing_behind(tmp_path):
    alive_at_kill = 0
    for t in op.kill_trials(tmp_path, _study, seed=18):
        process = op.start_run(t)
        started = time.monotonic()  # wait for the evaluations to begin (imports take a while), then kill
        while len(_tagged(t.tag)) < 2 and time.monotonic() - started < 90:
            time.sleep(0.05)
        time.sleep(2.0 * t.kill_at)
        before = op.finished_rows(t.results)
        alive_at_kill += len(_tagged(t.tag)) - 1
        op.kill_and_check(process, t.index, t.adapter, t.results, lambda tag=t.tag: _tagged(tag), before)
    assert alive_at_kill >= 2 * op.TRIALS  # workers and programs were running when the study was killed
    for adapter in ("python", "command"):  # each campaign then completes, nothing evaluated twice
        op.assert_completes_once(tmp_path / f"{adapter}.yaml", tmp_path / f"r-{adapter}",
                              RunOptions(jobs=2, quiet=True), 41,
                              lambda r, adapter=adapter: adapter == "command" and r.design["a"] < 0.08,
                              "timed out after 2 s")
