"""A results folder prepared by someone else (hostile10): links planted under the temporary names the
writers used, series files that are not files, and a ``--backend`` that cannot be an address.

Before, every atomic write went through a predictable name (``summary.<pid>.tmp``,
``artifact.json.<pid>.tmp``, ``series/.<key>.<pid>.tmp.npz``): a symbolic link planted there made the
write go to the link's target (any file the user may write) and then renamed the link over the
result. ``--backend dask://nohost:99999`` passed when nothing was left to evaluate. A FIFO in place of
a series file hung ``Campaign.load_series``; a folder or a garbage file was a traceback."""

from __future__ import annotations

import os
import sqlite3
import stat
from pathlib import Path

import numpy as np
import pytest

from simulators.atomic_file import atomic_writer, write_text_atomically
from simulators.errors import InputError
from tests.finished_campaign import campaign_fixtures
from tests.no_hang import no_hang
from tests.study_texts import small_front_study
from workflows.backend_address import parse_backend
from workflows.campaign import Campaign
from workflows.cli import main

STUDY = small_front_study("planted", 10, 3)

VICTIM_TEXT = "a file of the user's that no study may write\n"


base, campaign = campaign_fixtures("planted", STUDY)


def _victim(tmp_path: Path, name: str) -> Path:
    victim = tmp_path / f"victim-{name}"
    victim.write_text(VICTIM_TEXT)
    return victim


# -- --backend ------------------------------------------------------------------------------------------

@pytest.mark.parametrize("text", [
    "dask://nohost:99999", "dask://host:0", "dask://host:65536", "dask://host:-1", "dask://host:",
    "dask://:8786", "dask://nohost", "dask://bad host:8786", "dask://-host:8786", "dask://a..b:8786",
    "dask://1.2.3.999:8786", "dask://[zz::1]:8786", "dask://[1.2.3.4]:8786", "tcp://host:8786",
    "dask:/host:8786", "dask://host:８７８６",
])
def test_a_bad_backend_is_one_line_even_with_nothing_to_evaluate(campaign, capsys, text):
    """The campaign is finished, so no connection is tried: the old code exited 0 for a port out of
    range, a host with a space, a fullwidth port (``str.isdigit`` accepts it) or an IPv4 octet 999."""
    study, results = campaign
    capsys.readouterr()
    code = main(["run", str(study), "--results", str(results), "--no-progress", "--backend", text])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "Traceback" not in err[0], err
    assert "--backend" in err[0] and "65535" in err[0], err


@pytest.mark.parametrize("text, address", [
    ("dask://127.0.0.1:8786", "tcp://127.0.0.1:8786"), ("dask://[::1]:8786", "tcp://[::1]:8786"),
    ("dask://scheduler.example.org:1", "tcp://scheduler.example.org:1"),
    ("dask://node-07:65535", "tcp://node-07:65535"), ("loky", None), (None, None),
])
def test_a_good_backend_is_the_scheduler_address(text, address):
    assert parse_backend(text) == address


# -- atomic writes ----------------------------------------------------------------------------------------

def test_the_atomic_writer_replaces_a_planted_link_and_not_its_target(tmp_path):
    victim = _victim(tmp_path, "target")
    target = tmp_path / "out.json"
    target.symlink_to(victim)
    write_text_atomically(target, "new\n")
    assert victim.read_text() == VICTIM_TEXT
    assert not target.is_symlink() and target.read_text() == "new\n"
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_the_atomic_writer_gives_umask_permissions_and_cleans_up_on_failure(tmp_path):
    """``mkstemp`` makes 0o600 files: a colleague sharing the folder could not read the summary."""
    previous = os.umask(0o022)
    try:
        path = write_text_atomically(tmp_path / "a.txt", "x")
        assert stat.S_IMODE(path.stat().st_mode) == 0o644
        with pytest.raises(RuntimeError), atomic_writer(path) as handle:
            handle.write(b"half")
            raise RuntimeError("the writer failed")
    finally:
        os.umask(previous)
    assert path.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_links_planted_under_the_old_temporary_names_do_not_redirect_a_run(campaign, tmp_path, capsys):
    """The old writers' names for this process: each a link to a victim file. ``study run`` recomputes
    the surrogate (its artifact removed) and rewrites the summary; no victim changes and the results
    are regular files, not the planted links renamed into place."""
    study, results = campaign
    folder = results / "artifacts" / "rsm"
    (folder / "artifact.json").unlink()
    planted = {results / f"summary.{os.getpid()}.tmp": _victim(tmp_path, "summary"),
               folder / f"artifact.json.{os.getpid()}.tmp": _victim(tmp_path, "json"),
               folder / f"artifact.npz.{os.getpid()}.tmp": _victim(tmp_path, "npz")}
    for link, victim in planted.items():
        link.symlink_to(victim)
    capsys.readouterr()
    assert main(["run", str(study), "--results", str(results), "--no-progress"]) == 0
    for victim in planted.values():
        assert victim.read_text() == VICTIM_TEXT, victim
    for path in (results / "summary.json", folder / "artifact.json", folder / "artifact.npz"):
        assert path.is_file() and not path.is_symlink(), path
    assert main(["status", str(study), "--results", str(results)]) == 0


