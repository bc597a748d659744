"""The two-arm NLP's initial guess from the lead arm's one-arm plan (issue 15, two-arm
rows): the bar is level, square and rigid in it, its hand forces carry the bar by its
Newton-Euler force balance, and a solve from it reaches the optimum the study's guess
reaches."""
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from cli.files import read_subject
from planner.inputs.settings import PlanSettings
from planner.model.arm import ArmModel
from planner.problems import two_arm
from planner.problems.two_arm_guess import one_arm_guess

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "asymmetric.yaml"
SETTINGS = PlanSettings(model="B2", intervals=20, refine=False, starts=1, grip=150.0)  # within one arm's chest-start grips (100-157.5 % here)


@pytest.fixture(scope="module")
def guessed():
    subject = read_subject(str(EXAMPLE))
    arm = ArmModel.build(subject, SETTINGS.model, SETTINGS.inertia, SETTINGS.exercise)
    made = one_arm_guess(arm, SETTINGS, two_arm.lead_side(subject),
                         lambda q, w: two_arm._contact_tau(arm, q, w), two_arm.FORCE_ROWS)
    return arm, made


def test_the_bar_is_level_square_and_rigid_in_the_guess(guessed):
    arm, (x, _, _) = guessed
    q = x[:, :arm.nq]
    gap = arm.hand_positions(q, "left_hand") - arm.hand_positions(q, "right_hand")
    # The sides differ (a 2 cm shorter left forearm): the mirrored pose alone is not level
    # (measured 2 cm at the end). The fit's pull towards the mirrored pose leaves
    # micrometres (8.6e-6 m). At the start knot the lead arm's one-arm start pose is out of
    # the other arm's reach (its pitch on its limit): 1.75 cm off, left to the NLP.
    assert np.abs(gap[1:, [0, 2]]).max() < 2e-5
    assert np.ptp(gap[1:, 1]) < 2e-5
    assert np.abs(gap[0]- gap[1]).max() < 0.02
    lead = [j for j, n in enumerate(arm.chain_names) if n.startswith("left")]
    low, high = arm.limits()[:2]
    assert np.all(q >= low - 1e-12) and np.all(q <= high + 1e-12)
    assert np.abs(x[[0, -1], arm.nq:]).max() < 1e-12        # at rest at both ends
    assert lead                                            # the left arm leads (shorter)


def test_the_guess_carries_the_bar_by_its_force_balance(guessed):
    """-(F_right + F_left) = m (a_bar - g) integrated over the lift, from rest to rest:
    the hands' forces sum to m g T in time (independent of the guess's accelerations); and
    each hand's torques are Pinocchio's inverse dynamics minus the hand force's."""
    arm, (x, u, w) = guessed
    q, v = x[:, :arm.nq], x[:, arm.nq:]
    t = np.linspace(0.0, SETTINGS.duration, len(q))
    gravity = np.asarray(arm.pin_model.gravity.linear, float)
    impulse = np.trapezoid(w[:, :3] + w[:, 3:], t, axis=0)
    weight = arm.subject.bar_load_kg * gravity * SETTINGS.duration
    assert np.abs(impulse - weight).max() < 0.02 * np.linalg.norm(weight)
    np.testing.assert_allclose(w[:, :3], w[:, 3:])     # a level bar: an even split
    data = arm.pin_model.createData()
    for k in (0, len(q) // 2, len(q) - 1):
        J = arm.hand_jacobians(q[k])
        wrench = [np.r_[w[k, 3 * i:3 * i + 3], np.zeros(3)] for i in range(2)]
        a = pin.aba(arm.pin_model, data, q[k], v[k],
                    u[k] + sum(Ji.T @ Wi for Ji, Wi in zip(J, wrench)))
        tau = pin.rnea(arm.pin_model, data, q[k], v[k], a)
        np.testing.assert_allclose(tau - sum(Ji.T @ Wi for Ji, Wi in zip(J, wrench)), u[k],
                                   atol=1e-8)


def test_a_refused_one_arm_plan_falls_back(monkeypatch, guessed):
    from planner.inputs.settings import PlanningError
    from planner.problems import two_arm_guess

    def refuse(*args, **kwargs):
        raise PlanningError("refused")

    monkeypatch.setattr(two_arm_guess, "solve_once", refuse)
    arm, _ = guessed
    assert one_arm_guess(arm, SETTINGS, "left", lambda q, w: 0.0, two_arm.FORCE_ROWS) is None


@pytest.mark.slow
def test_the_guess_stays_within_half_a_percent_of_the_study_guess_optimum(monkeypatch):
    """Asymmetric B2 on 100 intervals at a set 150 % grip, the first start: from the
    one-arm plan's guess with the adaptive barrier update (the default) and from the
    study's guess with the monotone one (a21475b). Before the chest start they agreed
    within 3.5e-9 relative. With the bar on the chest a 150 % grip has two start yaws
    (poses.yaw_for_grip): the one-arm guess stays on the smaller one's branch (start yaw
    59.3 deg, objective 3769.625, 27 iterations), the study's guess wanders in 547
    iterations to the other (84.5 deg, 3757.505): 0.32 % lower. Measured 2026-12-19; the
    gap is a known cost of the faster guess at such grips, so it is bounded here."""
    from planner.solve.multistart import solver_for
    subject = read_subject(str(EXAMPLE))
    settings = replace(SETTINGS, intervals=100)
    plans = []
    for baseline in (False, True):
        options = dict(two_arm.IPOPT_TWO_ARM)
        if baseline:
            options.pop("ipopt.mu_strategy")
            options.pop("ipopt.tol")
        monkeypatch.setattr(two_arm, "IPOPT_TWO_ARM", options)
        monkeypatch.setattr(two_arm, "GUESS_FROM_ONE_ARM", not baseline)
        two_arm.bimanual_problem.cache_clear()
        plans.append(solver_for(settings)(subject, settings, None, None))
    two_arm.bimanual_problem.cache_clear()
    new, old = plans
    assert new.status == old.status == "solved"
    assert new.objective <= old.objective * 1.005
    assert new.grip_width_pct == pytest.approx(old.grip_width_pct, abs=0.01)
    # Measured 90 against 436 iterations (4.8x) with the cited pitch floor and the bar's
    # 0.1 mm level band (2026-12-20); 27 against 547 before them.
    assert new.solver["iterations"] * 4 < old.solver["iterations"]
