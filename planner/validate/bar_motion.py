"""The bar's motion as the papers measure it (issue 14, part 8): the sticking period from
the bar's vertical velocity (van den Tillaar & Ettema 2010's definition, as written in
planner/validation/measurements.yaml, quantity sticking_region) and the take-off angle and
horizontal travel of the bar path (McLaughlin 1984, quantity bar_path_shape).

Plans give the bar (hand) position per knot in the bench frame: z up from the bench,
x towards the feet (the head side is -x: planner.report.quantities.path_bows_towards).
"""
from __future__ import annotations

import math

import numpy as np

# A knot counts as "moving up" above this vertical speed (m/s). Numerical, not
# physiological: the plans start at rest, and 1 mm/s sits far below any lift's speed and
# far above the solver's tolerance on a zero velocity.
MOVING_UP_M_S = 1e-3


def vertical_velocity(time_s, height_m) -> np.ndarray:
    """The bar's vertical velocity per knot (m/s), second-order finite differences of the
    plan's knots (np.gradient: central inside, one-sided second-order at the ends)."""
    return np.gradient(np.asarray(height_m, float), np.asarray(time_s, float), edge_order=2)


def _first_rise(v: np.ndarray) -> int:
    """Knot where the upward movement starts: the last knot before v first exceeds
    MOVING_UP_M_S (the bar leaves the chest)."""
    up = np.flatnonzero(v > MOVING_UP_M_S)
    if not len(up):
        raise ValueError("the bar never moves up")
    return max(int(up[0]) - 1, 0)


def _first_local_max(v: np.ndarray, start: int) -> int | None:
    for i in range(max(start, 1), len(v) - 1):
        if v[i] >= v[i - 1] and v[i] > v[i + 1]:
            return i
    return None


def _first_local_min(v: np.ndarray, start: int) -> int | None:
    """First local minimum after `start`, before lockout: one after which the bar speeds
    up again (by more than MOVING_UP_M_S). The lift's end, where the plan comes to rest,
    is not a sticking point, and neither is a minimum the rest leaves a knot before it:
    measured on the 52.1 kg muscle max-load at 140 % (150 intervals) the bar sank at
    0.14 mm/s at knot 149 of 150 and the last knot's one-sided difference was higher, so
    the deceleration to lockout counted as a 0.64 s sticking period."""
    for i in range(start + 1, len(v) - 1):
        if v[i] < v[i - 1] and v[i] <= v[i + 1] and v[i + 1:].max() > v[i] + MOVING_UP_M_S:
            return i
    return None


def sticking_period(time_s, height_m) -> dict:
    """The sticking period of one lift: from the first peak of upward bar velocity to the
    first local minimum after it. `has_sticking_period` is 1 or 0; without a minimum the
    other numbers are None. Times are from the start of the upward movement; the height
    is the bar's above its chest (first-knot) position at the minimum."""
    t, z = np.asarray(time_s, float), np.asarray(height_m, float)
    v = vertical_velocity(t, z)
    rise = _first_rise(v)
    peak = _first_local_max(v, rise)
    low = None if peak is None else _first_local_min(v, peak)
    out = {"has_sticking_period": 0 if low is None else 1,
           "upward_start_s": float(t[rise]),
           "first_peak_velocity_m_s": None if peak is None else float(v[peak]),
           "first_peak_s": None if peak is None else float(t[peak] - t[rise]),
           "sticking_start_s": None, "sticking_duration_s": None,
           "sticking_bar_height_cm": None, "velocity_dip_m_s": None,
           "knots": None}
    if low is not None:
        out.update(sticking_start_s=float(t[peak] - t[rise]),
                   sticking_duration_s=float(t[low] - t[peak]),
                   sticking_bar_height_cm=float(100.0 * (z[low] - z[0])),
                   velocity_dip_m_s=float(v[peak] - v[low]), knots=(peak, low))
    return out


def take_off(time_s, hand_path_m) -> dict:
    """McLaughlin's take-off angle (deg from the horizontal, towards the head; 90 = straight
    up): the chord from the bar on the chest (first knot) to the bar at the first peak of
    its vertical velocity; and the horizontal travel from the chest to lockout (cm,
    positive towards the head)."""
    path = np.asarray(hand_path_m, float)
    v = vertical_velocity(time_s, path[:, 2])
    peak = _first_local_max(v, _first_rise(v))
    if peak is None:
        raise ValueError("the bar's vertical velocity has no peak before lockout")
    towards_head = -(path[:, 0] - path[0, 0])          # the head side is -x
    rise = path[peak, 2] - path[0, 2]
    return {"take_off_angle_deg": math.degrees(math.atan2(rise, towards_head[peak])),
            "horizontal_travel_toward_head_cm": float(100.0 * towards_head[-1]),
            "take_off_knot": int(peak)}
