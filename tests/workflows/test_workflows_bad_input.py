"""Bad input of every kind (issue 18, "Clean errors everywhere"; docs/reliability.md, "Bad input"):
study and data files (binary, non-UTF-8, alias bombs, deep nesting, huge values, out-of-range values,
over the documented limits) and command lines. Each must exit 2 with exactly one line of at most 300
characters on stderr, no traceback, and never echo a file's content."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

from workflows.cli import main

ROOT = Path(__file__).resolve().parents[2]
STUDIES = ROOT / "studies"

ANALYTIC = """\
name: bad-input
adapter:
  name: analytic
  config: {problem: zdt1, dimension: 3}
variables:
  x1: {bounds: [0, 1]}
  x2: {bounds: [0, 1]}
  x3: {bounds: [0, 1]}
outputs:
  f1: {sense: minimise}
pipeline:
  - {name: doe, step: doe, method: lhs, samples: 5, seed: 1}
"""
BOMB = "".join(f"{c}: &{c} [{', '.join(['*' + p] * 9 if p else ['lol'] * 9)}]\n"
               for p, c in zip(["", *"abcdefgh"], "abcdefghi", strict=True))
SECRET = "top-secret-content-never-printed"


def _mission_tree(tmp: Path) -> Path:
    """A copy of the shipped studies folder (police study and its data files) in ``tmp``."""
    target = tmp / "studies"
    if not target.exists():
        shutil.copytree(STUDIES, target)
    return target


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


def _study(tmp: Path, text: str) -> list[str]:
    path = tmp / "study.yaml"
    path.write_text(text)
    return ["validate", str(path)]


def _analytic(old: str, new: str) -> Callable[[Path], list[str]]:
    def setup(tmp: Path) -> list[str]:
        assert old in ANALYTIC, old
        return _study(tmp, ANALYTIC.replace(old, new, 1))
    return setup


def _raw_study(data: bytes) -> Callable[[Path], list[str]]:
    def setup(tmp: Path) -> list[str]:
        path = tmp / "study.yaml"
        path.write_bytes(data)
        return ["validate", str(path)]
    return setup


def _data_file(relative: str, content: bytes | None = None, edit: tuple | None = None,
               command: str = "validate") -> Callable[[Path], list[str]]:
    """Replace (``content``) or edit (``(old, new)`` or several) one data file of the police study,
    then run ``command`` on the study."""

    def setup(tmp: Path) -> list[str]:
        tree = _mission_tree(tmp)
        path = tree / relative
        if content is not None:
            path.write_bytes(content)
        for old, new in ([edit] if edit and isinstance(edit[0], str) else edit or []):
            _edit(path, old, new)
        return [command, str(tree / "police.yaml")]
    return setup


def _file_command(command: list[str], relative: str, content: bytes | None = None,
                  edit: tuple[str, str] | None = None) -> Callable[[Path], list[str]]:
    """``study <command[0]> <data file> <command[1:]>`` on a replaced or edited copy of a data file."""

    def setup(tmp: Path) -> list[str]:
        tree = _mission_tree(tmp)
        path = tree / relative
        if content is not None:
            path.write_bytes(content)
        if edit is not None:
            _edit(path, *edit)
        return [command[0], str(path), *command[1:]]
    return setup


def _spectra(rows: list[list[float]] | None = None, content: bytes | None = None):
    def setup(tmp: Path) -> list[str]:
        path = tmp / "spectra.csv"
        if content is not None:
            path.write_bytes(content)
        else:
            header = "time_s," + ",".join(f"b{i}" for i in range(24))
            path.write_text(header + "\n" + "\n".join(",".join(str(v) for v in row) for row in rows) + "\n")
        return ["noise-metrics", str(path), "--json"]
    return setup


def _cli(*argv: str, tree: bool = False) -> Callable[[Path], list[str]]:
    """A command line; ``{studies}`` and ``{tmp}`` in arguments are the copied studies and the tmp folder."""

    def setup(tmp: Path) -> list[str]:
        studies = _mission_tree(tmp) if tree else STUDIES
        (tmp / "a-file").write_text("not a folder\n")
        return [a.format(studies=studies, tmp=tmp) for a in argv]
    return setup


BO105 = "aircraft/bo105.yaml"
ENGINE = "engines/allison-250-c20b.yaml"
MISSION = "missions/police.yaml"
NOISE = "noise/police.yaml"
LATIN1 = "name: caf\xe9\n".encode("latin-1")
BINARY = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + bytes(range(256))

CASES: list[tuple[str, Callable[[Path], list[str]]]] = [
    # --- the study file: reading
    ("study binary", _raw_study(BINARY)),
    ("study not UTF-8", _raw_study(b"name: " + "\xe9t\xe9".encode("latin-1") + b"\n")),
    ("study UTF-16", _raw_study(ANALYTIC.encode("utf-16"))),
    ("study alias bomb", _raw_study(BOMB.encode())),
    ("study recursive alias", _raw_study(b"name: &a [*a]\n")),
    ("study nested 20000 deep", _raw_study(b"name: " + b"[" * 20000 + b"]" * 20000 + b"\n")),
    ("study larger than the cap", _raw_study(b"# " + b"x" * (2 * 2**20) + b"\n")),
    ("study python tag", _raw_study(b"name: !!python/object/apply:os.system [echo hi]\n")),
    ("study duplicate key", _analytic("  x2: {bounds", "  x1: {bounds")),
    ("study tab indentation", _raw_study(ANALYTIC.replace("  x1:", "\tx1:").encode())),
    ("study a list", _raw_study(b"- a\n- b\n")),
    ("study empty", _raw_study(b"")),
    ("study missing", lambda tmp: ["validate", str(tmp / "absent.yaml")]),
    ("study a folder", lambda tmp: ["validate", str(tmp)]),
    # --- the study file: values
    ("study key of 100k characters", _analytic("outputs:", "o" * 100_000 + ": 1\noutputs:")),
    ("study value of 1 MB", _analytic("name: bad-input", "name: " + "n" * 2**20)),
    ("variable name with a newline", _analytic("  x3: {bounds", '  "x3\\nrm -rf": {bounds')),
    ("bounds of three numbers", _analytic("x1: {bounds: [0, 1]}", "x1: {bounds: [0, 1, 2]}")),
    ("bounds NaN", _analytic("x1: {bounds: [0, 1]}", "x1: {bounds: [.nan, 1]}")),
    ("baseline infinite", _analytic("x1: {bounds: [0, 1]}", "x1: {bounds: [0, 1], baseline: .inf}")),
    ("baseline a boolean", _analytic("x1: {bounds: [0, 1]}", "x1: {bounds: [0, 1], baseline: true}")),
    ("variable a list", _analytic("x1: {bounds: [0, 1]}", "x1: [0, 1]")),
    ("drives empty", _analytic("x1: {bounds: [0, 1]}", "x1: {bounds: [0, 1], drives: []}")),
    ("description a mapping", _analytic("name: bad-input", "name: bad-input\ndescription: {a: 1}")),
    ("adapter without name", _analytic("  name: analytic\n", "")),
    ("adapter config a list", _analytic("config: {problem: zdt1, dimension: 3}", "config: [zdt1]")),
    ("fixed value a list", _analytic("outputs:", "fixed: {x9: [1, 2]}\noutputs:")),
    ("sense a boolean", _analytic("f1: {sense: minimise}", "f1: {sense: true}")),
    ("pipeline a mapping", _analytic("pipeline:\n  - {name", "pipeline:\n  {name")),
    ("pipeline entry a text", _analytic("  - {name: doe, step: doe, method: lhs, samples: 5, seed: 1}",
                                        "  - doe")),
    ("step name with a slash", _analytic("name: doe, step", "name: do/e, step")),
    # --- the study file: documented limits
    ("samples above the limit", _analytic("samples: 5", "samples: 1000000000")),
    ("maximin samples above the limit", _analytic("samples: 5", "samples: 50000")),
    ("center plan above the plan limit", lambda tmp: _study(tmp, ANALYTIC.replace(
        "dimension: 3", "dimension: 30").replace("  x1: {bounds: [0, 1]}\n", "".join(
            f"  x{i}: {{bounds: [0, 1]}}\n" for i in range(4, 31)) + "  x1: {bounds: [0, 1]}\n").replace(
        "samples: 5, seed: 1", "samples: 1000000, criterion: center, seed: 1"))),
    ("dimension above the limit", _analytic("dimension: 3", "dimension: 100000000")),
    ("front points above the limit", _analytic(
        "  - {name: doe, step: doe, method: lhs, samples: 5, seed: 1}",
        "  - {name: doe, step: doe, method: lhs, samples: 5, seed: 1}\n"
        "  - {name: front, step: pareto, points: 1000000}")),
    ("more variables than the limit", lambda tmp: _study(tmp, ANALYTIC.replace(
        "  x1: {bounds: [0, 1]}\n", "".join(f"  v{i}: {{bounds: [0, 1]}}\n" for i in range(1001))))),
    # --- data files of a mission study: reading
    ("aircraft binary", _data_file(BO105, BINARY)),
    ("aircraft not UTF-8", _data_file(BO105, LATIN1)),
    ("aircraft alias bomb", _data_file(BO105, BOMB.encode())),
    ("aircraft names /etc/passwd", _data_file("police.yaml", edit=(
        "aircraft: aircraft/bo105.yaml", "aircraft: ../../../../../../etc/passwd"))),
    ("aircraft a secret text file", _data_file(BO105, f"{SECRET}\n{SECRET}\n".encode())),
    ("engine binary", _data_file(ENGINE, BINARY)),
    ("engine not UTF-8", _data_file(ENGINE, LATIN1)),
    ("mission binary", _data_file(MISSION, BINARY)),
    ("mission not UTF-8", _data_file(MISSION, LATIN1)),
    ("mission alias bomb", _data_file(MISSION, BOMB.encode())),
    ("noise binary", _data_file(NOISE, BINARY)),
    ("noise not UTF-8", _data_file(NOISE, LATIN1)),
    ("noise alias bomb", _data_file(NOISE, BOMB.encode())),
    # --- data files: values and limits
    ("aircraft blade count 100", _data_file(BO105, edit=("n_blades: 4", "n_blades: 100"))),
    ("aircraft radius a text", _data_file(BO105, edit=("radius_m: 4.91", "radius_m: big"))),
    ("aircraft radius 1e308", _data_file(BO105, edit=("radius_m: 4.91", "radius_m: 1.0e308"))),
    ("aircraft unknown key", _data_file(BO105, edit=("  chord_m: 0.27", "  chord_mm: 0.27"))),
    ("aircraft engine file missing", _data_file(BO105, edit=("../engines/allison-250-c20b.yaml",
                                                             "../engines/none.yaml"))),
    ("engine efficiency 2", _data_file(ENGINE, edit=("efficiency: 0.99", "efficiency: 2.0"))),
    ("mission loiter turns 1e6", _data_file(MISSION, edit=("turns: 12", "turns: 1.0e6"))),
    ("mission airspeed 0", _data_file(MISSION, edit=("airspeed_kt: 120", "airspeed_kt: 0"))),
    ("mission longer than 24 h", _data_file(MISSION, edit=[("turns: 12", "turns: 199"),
                                                           ("radius_m: 990", "radius_m: 40000")])),
    ("mission 2000 waypoints", _data_file(MISSION, edit=("waypoints:", "waypoints: [" + ", ".join(
        ["{lat_deg: 59.3, lon_deg: 18.3}"] * 2000) + "]\n    old_waypoints:"))),
    ("mission elements empty", _data_file(MISSION, edit=("elements:", "elements: []\nold:"))),
    ("noise grid 10000 a side", _data_file(NOISE, edit=("grid: null", "grid: {n_lat: 10000, n_lon: 10000}"))),
    ("noise humidity NaN", _data_file(NOISE, edit=("humidity_pct: 70", "humidity_pct: .nan"))),
    ("noise ground soft", _data_file(NOISE, edit=("ground: hard", "ground: soft"))),
    ("noise area points 1e6", _data_file(NOISE, edit=("sample_s: 0.5",
                                                      "sample_s: 0.5\narea_points: 1000000"))),
    # --- command lines
    ("trim 1e9 airspeeds", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300", "--airspeed-kt",
                                "0:100:1e-7")),
    ("trim airspeed NaN", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300", "--airspeed-kt", "nan")),
    ("trim airspeed range to inf", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300",
                                        "--airspeed-kt", "0:inf:1")),
    ("trim mass negative", _cli("trim", str(STUDIES / BO105), "--mass-kg", "-1", "--airspeed-kt", "60")),
    ("trim mass a text", _cli("trim", str(STUDIES / BO105), "--mass-kg", "heavy", "--airspeed-kt", "60")),
    ("trim plot in a missing folder", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300",
                                           "--airspeed-kt", "0:40:20", "--plot", "{tmp}/no/such/p.png")),
    ("trim plot below a file", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300",
                                    "--airspeed-kt", "0:40:20", "--plot", "{tmp}/a-file/p.png")),
    ("trim plot a folder", _cli("trim", str(STUDIES / BO105), "--mass-kg", "2300",
                                "--airspeed-kt", "0:40:20", "--plot", "{tmp}")),
    ("trim aircraft binary", _file_command(["trim", "--mass-kg", "2300", "--airspeed-kt", "60"], BO105,
                                           BINARY)),
    ("engine power NaN", _cli("engine", str(STUDIES / ENGINE), "--power-kW", "nan")),
    ("engine power 1e30 kW", _cli("engine", str(STUDIES / ENGINE), "--power-kW", "1e30")),
    ("engine Mach 5", _cli("engine", str(STUDIES / ENGINE), "--power-kW", "300", "--mach", "5")),
    ("engine file binary", _file_command(["engine", "--power-kW", "300"], ENGINE, BINARY)),
    ("engine file alias bomb", _file_command(["engine", "--power-kW", "300"], ENGINE, BOMB.encode())),
    ("modes aircraft not UTF-8", _file_command(["modes"], BO105, LATIN1)),
    ("modes plot below a file", _cli("modes", str(STUDIES / BO105), "--plot", "{tmp}/a-file/f.png")),
    ("modes 100 modes", _cli("modes", str(STUDIES / BO105), "--modes", "100")),
    ("noise-metrics bands at 1e5 dB", _spectra([[0.5 * i] + [1e5] * 24 for i in range(4)])),
    ("noise-metrics NaN band", _spectra([[0.5 * i] + [60.0] * 23 + ["nan"] for i in range(4)])),
    ("noise-metrics binary", _spectra(content=BINARY)),
    ("noise-metrics not UTF-8", _spectra(content="time_s,caf\xe9\n".encode("latin-1"))),
    ("noise-metrics missing file", lambda tmp: ["noise-metrics", str(tmp / "absent.csv")]),
    ("simulate --set turns 1e6", _cli("simulate", "{studies}/police.yaml", "--set", "loiter1.turns=1e6",
                                      tree=True)),
    ("simulate --set airspeed 0", _cli("simulate", "{studies}/police.yaml", "--set",
                                       "loiter1.airspeed_kt=0", tree=True)),
    ("simulate --set unknown input", _cli("simulate", "{studies}/police.yaml", "--set", "nosuch=1",
                                          tree=True)),
    ("simulate --set without =", _cli("simulate", "{studies}/police.yaml", "--set", "loiter1.turns",
                                      tree=True)),
    ("simulate --set outside bounds", _cli("simulate", str(STUDIES / "analytic-demo.yaml"), "--set",
                                           "x1=99")),
    ("simulate --set the same variable twice", _cli("simulate", str(STUDIES / "analytic-demo.yaml"), "--set",
                                                    "x1=0.2", "--set", "x1=0.7")),
    ("simulate --set waypoint latitude 95", _cli("simulate", "{studies}/police.yaml", "--set",
                                                 "cruise1.waypoints[0].lat_deg=95", tree=True)),
    ("export output below a file", _cli("export", str(STUDIES / "analytic-demo.yaml"), "--output",
                                        "{tmp}/a-file/e.csv")),
    ("schema output below a file", _cli("schema", "--output", "{tmp}/a-file/s.json")),
    ("schema output a folder", _cli("schema", "--output", "{tmp}")),
    ("no command", _cli()),
    ("unknown command", _cli("nosuch")),
    ("unknown top-level option", _cli("--bogus", "run")),
    ("run without a study file", _cli("run")),
    ("validate with extra arguments", _cli("validate", "a.yaml", "b.yaml")),
    # --- design variables against the adapter's inputs (units, the mission's own ranges)
    ("variable units not those of its input", _data_file("police.yaml", edit=(
        "    baseline: 120\n    units: kt\n    drives: [cruise1.airspeed_kt]",
        "    baseline: 120\n    units: m/s\n    drives: [cruise1.airspeed_kt]"))),
    ("variable bounds beyond the mission's range", _data_file("police.yaml", edit=(
        "bounds: [80, 140]\n    baseline: 120\n    units: kt\n    drives: [cruise1.airspeed_kt]",
        "bounds: [80, 1400]\n    baseline: 120\n    units: kt\n    drives: [cruise1.airspeed_kt]"))),
    ("variable bounds to a negative altitude", _data_file("police.yaml", edit=(
        "bounds: [700, 1500]", "bounds: [-90000, 1500]"))),
    # the fuselage interference switched on for an aircraft file without a body
    ("mission with fuselage_interference but no geometry",
     _data_file("aircraft/bo105.yaml",
                edit=("name: Bo105-like", "name: Bo105-like\nfuselage_interference: true"))),
]


@pytest.mark.parametrize("label, setup", CASES, ids=[c[0] for c in CASES])
def test_bad_input_exits_2_with_one_short_line(label, setup, tmp_path, capsys):
    argv = setup(tmp_path)
    try:
        code = main(argv)
    except SystemExit as stop:    # argparse's errors (one line: workflows.commands.trim.one_line_errors)
        code = stop.code
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert code == 2, (label, code, err[-2000:])
    assert len(lines) == 1, (label, err[:2000])
    assert len(lines[0]) <= 300, (label, len(lines[0]), lines[0])
    assert lines[0].startswith("study") and ": error: " in lines[0] and "Traceback" not in err
    assert SECRET not in err and "root:x:0:0" not in err and "lollol" not in err


def test_a_closed_pipe_ends_quietly():
    """``study trim ... | head``: the reader goes away; no traceback, exit 141 (128 + SIGPIPE)."""
    import subprocess
    import sys

    command = [sys.executable, "-m", "workflows", "trim", str(STUDIES / BO105), "--mass-kg", "2300",
               "--airspeed-kt", "0:140:1", "--json"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.read(10)
    process.stdout.close()                  # the reader is gone before the table is written
    err = process.stderr.read().decode()
    assert process.wait(timeout=120) == 141, err
    assert "Traceback" not in err and err == ""


def test_suite_size():
    """Issue 18 asks for at least 100 bad inputs together with the existing bad-input tests."""
    assert len(CASES) >= 90
