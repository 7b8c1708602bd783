"""Uncertain distributions against the data files' loaders: both ends of a distribution's support
(a normal one truncated at mean +- 3 std) must be values the loader accepts (the aircraft schema:
transmission efficiency in [0.8, 1.0]), else the study is refused when loaded (one line, exit 2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import stats

from workflows.cli import main
from workflows.sensitivity.uncertain import UncertainParameter, latin_hypercube

STUDIES = Path(__file__).resolve().parents[2] / "studies"
ETA = "aircraft:powerplant.transmission_efficiency"


def police_with(tmp_path: Path, spec: dict) -> Path:
    raw = yaml.safe_load((STUDIES / "police.yaml").read_text())
    config = raw["adapter"]["config"]
    for key in ("aircraft", "mission", "noise"):
        config[key] = str(STUDIES / config[key])
    raw["uncertain"] = {"eta": {"parameter": ETA, **spec}}
    path = tmp_path / "police-uncertain.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


@pytest.mark.parametrize(("spec", "key"), [
    ({"distribution": "uniform", "lower": 0.9, "upper": 1.05}, "uncertain.eta.upper"),
    ({"distribution": "triangular", "lower": 0.7, "mode": 0.95, "upper": 0.98}, "uncertain.eta.lower"),
    ({"distribution": "normal", "mean": 0.97, "std": 0.02}, "uncertain.eta.std"),   # 0.97 + 0.06 > 1
    ({"distribution": "normal", "mean": 1.2, "std": 0.01}, "uncertain.eta.mean"),
])
def test_a_support_outside_the_loaders_range_exits_2(tmp_path, capsys, spec, key):
    assert main(["validate", str(police_with(tmp_path, spec))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "police-uncertain.yaml" in err[0] and key in err[0], err
    assert "transmission_efficiency" in err[0] and "Traceback" not in err[0]


def test_a_support_inside_the_range_is_accepted(tmp_path, capsys):
    path = police_with(tmp_path, {"distribution": "normal", "mean": 0.97, "std": 0.005})  # 0.955-0.985
    assert main(["validate", str(path)]) == 0, capsys.readouterr().err


def test_normal_is_truncated_at_three_std():
    """The sample never leaves mean +- 3 std, and its spread is the truncated normal's:
    std = sigma sqrt(1 - 2 b phi(b) / (2 Phi(b) - 1)) for b = 3 (0.98658 sigma)."""
    p = UncertainParameter("x", "data:offset", "normal", {"mean": 10.0, "std": 2.0})
    x = latin_hypercube((p,), 4000, seed=3)[:, 0]
    assert p.support() == (4.0, 16.0)
    assert x.min() >= 4.0 and x.max() <= 16.0 and x.min() < 4.1 and x.max() > 15.9
    b = 3.0
    ratio = np.sqrt(1.0 - 2.0 * b * stats.norm.pdf(b) / (2.0 * stats.norm.cdf(b) - 1.0))
    assert x.std() == pytest.approx(2.0 * ratio, rel=2e-3)
    assert x.mean() == pytest.approx(10.0, abs=2e-3)


def test_a_parameter_value_the_loader_refuses_names_the_data_file_not_its_temporary_copy():
    """The adapter rebuilds the aircraft from an overridden copy in a temporary folder; the loader's
    error names the file the user wrote (bo105.yaml) and the key, not the copy (gone by then)."""
    from simulators.errors import InputError
    from simulators.rotorcraft.mission_adapter import MissionAdapter

    adapter = MissionAdapter({"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml"},
                             base_dir=STUDIES, source="test")
    adapter.check()
    with pytest.raises(InputError) as caught:
        adapter._aircraft_with({"main_rotor.tip_loss_factor": 1.164})      # schema range [0.85, 1]
    assert caught.value.file == str(STUDIES / "aircraft" / "bo105.yaml")
    assert caught.value.key == "main_rotor.tip_loss_factor" and caught.value.got == 1.164
    assert "rotorstudy-parameters" not in str(caught.value)
