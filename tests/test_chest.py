"""Chest contact (issue 14, part 7): the cited default chest height, the start pose with
the bar on the chest, and plans that start there at rest and never go below it, checked
with Pinocchio's kinematics on the solved joint angles; the study keeps its formulation."""
import math
from dataclasses import replace

import numpy as np
import pytest

from planner.inputs import exercise as exercises
from planner.inputs.exercise import ExerciseError, Exercise
from planner.inputs.settings import PlanningError, PlanSettings
from planner.inputs.subject import Subject
from planner.model.arm import ArmModel
from planner.problems.chest_start import hand_height
from planner.problems.poses import start_pose
from planner.solve.multistart import plan
from planner.validation import constant
from tests.conftest import EXAMPLES
from cli.files import read_subject

MAN = dict(name="m", body_mass_kg=85.52, upper_arm_m=0.31, forearm_m=0.27,
           biacromial_m=0.42, sex="male")


@pytest.mark.parametrize("sex, mass_key", [("male", "male_body_mass_mean_kg"),
                                           ("female", "female_body_mass_mean_kg")])
def test_the_default_chest_height_is_the_cited_rule(sex, mass_key):
    # At the survey's mean body mass the fitted line gives the mean chest depth, so the
    # default is the constants file's own default at the mean (fraction x mean depth).
    subject = Subject(**{**MAN, "sex": sex, "body_mass_kg": constant("chest_depth", mass_key)})
    assert subject.chest_depth_m == pytest.approx(
        constant("chest_depth", f"{sex}_default_at_mean_m"), abs=5e-4)
    heavier = replace(subject, chest_depth_m=float("nan"), body_mass_kg=subject.body_mass_kg + 10)
    slope = constant("chest_depth", f"{sex}_slope_mm_per_kg")
    assert heavier.chest_depth_m - subject.chest_depth_m == pytest.approx(
        0.5 * 10 * slope / 1000, rel=1e-9)


def test_a_given_chest_height_is_kept_and_written_back():
    subject = Subject.from_mapping({**MAN, "chest_depth_m": 0.15})
    assert subject.chest_depth_m == 0.15
    assert Subject.from_mapping(subject.to_dict()) == subject


def test_an_exercise_says_where_the_chest_is():
    assert {name: exercises.builtin(name).chest for name in exercises.builtin_names()} == {
        "close-grip-bench": "start", "decline-15": "start", "dumbbell-bench": "none",
        "flat-bench": "start", "floor-press": "above", "incline-30": "start",
        "incline-45": "start", "overhead-press": "none"}
    data = exercises.flat_bench().to_dict()
    assert Exercise.from_mapping({**data, "chest": "above"}).chest == "above"
    with pytest.raises(ExerciseError, match="field 'chest' must be one of start, above, none"):
        Exercise.from_mapping({**data, "chest": "belly"}, source="x.yaml")


@pytest.mark.parametrize("example, model, raised", [
    ("loaded-shoulder-pain", "B", False),   # long forearm: the elbow bends further
    ("case-elbow", "B", True),              # short arm: the pitch rises to reach the chest
    ("loaded-shoulder-pain", "C", False)])
def test_the_start_pose_puts_the_hand_on_the_chest(example, model, raised):
    subject = read_subject(EXAMPLES / f"{example}.yaml")
    bench = exercises.flat_bench()
    arm = ArmModel.build(subject, model, exercise=bench)
    pitch, elbow = arm.chain_index("shoulder_pitch"), arm.chain_index("elbow")
    for yaw in (0.0, 0.5, 1.2):
        q = start_pose(arm, bench, yaw)
        assert hand_height(arm, q, elbow) == pytest.approx(subject.chest_depth_m, abs=1e-9)
        # The flexed of the two elbows that touch the chest: bending further lowers the hand.
        bent = q.copy()
        bent[elbow] += 1e-4
        assert hand_height(arm, bent, elbow) < hand_height(arm, q, elbow) + 1e-12
    # At yaw 0 the short arm needs a higher pitch (a yaw lifts the hand of a lowered arm).
    q = start_pose(arm, bench, 0.0)
    assert (q[pitch] > bench.start_pose_rad()["shoulder_pitch"] + 1e-6) == raised
    # The hand lies over the chest, towards the feet of the shoulder, not on the belly.
    assert 0.0 < arm.hand_positions(start_pose(arm, bench, 0.0))[0, 0] < 0.3


