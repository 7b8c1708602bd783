"""The ``command`` adapter's hardening: bounded memory for a program that prints a lot, no control
characters substituted into an input deck, a retention limit on failed scratch folders, a fingerprint
of what is run (``{study_dir}/model.py`` too), and the documented ``[python3, model.py, ...]`` example."""

from __future__ import annotations

import resource
import shutil
import sys

import pytest

from simulators.errors import InputError
from workflows.campaign import Campaign
from workflows.pipeline import RunOptions, run_pipeline, study_identity
from workflows.study import load_study

CHATTY = """\
import json, sys
inputs = json.load(open(sys.argv[1]))
block = b"x" * (1 << 20) + b"\\n"
for _ in range({megabytes}):                 # prints {megabytes} MB on stdout and on stderr
    sys.stdout.buffer.write(block)
    sys.stderr.buffer.write(block)
sys.stderr.write("last words of the solver")
json.dump({{"f": inputs["a"] * 3}}, open(sys.argv[2], "w"))
sys.exit(int(inputs["a"] > 0.5))
"""


def _study(write_study, command: str, extra: str = "", samples: int = 2, name: str = "study.yaml"):
    return write_study(
        f"""\
    name: cmd-hard
    adapter:
      name: command
      config:
        command: {command}
        inputs: {{a: {{}}, label: {{default: plain}}}}
        outputs: [f]
        {extra}
    variables:
      a: {{bounds: [0, 1]}}
    pipeline:
      - {{name: doe, step: doe, samples: {samples}, seed: 3}}
    """,
        name,
    )


def test_a_program_printing_300_mb_costs_no_300_mb(tmp_path, write_study):
    command = f'["{sys.executable}", "{tmp_path / "chatty.py"}", "{{inputs}}", "{{outputs}}"]'
    (tmp_path / "chatty.py").write_text(CHATTY.format(megabytes=0))  # warm-up: every import done
    run_pipeline(load_study(_study(write_study, command)), tmp_path / "warm", RunOptions(jobs=1, quiet=True))
    megabytes = 150  # on each of stdout and stderr: 300 MB printed
    (tmp_path / "chatty.py").write_text(CHATTY.format(megabytes=megabytes))
    path = _study(write_study, command)
    before_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # this process's peak so far
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before_kb) / 1024
    assert grown_mb < 50, f"the adapter's process grew by {grown_mb:.0f} MB"
    with Campaign(tmp_path / "r") as campaign:
        records = campaign.records()
    assert len(records) == 3
    for r in records:
        if r.design["a"] > 0.5:  # exit status 1: the error carries the tail of stderr, bounded
            assert r.status == "failed" and "exit status 1" in r.error
            assert r.error.endswith("last words of the solver") and len(r.error) < 2500
        else:
            assert r.status == "ok" and r.outputs["f"] == pytest.approx(3 * r.design["a"])


DECK_PROGRAM = """\
import json, sys
lines = open("deck.in").read().splitlines()
json.dump({"f": float(len(lines))}, open("outputs.json", "w"))
"""


def test_control_characters_in_template_text_are_refused(tmp_path, write_study):
    (tmp_path / "deck.tmpl").write_text("a = {{ a }}\nlabel = {{ label }}\n")
    (tmp_path / "deck.py").write_text(DECK_PROGRAM)
    command = f'["{sys.executable}", deck.py]'
    extra = "template: deck.tmpl\n        input_file: deck.in"
    path = _study(write_study, command, extra)
    # a default with a newline: refused at validation (it is in the adapter's own configuration)
    bad = path.read_text().replace("default: plain", 'default: "plain\\nextra = 1"')
    with pytest.raises(InputError, match=r"adapter.config.inputs.label.default: .*control characters"):
        load_study(write_study(bad, "bad.yaml"))
    # a fixed text value with a newline: the adapter only sees it when evaluating, so the design fails
    # with the reason; a clean value writes a deck of exactly the template's two lines
    for label, expected in (("clean text", "ok"), ("two\\nlines", "failed")):
        text = path.read_text().replace("variables:", f'fixed: {{label: "{label}"}}\nvariables:')
        study = load_study(write_study(text, f"s-{expected}.yaml"))
        run_pipeline(study, tmp_path / expected, RunOptions(jobs=1, quiet=True))
        with Campaign(tmp_path / expected) as campaign:
            records = campaign.records()
        assert {r.status for r in records} == {expected}
        for r in records:
            if expected == "ok":
                assert r.outputs["f"] == 2.0
            else:
                assert "UnsafeValue" in r.error and "'label'" in r.error and "U+000A" in r.error


