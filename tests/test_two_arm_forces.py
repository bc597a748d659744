"""The hands' forces on the bar of two-arm plans (issue 14 part 7): each hand may push along
the bar; plan.json reports every hand's force (x, y, z, world axes) and its push along the
bar, positive outward; the summary shows the push; old plans still read."""
import json
import types
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from cli.summary import summary
from planner.inputs.settings import PlanSettings
from planner.inputs.subject import study_subject
from planner.problems.two_arm import BAR_LEVEL_TOLERANCE_M, lateral_pushes, torso_hand_forces
from planner.report.plan import Plan
from planner.solve.multistart import plan

FIXTURES = Path(__file__).resolve().parent / "fixtures"
REPO = Path(__file__).resolve().parents[1]


def test_a_push_along_the_bar_is_positive_outward():
    """The right hand sits at -y (world and torso: y to the lifter's left). Pushing the bar
    outward it pushes it towards -y, so the bar's force on the right hand points +y; the
    left hand's outward push makes the bar push it towards -y."""
    right_to_left = np.array([[0.0, 0.6, 0.0], [0.0, 0.6, 0.0]])
    outward = np.array([[0.0, 10.0, -100.0, 0.0, -10.0, -100.0]] * 2)
    pushes = lateral_pushes(outward, right_to_left)
    assert pushes == {"right": [10.0, 10.0], "left": [10.0, 10.0]}
    squeeze = lateral_pushes(-outward, right_to_left)
    assert squeeze == {"right": [-10.0, -10.0], "left": [-10.0, -10.0]}


def test_hand_forces_in_world_axes_read_back_as_the_nlp_variables():
    """plan.json's forces are in world axes; a warm start turns them back into the torso
    axes of the NLP (an incline rotates them about y); plans written before the hands could
    push along the bar carry 4 numbers per knot (torso x, z), read with zero along it."""
    angle = np.radians(30.0)
    to_world = np.array([[np.cos(angle), 0, np.sin(angle)], [0, 1, 0],
                         [-np.sin(angle), 0, np.cos(angle)]])
    torso = np.array([[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]])
    world = np.hstack([torso[:, :3] @ to_world.T, torso[:, 3:] @ to_world.T])
    np.testing.assert_allclose(torso_hand_forces(world, to_world), torso, atol=1e-12)
    old = json.loads((FIXTURES / "plan-671d318-asymmetric-B2.json").read_text())
    four = np.asarray(old["bar"]["hand_forces_N"])
    six = torso_hand_forces(four, to_world)
    assert four.shape[1] == 4 and six.shape == (len(four), 6)
    np.testing.assert_array_equal(six[:, [0, 2, 3, 5]], four)
    assert not six[:, [1, 4]].any()


def test_summary_shows_each_hands_push_and_old_plans_have_none():
    old = Plan.from_dict(json.loads((FIXTURES / "plan-671d318-asymmetric-B2.json").read_text()))
    assert "lateral_force_N" not in old.bar
    assert "along the bar" not in summary(old, "out", 0)
    new = replace(old, bar={**old.bar, "lateral_force_N": {"right": [1.0, -3.0, 2.0],
                                                          "left": [0.5, 0.5, 2.0]}})
    line = [l for l in summary(new, "out", 0).splitlines() if "along the bar" in l]
    assert line == ["  along the bar   right +0.0 N mean, -3.0 N peak; left +1.0 N mean, "
                    "+2.0 N peak (each hand's push, + outward)"]


@pytest.fixture(scope="module")
def loaded_two_arm_plan():
    """examples/asymmetric.yaml (40 kg bar, sides that differ), one start, 100 intervals."""
    from cli.files import read_subject
    subject = read_subject(str(REPO / "examples" / "asymmetric.yaml"))
    return plan(subject, PlanSettings(model="B2", inertia="anatomical", starts=1, refine=False))


def test_two_arm_plan_reports_the_hands_forces_and_balances_the_bar_along_its_axis(
        loaded_two_arm_plan):
    """The hands' forces are 6 numbers per knot; the bar's Newton equation along its axis,
    checked from the plan's own bar path (central differences): the two outward pushes
    differ by the bar's mass times its lateral acceleration (its drift is bounded, so
    nearly zero); and the plan passes its self-checks (re-simulation included)."""
    p = loaded_two_arm_plan
    assert p.status == "solved", p.warnings
    forces = np.asarray(p.bar["hand_forces_N"])
    assert forces.shape == (len(p.time_s), 6)
    right, left = (np.asarray(p.bar["lateral_force_N"][s]) for s in ("right", "left"))
    dt = p.time_s[1] - p.time_s[0]
    lateral_acceleration = np.diff(p.hand_path_m[:, 1], 2) / dt ** 2
    # (right - left) = the y force on the bar's hands summed = -m a_y (world y = torso y)
    np.testing.assert_allclose((right - left)[1:-1], -40.0 * lateral_acceleration,
                               atol=0.05 * 40.0 * 9.81)
    # World-axis forces agree with the pushes along the bar: the bar lies along y, up to
    # its level band's tilt and yaw (at most sqrt(2) band / separation rad, times the
    # force across the bar; measured 0.039 N at a 0.1 mm band).
    turn = np.sqrt(2) * BAR_LEVEL_TOLERANCE_M / min(p.bar["hand_separation_m"])
    across = np.abs(forces).max()
    np.testing.assert_allclose(forces[:, 1], right, atol=turn * across + 1e-6)
    np.testing.assert_allclose(-forces[:, 4], left, atol=turn * across + 1e-6)


def test_the_closed_chain_gives_back_the_plans_hand_forces(loaded_two_arm_plan):
    """The re-simulation's closed chain (planner.report.closed_chain), solved at each
    knot's state and torques from plan.json alone, gives the plan's own hand forces: the
    same bar equations, so they differ by the NLP's tolerance only (measured 1e-9 N on
    the C2 max-loads, forces of 600 N)."""
    from planner.model.arm import ArmModel
    from planner.report.closed_chain import ClosedChain
    p = loaded_two_arm_plan
    settings = PlanSettings(model="B2", inertia="anatomical")
    arm = ArmModel.build(_asymmetric(), "B2", "anatomical", settings.exercise)
    x = np.hstack([arm.from_study(p.q_rad), arm.from_study(p.v_rad_s)])
    forces = torso_hand_forces(p.bar["hand_forces_N"], settings.exercise.torso_to_world())
    chained = ClosedChain(arm, arm.subject.bar_load_kg).hand_forces(x, arm.from_study(p.tau_Nm))
    assert np.abs(chained - forces).max() < 1e-5 * np.abs(forces).max()


def _asymmetric():
    from cli.files import read_subject
    return read_subject(str(REPO / "examples" / "asymmetric.yaml"))
