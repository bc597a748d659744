"""The hands' push along the bar as the papers report it (issue 14, part 8, quantity
lateral_bar_force): measurements.yaml's `model.computation`, written before our number.

Larsen et al. 2021 report each hand's horizontal force along the bar's long axis as a
percentage of that hand's vertical force, averaged over the sticking region, positive
outward (pulling the bar apart). For a two-arm plan: over the knots of the sticking
period (planner.validate.bar_motion, the velocity definition of quantity
sticking_region), each hand's mean push along the bar (`bar.lateral_force_N`, positive
outward) over its mean vertical push (the negated z of `bar.hand_forces_N`, the bar's
force on the hand, world axes), times 100; then the mean of the two hands.

The ratio of the means (not the mean of the ratios) is taken: "average each hand's
lateral force divided by that hand's vertical force" reads so, and it cannot blow up at
a knot where a hand's vertical force passes near zero.
"""
from __future__ import annotations

import numpy as np

from .bar_motion import sticking_period

SIDES = ("right", "left")


def vertical_pushes(plan) -> dict:
    """Each hand's upward push on the bar (N) per knot: minus the z of the bar's force on
    it (bar.hand_forces_N: x, y, z of the right hand, then of the left, world axes)."""
    f = np.asarray(plan.bar["hand_forces_N"], float)
    return {"right": -f[:, 2], "left": -f[:, 5]}


def lateral_pct(plan, knots: slice) -> dict:
    """Per hand and averaged: the mean push along the bar over `knots` as a percentage of
    the mean vertical push there (+ outward)."""
    vertical = vertical_pushes(plan)
    out = {}
    for side in SIDES:
        push = np.asarray(plan.bar["lateral_force_N"][side], float)[knots]
        out[side] = float(100.0 * push.mean() / vertical[side][knots].mean())
    out["mean"] = float(np.mean([out[s] for s in SIDES]))
    return out


def sticking_lateral_pct(plan) -> dict:
    """The paper's number for one plan: `value` (the two hands' mean lateral force, % of
    vertical, over the sticking period; None when the plan's bar velocity has no sticking
    period), the per-hand numbers, the period's knots and times, and for comparison (not
    a verdict) the same ratio over the whole upward phase and each hand's largest
    |lateral| / vertical there (Duffey & Challis 2011 report a peak)."""
    t = np.asarray(plan.time_s, float)
    period = sticking_period(t, np.asarray(plan.hand_path_m, float)[:, 2])
    rise = int(np.searchsorted(t, period["upward_start_s"]))
    upward = slice(rise, None)
    vertical = vertical_pushes(plan)
    peaks = {}
    for side in SIDES:
        push = np.asarray(plan.bar["lateral_force_N"][side], float)[upward]
        ratio = 100.0 * push / vertical[side][upward]
        peaks[side] = float(ratio[np.argmax(np.abs(ratio))])
    out = {"value": None, "hands": None, "knots": None, "period_s": None,
           "upward_phase_pct": lateral_pct(plan, upward), "upward_peak_pct": peaks}
    if period["knots"] is not None:
        first, last = period["knots"]
        hands = lateral_pct(plan, slice(first, last + 1))
        out.update(value=hands["mean"], hands=hands, knots=(int(first), int(last)),
                   period_s=(float(t[first]), float(t[last])))
    return out
