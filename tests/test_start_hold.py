"""The start-hold check (planner.problems.checks.check_load_holdable) searches the start
poses the plan may choose (planner.problems.start_hold), not only the pitch's floor: it
lets through a load a higher start pitch holds, and still refuses, before any solve, a
load no start pose holds. Measured on examples/loaded-shoulder-pain.yaml at a 120 % grip,
whose torque-driven max-load (Model B) is 91.28 kg (tests/test_max_load.py)."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from cli.files import read_subject
from cli.main import EXIT_SOLVER_FAILED, main
from planner.inputs.settings import PlanSettings
from planner.model.arm import ArmModel
from planner.problems.checks import check_load_holdable
from planner.problems.chest_start import hand_height
from planner.problems.formulation import pitch_elbow_pairs
from planner.problems.one_arm import resolve_start_yaw
from planner.problems.poses import start_pitch_range
from planner.problems.start_hold import easiest_hold, floor_holds

LIFTER = "examples/loaded-shoulder-pain.yaml"
NEAR_MAX_KG = 88.5            # 97 % of the max-load: the planner solves it


def _arm(model: str, load_kg: float):
    settings = PlanSettings(model=model, grip=120.0)
    subject = replace(read_subject(LIFTER), bar_load_kg=load_kg)
    arm = ArmModel.build(subject, model, settings.inertia, settings.exercise)
    return arm, settings, resolve_start_yaw(arm, settings)


@pytest.mark.parametrize("model", ["B", "C"])
def test_a_load_only_a_higher_start_pitch_holds_passes(model):
    arm, settings, start_yaw = _arm(model, NEAR_MAX_KG)
    assert start_yaw is None                       # the plan chooses its start pitch
    assert floor_holds(arm, settings.exercise, start_yaw).worst > 1.0   # the old refusal
    check_load_holdable(arm, settings, start_yaw)  # no InfeasibleLoad


def test_the_easiest_start_pose_is_one_the_plan_may_choose():
    """On the chest, its pitch inside the plan's range, and its shares the gravity
    torques (Pinocchio) over the joints' strength."""
    arm, settings, start_yaw = _arm("B", NEAR_MAX_KG)
    hold = easiest_hold(arm, settings.exercise, start_yaw)
    (pitch, elbow), = pitch_elbow_pairs(arm)
    low, high = start_pitch_range(arm, settings.exercise, pitch, elbow)
    assert low <= hold.q[pitch] <= high
    assert hand_height(arm, hold.q, elbow) == pytest.approx(arm.subject.chest_depth_m, abs=1e-6)
    np.testing.assert_allclose(hold.share, np.abs(arm.gravity_torques(hold.q)) / arm.limits()[3])
    # Easier than the floor's poses: 80.3 % against 100.9 % (measured 2026-12-20).
    assert hold.worst < floor_holds(arm, settings.exercise, start_yaw).worst - 0.1


def test_five_times_the_max_load_is_refused_before_any_solve(tmp_path, monkeypatch, capsys):
    import planner.ocp.problem as problem

    def solve(*args, **kwargs):
        raise AssertionError("the load reached the solver")
    monkeypatch.setattr(problem.OptimalControlProblem, "solve", solve)
    heavy = tmp_path / "heavy.yaml"
    heavy.write_text(yaml.safe_dump(dict(yaml.safe_load(open(LIFTER)), bar_load_kg=456.4)))
    code = main([str(heavy), "--model", "B", "--grip", "120", "--no-figures",
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == EXIT_SOLVER_FAILED, err
    assert "heavy.yaml" in err and "bar_load_kg" in err and "not feasible" in err
    assert "Traceback" not in err and not (tmp_path / "out").exists()
