"""Bar load and joint strength, cost curves, Model C (elbow flare) and two arms on a bar."""
import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from planner.inputs import strength
from planner.inputs.settings import InfeasibleLoad, PlanningError, PlanSettings
from planner.solve.multistart import plan
from planner.solve.curves import grip_curve
from planner.inputs.exercise import flat_bench
from planner.model.arm import ArmModel
from planner.report.quantities import flare_deg
from planner.inputs.subject import study_subject
from planner.problems.two_arm import BAR_LEVEL_TOLERANCE_M

REPO = Path(__file__).resolve().parents[1]


def _gravity(arm, q):
    return np.array(pin.computeGeneralizedGravity(arm.pin_model, arm.pin_model.createData(), q))


def test_static_hold_torque_is_load_weight_times_lever_arm():
    """Half the bar at the hand: the extra shoulder and elbow torque is m g x lever."""
    load = 40.0
    empty = ArmModel.build(study_subject(), "A", "anatomical")
    loaded = ArmModel.build(study_subject(bar_load_kg=load), "A", "anatomical")
    for q in ([-math.pi / 8, 5 * math.pi / 8], [0.3, 0.9], [1.0, 0.2]):
        q = np.array(q)
        hand = loaded.hand_positions(q)[0]
        elbow = loaded.skeleton(q)[0, 1]
        extra = _gravity(loaded, q) - _gravity(empty, q)
        weight = load / 2 * 9.81
        assert extra[0] == pytest.approx(weight * hand[0], rel=1e-9)       # lever from shoulder
        assert extra[1] == pytest.approx(weight * (hand[0] - elbow[0]), rel=1e-9, abs=1e-9)


def test_strength_defaults_scale_with_body_mass_and_sex_and_take_overrides():
    man, woman = study_subject(sex="male"), study_subject(sex="female")
    for joint in strength.DEFAULTS:
        assert strength.capacity_Nm(woman, joint) == pytest.approx(0.5 * strength.capacity_Nm(man, joint))
    heavy = study_subject(sex="male", body_mass_kg=2 * 67.8)
    assert strength.capacity_Nm(heavy, "elbow") == pytest.approx(2 * strength.capacity_Nm(man, "elbow"))
    assert strength.capacity_Nm(man, "shoulder_pitch") == pytest.approx(89.9 * 67.8 / 73.0)
    custom = study_subject(bar_load_kg=20.0, max_torque_Nm={"shoulder_pitch": 77.0})
    arm = ArmModel.build(custom, "B", "anatomical")
    effort = dict(zip(arm.chain_names, arm.limits()[3]))
    assert effort["shoulder_pitch"] == 77.0
    assert effort["elbow"] == pytest.approx(strength.capacity_Nm(custom, "elbow"))
    # Without a load or strengths the study's 40 N·m bound stays.
    assert set(ArmModel.build(study_subject(), "B", inertia="study").limits()[3]) == {40.0}


def test_loaded_plan_reports_torque_against_strength():
    p = plan(study_subject(bar_load_kg=16.0), PlanSettings(model="B", grip=120.0, inertia="anatomical", refine=False))
    assert p.status == "solved", p.warnings
    section = p.strength
    assert section["torque_bound"] == "joint strength"
    for j, joint in enumerate(p.joints):
        peak = np.max(np.abs(p.tau_Nm[:, j]))
        assert section["peak_pct_capacity"][joint] == pytest.approx(100 * peak / section["capacity_Nm"][joint])
        assert peak <= section["capacity_Nm"][joint] * (1 + 1e-6)
    assert 0 <= section["sticking"]["lift_pct"] <= 100
    lighter = plan(study_subject(bar_load_kg=8.0), PlanSettings(model="B", grip=120.0, inertia="anatomical", refine=False))
    assert lighter.effort_Nms["shoulder_pitch"] < p.effort_Nms["shoulder_pitch"]


def test_too_heavy_a_load_is_not_feasible():
    with pytest.raises(InfeasibleLoad, match="not feasible"):
        plan(study_subject(bar_load_kg=120.0), PlanSettings(model="B", grip=100.0, inertia="study", refine=False))


