"""Bad values of the newest study options (hostile10, session 9): each is one line naming the file and
the key, exit 2, at validation, before anything is simulated.

Before: ``nsga2: {population: 10**12}`` or ``{generations: 10**12}`` and a pareto ``refine: {points:
10**12}`` passed validation and the step then hung or took all memory; an ``uncertain:`` distribution
whose width overflows (``[-1e308, 1e308]``, or a normal with mean +- 3 std beyond the largest float)
passed and every sample was infinite; an ``uncertainty`` step without an ``uncertain:`` section passed
``validate`` and stopped ``run`` only after the steps before it had simulated; ``designs: [opt, opt]``
passed the designs check and ``designs: opt`` blamed ``reference``, a key the file did not have."""

from __future__ import annotations

import textwrap

import pytest

from simulators.errors import InputError
from tests.study_texts import two_objective_study
from workflows.cli import main

FRONT = "  - {{name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 5, verify: 2, {}}}\n"
BASE = """\
  - {name: doe, step: doe, samples: 10, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
"""
UNCERTAIN_STUDY = """\
name: unc
adapter: {{name: analytic, config: {{problem: sphere, dimension: 2, data: model.yaml}}}}
variables:
  x1: {{bounds: [0, 1], baseline: 0.9}}
  x2: {{bounds: [0, 1], baseline: 0.1}}
outputs:
  f: {{sense: minimise}}
{uncertain}
pipeline:
  - {{name: doe, step: doe, samples: 8, seed: 1}}
  - {{name: rsm, step: surrogate, data: doe, method: rbf, validation: none}}
  - {{name: opt, step: optimise, surrogate: rsm, objective: f, restarts: 0}}
  - {{name: robust, step: uncertainty, samples: 4, {step}}}
"""
OFFSET = "  s: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 1}"


