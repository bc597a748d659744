"""The two-arm bar's tilt report (planner.problems.bar_inertia): the loaded bar's inertia
by hand, and the tilt and angular acceleration of a bar rolled and yawed at known rates."""
import numpy as np
import pytest

from planner.problems.bar_inertia import bar_inertia_kg_m2, tilt_report


def test_inertia_of_the_bar_and_its_plates():
    # 20 kg over 2.2 m: 20 * 2.2^2 / 12; 40 kg of plates at 1.31 / 2 m: 40 * 0.655^2.
    assert bar_inertia_kg_m2(20.0) == pytest.approx(8.0667, abs=1e-4)
    assert bar_inertia_kg_m2(60.0) == pytest.approx(8.0667 + 17.161, abs=1e-3)
    assert bar_inertia_kg_m2(10.0) == pytest.approx(4.0333, abs=1e-4)


@pytest.mark.parametrize("axis", ["roll", "yaw"])
def test_a_bar_turning_at_a_known_rate(axis):
    """angle(t) = A t^2 / 2: angular acceleration A at every knot. Roll lifts the left
    hand; yaw takes it towards -x (the feet are +x)."""
    t = np.linspace(0.0, 1.0, 51)
    A, w = 0.02, 0.6
    angle = 0.5 * A * t ** 2
    right = np.column_stack([np.zeros_like(t), -w / 2 * np.ones_like(t), np.ones_like(t)])
    left = right.copy()
    left[:, 1] = right[:, 1] + w * np.cos(angle)
    if axis == "roll":
        left[:, 2] = 1.0 + w * np.sin(angle)
    else:
        left[:, 0] = -w * np.sin(angle)
    report = tilt_report({"right_hand": right, "left_hand": left}, t, 60.0)
    assert report["max_angular_acceleration_rad_s2"] == pytest.approx(A, rel=1e-6)
    assert report["max_tilt_deg"] == pytest.approx(np.degrees(A / 2), rel=1e-9)
    assert report["omitted_moment_Nm"] == pytest.approx(A * bar_inertia_kg_m2(60.0), rel=1e-6)
    moved = "max_height_difference_mm" if axis == "roll" else "max_fore_aft_difference_mm"
    assert report[moved] == pytest.approx(1e3 * w * np.sin(A / 2), rel=1e-9)
