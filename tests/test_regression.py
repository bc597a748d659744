"""Regression: plans keep the numbers recorded in tests/regression/baseline.json.

The baseline was recorded before the redesign of issue 13 (tests/regression/make_baseline.py
says how). A change that moves physics on purpose re-records the cases it moves, in a commit
that names the issue and lists old -> new; any other difference is a bug.
Tolerances (issue 13): objective 1e-6 relative, efforts 1e-4 N·m·s, start yaw 0.01 deg,
grip 0.01 % of biacromial.
"""
import json

import pytest

from cli.main import main
from tests.conftest import EXAMPLES, REPO
from tests.regression.make_baseline import CASES, case_key, extract

BASELINE = json.loads((REPO / "tests" / "regression" / "baseline.json").read_text())
# The default run checks the cheap cases; the slow tier checks every example and model.
FAST_CASES = {"case-elbow/B", "average/A", "loaded/B", "case-elbow/C"}
# The model a one-arm example is planned on without --model (its sides are the same).
DEFAULT_ONE_ARM_MODEL = "B"


def _plan_json(example, model, flags, tmp_path, capsys):
    code = main([str(EXAMPLES / f"{example}.yaml"), "--model", model, "--json",
                 "--no-figures", "--quiet", "--out", str(tmp_path / "out"), *flags])
    assert code in (0, 1)
    return json.loads(capsys.readouterr().out)


def assert_same_numbers(got: dict, want: dict, where: str):
    assert got["status"] == want["status"], where
    if want["status"] != "solved":
        return  # a failed plan's numbers are whatever the solver stopped at
    assert got["intervals"] == want["intervals"], where
    assert got["objective"] == pytest.approx(want["objective"], rel=1e-6), where
    assert got["effort_Nms"].keys() == want["effort_Nms"].keys(), where
    for joint, effort in want["effort_Nms"].items():
        assert got["effort_Nms"][joint] == pytest.approx(effort, abs=1e-4), f"{where} {joint}"
    for key, tol in (("yaw_start_deg", 0.01), ("grip_width_pct", 0.01)):
        if want[key] is None:
            assert got[key] is None, f"{where} {key}"
        else:
            assert got[key] == pytest.approx(want[key], abs=tol), f"{where} {key}"
    assert got["grip_curve_objectives"].keys() == want["grip_curve_objectives"].keys(), where
    for grip, objective in want["grip_curve_objectives"].items():
        if objective is not None:
            assert got["grip_curve_objectives"][grip] == pytest.approx(objective, rel=1e-6), \
                f"{where} grip curve {grip} %"


def _case_params():
    for example, model, flags in CASES:
        key = case_key(example, model)
        marks = () if key in FAST_CASES else (pytest.mark.slow,)
        yield pytest.param(example, model, flags, id=key, marks=marks)


@pytest.mark.parametrize("example, model, flags", list(_case_params()))
def test_example_keeps_its_numbers(example, model, flags, tmp_path, capsys, planned_example):
    key = case_key(example, model)
    if model == DEFAULT_ONE_ARM_MODEL and not flags:
        # The example as shipped: the run test_cli and test_curve_plan_point read too
        # (tests/conftest.py; with figures, which change no number of the plan).
        run = planned_example(example)
        assert run.code in (0, 1)
        got = extract(run.plan)
    else:
        got = extract(_plan_json(example, model, flags, tmp_path, capsys))
    assert_same_numbers(got, BASELINE["cases"][key], key)


def test_study_keeps_its_numbers(tmp_path, capsys):
    assert main(["study", "--out", str(tmp_path / "study"), "--no-figures"]) == 0
    capsys.readouterr()
    tests = json.loads((tmp_path / "study" / "study.json").read_text())["tests"]
    assert tests.keys() == BASELINE["study"].keys()
    for tid, want in BASELINE["study"].items():
        got = {k: tests[tid].get(k) for k in want}
        for key, tol in (("yaw_start_deg", 0.01), ("grip_width_pct", 0.01)):
            if want[key] is not None:
                assert got[key] == pytest.approx(want[key], abs=tol), f"{tid} {key}"
        assert got["objective"] == pytest.approx(want["objective"], rel=1e-6), tid
        for joint, effort in want["effort_Nms"].items():
            assert got["effort_Nms"][joint] == pytest.approx(effort, abs=1e-4), f"{tid} {joint}"