def test_too_heavy_a_load_exits_1_with_a_clear_message(tmp_path):
    subject = tmp_path / "heavy.yaml"
    subject.write_text(yaml.safe_dump({"name": "heavy", "body_mass_kg": 60, "upper_arm_m": 0.3,
                                       "forearm_m": 0.25, "biacromial_m": 0.36,
                                       "bar_load_kg": 150}))
    run = subprocess.run([sys.executable, "-m", "cli", str(subject), "--out", str(tmp_path / "o")],
                         cwd=REPO, capture_output=True, text=True)
    assert run.returncode == 1
    assert "not feasible" in run.stderr and "Traceback" not in run.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("direction, expected", [((1, 0, 0), 0.0), ((0, -1, 0), 90.0),
                                                 ((1, -1, 0), 45.0), ((1, -1, 0.5), 45.0),
                                                 ((0.2, 0, 1), None)])
def test_flare_definition_on_known_poses(direction, expected):
    got = flare_deg(np.array([direction], float))[0]
    if expected is None:          # the upper arm points at the ceiling: no flare
        assert np.isnan(got)
    else:
        assert got == pytest.approx(expected)
    # The left arm (+y side) mirrors the right one.
    mirrored = np.array([direction], float) * [1, -1, 1]
    assert np.allclose(flare_deg(mirrored, lateral_sign=1.0), got, equal_nan=True)


def test_model_c_with_rotation_held_at_zero_equals_model_b():
    """Exact at the dynamics level: with the rotation at 0 (still), Model C's kinematics and
    inverse dynamics of the other joints are Model B's."""
    s = study_subject()
    for inertia in ("study", "anatomical"):
        b, c = (ArmModel.build(s, m, inertia) for m in ("B", "C"))
        rng = np.random.default_rng(5)
        for _ in range(20):
            q, v, a = (rng.uniform(-1, 1, 3) for _ in range(3))
            qc, vc, ac = (c.from_study(np.insert(b.to_study(x), 2, 0.0)) for x in (q, v, a))
            tau_b = b.to_study(np.array(pin.rnea(b.pin_model, b.pin_model.createData(), q, v, a)))
            tau_c = c.to_study(np.array(pin.rnea(c.pin_model, c.pin_model.createData(), qc, vc, ac)))
            assert np.allclose(np.delete(tau_c, 2), tau_b, atol=1e-10)
            assert np.allclose(c.hand_positions(qc), b.hand_positions(q), atol=1e-12)


def test_model_c_plan_with_rotation_held_at_zero_follows_model_b():
    """In a plan the held rotation still costs its reaction torque, so the objective
    differs a little; the motion stays Model B's to within millimetres."""
    held = replace(flat_bench(), joint_limits=(("shoulder_rotation", (0.0, 0.0)),))
    b = plan(study_subject(), PlanSettings(model="B", start_yaw_rad=0.3, intervals=40, inertia="study", refine=False))
    c = plan(study_subject(), PlanSettings(model="C", start_yaw_rad=0.3, intervals=40,
                                           exercise=held, weights=(1, 1, 1e-6, 1), inertia="study", refine=False))
    assert b.status == c.status == "solved"
    assert np.allclose(c.q_rad[:, 2], 0.0)
    assert np.max(np.abs(c.hand_path_m - b.hand_path_m)) < 5e-3
    for joint in b.joints:
        assert c.effort_Nms[joint] == pytest.approx(b.effort_Nms[joint], rel=0.05, abs=0.02)


def test_model_c_frees_the_elbow_from_the_grip():
    """At the same grip, shoulder rotation lets the elbow move: a different flare than
    Model B's (which the grip fixes) and no more effort."""
    b = plan(study_subject(), PlanSettings(model="B", grip=160.0, inertia="anatomical", intervals=40, refine=False))
    c = plan(study_subject(), PlanSettings(model="C", grip=160.0, inertia="anatomical", intervals=40, refine=False))
    assert c.status == "solved" and c.grip_width_pct == pytest.approx(160.0, abs=1e-4)
    assert c.objective < b.objective
    assert abs(c.flare["start_deg"] - b.flare["start_deg"]) > 1.0


def test_grip_curve_brackets_the_best_grip():
    settings = PlanSettings(model="B", inertia="anatomical", intervals=40, starts=1, refine=False)
    free = plan(study_subject(), settings)
    # Within the grips this lifter's arm reaches with the bar on the chest (about 100-164 %;
    # 200 % is refused as not posable since the chest start).
    curve = grip_curve(study_subject(), settings, free, grid=(100, 130, 160))
    solved = [p for p in curve["points"] if p["status"] == "solved"]
    assert len(solved) == 3
    best = min(solved, key=lambda p: p["objective"])
    assert curve["best"] == best["grip_pct"]
    low, high = curve["band"]
    assert low <= curve["best"] <= high
    for p in solved:
        inside = p["objective"] <= 1.02 * best["objective"]
        assert inside == (low <= p["grip_pct"] <= high)
        assert sum(p["effort_share"].values()) == pytest.approx(1.0)
        assert p["grip_width_pct_actual"] == pytest.approx(p["grip_pct"], abs=1e-3)


