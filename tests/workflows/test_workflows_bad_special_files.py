"""Files of a results folder or a study replaced by something that is not a regular file (hostile9).

A FIFO (named pipe) blocks ``open`` until a writer comes, so a command reading one hung for ever;
``/dev/zero`` behind a symbolic link never ends, so reading it took all memory (``study status`` with
``summary.json -> /dev/zero`` was killed by the kernel at 21 GB). Each is now one line naming the file
and what it is, exit 2 (a step's artifact: refused and recomputed by ``study run``), never a hang.
Every case runs under an alarm (in-process) or a memory limit (in a child process), so the old code
fails the test instead of hanging or exhausting the machine."""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.finished_campaign import campaign_fixtures
from tests.no_hang import no_hang
from tests.study_texts import small_front_study
from workflows.cli import main

STUDY = small_front_study("special", 12, 4)

REPO = Path(__file__).resolve().parents[2]


base, campaign = campaign_fixtures("special", STUDY)


def _one_line(argv, capsys, code=2):
    capsys.readouterr()
    with no_hang():
        got = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert got == code, (argv, err)
    assert len(err) == 1 and "Traceback" not in err[0], err
    return err[0]


def _fifo(path: Path) -> None:
    path.unlink()
    os.mkfifo(path)


@pytest.mark.parametrize("command", [["status"], ["report", "--quiet"], ["select", "--trade", "0.5"],
                                     ["run", "--no-progress"]])
def test_a_summary_that_is_a_fifo_is_one_line_not_a_hang(campaign, capsys, command):
    study, results = campaign
    _fifo(results / "summary.json")
    line = _one_line([command[0], str(study), "--results", str(results), *command[1:]], capsys)
    assert "summary.json" in line and "FIFO" in line, line
    assert (results / "summary.json").is_fifo()   # left as it was


@pytest.mark.parametrize("command", [["status"], ["report", "--quiet"], ["select", "--trade", "0.5"],
                                     ["export"], ["run", "--no-progress"]])
def test_a_store_that_is_a_fifo_is_one_line_not_a_hang(campaign, capsys, command):
    """``status`` / ``select`` / ``run`` hung in ``open``; ``report`` made a report without the store
    and exited 0."""
    study, results = campaign
    _fifo(results / "campaign.sqlite")
    line = _one_line([command[0], str(study), "--results", str(results), *command[1:]], capsys)
    assert "campaign.sqlite" in line, line
    assert (results / "campaign.sqlite").is_fifo()


@pytest.mark.parametrize("name", ["artifact.json", "artifact.npz"])
def test_an_artifact_that_is_a_fifo_is_refused_and_recomputed(campaign, capsys, name):
    study, results = campaign
    _fifo(results / "artifacts" / "rsm" / name)
    capsys.readouterr()
    with no_hang():
        assert main(["run", str(study), "--results", str(results), "--no-progress"]) == 0
    lines = [ln for ln in capsys.readouterr().err.splitlines() if "refused" in ln]
    assert len(lines) == 1 and "FIFO" in lines[0] and lines[0].endswith("recomputing step rsm"), lines
    assert (results / "artifacts" / "rsm" / name).is_file()  # written afresh


@pytest.mark.parametrize("name", ["artifact.json", "artifact.npz"])
def test_an_artifact_that_is_a_folder_is_one_line(campaign, capsys, name):
    """The recomputed step could not be saved over a folder: one line naming it (was a traceback)."""
    study, results = campaign
    path = results / "artifacts" / "rsm" / name
    path.unlink()
    path.mkdir()
    capsys.readouterr()
    assert main(["run", str(study), "--results", str(results), "--no-progress"]) == 2
    err = capsys.readouterr().err
    errors = [ln for ln in err.splitlines() if ln.startswith("study: error:")]
    assert "Traceback" not in err and len(errors) == 1, err
    assert name in errors[0] and "folder" in errors[0], errors
    assert path.is_dir()


def test_an_artifacts_folder_that_is_a_file(campaign, capsys):
    """``artifacts`` replaced by a file: ``select`` finds no Pareto model (one line), ``report`` goes on
    without the surfaces, ``run`` cannot save a step there (one line naming it); never a traceback."""
    study, results = campaign
    shutil.rmtree(results / "artifacts")
    (results / "artifacts").write_text("not a folder\n")
    line = _one_line(["select", str(study), "--results", str(results), "--trade", "0.5"], capsys)
    assert "front_model" in line, line
    capsys.readouterr()
    with no_hang():
        assert main(["report", str(study), "--results", str(results), "--quiet", "--format", "md"]) == 0
    capsys.readouterr()
    with no_hang():
        code = main(["run", str(study), "--results", str(results), "--no-progress"])
    err = capsys.readouterr().err
    errors = [ln for ln in err.splitlines() if ln.startswith("study: error:")]
    assert code == 2 and "Traceback" not in err and len(errors) == 1 and "artifacts" in errors[0], err