def test_a_chest_the_arm_cannot_reach_is_refused_before_solving(tmp_path, capsys):
    # A long forearm on a short upper arm cannot fold the hand down to a shallow chest.
    odd = {**MAN, "chest_depth_m": 0.04, "upper_arm_m": 0.15, "forearm_m": 0.5}
    arm = ArmModel.build(Subject(**odd), "B", exercise=exercises.flat_bench())
    with pytest.raises(PlanningError, match="chest_depth_m = 0.040 m .* lower than this arm"):
        start_pose(arm, exercises.flat_bench(), 0.0)
    from cli.main import main
    path = tmp_path / "odd.yaml"
    path.write_text("".join(f"{k}: {v}\n" for k, v in odd.items()))
    assert main([str(path), "--out", str(tmp_path / "out"), "--no-figures"]) == 2
    err = capsys.readouterr().err
    assert "chest_depth_m" in err and "Traceback" not in err


def _torso_heights(result, arm, exercise):
    q = arm.from_study(np.asarray(result.q_rad))
    return arm.hand_positions(q)[:, 2], q


@pytest.mark.parametrize("exercise_name, grip", [("flat-bench", "free"), ("incline-30", 120.0)])
def test_a_plan_starts_on_the_chest_at_rest_and_never_goes_below_it(exercise_name, grip):
    subject = read_subject(EXAMPLES / "case-shoulder.yaml")
    exercise = exercises.builtin(exercise_name)
    # (a coarse mesh, refined when only its re-simulation fails, as plans are)
    settings = PlanSettings(model="B", intervals=30, exercise=exercise, grip=grip, starts=1)
    result = plan(subject, settings)
    assert result.status == "solved", result.warnings
    arm = ArmModel.build(subject, "B", exercise=exercise)
    heights, q = _torso_heights(result, arm, exercise)
    chest = subject.chest_depth_m
    assert heights[0] == pytest.approx(chest, abs=1e-6)
    assert heights.min() >= chest - 1e-6
    assert np.allclose(result.v_rad_s[0], 0.0)
    assert result.chest == {"chest_depth_m": chest, "contact": "start",
                            "start_bar_above_chest_m": pytest.approx(0.0, abs=1e-6),
                            "lowest_bar_above_chest_m": pytest.approx(heights.min() - chest,
                                                                      abs=1e-9)}


def test_without_a_chest_the_start_is_the_exercises_pose():
    """An exercise without a chest, and any study-inertia arm, start at the exercise's own
    pose (the study's formulation), here higher than this lifter's chest."""
    subject = read_subject(EXAMPLES / "case-shoulder.yaml")
    no_chest = replace(exercises.flat_bench(), chest="none")
    settings = PlanSettings(model="B", intervals=30, exercise=no_chest, grip=150.0, starts=1,
                            refine=False)
    result = plan(subject, settings)
    assert result.chest is None
    arm = ArmModel.build(subject, "B", exercise=no_chest)
    heights, q = _torso_heights(result, arm, no_chest)
    start = no_chest.start_pose_rad()
    assert q[0, arm.chain_index("elbow")] == pytest.approx(start["elbow"])
    assert heights[0] > subject.chest_depth_m + 0.02      # the study's start is higher
    study = ArmModel.build(subject, "B", inertia="study", exercise=exercises.flat_bench())
    assert start_pose(study, exercises.flat_bench(), 0.3)[study.chain_index("elbow")] == \
        pytest.approx(start["elbow"])
    assert math.isfinite(result.objective)


@pytest.mark.parametrize("grip_pct", [100.0, 100.5, 130.0, 160.0])
def test_a_set_grip_gets_the_start_yaw_that_gives_it(grip_pct):
    """yaw_for_grip on the chest start: the grip at the yaw found is the grip asked for,
    at the edge of the range too (100 % is the grip at yaw 0; a bracket whose end equals
    the grip was once bisected the wrong way, and a 100 % plan came out at 106.19 %)."""
    from planner.inputs.subject import study_subject
    from planner.problems.poses import grip_at_yaw, yaw_for_grip
    settings = PlanSettings(model="B")
    arm = ArmModel.build(study_subject(), "B", settings.inertia, settings.exercise)
    yaw = yaw_for_grip(arm, grip_pct, settings.exercise)
    assert grip_at_yaw(arm, yaw, settings.exercise)[1] == pytest.approx(grip_pct, abs=1e-6)


