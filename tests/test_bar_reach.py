"""Two-arm grips the other arm cannot meet are refused before any solve (issue 15: such
grip-curve points took minutes of IPOPT iterations to fail). The refusals agree with
IPOPT's own verdict, measured on examples/asymmetric.yaml (B2, 100 intervals, solved from
the problem's guess). Without the chest 100 % and 120 % ended in Infeasible_Problem_Detected
(the bar 2.1 and 1.4 cm off level at the start); with the bar on the chest the start elbows
are free and 120 % solves (Solve_Succeeded, objective 5168.64), while the start, the hands on
the chest and the elbows on their flexed branch, could not be met from 160 % up. Since the
shoulder pitch may go down to its cited extension floor (constants.yaml,
shoulder_extension_rom) the start poses reach wider and the check refuses from 240 % up
(1.2 cm at 240 %, 2.0 at 250, 2.2 at 260, 2.9 at 270, measured on the check itself; IPOPT's
verdict at those grips was not re-measured)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cli.files import read_subject
from planner.inputs.settings import PlanningError, PlanSettings
from planner.inputs.subject import study_subject
from planner.model.arm import ArmModel
from planner.problems.bar_reach import REACH_TOLERANCE_M, closest_gap_m
from planner.problems.two_arm import TWO_ARMS
from planner.solve.curves import grip_curve

REPO = Path(__file__).resolve().parents[1]


def _context(subject, grip, model="B2"):
    settings = PlanSettings(model=model, inertia="anatomical", grip=grip, refine=False)
    arm = ArmModel.build(subject, model, "anatomical", settings.exercise)
    return TWO_ARMS.context(subject, arm, settings)


@pytest.fixture(scope="module")
def asymmetric():
    return read_subject(str(REPO / "examples" / "asymmetric.yaml"))


@pytest.mark.parametrize("grip, gap_cm", [(250.0, 2.0), (270.0, 2.9)])
def test_a_grip_the_other_arm_cannot_meet_is_refused_with_the_gap(asymmetric, grip, gap_cm):
    with pytest.raises(PlanningError, match=f"grip {grip:g} % cannot be held with the bar "
                                            f"level on the chest at the start pose.* "
                                            f"{gap_cm} cm"):
        _context(asymmetric, grip)


@pytest.mark.parametrize("grip", [120.0, 140.0])
def test_grips_that_solve_are_not_refused(asymmetric, grip):
    """120 and 140 % solve (measured, from the problem's guess): the check must pass them."""
    assert _context(asymmetric, grip).settings.grip_choice == grip


@pytest.mark.parametrize("model", ["B2", "C2"])
def test_a_symmetric_lifter_meets_the_bar_at_every_grip_of_the_curve(model):
    """Both arms alike: the mirror image of one arm's pose always meets the level bar, at
    every grip of the curve one arm reaches with the bar on the chest; a wider one is
    refused as one arm's (the study's subject: up to 270.6 % with the pitch's cited floor)."""
    for grip in range(100, 161, 20):
        _context(study_subject(), float(grip), model)
    if model == "B2":
        with pytest.raises(PlanningError, match="grip 280 % is not reachable by this arm"):
            _context(study_subject(), 280.0, model)


def test_the_gap_is_the_distance_the_hands_miss_by():
    """With every joint fixed the least squares has nothing to move: the gap is the hands'
    own miss of the level bar, computed by Pinocchio (the problem's guessed start pose,
    hands in front of the head)."""
    ctx = _context(study_subject(), 140.0)
    arm, exercise = ctx.arm, ctx.settings.exercise
    q = TWO_ARMS.guess(ctx, None)[0][0, :arm.nq]
    miss = arm.hand_positions(q[None], "left_hand")[0] - arm.hand_positions(q[None], "right_hand")[0]
    for width in (miss[1], miss[1] + 0.03):
        expected = np.linalg.norm(miss - [0.0, width, 0.0])
        assert closest_gap_m(arm, exercise, q, q, width, q) == pytest.approx(expected, abs=1e-12)
    assert REACH_TOLERANCE_M < 0.014                 # below the measured infeasible gap


def test_the_command_line_refuses_such_a_grip_with_exit_2(tmp_path):
    run = subprocess.run([sys.executable, "-m", "cli", "examples/asymmetric.yaml", "--grip", "270",
                          "--no-figures", "--out", str(tmp_path / "o")],
                         cwd=REPO, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2, run.stderr
    assert "grip 270 % cannot be held with the bar level on the chest" in run.stderr
    assert "Traceback" not in run.stderr


def test_a_two_arm_grip_curve_reports_such_points_as_not_posable(asymmetric):
    """The refused points cost no solve; the other points are solved as before (tried:
    IPOPT is capped at 100 iterations, the test asks only that 140 % is not refused; with
    the default 3000 the free plan and the 140 % point both end failed on 40 intervals,
    measured 2026-12-20, the point's failing solve 54 of the test's 62 s)."""
    from planner.solve.multistart import plan
    settings = PlanSettings(model="B2", inertia="anatomical", starts=1, refine=False,
                            intervals=40, max_iterations=100)
    free = plan(asymmetric, settings)
    curve = grip_curve(asymmetric, settings, free, grid=(140, 260))
    solved, refused = curve["points"]
    assert refused["status"] == "not posable" and "2.2 cm" in refused["reason"]
    assert solved["status"] != "not posable"
