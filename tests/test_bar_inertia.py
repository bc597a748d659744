"""The two-arm bar's rotational balance (planner.problems.bar_inertia): the inertia of a
loaded bar by hand, and the balance's signs against a bar turned by known forces."""
import casadi as ca
import numpy as np
import pytest

from planner.problems.bar_inertia import bar_inertia_kg_m2, moment_rows


def test_inertia_of_the_bar_and_its_plates():
    # 20 kg over 2.2 m: 20 * 2.2^2 / 12; 40 kg of plates at 1.31 / 2 m: 40 * 0.655^2.
    assert float(bar_inertia_kg_m2(20.0)) == pytest.approx(8.0667, abs=1e-4)
    assert float(bar_inertia_kg_m2(60.0)) == pytest.approx(8.0667 + 17.161, abs=1e-3)
    assert float(bar_inertia_kg_m2(10.0)) == pytest.approx(4.0333, abs=1e-4)


@pytest.mark.parametrize("axis", ["roll", "yaw"])
def test_a_bar_turned_by_opposite_hand_forces_balances(axis):
    """Opposite forces F at the hands (w apart, along y) turn the bar at alpha = w F / I:
    roll lifts the left hand, yaw takes it towards -x. The rows are zero only with the
    right sign of the acceleration."""
    w, alpha, mass = 0.6, 2.0, 20.0
    inertia = float(bar_inertia_kg_m2(mass))
    F = inertia * alpha / w
    hands = np.array([[0.0, 0.0], [-w / 2, w / 2], [1.0, 1.0]])
    row = 2 if axis == "roll" else 0
    sign = 1.0 if axis == "roll" else -1.0
    acc = np.zeros((3, 2))
    acc[row] = sign * alpha * w / 2 * np.array([-1.0, 1.0])
    on_bar = np.zeros((3, 2))
    on_bar[row] = sign * F * np.array([-1.0, 1.0])
    moment = sum(np.cross(hands[:, i] - [0.0, 0.0, 1.0], on_bar[:, i]) for i in range(2))
    rows = [float(r) for r in moment_rows(ca.DM(moment), ca.DM(hands), ca.DM(acc), mass)]
    assert rows == pytest.approx([0.0, 0.0], abs=1e-9)
    wrong = [float(r) for r in moment_rows(ca.DM(moment), ca.DM(hands), ca.DM(-acc), mass)]
    assert max(map(abs, wrong)) == pytest.approx(2 * inertia * alpha, rel=1e-9)
