"""No code runs from a results folder (issue 18): step artifacts are JSON + npz, never unpickled.

Real crafted payloads are planted in a campaign of the analytic ZDT1 problem (Zitzler, Deb & Thiele
2000): a pickle whose ``__reduce__`` creates a marker file (checked to do so when unpickled), a JSON
artifact naming a class outside our packages, one naming a class merely imported into our packages,
and an npz holding an object array (a pickle in disguise). ``study report``, ``study select`` and
``study run --until rsm`` must never create the marker: the run recomputes the step with one line,
``select`` refuses with one line and exit 2, the report goes on without that step's surfaces."""

from __future__ import annotations

import io
import json
import pickle

import numpy as np
import pytest

from surrogates.codec import CodecError, decode, encode
from tests.finished_campaign import campaign_copy, finished_campaign
from tests.study_texts import two_objective_study
from workflows.cli import main
from workflows.steps.artifacts import canonical_json, inputs_key, read_artifact

STUDY = two_objective_study('crafted', """\
  - {name: doe, step: doe, samples: 24, seed: 4}
  - {name: rsm, step: surrogate, data: doe, method: rbf, per_output: {f2: kpls}, kriging_loo_points: 3}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 6, verify: 0, restarts: 0,
     anchors_from_optima: false}
  - {name: front_model, step: pareto_model, pareto: front}
""")


class Payload:
    """Unpickling this creates the file ``path`` (what an attacker's code would do, harmlessly)."""

    def __init__(self, path: str) -> None:
        self.path = path

    def __reduce__(self):
        return (open, (self.path, "w"))


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    return finished_campaign(tmp_path_factory.mktemp("crafted"), STUDY)


@pytest.fixture()
def campaign(base, tmp_path):
    """A fresh copy of the finished campaign: (study file, results folder, marker path)."""
    return (*campaign_copy(base, tmp_path), tmp_path / "MARKER")


def _plant_pickle(results, step, marker):
    folder = results / "artifacts" / step
    for name in ("artifact.json", "artifact.npz"):
        (folder / name).unlink()
    blob = pickle.dumps({"inputs_hash": "x", "object": Payload(str(marker))})
    (folder / "artifact.pkl").write_bytes(blob)
    return blob


def _rewrite_json(results, step, change):
    path = results / "artifacts" / step / "artifact.json"
    document = json.loads(path.read_text())
    change(document)
    path.write_text(json.dumps(document))


def test_the_payloads_are_real(tmp_path):
    """The planted pickle and npz do create the marker when loaded the unsafe way (so the tests below
    would see it if the code unpickled them)."""
    pickle.loads(pickle.dumps(Payload(str(tmp_path / "a"))))
    assert (tmp_path / "a").exists()
    buffer = io.BytesIO()
    np.savez(buffer, a0=np.array([Payload(str(tmp_path / "b"))], dtype=object))
    np.load(io.BytesIO(buffer.getvalue()), allow_pickle=True)["a0"]
    assert (tmp_path / "b").exists()