def test_a_link_planted_under_the_old_series_name_does_not_redirect_the_series(tmp_path):
    store = Campaign(tmp_path / "c")
    key = "ab" * 32
    store.request("doe", [(key, {"x": 0.5}, {"x": 0.5})])
    store.claim([key])
    (tmp_path / "c" / "series").mkdir()
    victim = _victim(tmp_path, "series")
    (tmp_path / "c" / "series" / f".{key}.{os.getpid()}.tmp.npz").symlink_to(victim)
    store.finish(key, status="ok", outputs={"f": 1.0}, series={"t": np.arange(3.0)})
    assert victim.read_text() == VICTIM_TEXT
    record = store.get([key])[key]
    assert np.array_equal(store.load_series(record)["t"], [0.0, 1.0, 2.0])
    assert not (tmp_path / "c" / record.series_path).is_symlink()


# -- series files that are not series files ---------------------------------------------------------------

def _stored_series(tmp_path: Path) -> tuple[Campaign, object, Path]:
    store = Campaign(tmp_path / "c")
    key = "cd" * 32
    store.request("doe", [(key, {"x": 0.5}, {"x": 0.5})])
    store.claim([key])
    store.finish(key, status="ok", outputs={"f": 1.0}, series={"t": np.arange(4.0)})
    record = store.get([key])[key]
    return store, record, tmp_path / "c" / record.series_path


def _replace_with(path: Path, kind: str) -> None:
    path.unlink()
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "dev-zero":
        path.symlink_to("/dev/zero")
    elif kind == "folder":
        path.mkdir()
    elif kind == "garbage":
        path.write_bytes(b"PK\x03\x04 not really a zip")
    elif kind == "npy":
        with open(path, "wb") as handle:
            np.save(handle, np.arange(3.0))
    elif kind == "pickle":
        np.savez(open(path, "wb"), t=np.array([{"a": 1}], dtype=object))  # noqa: SIM115


@pytest.mark.parametrize("kind, words", [("fifo", "FIFO"), ("dev-zero", "character device"),
                                         ("folder", "folder"), ("garbage", "not an npz"),
                                         ("npy", "not an npz"), ("pickle", "ValueError")])
def test_load_series_refuses_what_is_not_an_npz_of_arrays(tmp_path, kind, words):
    """The FIFO hung in ``open``; the folder, the garbage and the pickle were tracebacks of other
    types; the single ``.npy`` came back as an array, not the named arrays."""
    store, record, path = _stored_series(tmp_path)
    _replace_with(path, kind)
    with no_hang(), pytest.raises(InputError) as caught:
        store.load_series(record)
    line = str(caught.value)
    assert "\n" not in line and path.name in line and words in line, line


