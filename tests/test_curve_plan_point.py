"""The plan sits on its own grip cost curve and is at least as good as every solved point
(issue 17 item 11), on the shipped one-arm examples as shipped and with a 40 kg bar."""
import json

import pytest
import yaml

from cli.main import main
from tests.conftest import EXAMPLES

ONE_ARM_EXAMPLES = ("average", "case-elbow", "case-shoulder", "loaded")


def _plan(subject_path, tmp_path, capsys):
    assert main([str(subject_path), "--json", "--no-figures", "--quiet",
                 "--out", str(tmp_path / "out")]) == 0
    return json.loads(capsys.readouterr().out)


def assert_plan_on_its_curve(plan):
    points = plan["grip_curve"]["points"]
    solved = [p for p in points if p["status"] == "solved"]
    assert solved
    assert plan["objective"] <= min(p["objective"] for p in solved) * (1 + 1e-6)
    on_curve = [p for p in points if abs(p["grip_pct"] - plan["grip_width_pct"]) < 0.5]
    assert on_curve and on_curve[0]["status"] == "solved"
    # A grid point within 0.5 % stands for the plan's grip; a point added at the free
    # solve's grip re-solves the plan itself, unless a better curve point replaced it.
    own = [p for p in points if p["added_at_plan_grip"]]
    assert len(own) <= 1
    if own and own[0]["grip_pct"] == plan["grip_width_pct"]:
        assert own[0]["objective"] == pytest.approx(plan["objective"], rel=1e-5)


@pytest.mark.parametrize("example", ONE_ARM_EXAMPLES)
def test_plan_on_its_curve_as_shipped(example, planned_example):
    # The run test_cli's plan-each-example test checks too (tests/conftest.py).
    run = planned_example(example)
    assert run.code == 0
    assert_plan_on_its_curve(run.plan)


@pytest.mark.slow
@pytest.mark.parametrize("example", ONE_ARM_EXAMPLES)
def test_plan_on_its_curve_with_a_40_kg_bar(example, tmp_path, capsys):
    subject = yaml.safe_load((EXAMPLES / f"{example}.yaml").read_text())
    subject.update(bar_load_kg=40.0, sex="male")
    path = tmp_path / f"{example}-40kg.yaml"
    path.write_text(yaml.safe_dump(subject))
    assert_plan_on_its_curve(_plan(path, tmp_path, capsys))
