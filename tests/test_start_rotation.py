"""Model C's start pose of a set grip (issue 14, parts 7-8): where no pose with the
shoulder rotation held at 0 has the grip, the guess turns the rotation within its cited
range (poses.start_for_grip), so the grips refused are the arm's limit, not the held
scan's; Model B, which has no rotation, gets the same answers as before."""
import math

import numpy as np
import pytest

from cli.files import read_subject
from planner.inputs.settings import PlanningError, PlanSettings
from planner.model.arm import ArmModel
from planner.problems.poses import ROTATION, grip_at_yaw, start_for_grip, yaw_for_grip
from planner.solve.multistart import plan
from tests.conftest import EXAMPLES

LOADED = EXAMPLES / "loaded.yaml"


def _arm(model: str):
    settings = PlanSettings(model=model)
    return ArmModel.build(read_subject(LOADED), model, settings.inertia,
                          settings.exercise), settings


def test_a_grip_wider_than_the_straight_arm_is_refused_without_a_scan():
    """The bound by hand: Model C's hand frame ends the forearm, so the straight arm is
    upper_arm_m + forearm_m long, and with the hand at the chest's height it reaches
    sqrt(length^2 - chest_depth_m^2) out from the shoulder (371.4 % for this lifter)."""
    arm, settings = _arm("C")
    s = arm.subject
    out = math.sqrt((s.upper_arm_m + s.forearm_m) ** 2 - s.chest_depth_m ** 2)
    widest = 100.0 * (1.0 + 2.0 * out / s.biacromial_m)
    with pytest.raises(PlanningError, match=rf"at most {widest:.1f} %, the arm straight"):
        start_for_grip(arm, widest + 0.5, settings.exercise)


@pytest.mark.slow      # ~1-3 min: ~130 chest-start poses (0.2-0.5 s each) and a Model C solve
def test_model_c_reaches_a_grip_the_held_rotation_scan_refused():
    """loaded.yaml, chest start: the held scan reaches 100.0-222.4 % (measured), so 250 %
    was refused before any solve; with the rotation turned a start pose has it, and the
    torque-driven plan from that guess solves at 250 % with every self-check passing."""
    arm, settings = _arm("C")
    with pytest.raises(PlanningError, match="possible 100.0-222.4 % of biacromial"):
        yaw_for_grip(arm, 250.0, settings.exercise)          # what the guess called before
    yaw, rotation = start_for_grip(arm, 250.0, settings.exercise)
    turn = arm.chain_index(ROTATION)
    low, high = arm.limits()[0][turn], arm.limits()[1][turn]
    assert rotation is not None and low <= rotation <= high and abs(rotation) > 0.1
    assert grip_at_yaw(arm, yaw, settings.exercise, True, rotation)[1] == \
        pytest.approx(250.0, abs=1e-6)
    result = plan(read_subject(LOADED), PlanSettings(model="C", grip=250.0, starts=1))
    assert result.status == "solved", result.warnings
    assert result.grip_width_pct == pytest.approx(250.0, abs=1e-4)
    assert np.all(np.isfinite(result.tau_Nm))


@pytest.mark.slow      # ~30-60 s: one held scan of Model B's chest start
def test_model_b_gets_the_held_scans_yaw():
    """No rotation to turn: B's pose is yaw_for_grip's, its refusal the same words."""
    arm, settings = _arm("B")
    assert start_for_grip(arm, 200.0, settings.exercise) == \
        (yaw_for_grip(arm, 200.0, settings.exercise), None)
    with pytest.raises(PlanningError) as held:
        yaw_for_grip(arm, 300.0, settings.exercise)
    with pytest.raises(PlanningError, match=f"^{held.value}$".replace("(", r"\(")
                       .replace(")", r"\)")):
        start_for_grip(arm, 300.0, settings.exercise)