def test_a_grip_at_the_yaw_bound_gets_the_bound():
    """A free plan that stopped on the 90 deg yaw bound has a grip a few 1e-8 % beyond the
    bound's (IPOPT's bound tolerance). Its curve point, which asks for the yaw nearest the
    plan's, must get the bound, not the rising branch's yaw with the same grip: the
    40 kg case-shoulder point once re-solved there to 3894.3 against its plan's 3653.2.
    case-shoulder: with the pitch's cited floor its grip peaks before the bound (222.2 % at
    87 deg, 202.1 % at 90, the rising branch's yaw 78.0 deg); the study's subject's grip
    now rises all the way to 90 deg and has no other branch."""
    from planner.problems.poses import grip_at_yaw, yaw_for_grip
    settings = PlanSettings(model="B")
    arm = ArmModel.build(read_subject(EXAMPLES / "case-shoulder.yaml"), "B", settings.inertia,
                         settings.exercise)
    bound = math.pi / 2
    at_bound = grip_at_yaw(arm, bound, settings.exercise)[1]
    beyond = grip_at_yaw(arm, bound + math.radians(3e-7), settings.exercise)[1]
    assert beyond != at_bound
    assert yaw_for_grip(arm, beyond, settings.exercise, near_rad=bound) == bound
    lower = yaw_for_grip(arm, beyond, settings.exercise)
    assert lower < bound - 0.1      # the other branch's yaw exists: the test would catch it


def test_a_grip_scan_is_done_once_per_arm(monkeypatch):
    """poses keeps each arm's yaw scans (a curve point asked for the same one once per
    start and once for its guess): asked again, no kinematics run, either branch's yaw is
    chosen from the same roots as a fresh arm's scan, and a refusal is the same words."""
    from planner.problems import poses
    settings = PlanSettings(model="B")
    subject = read_subject(EXAMPLES / "case-shoulder.yaml")
    arm, fresh = (ArmModel.build(subject, "B", settings.inertia, settings.exercise)
                  for _ in range(2))
    beyond = poses.grip_at_yaw(arm, math.pi / 2, settings.exercise)[1]   # two yaws give it
    lower = poses.yaw_for_grip(arm, beyond, settings.exercise)
    with pytest.raises(PlanningError) as refused:
        poses.yaw_for_grip(arm, 400.0, settings.exercise)
    want = (poses.yaw_for_grip(fresh, beyond, settings.exercise, near_rad=math.pi / 2),
            lower)
    assert want[0] > lower + 0.1            # two branches: near_rad chooses between them

    def no_kinematics(*args, **kwargs):
        raise AssertionError("the yaw scan ran again")
    monkeypatch.setattr(poses, "grip_at_yaw", no_kinematics)
    assert (poses.yaw_for_grip(arm, beyond, settings.exercise, near_rad=math.pi / 2),
            poses.yaw_for_grip(arm, beyond, None)) == want
    with pytest.raises(PlanningError) as again:
        poses.yaw_for_grip(arm, 400.0, settings.exercise)
    assert str(again.value) == str(refused.value)


@pytest.mark.parametrize("example, model", [("case-shoulder", "B"), ("loaded", "C"),
                                            ("asymmetric", "B2")])
def test_the_hands_highest_point_is_the_closed_forms(example, model):
    """chest_start._highest's closed form (the height is a sinusoid of the elbow angle)
    against a dense scan of the elbow's range, at random poses of each arm."""
    from planner.problems.chest_start import _highest
    arm = ArmModel.build(read_subject(EXAMPLES / f"{example}.yaml"), model, "anatomical",
                         exercises.flat_bench())
    low, high = arm.limits()[0], arm.limits()[1]
    rng = np.random.default_rng(7)
    elbows = [j for j, name in enumerate(arm.chain_names) if name.endswith("elbow")]
    for _ in range(5):
        q = low + (high - low) * rng.random(arm.nq)
        for elbow in elbows:
            angle, top = _highest(arm, q, elbow)
            assert low[elbow] <= angle <= high[elbow]
            grid = np.linspace(low[elbow], high[elbow], 2001)
            scanned = []
            for e in grid:
                trial = q.copy()
                trial[elbow] = e
                scanned.append(hand_height(arm, trial, elbow))
            # Never below the scan's best, and no higher than the scan's spacing allows.
            assert max(scanned) - 1e-12 <= top <= max(scanned) + 1e-6
            trial = q.copy()
            trial[elbow] = angle
            assert hand_height(arm, trial, elbow) == pytest.approx(top, abs=1e-15)
