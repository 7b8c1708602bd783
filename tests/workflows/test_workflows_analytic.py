"""The analytic adapter against the published optima of its test functions."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from simulators.analytic import AnalyticAdapter
from simulators.errors import InputError


def make(problem: str, **config) -> AnalyticAdapter:
    adapter = AnalyticAdapter({"problem": problem, **config}, base_dir=".")
    adapter.check()
    return adapter


@pytest.mark.parametrize("x1, x2", [(-math.pi, 12.275), (math.pi, 2.275), (9.42478, 2.475)])
def test_branin_global_minima(x1, x2):
    """Branin's three global minima, f* = 0.397887 (Forrester, Sobester & Keane 2008, appendix A)."""
    assert make("branin").evaluate({"x1": x1, "x2": x2}).outputs["f"] == pytest.approx(0.397887, abs=1e-6)


def test_n_dimensional_optima():
    n = 14
    assert make("rosenbrock").evaluate({f"x{i}": 1.0 for i in range(1, n + 1)}).outputs["f"] == 0.0
    assert make("rastrigin").evaluate({f"x{i}": 0.0 for i in range(1, n + 1)}).outputs["f"] == pytest.approx(
        0.0
    )
    centre = {f"x{i}": i / (n + 1) for i in range(1, n + 1)}
    assert make("sphere").evaluate(centre).outputs["f"] == pytest.approx(0.0, abs=1e-15)
    # Rastrigin at x = 1 in every coordinate: 10 n + n (1 - 10) = n
    assert make("rastrigin").evaluate({f"x{i}": 1.0 for i in range(1, n + 1)}).outputs["f"] == pytest.approx(
        n
    )


def test_zdt1_pareto_front():
    """ZDT1's Pareto-optimal set x2..xn = 0 gives f2 = 1 - sqrt(f1) (Zitzler, Deb & Thiele 2000)."""
    adapter = make("zdt1", dimension=30)
    for f1 in np.linspace(0.0, 1.0, 7):
        out = adapter.evaluate({"x1": f1, **{f"x{i}": 0.0 for i in range(2, 31)}}).outputs
        assert out["f1"] == pytest.approx(f1)
        assert out["f2"] == pytest.approx(1.0 - math.sqrt(f1))
    assert set(adapter.inputs()) == {f"x{i}" for i in range(1, 31)}


def test_bisphere_pareto_front():
    """Two spheres centred on 0 and e1 (Schaffer 1985, shifted by 1): on the edge x1 = t, x2.. = 0,
    f1 = 1 + t^2 and f2 = 1 + (1 - t)^2, so sqrt(f1 - 1) + sqrt(f2 - 1) = 1; leaving the edge raises both."""
    adapter = make("bisphere", dimension=4)
    for t in np.linspace(0.0, 1.0, 5):
        out = adapter.evaluate({"x1": t, "x2": 0.0, "x3": 0.0, "x4": 0.0}).outputs
        assert out["f1"] == pytest.approx(1 + t * t) and out["f2"] == pytest.approx(1 + (1 - t) ** 2)
        assert math.sqrt(out["f1"] - 1) + math.sqrt(out["f2"] - 1) == pytest.approx(1.0)
        off = adapter.evaluate({"x1": t, "x2": 0.1, "x3": 0.0, "x4": 0.0}).outputs
        assert off["f1"] > out["f1"] and off["f2"] > out["f2"]


def test_branin_partial_raises_on_part_of_domain():
    adapter = make("branin_partial")
    assert adapter.evaluate({"x1": 0.0, "x2": 5.0}).outputs["f"] > 0
    with pytest.raises(ValueError, match="x1 \\+ x2 > 15"):
        adapter.evaluate({"x1": 8.0, "x2": 10.0})


@pytest.mark.parametrize(
    "config, key",
    [
        ({"problem": "zdt9"}, "adapter.config.problem"),
        ({"problem": "zdt1", "dimension": 1}, "adapter.config.dimension"),
        ({"problem": "branin", "work_s": -1}, "adapter.config.work_s"),
        ({"problem": "branin", "colour": 1}, "adapter.config.colour"),
    ],
)
def test_bad_config(config, key):
    with pytest.raises(InputError, match=key.replace(".", "\\.")):
        AnalyticAdapter(config, base_dir=".", source="s.yaml").check()


@pytest.mark.parametrize(("config", "key", "expected"), [
    ({"problem": "ackley"}, "adapter.config.problem", "one of branin"),
    ({"problem": "sphere", "dimension": 1}, "adapter.config.dimension", "an integer in [2, 1000]"),
    ({"problem": "sphere", "dimension": 2.5}, "adapter.config.dimension", "integer"),
    ({"problem": "branin", "dimension": 3}, "adapter.config.dimension", "2 (Branin is 2-D)"),
    ({"problem": "sphere", "work_s": -1}, "adapter.config.work_s", "<= 60"),
    ({"problem": "sphere", "numpy_work": True}, "adapter.config.numpy_work", "integer"),
    ({"problem": "sphere", "colour": "red"}, "adapter.config.colour", "a known key"),
])
def test_bad_config_names_the_key(config, key, expected):
    """The analytic adapter's configuration is validated by its schema (AnalyticConfig)."""
    adapter = AnalyticAdapter(config, base_dir=".")
    with pytest.raises(InputError) as error:
        adapter.check()
    assert error.value.key == key and expected in error.value.expected


SHORT_ZDT1 = """\
name: short
adapter: {name: analytic, config: {problem: zdt1, dimension: 5}}
variables:
  x1: {bounds: [0, 1], baseline: 0.25}
  x2: {bounds: [0, 1], baseline: 0}
FIXED
outputs:
  f1: {sense: minimise}
  f2: {sense: minimise}
"""


def test_an_input_of_the_problem_left_out_is_refused_not_set_to_its_midpoint(tmp_path, capsys):
    """ZDT1 on 5 inputs with 2 variables: x3..x5 used to take 0.5 silently (a different problem,
    g = 1 + 9 mean(x2..x5) = 3.7); now the study is refused, or simulated on the true ZDT1 front
    (f2 = 1 - sqrt(f1) = 0.5 at f1 = 0.25) when the others are fixed at 0."""
    from workflows.cli import main

    path = tmp_path / "short.yaml"
    path.write_text(SHORT_ZDT1.replace("FIXED\n", ""))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "x3, x4, x5 missing" in err and str(path) in err
    with pytest.raises(ValueError, match="x3"):
        make("zdt1", dimension=5).evaluate({"x1": 0.25, "x2": 0.0})
    path.write_text(SHORT_ZDT1.replace("FIXED", "fixed: {x3: 0, x4: 0, x5: 0}"))
    assert main(["simulate", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["f1"] == pytest.approx(0.25) and out["f2"] == pytest.approx(0.5, abs=1e-12)
