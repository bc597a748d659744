"""Two-arm max-load (issue 14 part 6; planner/problems/max_load_two_arm.py): both arms of
B2 / C2 press the heaviest bar, the bar's mass a decision of the two-arm problem."""
import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from cli.args import EXIT_OK, EXIT_SOLVER_FAILED
from planner.inputs.settings import PlanSettings
from planner.inputs.subject import study_subject
from planner.model.arm import ArmModel
from planner.problems.formulation import initial_guess
from planner.problems.load_decision import load_guess
from planner.problems.max_load_two_arm import capacity_chain, two_arm_load_guess

REPO = Path(__file__).resolve().parents[1]


def test_the_two_arm_static_load_guess_is_twice_one_arm_of_half_the_bar():
    """A symmetric lifter: both arms hold still exactly the bar one arm holds still with
    half of it at its hand, pose by pose (one-arm: load_decision.load_guess; two-arm: both
    arms' Pinocchio torques, here with the right arm on the one-arm pose and the left arm
    its mirror image)."""
    subject = study_subject(bar_load_kg=0.0)
    settings = PlanSettings(model="B", grip=150.0, intervals=4)
    one = ArmModel.build(subject, "B", "anatomical", settings.exercise)
    two = ArmModel.build(subject, "B2", "anatomical", settings.exercise)
    from planner.problems.one_arm import resolve_start_yaw
    x = initial_guess(one, settings, resolve_start_yaw(one, settings))[0]
    single = load_guess(one, settings, x, one.from_study(one.capacity_Nm()))
    q_two = np.zeros((len(x), two.nq))
    for name in one.chain_names:
        # Mirror: the left arm's yaw (and, on C, rotation) turn the other way.
        sign = -1.0 if name in ("shoulder_yaw", "shoulder_rotation") else 1.0
        q_two[:, two.chain_index(f"right_{name}")] = x[:, one.chain_index(name)]
        q_two[:, two.chain_index(f"left_{name}")] = sign * x[:, one.chain_index(name)]
    both = two_arm_load_guess(two, q_two)
    assert both == pytest.approx(single, rel=1e-9)
    assert capacity_chain(two).shape == (two.nq,)


@pytest.mark.slow      # a B and a B2 max-load on 20 intervals: ~1 min on the shared machine
def test_two_arms_press_at_least_what_one_arm_presses_without_lateral_drift():
    """A symmetric lifter at 150 %: two arms on one rigid bar can do all one arm does with
    its hand held to the bar's line (hand_on_bar 'exact'), mirrored, with no push along the
    bar, so their max-load is at least that one-arm max-load (the whole bar, half at the
    hand) -- up to the regularisation: the objective is -load plus the smoothness of every
    arm's torques (load_decision.SMOOTHING, ~1 % of the load on one arm), which two arms
    count twice; measured 28.774 kg two-arm against 28.837 kg one-arm exact (-0.2 %) and
    28.941 kg one-arm soft (each hand may drift 1 cm sideways on its own there, which a
    rigid bar forbids), 20 intervals. A load counted per hand instead of per bar would be
    off by a factor of 2. The hands share the bar evenly (a bar loaded at its centre);
    joints reach their strength."""
    from planner.solve.max_load import max_load
    subject = study_subject(bar_load_kg=0.0)
    settings = PlanSettings(grip=150.0, intervals=20, refine=False, starts=1)
    one = max_load(subject, replace(settings, model="B", hand_on_bar="exact"))
    two = max_load(subject, replace(settings, model="B2"))
    assert one.plan.solver["status"] == two.plan.solver["status"] == "Solve_Succeeded"
    assert two.max_load_kg >= one.max_load_kg * (1 - 0.01)
    assert two.grip_width_pct == pytest.approx(150.0, abs=1e-6)
    shares = two.plan.bar["mean_share_pct"]
    # Equal halves of the weight plus the bar's acceleration (measured 50.009 % each with
    # the bar exactly level; with its 0.1 mm level band 49.9970 / 49.9962 %: the tilt's
    # moment of the pushes along the bar, planner.problems.two_arm).
    assert shares["right"] == pytest.approx(shares["left"], abs=0.01)
    assert shares["right"] == pytest.approx(50.0, abs=0.5)
    assert two.limiting_joints, "at the heaviest bar some joint is at its strength"
    assert float(two.plan.subject["bar_load_kg"]) == two.max_load_kg


@pytest.mark.slow      # one B2 max-load on 20 intervals: ~30 s on the shared machine
def test_max_load_command_takes_the_two_arm_example(tmp_path):
    """plan-lift max-load examples/asymmetric.yaml (B2: its sides differ) prints the load,
    grip and the limiting joints; --json has one-arm's keys. On 20 intervals the plan
    fails its re-simulation (a coarse mesh), which the command reports with exit 1."""
    run = subprocess.run([sys.executable, "-m", "cli", "max-load", "examples/asymmetric.yaml",
                          "--grip", "150", "--intervals", "20", "--no-refine", "--json"],
                         cwd=REPO, capture_output=True, text=True)
    assert run.returncode in (EXIT_OK, EXIT_SOLVER_FAILED), run.stderr
    out = json.loads(run.stdout)
    assert out["max_load_kg"] > 40.0            # more than the file's own 40 kg bar
    assert out["grip_width_pct"] == pytest.approx(150.0, abs=1e-6)
    assert out["actuation"] == "torque" and out["limiting_joints_at_torque_limit"]
    assert out["solver"]["status"] == "Solve_Succeeded"
    text = subprocess.run([sys.executable, "-m", "cli", "max-load", "examples/asymmetric.yaml",
                           "--grip", "150", "--intervals", "20", "--no-refine", "--quiet"],
                          cwd=REPO, capture_output=True, text=True).stdout
    assert "Model B2" in text and "both hands" in text and "push along the bar" in text
