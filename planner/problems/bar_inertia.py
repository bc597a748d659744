"""The bar's rotation in the two-arm problem (planner.problems.two_arm): its moment
balance about its centre, with the rotational inertia a tilt needs.

The bar is level and square only within a band (two_arm.BAR_LEVEL_TOLERANCE_M), so it may
roll (the left hand higher than the right) and yaw (the left hand nearer the feet) a
little. A bar that turns needs a moment: about the fore-aft axis x and the vertical axis z

    M_x = I * (a_left,z - a_right,z) / w        roll, sin(roll) = dz / w
    M_z = -I * (a_left,x - a_right,x) / w       yaw,  sin(yaw) = -dx / w

(w the hands' separation along the bar, small angles: at most 0.14 deg in the band). With
the moment taken as zero, as it was while the bar was held exactly level, the plans used
the band to make the tilt chatter from knot to knot (symmetric B2, 140 %, 40 intervals:
tilt accelerations up to 0.69 rad/s^2, against a 20 kg bar's 8.07 kg m^2 a 5.6 N·m
moment the balance left out). About its own axis point forces have no moment, and the
bar's spin about it is not modelled.

I, the bar's moment of inertia about a perpendicular axis through its centre: the bar of
planner/validation/constants.yaml (barbell: bar_kg over bar_length_max_m) as a uniform
rod, m L^2 / 12; the rest of the load (plates, m - bar_kg) at the inner collars, at
inner_collar_distance_min_m / 2 from the centre. Both ASSUMED: a real bar's sleeves
are heavier than its grip, and plates sit outward of the collars, so I is a lower bound
for a loaded bar. A load below the bar's own mass is a uniform rod of that mass.
"""
from __future__ import annotations

import casadi as ca

from ..validation import constant

BAR_KG = constant("barbell", "bar_kg")
BAR_LENGTH_M = constant("barbell", "bar_length_max_m")
PLATE_RADIUS_M = 0.5 * constant("barbell", "inner_collar_distance_min_m")


def bar_inertia_kg_m2(mass_kg):
    """The loaded bar's moment of inertia (kg m^2) about a perpendicular axis through its
    centre, for a load of `mass_kg` (a number or a CasADi symbol: the max-load's load)."""
    rod = ca.fmin(mass_kg, BAR_KG) * BAR_LENGTH_M ** 2 / 12.0
    return rod + ca.fmax(mass_kg - BAR_KG, 0.0) * PLATE_RADIUS_M ** 2


def moment_rows(moment, hands, accelerations, mass_kg):
    """The bar's rotational balance about x and z: the hands' moment about the centre
    (3-vector) less the inertia times the tilt's angular acceleration. `hands`,
    `accelerations`: 3 x 2 (right, left), torso axes."""
    width = hands[1, 1] - hands[1, 0]
    inertia = bar_inertia_kg_m2(mass_kg)
    roll = (accelerations[2, 1] - accelerations[2, 0]) / width
    yaw = -(accelerations[0, 1] - accelerations[0, 0]) / width
    return moment[0] - inertia * roll, moment[2] - inertia * yaw