_CHILD = """
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, 3 * 2**30))
from workflows.cli import main
sys.exit(main(sys.argv[1:]))
"""


@pytest.mark.parametrize("target", [("summary.json",), ("campaign.sqlite",),
                                    ("artifacts", "rsm", "artifact.npz"),
                                    ("artifacts", "rsm", "artifact.json")])
def test_a_file_replaced_by_dev_zero_is_refused_in_bounded_memory(campaign, target):
    """Read without the check, ``/dev/zero`` fills memory: the child's address space is capped at
    3 GB, so the old code fails with a MemoryError traceback instead of exhausting the machine."""
    study, results = campaign
    path = results.joinpath(*target)
    path.unlink()
    path.symlink_to("/dev/zero")
    command = ["run", str(study), "--results", str(results), "--no-progress", "--until", "rsm"]
    done = subprocess.run([sys.executable, "-c", _CHILD, *command], capture_output=True, text=True,
                          timeout=240, cwd=REPO)
    err = done.stderr.strip().splitlines()
    assert "Traceback" not in done.stderr and "MemoryError" not in done.stderr, done.stderr[-2000:]
    if target[0] == "artifacts":   # a step's artifact: refused with one line, the step recomputed
        assert done.returncode == 0, done.stderr
        refused = [ln for ln in err if "refused" in ln]
        assert len(refused) == 1 and "character device" in refused[0], err
    else:
        assert done.returncode == 2 and len(err) == 1, err
        assert target[0] in err[0] and "character device" in err[0], err


def test_a_study_file_that_is_a_fifo_says_so(tmp_path, capsys):
    """``read_text`` never opens it (it would block) and no longer calls it a folder."""
    study = tmp_path / "study.yaml"
    os.mkfifo(study)
    line = _one_line(["validate", str(study)], capsys)
    assert "FIFO" in line and "folder" not in line, line


def test_an_npz_header_stating_a_huge_shape_is_refused(campaign, capsys):
    """A consistent json/npz pair whose ``.npy`` header states 10**12 values for 64 bytes of data:
    numpy allocated the stated shape first (a MemoryError traceback); now refused, step recomputed."""
    import hashlib
    import io
    import json
    import zipfile

    import numpy as np
    from numpy.lib import format as npy_format

    study, results = campaign
    folder = results / "artifacts" / "rsm"
    with np.load(folder / "artifact.npz") as data:
        arrays = {name: data[name] for name in data.files}
    first = next(iter(arrays))
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        for name, array in arrays.items():
            with archive.open(f"{name}.npy", "w") as member:
                if name == first:
                    npy_format.write_array_header_1_0(
                        member, {"descr": "<f8", "fortran_order": False, "shape": (10**12,)})
                    member.write(bytes(64))
                else:
                    npy_format.write_array(member, array)
    blob = buffer.getvalue()
    (folder / "artifact.npz").write_bytes(blob)
    document = json.loads((folder / "artifact.json").read_text())
    document["npz_sha256"] = hashlib.sha256(blob).hexdigest()
    (folder / "artifact.json").write_text(json.dumps(document))
    capsys.readouterr()
    assert main(["run", str(study), "--results", str(results), "--no-progress", "--until", "rsm"]) == 0
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if "refused" in ln]
    assert "Traceback" not in err and len(lines) == 1 and "states shape" in lines[0], err


@pytest.mark.parametrize("command", [["status"], ["select", "--trade", "0.5"], ["run", "--no-progress"]])
def test_a_summary_nested_too_deeply_is_one_line(campaign, capsys, command):
    """200 000 nested lists: ``json.loads`` raised RecursionError (a traceback); the file is kept."""
    study, results = campaign
    text = '{"steps": ' + "[" * 200_000 + "]" * 200_000 + "}"
    (results / "summary.json").write_text(text)
    line = _one_line([command[0], str(study), "--results", str(results), *command[1:]], capsys)
    assert "summary.json" in line and "nested too deeply" in line, line
    assert (results / "summary.json").read_text() == text


def test_a_row_nested_too_deeply_is_one_line(campaign, capsys):
    """A store row whose ``outputs`` is 200 000 nested lists: RecursionError before; now the row's
    one-line message (the store left as it was)."""
    import sqlite3

    study, results = campaign
    with contextlib.closing(sqlite3.connect(results / "campaign.sqlite")) as db:
        key = db.execute("SELECT key FROM evaluations LIMIT 1").fetchone()[0]
        db.execute("UPDATE evaluations SET outputs = ? WHERE key = ?", ("[" * 200_000 + "]" * 200_000, key))
        db.commit()
    line = _one_line(["export", str(study), "--results", str(results)], capsys)
    assert "campaign.sqlite" in line and ".outputs" in line, line