def test_a_template_field_without_a_value_fails_its_design(tmp_path, write_study):
    """An input with no default that no variable drives leaves its template field without a value:
    the design fails naming the field, never a deck with an empty string in its place."""
    (tmp_path / "deck.tmpl").write_text("a = {{ a }}\nz = {{ z }}\n")
    (tmp_path / "deck.py").write_text(DECK_PROGRAM)
    extra = "template: deck.tmpl\n        input_file: deck.in"
    path = _study(write_study, f'["{sys.executable}", deck.py]', extra)
    path.write_text(path.read_text().replace("label: {default: plain}", "label: {default: plain}, z: {}"))
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    with Campaign(tmp_path / "r") as campaign:
        records = campaign.records()
    assert records and all(r.status == "failed" and "{{ z }}" in r.error for r in records)


FAILING = """\
import sys
sys.exit(2)
"""


def test_failed_scratch_folders_are_kept_up_to_the_limit(tmp_path, write_study):
    (tmp_path / "failing.py").write_text(FAILING)
    scratch = tmp_path / "scratch"
    command = f'["{sys.executable}", failing.py]'
    path = _study(write_study, command, f"scratch_dir: {scratch}\n        keep_failed: 3", samples=7)
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    with Campaign(tmp_path / "r") as campaign:
        assert campaign.counts()["total"]["failed"] == 8
    kept = sorted(scratch.iterdir())
    assert len(kept) == 3 and all((p / "FAILED").read_text().startswith("CommandFailed") for p in kept)
    with pytest.raises(InputError, match="adapter.config.keep_failed"):
        load_study(_study(write_study, command, "keep_failed: -1", name="bad.yaml"))


MODEL = """\
import json, sys
a = json.load(open(sys.argv[1]))["a"]
json.dump({"f": SCALE * a}, open(sys.argv[2], "w"))
"""


@pytest.mark.parametrize("program", ["{study_dir}/model.py", "model.py"])
def test_the_fingerprint_hashes_the_program_that_is_run(tmp_path, write_study, program):
    (tmp_path / "model.py").write_text("SCALE = 2.0\n" + MODEL)
    path = _study(write_study, f'["{sys.executable}", "{program}", "{{inputs}}", "{{outputs}}"]')
    before = study_identity(load_study(path))
    (tmp_path / "model.py").write_text("SCALE = 5.0\n" + MODEL)
    assert study_identity(load_study(path)) != before  # the edited program is a new model


def test_the_documented_example_runs_a_program_of_the_study_folder(tmp_path, write_study):
    """``command: [python3, model.py, "{inputs}", "{outputs}"]`` from docs/study-files.md: the program
    runs in its scratch folder, ``model.py`` is the study folder's."""
    python3 = shutil.which("python3")
    assert python3, "python3 must be on PATH (the documented example names it)"
    (tmp_path / "model.py").write_text("SCALE = 2.0\n" + MODEL)
    path = _study(write_study, '[python3, model.py, "{inputs}", "{outputs}"]', samples=4)
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=2, quiet=True))
    with Campaign(tmp_path / "r") as campaign:
        records = campaign.records()
    assert len(records) == 5
    assert all(r.status == "ok" and r.outputs["f"] == pytest.approx(2.0 * r.design["a"]) for r in records)


@pytest.mark.parametrize(("extra", "key"), [
    ("timeout_s: .inf", "adapter.config.timeout_s"),        # inf: every design would be stored as failed
    ("timeout_s: 0", "adapter.config.timeout_s"),
    ("input_file: ../outside.json", "adapter.config.input_file"),
    ("output_file: /tmp/x.json", "adapter.config.output_file"),
    ("keep_workdir: sometimes", "adapter.config.keep_workdir"),
    ("env: {A: [1, 2]}", "adapter.config.env"),
    ("colour: red", "adapter.config.colour"),
])
def test_bad_configuration_names_the_key(tmp_path, write_study, extra, key):
    """The command adapter's configuration is validated by its schema (CommandConfig)."""
    with pytest.raises(InputError) as error:
        load_study(_study(write_study, f"[{sys.executable}, model.py]", extra, name="bad.yaml"))
    assert error.value.key.startswith(key), error.value


def test_bad_port_declarations_name_the_key(tmp_path, write_study):
    """Declared inputs and outputs (simulators/declared_ports.py): a NaN default, an unknown key."""
    text = _study(write_study, f"[{sys.executable}, model.py]").read_text()
    for old, new, key in (("label: {default: plain}", "label: {default: .nan}", "inputs.label.default"),
                          ("label: {default: plain}", "label: {unit: m}", "inputs.label.unit"),
                          ("outputs: [f]", "outputs: []", "outputs")):
        bad = tmp_path / "ports.yaml"
        bad.write_text(text.replace(old, new))
        with pytest.raises(InputError) as error:
            load_study(bad)
        assert error.value.key == f"adapter.config.{key}", error.value