def _validate(path, capsys) -> str:
    capsys.readouterr()
    code = main(["validate", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "Traceback" not in err[0], err
    assert str(path.name) in err[0], err
    return err[0]


@pytest.mark.parametrize("options, key", [
    ("method: nsga2, nsga2: {population: 1000000000000}", "pipeline.front.nsga2.population"),
    ("method: nsga2, nsga2: {generations: 1000000000000}", "pipeline.front.nsga2.generations"),
    ("method: nsga2, nsga2: {population: 10001}", "pipeline.front.nsga2.population"),
    ("refine: {points: 1000000000000}", "pipeline.front.refine.points"),
])
def test_unbounded_front_options_are_refused(tmp_path, capsys, options, key):
    path = tmp_path / "study.yaml"
    path.write_text(two_objective_study("recent", BASE + FRONT.format(options)), encoding="utf-8")
    line = _validate(path, capsys)
    assert f"{key}: expected an integer in [" in line and "10000]" in line, line


@pytest.mark.parametrize("options", ["method: nsga2, nsga2: {population: 10000, generations: 10000}",
                                     "refine: {points: 10000}"])
def test_the_largest_accepted_front_options_validate(tmp_path, capsys, options):
    path = tmp_path / "study.yaml"
    path.write_text(two_objective_study("recent", BASE + FRONT.format(options)), encoding="utf-8")
    assert main(["validate", str(path)]) == 0


def _uncertain_study(tmp_path, uncertain: str, step: str = "seed: 3"):
    (tmp_path / "model.yaml").write_text("offset: 0.0\nscale: 1.0\n", encoding="utf-8")
    section = f"uncertain:\n{textwrap.indent(uncertain, '  ')}" if uncertain else ""
    path = tmp_path / "study.yaml"
    path.write_text(UNCERTAIN_STUDY.format(uncertain=section, step=step), encoding="utf-8")
    return path


@pytest.mark.parametrize("spec, key", [
    ("s: {parameter: 'data:offset', distribution: uniform, lower: -1e308, upper: 1e308}",
     "uncertain.s.upper"),
    ("s: {parameter: 'data:scale', distribution: triangular, lower: -1e308, mode: 0, upper: 1e308}",
     "uncertain.s.upper"),
    ("s: {parameter: 'data:offset', distribution: normal, mean: 1e308, std: 1e308}", "uncertain.s.std"),
    ("s: {parameter: 'data:offset', distribution: normal, mean: 0, std: 1e308}", "uncertain.s.std"),
])
def test_an_uncertain_distribution_of_infinite_width_is_refused(tmp_path, capsys, spec, key):
    line = _validate(_uncertain_study(tmp_path, spec), capsys)
    assert f"{key}: expected" in line and "finite" in line, line


def test_an_uncertainty_step_without_an_uncertain_section_is_refused_at_validation(tmp_path, capsys):
    line = _validate(_uncertain_study(tmp_path, ""), capsys)
    assert "uncertain: expected" in line and "robust" in line, line


@pytest.mark.parametrize("step, words", [
    ("designs: [baseline, opt, opt]", "designs: expected designs each listed once, got 'opt'"),
    ("designs: opt", "designs: expected designs including baseline"),
    ("designs: [opt], reference: baseline", "reference: expected one of the designs (opt)"),
])
def test_uncertainty_designs_name_the_key_at_fault(tmp_path, capsys, step, words):
    line = _validate(_uncertain_study(tmp_path, OFFSET, step), capsys)
    assert f"pipeline.robust.{words}" in line, line


# -- fuselage panel meshes (CSV) ---------------------------------------------------------------------------

def _mesh_file(tmp_path, scale: float = 1.0, prefix: bytes = b"", name: str = "mesh.csv"):
    from simulators.rotorcraft.fuselage.mesh import PanelMesh
    from simulators.rotorcraft.fuselage.mesh_csv import write_panel_csv
    from simulators.rotorcraft.fuselage.shapes import cube_sphere

    path = write_panel_csv(PanelMesh(cube_sphere(3, 1.0).corners_m * scale), tmp_path / name)
    path.write_bytes(prefix + path.read_bytes())
    return path


@pytest.mark.parametrize("scale, prefix, words", [
    (1e300, b"", "within 10000 m"),                        # areas and volume overflowed: NaN accepted
    (1.0, b"# scale_to_m: 1e300\n", "within 10000 m"),
    (1.0, b"\xff# a Latin-1 comment\n", "non-UTF-8 byte at offset 0"),   # a UnicodeDecodeError traceback
])
def test_a_panel_mesh_out_of_range_or_not_text_is_one_line(tmp_path, scale, prefix, words):
    from simulators.rotorcraft.fuselage.mesh_csv import read_panel_csv

    path = _mesh_file(tmp_path, scale, prefix)
    with pytest.raises(InputError) as caught:
        read_panel_csv(path)
    line = str(caught.value)
    assert "\n" not in line and "mesh.csv" in line and "mesh_file" in line and words in line, line


@pytest.mark.parametrize("kind, words", [("fifo", "FIFO"), ("dev-zero", "character device")])
def test_a_panel_mesh_that_is_not_a_file_says_what_it_is(tmp_path, kind, words):
    import os

    from simulators.rotorcraft.fuselage.mesh_csv import read_panel_csv

    path = tmp_path / "mesh.csv"
    os.mkfifo(path) if kind == "fifo" else path.symlink_to("/dev/zero")
    with pytest.raises(InputError, match=words):
        read_panel_csv(path)


def test_a_good_panel_mesh_still_reads(tmp_path):
    from simulators.rotorcraft.fuselage.mesh_csv import read_panel_csv

    mesh = read_panel_csv(_mesh_file(tmp_path, 2.0, b"# a comment\n"))
    # a cube-sphere of radius 2 m: the enclosed volume of its 54 flat panels is below 4/3 pi 2^3 = 33.5
    assert mesh.n_panels == 54 and 0.8 * 33.51 < mesh.enclosed_volume_m3 < 33.51


def test_too_many_load_stations_is_one_line_before_any_trim(capsys):
    """20 000 stations ran for more than 5 minutes (0.045 s of CPU each); 200 is the limit."""
    from pathlib import Path

    aircraft = Path(__file__).resolve().parents[2] / "studies" / "aircraft" / "bo105.yaml"
    stations = ",".join(["0.5"] * 201)
    capsys.readouterr()
    code = main(["trim", str(aircraft), "--mass-kg", "2200", "--airspeed-kt", "80", "--rotor", "level3",
                 "--loads", stations])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--loads: expected at most 200 stations" in err[0], err


# -- tie_break of an optimise step ---------------------------------------------------------------------------

@pytest.mark.parametrize("options, words", [
    # both tolerances: tie_tol won and tie_tol_pct was dropped without a word
    ("tie_tol_pct: 1, tie_tol: 0.1", "pipeline.opt.tie_tol: expected tie_tol or tie_tol_pct, not both"),
    # a tolerance with no tie-break output was ignored
    ("tie_break: [], tie_tol: 0.1", "pipeline.opt.tie_break: expected outputs for the tolerance"),
    # the message said the output had no sense in the study, which it has
    ("sense: max", "pipeline.opt.sense: expected minimise or maximise, got 'max'"),
])
def test_contradictory_tie_break_options_are_refused(tmp_path, capsys, options, words):
    step = f"  - {{name: opt, step: optimise, surrogate: rsm, objective: f1, {options}}}\n"
    path = tmp_path / "study.yaml"
    path.write_text(two_objective_study("recent", BASE + step), encoding="utf-8")
    assert words in _validate(path, capsys)


@pytest.mark.parametrize("name", ["../../../../etc/passwd", "/tmp/elsewhere", "sub/naca0012"])
def test_an_aerofoil_is_a_name_of_the_aerofoils_folder(tmp_path, name):
    """``aerofoil: ../../etc/passwd`` resolved outside studies/aerofoils/ and the error named neither the
    aircraft file nor ``rotor_level3.aerofoil``."""
    from simulators.data_file import validate
    from simulators.rotorcraft.schema.aircraft import RotorLevel3

    with pytest.raises(InputError) as caught:
        validate(RotorLevel3, {"sections": "leishman_beddoes", "aerofoil": name}, tmp_path / "heli.yaml",
                 key="rotor_level3")
    line = str(caught.value)
    assert "heli.yaml" in line and "rotor_level3.aerofoil: expected an aerofoil name" in line, line
    assert validate(RotorLevel3, {"sections": "leishman_beddoes", "aerofoil": "naca0012"}, None).aerofoil \
        == "naca0012"