def test_an_earlier_format_pickle_is_never_opened_by_run_select_or_report(campaign, capsys):
    study, results, marker = campaign
    _plant_pickle(results, "rsm", marker)
    _plant_pickle(results, "front_model", marker)
    capsys.readouterr()
    assert main(["report", str(study), "--results", str(results), "--format", "md", "--quiet"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["report: artifacts/rsm/artifact.pkl is a pickle of an earlier version, not opened; "
                   "no surfaces of step rsm",
                   "report: artifacts/front_model/artifact.pkl is a pickle of an earlier version, "
                   "not opened; no accepted-trade control for step front_model"]
    assert main(["select", str(study), "--results", str(results), "--trade", "0.5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and len(err[0]) <= 300
    assert "front_model/artifact.pkl is a pickle of an earlier version, not opened" in err[0]
    assert main(["run", str(study), "--results", str(results), "--until", "rsm", "--no-progress"]) == 0
    err = capsys.readouterr().err
    assert err.count("artifacts/rsm/artifact.pkl is a pickle of an earlier version, not opened: "
                     "recomputing step rsm") == 1
    assert not marker.exists()
    folder = results / "artifacts" / "rsm"
    assert (folder / "artifact.json").is_file() and not (folder / "artifact.pkl").exists()


@pytest.mark.parametrize(
    "node, reason",
    [
        ({"$": "dataclass", "class": "subprocess:Popen", "fields": {"args": ["touch", "MARKER"]}},
         "outside the allowed packages"),
        ({"$": "estimator", "class": "os:system", "data": "touch MARKER"}, "outside the allowed packages"),
        ({"$": "estimator", "class": "workflows.pipeline:Path", "data": "MARKER"}, "not a class defined in"),
        ({"$": "dataclass", "class": "surrogates.rbf:RBFSurface", "fields": {}}, "is not a dataclass"),
        # importing workflows.__main__ would run the command line inside the decoder
        ({"$": "dataclass", "class": "workflows.__main__:X", "fields": {}}, "private or special module"),
        ({"$": "estimator", "class": "workflows.steps.base:Record", "data": {}}, "not an estimator"),
    ],
)
def test_a_json_artifact_naming_a_foreign_class_is_refused(campaign, capsys, node, reason):
    study, results, marker = campaign
    node = json.loads(json.dumps(node).replace("MARKER", str(marker)))
    _rewrite_json(results, "front_model", lambda d: d.update(object=node))
    capsys.readouterr()
    assert main(["select", str(study), "--results", str(results), "--trade", "0.5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and len(err[0]) <= 300 and reason in err[0]
    assert "artifacts/front_model/artifact.json refused" in err[0]
    assert "Traceback" not in err[0] and not marker.exists()


def test_an_npz_with_an_object_array_is_refused(campaign, capsys):
    import hashlib

    study, results, marker = campaign
    buffer = io.BytesIO()
    np.savez(buffer, a0=np.array([Payload(str(marker))], dtype=object))
    blob = buffer.getvalue()
    (results / "artifacts" / "front_model" / "artifact.npz").write_bytes(blob)

    def point_to_it(document):  # a consistent pair: only allow_pickle=False stands in the way
        document["npz_sha256"] = hashlib.sha256(blob).hexdigest()
        document["object"] = {"$": "array", "ref": "a0"}

    _rewrite_json(results, "front_model", point_to_it)
    capsys.readouterr()
    assert main(["select", str(study), "--results", str(results), "--trade", "0.5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and len(err[0]) <= 300
    assert "Object arrays cannot be loaded" in err[0] and not marker.exists()


def test_a_run_recomputes_a_refused_artifact_with_one_line(campaign, capsys):
    study, results, marker = campaign
    before = json.loads((results / "summary.json").read_text())["steps"]["rsm"]
    _rewrite_json(
        results, "rsm",
        lambda d: d.update(object={"$": "estimator", "class": "os:system", "data": f"touch {marker}"}),
    )
    capsys.readouterr()
    assert main(["run", str(study), "--results", str(results), "--until", "rsm", "--no-progress"]) == 0
    lines = [ln for ln in capsys.readouterr().err.splitlines() if "refused" in ln]
    assert len(lines) == 1 and lines[0].endswith("recomputing step rsm") and not marker.exists()
    after = json.loads((results / "summary.json").read_text())["steps"]["rsm"]
    assert after["artifact_hash"] == before["artifact_hash"]
    assert after["outputs"] == before["outputs"]  # the same surfaces, refitted on the same data


@pytest.mark.parametrize("step, node, reason", [
    ("rsm", {"a": 1}, "has no 'surfaces'"),
    ("front", [1, 2, 3], "not a mapping"),
    ("front_model", {"surfaces": 5}, "not a ParetoModel"),
])
def test_an_artifact_of_the_wrong_shape_is_refused_with_one_line(campaign, capsys, step, node, reason):
    """A well-formed artifact (its key matches) whose object is not what its step saves: ``study run``
    recomputes it with one line, and ``study select``, which reads the Pareto model, stops with one
    line (exit 2); never a traceback."""
    study, results, _ = campaign
    _rewrite_json(results, step, lambda d: d.update(object=node))
    capsys.readouterr()
    if step == "front_model":
        assert main(["select", str(study), "--results", str(results), "--trade", "0.5"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and reason in err[0] and "Traceback" not in err[0], err
    assert main(["run", str(study), "--results", str(results), "--no-progress"]) == 0
    lines = [ln for ln in capsys.readouterr().err.splitlines() if "refused" in ln]
    assert len(lines) == 1 and reason in lines[0] and lines[0].endswith(f"recomputing step {step}"), lines
    assert main(["select", str(study), "--results", str(results), "--trade", "0.5"]) == 0


def test_a_mismatched_json_npz_pair_is_refused_not_mixed(campaign):
    _, results, _ = campaign
    front = results / "artifacts" / "front" / "artifact.npz"
    (results / "artifacts" / "front_model" / "artifact.npz").write_bytes(front.read_bytes())
    key = json.loads((results / "summary.json").read_text())["steps"]["front_model"]["artifact_hash"]
    with pytest.raises(Exception, match="does not belong to artifact.json"):
        read_artifact(results, "front_model", key)


def test_the_codec_round_trips_data_and_refuses_non_data():
    """Tuples, non-text keys, non-finite floats, arrays of every numeric kind and our dataclasses come
    back equal; a lambda or an object array cannot be stored."""
    from workflows.steps.base import Record

    value = {
        "t": (1, 2.5, "x"), "d": {3: "a", (1, 2): None}, "$": [np.nan, np.inf, -np.inf],
        "a": np.arange(6, dtype=np.int32).reshape(2, 3), "b": np.array([True, False]),
        "c": np.array([1 + 2j]), "r": Record("k", {"x": 1.0}, {"x": 1.0}, {"f": 2.0}, "ok"),
        "n": np.float64(0.1), "i": np.int64(7),
    }
    tree, arrays = encode(value)
    text = json.dumps(tree, allow_nan=False)  # strict JSON
    back = decode(json.loads(text), arrays, ("workflows.",))
    assert back["t"] == (1, 2.5, "x") and back["d"] == {3: "a", (1, 2): None}
    assert np.isnan(back["$"][0]) and back["$"][1:] == [np.inf, -np.inf]
    assert back["a"].dtype == np.int32 and np.array_equal(back["a"], value["a"])
    assert back["r"] == value["r"] and back["n"] == 0.1 and back["i"] == 7
    with pytest.raises(CodecError):
        encode({"f": lambda: 0})
    with pytest.raises(CodecError):
        encode(np.array([object()], dtype=object))
    with pytest.raises(CodecError, match="outside the allowed"):
        decode(tree, arrays, ("surrogates.",))  # Record is in workflows


def test_keys_are_canonical_json_of_the_declared_inputs():
    """Key order does not matter, any option value and the step version do; arrays enter by content."""
    a = {"step": "k", "version": "1", "options": {"x": 1.0, "y": (1, 2)}, "extra": np.arange(3.0)}
    b = {"extra": np.arange(3.0), "options": {"y": [1, 2], "x": 1.0}, "version": "1", "step": "k"}
    assert canonical_json(a) == canonical_json(b) and inputs_key(a) == inputs_key(b)
    assert inputs_key({**a, "version": "2"}) != inputs_key(a)
    assert inputs_key({**a, "options": {"x": 1.0 + 1e-15, "y": (1, 2)}}) != inputs_key(a)
    assert inputs_key({**a, "extra": np.arange(3.0) + 1e-12}) != inputs_key(a)


def test_nothing_in_the_tree_unpickles():
    """No ``pickle.load(s)``, ``joblib.load`` or ``np.load(..., allow_pickle=True)`` in the code."""
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    pattern = re.compile(r"pickle\.loads?\(|joblib\.load\(|allow_pickle\s*=\s*True|read_pickle\(")
    hits = [
        f"{path.relative_to(root)}:{n}"
        for folder in ("workflows", "surrogates", "simulators", "benchmarks")
        if (root / folder).is_dir()
        for path in sorted((root / folder).rglob("*.py"))
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if pattern.search(line)
    ]
    assert hits == []
