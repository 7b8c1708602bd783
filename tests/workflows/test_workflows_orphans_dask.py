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
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.workflows import orphan_processes as op
from workflows.pipeline import RunOptions

ROOT, TAG = op.ROOT, op.TAG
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
    return op.orphan_study(folder, adapter, prefix="dask_orphan", hangs="b < 0.3", sleep="a", timeout_s=1,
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
@op.needs_proc
def test_kill_9_of_a_study_on_a_dask_cluster_leaves_nothing_behind(tmp_path, cluster):
    programs_at_kill = 0
    for t in op.kill_trials(tmp_path, _study, seed=21):
        needle = f"{TAG}={t.tag}".encode()
        folder = str(tmp_path)

        def of_study(environ, cmdline, needle=needle, folder=folder):
            return needle in environ or "dask_orphan_prog.py" in cmdline and folder in cmdline

        process = op.start_run(t, "--backend", cluster)
        started = time.monotonic()  # wait until the study evaluates (its programs run, for command)
        while time.monotonic() - started < 90:
            programs = op.live_processes(of_study).values()
            if t.adapter == "command" and any("dask_orphan_prog.py" in c for c in programs):
                break
            if t.adapter == "python" and op.finished_rows(t.results):
                break
            time.sleep(0.05)
        time.sleep((0.5 if t.adapter == "command" else 2.0) * t.kill_at)
        before = op.finished_rows(t.results)
        programs_at_kill += sum("dask_orphan_prog.py" in c for c in op.live_processes(of_study).values())
        op.kill_and_check(process, t.index, t.adapter, t.results, lambda: op.live_processes(of_study), before)
    assert programs_at_kill >= 2  # programs of the study were running on the cluster when it was killed
    for adapter in ("python", "command"):  # the cluster still serves: each campaign completes once
        options = RunOptions(jobs=2, backend=cluster.replace("dask://", "tcp://"), quiet=True)
        op.assert_completes_once(tmp_path / f"{adapter}.yaml", tmp_path / f"r-{adapter}", options, 31,
                              lambda r, adapter=adapter: adapter == "command" and r.design["b"] < 0.3,
                              "timed out")
