"""Both arms and the bar as one closed chain (planner.report.closed_chain), the dynamics
two-arm plans are re-simulated with: its accelerations and hand forces meet the planner's
own equations (the arms' inverse dynamics by Pinocchio's RNEA, the bar's balance and
rigidity with the planner's CasADi hand accelerations), and a bar held still stays still."""
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from cli.files import read_subject
from planner.inputs.settings import PlanSettings
from planner.model.arm import ArmModel
from planner.problems import two_arm
from planner.report import checks
from planner.report.closed_chain import ClosedChain

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SETTINGS = PlanSettings(model="C2", intervals=20, refine=False, starts=1, grip=140.0)


@pytest.fixture(scope="module")
def held():
    """loaded.yaml (60 kg bar, the same both sides) on Model C2 at a 140 % grip: the
    two-arm guess's start pose (both arms mirrored, the bar level) and the torques and
    hand forces that hold it still (half the bar on each hand)."""
    subject = read_subject(str(EXAMPLES / "loaded.yaml"))
    arm = ArmModel.build(subject, SETTINGS.model, SETTINGS.inertia, SETTINGS.exercise)
    x, tau, w = two_arm._guess(arm, SETTINGS)
    return arm, x[0], tau[0], w[0]


def test_the_chain_meets_the_planners_arm_and_bar_equations(held):
    """At a moving state off the guess (random velocities and torques), the solved
    accelerations a and hand forces F satisfy RNEA(q, v, a) - J^T F = tau and the six bar
    rows of planner.problems.two_arm (force balance with a_bar the hands' mean CasADi
    acceleration, moments about x and z, rigidity along y)."""
    arm, x0, tau0, _ = held
    nq, rng = arm.nq, np.random.default_rng(3)
    q = x0[:nq] + 0.05 * rng.standard_normal(nq)
    v = rng.standard_normal(nq)
    tau = tau0 + 5.0 * rng.standard_normal(nq)
    chain = ClosedChain(arm, arm.subject.bar_load_kg)
    a, F = chain.solve(q, v, tau)
    inverse = np.array(pin.rnea(arm.pin_model, arm.pin_model.createData(), q, v, a))
    np.testing.assert_allclose(inverse - two_arm._contact_tau(arm, q, F), tau, atol=1e-8)
    acc = np.array(two_arm._hand_acceleration_function(arm.dynamics)(q, v, a, arm.parameters))
    p = np.array([arm.hand_positions(q, h)[0] for h in arm.layout.hands]).T      # 3 x 2
    c, g, m = p.mean(axis=1), arm.pin_model.gravity.linear, arm.subject.bar_load_kg
    force = -(F[:3] + F[3:]) - m * (acc.mean(axis=1) - g)
    moment = np.cross(p[:, 0] - c, -F[:3]) + np.cross(p[:, 1] - c, -F[3:])
    rows = np.concatenate([force, moment[[0, 2]], [acc[1, 1] - acc[1, 0]]])
    assert np.abs(rows).max() < 1e-8, rows
    assert np.abs(a).max() > 1.0          # a state that moves: the check is not at rest


def test_a_bar_held_still_stays_still(held):
    """At the static hold (torques from Pinocchio's gravity torques and half the bar's
    weight per hand) the chain gives zero accelerations and back the hand forces, and the
    re-simulation over an interval of 10 ms leaves the state where it was."""
    arm, x0, tau, w = held
    chain = ClosedChain(arm, arm.subject.bar_load_kg)
    a, F = chain.solve(x0[:arm.nq], x0[arm.nq:], tau)
    assert np.abs(a).max() < 1e-9
    np.testing.assert_allclose(F, w, atol=1e-8)
    gaps = checks.resimulation_errors(arm, np.array([x0, x0]), np.array([tau, tau]), 0.01,
                                      forward_dynamics=chain.accelerations)
    assert gaps.max() < 1e-10


def test_the_chain_carries_the_bars_mass(held):
    """The same hold with one hand's torques raised: the bar (its 60 kg at the hands'
    midpoint) moves with the arms, so the joint accelerations are smaller than those of
    the arms under the held forces replayed (the old re-simulation's dynamics)."""
    arm, x0, tau, w = held
    q, v = x0[:arm.nq], x0[arm.nq:]
    push = tau + np.where([n.startswith("right") for n in arm.chain_names], 2.0, 0.0)
    chained = ClosedChain(arm, arm.subject.bar_load_kg).accelerations(q, v, push)
    replayed = arm.forward_dynamics(q, v, push + two_arm._contact_tau(arm, q, w))
    assert 0.0 < np.abs(chained).max() < np.abs(replayed).max()


def test_a_one_handed_model_is_refused():
    one = ArmModel.build(read_subject(str(EXAMPLES / "loaded.yaml")), "C")
    with pytest.raises(ValueError, match="two hands"):
        ClosedChain(one, 60.0)