def test_a_report_with_a_damaged_series_file_says_so_and_goes_on(campaign, capsys):
    """A row pointing at a garbage ``series/*.npz`` (the baseline's): one line naming it, the report is
    written; before, ``numpy.load`` raised a traceback and no report was written."""
    study, results = campaign
    db = sqlite3.connect(results / "campaign.sqlite")
    key = db.execute("SELECT key FROM evaluations WHERE status = 'ok' LIMIT 1").fetchone()[0]
    db.execute("UPDATE evaluations SET series_path = ?", (f"series/{key}.npz",))
    db.commit()
    db.close()
    (results / "series").mkdir(exist_ok=True)
    (results / "series" / f"{key}.npz").write_bytes(b"garbage, not a zip")
    capsys.readouterr()
    with no_hang(120):
        code = main(["report", str(study), "--results", str(results), "--quiet", "--format", "md"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 0, err
    said = [ln for ln in err if f"{key}.npz" in ln]
    assert said and all("Traceback" not in ln for ln in err), err
    assert (results / "report" / "report.md").is_file()


# -- a read-only campaign folder ----------------------------------------------------------------------------
# Running as root, permissions do not stop writes, so the read-only mount is simulated by its statvfs
# flag (ST_RDONLY) for the campaign folder. On a real read-only tmpfs (mount -o remount,ro) the same
# commands were run by hand with the same results (docs/reliability.md, session 9); before, status,
# select and export all said the store was damaged ("unable to open database file ... move it away").

@pytest.fixture()
def read_only(campaign, monkeypatch):
    study, results = campaign
    real = os.statvfs

    class Flags:
        def __init__(self, info):
            self.f_flag = info.f_flag | os.ST_RDONLY

    def statvfs(path):
        info = real(path)
        return Flags(info) if Path(path).resolve().is_relative_to(results.resolve()) else info

    monkeypatch.setattr(os, "statvfs", statvfs)
    return study, results


def _files(results: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in results.iterdir() if p.is_file()}


def test_a_read_only_campaign_can_be_read_and_is_not_touched(read_only, tmp_path, capsys):
    """``status`` and ``export --output`` elsewhere read the store opened immutable, and every file
    stays byte for byte. (Only on a real read-only mount did the old code fail here, saying the store
    was damaged: the simulation cannot make SQLite's own open fail, so this test holds the new path
    working, not the old failure.)"""
    study, results = read_only
    before = _files(results)
    assert main(["status", str(study), "--results", str(results)]) == 0
    out = tmp_path / "e.csv"
    assert main(["export", str(study), "--results", str(results), "--output", str(out)]) == 0
    assert len(out.read_text().splitlines()) == 1 + 11  # header, the DOE's 10 designs and the baseline
    assert _files(results) == before


@pytest.mark.parametrize("command, option", [(["select", "--trade", "0.5"], "--results"),
                                             (["export"], "--output"),
                                             (["run", "--no-progress"], "--results")])
def test_a_write_into_a_read_only_campaign_is_refused_up_front(read_only, capsys, command, option):
    study, results = read_only
    before = _files(results)
    capsys.readouterr()
    code = main([command[0], str(study), "--results", str(results), *command[1:]])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and option in err[0] and "read-only" in err[0].lower(), err
    assert _files(results) == before


def test_a_claim_on_a_read_only_store_is_one_line(read_only):
    _, results = read_only
    store = Campaign(results)
    with pytest.raises(InputError, match="read-only file system") as caught:
        store.claim(["00" * 32])
    assert "\n" not in str(caught.value)
    store.close()


# -- study select --trade (a command-line value, on the same finished campaign) ------------------------------

@pytest.mark.parametrize("value", ["nan", "inf", "1.0000001", "1_0"])
def test_select_trade_out_of_range_names_the_option(campaign, capsys, value):
    """The range error named ``select`` (the selection step), not the ``--trade`` option given."""
    study, results = campaign
    before = (results / "summary.json").read_bytes()
    capsys.readouterr()
    code = main(["select", str(study), "--results", str(results), "--trade", value])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("study: error: --trade: expected a number in [0, 1]"), err
    assert (results / "summary.json").read_bytes() == before


def test_select_trade_minus_zero_is_zero(campaign, capsys):
    study, results = campaign
    capsys.readouterr()
    assert main(["select", str(study), "--results", str(results), "--trade", "-0"]) == 0
    out = capsys.readouterr().out
    assert "trade 0 " in out and "-0" not in out, out


# -- study sensitivity: --jobs and --results as study run's ----------------------------------------------

def test_sensitivity_jobs_are_capped_as_run_jobs(campaign, capsys):
    """``--jobs 100000`` was accepted (Morris would start that many workers)."""
    study, results = campaign
    capsys.readouterr()
    code = main(["sensitivity", str(study), "--results", str(results), "--jobs", "100000"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--jobs: expected at most" in err[0], err
    assert "--allow-oversubscribe" in err[0]


def test_sensitivity_results_under_a_file_is_one_line(campaign, capsys):
    """A ``NotADirectoryError`` traceback before."""
    study, results = campaign
    capsys.readouterr()
    code = main(["sensitivity", str(study), "--results", str(results / "summary.json" / "x")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("study: error: --results:"), err


def test_report_files_planted_as_links_are_replaced_not_written_through(campaign, tmp_path, capsys):
    """``report/report.md`` and ``report/evaluations.csv`` planted as links to a user's file: the old
    ``write_text`` / ``to_csv`` overwrote that file."""
    study, results = campaign
    folder = results / "report"
    folder.mkdir()
    victims = {name: _victim(tmp_path, name) for name in ("report.md", "evaluations.csv")}
    for name, victim in victims.items():
        (folder / name).symlink_to(victim)
    capsys.readouterr()
    assert main(["report", str(study), "--results", str(results), "--quiet", "--format", "md,csv"]) == 0
    for name, victim in victims.items():
        assert victim.read_text() == VICTIM_TEXT, name
        assert (folder / name).is_file() and not (folder / name).is_symlink(), name
