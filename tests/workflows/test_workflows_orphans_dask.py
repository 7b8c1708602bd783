"""No orphans on the dask backend: kill -9 of a study running on a dask cluster (``python`` and ``command``
adapters), once for each adapter and way of killing (the process group, the study alone) at a random point
of its own share of the kill window (stratified): no finished evaluation lost, none evaluated twice, no
process of the study alive 5 s later, and the cluster keeps serving the next run.

The cluster is not the study's: it is started beforehand (as a user's ``dask scheduler`` / ``dask
worker`` would be) and outlives the study by design. The study's processes are the ``study run``
process (found by a tag in its environment) and the external programs it started on the cluster's
workers (found by the study folder in their command line): those must be gone 5 s after the kill
(the command adapter's programs carry their own time limit, set before ``exec``; with a limit longer
than 5 s the hanging programs of this test are found alive, which is how the test was checked)."""

from __future__ import annotations

import os
import random
import signal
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
CLUSTER = """\
import sys, time
from workflows.dask_pool import local_cluster

if __name__ == "__main__":
    with local_cluster(2) as cluster:
        print(cluster.scheduler_address, flush=True)
        while True:
            time.sleep(1)
"""


def _study(folder: Path, adapter: str) -> Path:
    return orphan_study(folder, adapter, prefix="dask_orphan", hangs="b < 0.3", sleep="a", timeout_s=1,
                        samples=30)    # a third of the programs hang far past timeout_s


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    script = tmp_path_factory.mktemp("cluster") / "cluster.py"
    script.write_text(CLUSTER)
    process = subprocess.Popen([sys.executable, str(script)], cwd=ROOT, stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL, text=True, start_new_session=True)
    address = process.stdout.readline().strip()
    assert address.startswith("tcp://"), address
    yield address.replace("tcp://", "dask://")
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.skipif(not Path("/proc/self/environ").is_file(), reason="needs /proc (Linux)")
def test_kill_9_of_a_study_on_a_dask_cluster_leaves_nothing_behind(tmp_path, cluster):
    rng = random.Random(21)
    programs_at_kill, trials = 0, 4   # trial % 2: the adapter; trial % 4 < 2: the whole group is killed
    for trial in range(trials):
        adapter = ("python", "command")[trial % 2]
        path = _study(tmp_path, adapter)
        results = tmp_path / f"r-{adapter}"
        tag = uuid.uuid4().hex
        needle = f"{TAG}={tag}".encode()
        folder = str(tmp_path)

        def of_study(environ, cmdline, needle=needle, folder=folder):
            return needle in environ or "dask_orphan_prog.py" in cmdline and folder in cmdline

        command = [sys.executable, "-m", "workflows", "run", str(path), "--jobs", "2", "--backend", cluster,
                   "--results", str(results), "--no-progress"]
        process = subprocess.Popen(command, cwd=ROOT, env={**os.environ, TAG: tag}, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL, start_new_session=True)
        started = time.monotonic()  # wait until the study evaluates (its programs run, for command)
        while time.monotonic() - started < 90:
            programs = live_processes(of_study).values()
            if adapter == "command" and any("dask_orphan_prog.py" in c for c in programs):
                break
            if adapter == "python" and finished_rows(results):
                break
            time.sleep(0.05)
        window = 0.5 if adapter == "command" else 2.0
        time.sleep(rng.uniform(window * trial / trials, window * (trial + 1) / trials))
        before = finished_rows(results)
        programs_at_kill += sum("dask_orphan_prog.py" in c for c in live_processes(of_study).values())
        kill_and_check(process, trial, adapter, results, lambda: live_processes(of_study), before)
    assert programs_at_kill >= 2  # programs of the study were running on the cluster when it was killed
    for adapter in ("python", "command"):  # the cluster still serves: each campaign completes once
        options = RunOptions(jobs=2, backend=cluster.replace("dask://", "tcp://"), quiet=True)
        assert_completes_once(tmp_path / f"{adapter}.yaml", tmp_path / f"r-{adapter}", options, 31,
                              lambda r, adapter=adapter: adapter == "command" and r.design["b"] < 0.3,
                              "timed out")
