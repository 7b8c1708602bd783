"""No orphans: kill -9 of a running study (``python`` and ``command`` adapters, loky pool of 2 workers), once
for each adapter and way of killing (the process group, the study alone) at a random point of its own
quarter of the first 2 s of evaluation (stratified, so the four kills spread over the window): no finished
evaluation lost, none evaluated twice, and no process of the study alive 5 s later (workers, loky's resource
tracker, the external programs, including one that would otherwise sleep far past its ``timeout_s``).

A study's processes are found by a tag in their environment, which every child inherits, so they are
found even after they were re-parented to init."""

from __future__ import annotations

import os
import random
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

from tests.workflows.orphan_processes import (
    assert_completes_once,
    finished_rows,
    kill_and_check,
    live_processes,
    orphan_study,
)
from workflows.pipeline import RunOptions

ROOT = Path(__file__).resolve().parents[2]
TAG = "ROTORSTUDY_ORPHAN_TEST"



def _study(folder: Path, adapter: str) -> Path:
    return orphan_study(folder, adapter, prefix="orphan", hangs="a < 0.08", sleep="b", timeout_s=2,
                        samples=40)    # a few programs hang far past timeout_s


def _tagged(tag: str) -> dict[int, str]:
    """Live processes whose environment holds ``TAG=tag``: pid -> command line."""
    needle = f"{TAG}={tag}".encode()
    return live_processes(lambda environ, _cmdline: needle in environ)


@pytest.mark.slow
@pytest.mark.timeout(400)
@pytest.mark.skipif(not Path("/proc/self/environ").is_file(), reason="needs /proc (Linux)")
def test_kill_9_of_a_running_study_leaves_nothing_behind(tmp_path):
    rng = random.Random(18)
    alive_at_kill, trials = 0, 4      # trial % 2: the adapter; trial % 4 < 2: the whole group is killed
    for trial in range(trials):
        adapter = ("python", "command")[trial % 2]
        path = _study(tmp_path, adapter)
        results = tmp_path / f"r-{adapter}"
        tag = uuid.uuid4().hex
        env = {**os.environ, TAG: tag}
        command = [sys.executable, "-m", "workflows", "run", str(path), "--jobs", "2", "--results",
                   str(results), "--no-progress"]  # fmt: skip
        process = subprocess.Popen(
            command, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True,  # its own process group, as a shell job would be
        )  # fmt: skip
        started = time.monotonic()  # wait for the evaluations to begin (imports take a while), then kill
        while len(_tagged(tag)) < 2 and time.monotonic() - started < 90:
            time.sleep(0.05)
        time.sleep(rng.uniform(2.0 * trial / trials, 2.0 * (trial + 1) / trials))
        before = finished_rows(results)
        alive_at_kill += len(_tagged(tag)) - 1
        kill_and_check(process, trial, adapter, results, lambda tag=tag: _tagged(tag), before)
    assert alive_at_kill >= 2 * trials  # workers and programs were running when the study was killed
    for adapter in ("python", "command"):  # each campaign then completes, nothing evaluated twice
        assert_completes_once(tmp_path / f"{adapter}.yaml", tmp_path / f"r-{adapter}",
                              RunOptions(jobs=2, quiet=True), 41,
                              lambda r, adapter=adapter: adapter == "command" and r.design["a"] < 0.08,
                              "timed out after 2 s")
