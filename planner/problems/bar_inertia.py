"""What the two-arm bar's tilt inside its level band leaves out (planner.problems.two_arm):
the moment a turning bar needs, reported with the plan as `bar.tilt`.

The bar is level and square only within a band (two_arm.BAR_LEVEL_TOLERANCE_M), so it may
roll (one hand higher) and yaw (one hand nearer the feet) a little, while its moment
balance about its centre is still written for a bar that does not turn (zero angular
acceleration, no rotational inertia). A bar that turns needs, about the fore-aft and the
vertical axis,

    M = I * alpha,   alpha = (d^2/dt^2) asin(dz / w)  (roll),  -(d^2/dt^2) asin(dx / w)  (yaw)

(dz, dx: the left hand less the right, w the hands' separation), which the balance leaves
out: `omitted_moment_Nm` is I times the largest alpha over the knots (second differences),
to set against the moment each hand's vertical force has about the centre.

Putting I alpha into the balance was tried and not kept: a symmetric B2 plan (20 kg,
140 %, 40 intervals) then cost 1086.12 / 1086.32 at a 1 / 0.1 mm band (0.02 % apart,
against 1080.35 / 1081.05 without it: the tilt chattered within the band), but
loaded.yaml's C2 max-load crawled (37 kg after 83 iterations at 1 mm, 42 kg after 196 at
0.1 mm, against 76 kg after 55 without it): a chattering tilt lets the bar's inertia move
load between the hands.

I, the bar's moment of inertia about a perpendicular axis through its centre: the bar of
planner/validation/constants.yaml (barbell: bar_kg over bar_length_max_m) as a uniform
rod, m L^2 / 12; the rest of the load (plates, m - bar_kg) at the inner collars, at
inner_collar_distance_min_m / 2 from the centre. Both ASSUMED: a real bar's sleeves are
heavier than its grip, and plates sit outward of the collars, so I is a lower bound for a
loaded bar. A load below the bar's own mass is a uniform rod of that mass.
"""
from __future__ import annotations

import numpy as np

from ..validation import constant

BAR_KG = constant("barbell", "bar_kg")
BAR_LENGTH_M = constant("barbell", "bar_length_max_m")
PLATE_RADIUS_M = 0.5 * constant("barbell", "inner_collar_distance_min_m")


def bar_inertia_kg_m2(mass_kg: float) -> float:
    """The loaded bar's moment of inertia (kg m^2) about a perpendicular axis through its
    centre, for a load (bar and plates) of `mass_kg`."""
    rod = min(mass_kg, BAR_KG) * BAR_LENGTH_M ** 2 / 12.0
    return rod + max(mass_kg - BAR_KG, 0.0) * PLATE_RADIUS_M ** 2


def tilt_report(hands_m: dict, time_s, mass_kg: float) -> dict:
    """The bar's largest height and fore-aft difference between the hands (mm), its
    largest tilt (deg) and angular acceleration (rad/s^2), and the moment (N·m) the
    balance leaves out. `hands_m`: 'right_hand' and 'left_hand' positions per knot (world
    axes, z up)."""
    gap = np.asarray(hands_m["left_hand"], float) - np.asarray(hands_m["right_hand"], float)
    width = np.linalg.norm(gap, axis=1)
    angles = np.arcsin(np.stack([gap[:, 2], -gap[:, 0]]) / width)     # roll, yaw
    t = np.asarray(time_s, float)
    rate = np.diff(angles, axis=1) / np.diff(t)
    alpha = np.diff(rate, axis=1) / (0.5 * (t[2:] - t[:-2]))
    largest = float(np.abs(alpha).max()) if alpha.size else 0.0
    inertia = bar_inertia_kg_m2(mass_kg)
    return {"max_height_difference_mm": 1e3 * float(np.abs(gap[:, 2]).max()),
            "max_fore_aft_difference_mm": 1e3 * float(np.abs(gap[:, 0]).max()),
            "max_tilt_deg": float(np.degrees(np.abs(angles).max())),
            "max_angular_acceleration_rad_s2": largest,
            "inertia_kg_m2": inertia, "omitted_moment_Nm": inertia * largest,
            "note": "the bar is level and square within a band; its moment balance is "
                    "written for a bar that does not turn, and omitted_moment_Nm is what "
                    "its largest angular acceleration would need (inertia ASSUMED: "
                    "planner/problems/bar_inertia.py)"}