def test_free_grip_is_bounded_and_multi_started():
    p = plan(study_subject(), PlanSettings(model="B", intervals=40, inertia="study", refine=False))
    assert 100 - 1e-3 <= p.grip_width_pct <= 200 + 1e-3
    assert len(p.solver["starts"]) == 3


# Both slow: symmetric B2 at 140 % took 1012 s of a 2048 s fast tier (load 8, 2026-12-19;
# about 5 min on an idle machine) and at 40 intervals stops at 3000 iterations, so it
# cannot simply be made smaller; C2: ~3 min (solve 154 s).
@pytest.mark.slow
@pytest.mark.parametrize("one_arm, two_arms", [("B", "B2"), ("C", "C2")])
def test_symmetric_two_arm_plan_splits_the_bar_evenly_and_may_squeeze_it(one_arm, two_arms):
    """Both arms alike: the plan is the mirror image of itself (equal vertical forces and
    equal pushes along the bar), the bar level, square and its length kept; and, with the
    push along the bar a freedom the one-arm model lacks (issue 14 part 7), it costs no more
    than two one-arm plans (the mirrored one-arm plan with no push is feasible up to the
    bar's rigidity at midpoints, hence the small tolerance)."""
    s = study_subject(bar_load_kg=20.0)
    settings = PlanSettings(grip=140.0, inertia="anatomical", refine=False)
    one = plan(s, replace(settings, model=one_arm))
    two = plan(s, replace(settings, model=two_arms))
    assert one.status == two.status == "solved", two.warnings
    assert two.objective <= 2 * one.objective * (1 + 1e-4)
    # Mirrored up to the bar's level band (0.1 mm), which the plan uses (measured on 100
    # intervals: efforts 0.109 N·m·s apart on B2, 0.026 on C2, of ~1075 in all).
    for joint in one.joints:
        assert two.effort_Nms[f"right_{joint}"] == pytest.approx(two.effort_Nms[f"left_{joint}"],
                                                                abs=0.25)
    # The grip is an equality constraint, met to IPOPT's constraint tolerance (measured
    # 5.7e-6 % off with the chest start and the adaptive barrier).
    assert two.grip_width_pct == pytest.approx(140.0, abs=1e-4)
    # Each hand carries half the bar's weight (plus half its acceleration), up to the
    # moment the pushes along the bar have about its centre when it tilts within its level
    # band: F_right,z - F_left,z = (dz / w)(push_right + push_left) (measured 0.016 N on B2,
    # 0.021 N on C2, pushes up to 52 N).
    right, left = (np.array(two.bar["vertical_force_N"][side]) for side in ("right", "left"))
    pushes = two.bar["lateral_force_N"]
    squeeze = np.abs(np.add(pushes["right"], pushes["left"])).max()
    tilt = BAR_LEVEL_TOLERANCE_M / min(two.bar["hand_separation_m"])
    assert np.allclose(right, left, atol=2 * tilt * squeeze + 1e-6)
    assert np.mean(right + left) == pytest.approx(20.0 * 9.81, rel=0.05)   # the bar, plus its acceleration
    # Equal pushes on average; knot by knot they differ by the bar's mass times its
    # lateral acceleration inside the soft band (Newton along the bar). While the bar was
    # exactly level they differed by at most 0.03 N (pushes ~25 N); with its level band the
    # B2 plan's bar shakes sideways over the first knots and they differ by up to 4.6 N
    # there (pushes ~40 N; mean pushes +3.8 N each).
    assert np.mean(pushes["right"]) == pytest.approx(np.mean(pushes["left"]), abs=0.1)
    dt = two.time_s[1] - two.time_s[0]
    shaking = 20.0 * np.diff(two.hand_path_m[:, 1], 2) / dt ** 2
    np.testing.assert_allclose(np.subtract(pushes["right"], pushes["left"])[1:-1], -shaking,
                               atol=0.05 * 20.0 * 9.81)
    assert max(map(abs, pushes["right"])) > 1.0      # the hands do push along the bar
    # The bar stays level and square (within its band), the hands a fixed distance apart. The bar's
    # rigidity along its axis is an equation on accelerations, so the separation drifts by
    # the collocation's integration error: measured 1.8e-6 m on B2 and 1.2e-5 m on C2
    # over the lift; 0.1 mm still fails any real stretch or slip of the grip.
    hands = {h: np.array(p) for h, p in two.bar["hands_m"].items()}
    gap = hands["left_hand"] - hands["right_hand"]
    assert np.abs(gap[:, [0, 2]]).max() <= BAR_LEVEL_TOLERANCE_M + 1e-6 and np.ptp(gap[:, 1]) < 1e-4


