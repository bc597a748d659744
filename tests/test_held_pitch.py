"""The multi-start's start with the chest start pitch held on the top of its range
(planner.problems.held_pitch): it narrows only that pitch, and its plan counts as an
optimum of the free-pitch problem only when the held pitch's bound multiplier says so.
Measured on examples/average.yaml (Model B): the held start finds the 45.2585 plan (161.6 %)
that the free starts miss (45.5112, 179.7 %)."""
import math

import numpy as np
import pytest

from cli.files import read_subject
from planner.inputs.settings import PlanSettings
from planner.problems.held_pitch import HeldStartPitch
from planner.problems.kind import solve_once
from planner.problems.one_arm import ONE_ARM
from planner.problems.poses import start_pitch_range
from planner.solve.multistart import holds_a_chosen_start_pitch
from tests.conftest import EXAMPLES


@pytest.fixture(scope="module")
def average():
    return read_subject(EXAMPLES / "average.yaml")


def _context(subject, settings):
    from planner.problems.kind import arm_model
    arm = arm_model(subject, settings.model, settings.inertia, settings.exercise)
    return ONE_ARM.context(subject, arm, settings)


def test_only_the_chosen_start_pitch_is_held_on_its_top(average):
    ctx = _context(average, PlanSettings(model="B"))
    (free_low, free_high), free_u = ONE_ARM.bounds(ctx)
    (low, high), u = HeldStartPitch(ONE_ARM).bounds(ctx)
    pitch, elbow = ctx.arm.chain_index("shoulder_pitch"), ctx.arm.chain_index("elbow")
    top = start_pitch_range(ctx.arm, ctx.settings.exercise, pitch, elbow)[1]
    assert free_low[0, pitch] < free_high[0, pitch] == pytest.approx(top)
    assert low[0, pitch] == high[0, pitch] == pytest.approx(top)
    low[0, pitch] = free_low[0, pitch]
    assert np.array_equal(low, free_low) and np.array_equal(high, free_high)
    assert all(np.array_equal(a, b) for a, b in zip(u, free_u))


def test_no_held_start_where_the_plan_does_not_choose_the_pitch():
    assert holds_a_chosen_start_pitch(PlanSettings(model="B"))
    assert holds_a_chosen_start_pitch(PlanSettings(model="B", grip=130.0))   # a constraint
    assert not holds_a_chosen_start_pitch(PlanSettings(model="B", start_yaw_rad=0.5))
    assert not holds_a_chosen_start_pitch(PlanSettings(model="B", inertia="study"))
    assert not holds_a_chosen_start_pitch(PlanSettings(model="C", actuation="muscle"))


def test_the_held_start_finds_the_old_optimum_and_checks_it(average):
    held = solve_once(HeldStartPitch(ONE_ARM), average, PlanSettings(model="B", refine=False))
    info = held.solver["start_pitch_held"]
    assert held.status == "solved"
    assert held.objective == pytest.approx(45.2585, abs=1e-4)
    assert held.grip_width_pct == pytest.approx(161.58, abs=0.01)
    assert info["pitch_deg"] == [pytest.approx(math.degrees(held.q_rad[0][1]), abs=1e-6)]
    # The objective falls by raising the pitch (measured +7.80 per rad): the range's top
    # binds, so the plan is an optimum of the free-pitch problem too.
    assert info["bound_multipliers"][0] == pytest.approx(7.80, abs=0.05)
    assert info["optimum_of_free_pitch"]


def test_a_warm_start_gets_the_held_start_only_on_the_top(average):
    """A warm start (a curve point's neighbour) gets the held start only when its start
    pitch is on the top of its range (held_pitch.warm_start_on_top): below it the held
    start is a cold start of a narrower problem."""
    from types import SimpleNamespace
    from planner.problems.held_pitch import on_top, warm_start_on_top
    from planner.problems.kind import arm_model
    from planner.problems.poses import start_pose
    settings = PlanSettings(model="B")
    exercise = settings.exercise
    arm = arm_model(average, "B", settings.inertia, exercise)

    def plan_starting(pitch):
        # At 69 deg of yaw: the top (-21.5 deg), or the lowest pitch on the chest (-38.2)
        q = start_pose(arm, exercise, 1.2, lowest=pitch == "floor")
        if pitch == "near top":     # IPOPT's bound tolerance: a few 1e-9 rad above
            q[arm.chain_index("shoulder_pitch")] += 5e-9
        return SimpleNamespace(q_rad=arm.to_study(q[None, :]))

    assert on_top(arm, exercise, plan_starting("top")) == [True]
    assert warm_start_on_top(arm, exercise, plan_starting("near top"))
    assert on_top(arm, exercise, plan_starting("floor")) == [False]
    assert not warm_start_on_top(arm, exercise, plan_starting("floor"))