def test_two_arm_models_refuse_a_bar_without_lateral_drift():
    s = study_subject(bar_load_kg=20.0)
    settings = PlanSettings(model="B2", grip=140.0, inertia="anatomical", hand_on_bar="exact")
    with pytest.raises(PlanningError, match="two-arm models need --hand-on-bar soft"):
        plan(s, settings)


def test_asymmetric_subject_runs_both_arms_end_to_end(tmp_path):
    run = subprocess.run([sys.executable, "-m", "cli", "examples/asymmetric.yaml", "--grip", "150",
                          "--no-figures", "--out", str(tmp_path / "o")],
                         cwd=REPO, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr + run.stdout
    assert "Model B2" in run.stdout and "left: " in run.stdout
    import json
    p = json.loads((tmp_path / "o" / "plan.json").read_text())
    # The injured left elbow (weight 5) works less than the right one.
    assert p["effort_Nms"]["left_elbow"] < p["effort_Nms"]["right_elbow"]


@pytest.mark.slow
def test_loaded_asymmetric_lifter_with_model_c2_gets_a_valid_plan(tmp_path):
    """The issue's end-to-end case: bar load, sides that differ, shoulder rotation. On 100
    intervals the best start's re-simulation error is about 2e-2 (the injured left arm
    leaves the start pose fast); it is re-solved on a finer mesh and then meets 1e-3.
    (About 100 s: 3 starts, then the 200-interval NLP is built and solved.)"""
    import json
    run = subprocess.run([sys.executable, "-m", "cli", "examples/asymmetric.yaml", "--model", "C2",
                          "--no-curves", "--no-figures", "--out", str(tmp_path / "o")],
                         cwd=REPO, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr + run.stdout
    assert "Model C2" in run.stdout and "refined mesh" in run.stdout
    p = json.loads((tmp_path / "o" / "plan.json").read_text())
    assert p["status"] == "solved" and p["solver"]["refinement"]["kept"] == "refined"
    assert max(p["resimulation_errors"]) < p["resimulation_tolerance"]
    assert set(p["flare"]) == {"right", "left"}
    assert p["strength"]["torque_bound"] == "joint strength"
    assert p["effort_Nms"]["left_elbow"] < p["effort_Nms"]["right_elbow"]


@pytest.mark.slow      # 479 s on 2026-12-20 (load 3-4): the free plan and two curve points,
def test_two_arm_grip_curve_of_an_asymmetric_lifter():   # each with the held-pitch start
    from cli.files import read_subject
    subject = read_subject(str(REPO / "examples" / "asymmetric.yaml"))
    settings = PlanSettings(model="B2", inertia="anatomical", starts=1, refine=False)
    free = plan(subject, settings)
    assert free.status == "solved", free.warnings
    curve = grip_curve(subject, settings, free, grid=(120, 140))
    assert [p["status"] for p in curve["points"]] == ["solved", "solved"]
    for p in curve["points"]:
        assert p["grip_width_pct_actual"] == pytest.approx(p["grip_pct"], abs=1e-6)
        assert set(p["start_flare_deg"]) == {"right", "left"}
    # With the cited pitch floor (2026-12-20) the free grip lands at 161.4 % (measured,
    # objective 3541.79, tests/regression/baseline.json asymmetric/B2); before it at 151.1 %
    # (objective 3719.86;
    # without the chest, pushing along the bar: 198 %): the start on the chest reaches
    # 100-155 % (the lead arm's pitch held at -22.5 deg, README "What the chest changes").
    # Both fixed grips cost more than the free plan, the narrower one most (measured
    # 4330.95 at 140 %, 5168.64 at 120 %).
    at_120, at_140 = (p["objective"] for p in curve["points"])
    assert 140.0 < free.grip_width_pct < 170.0
    assert free.objective < at_140 < at_120
