"""The start pose of a bar on the chest: the shoulder pitch and elbow that put one hand on
the chest surface (torso-frame height chest_depth_m), by Pinocchio's kinematics. No NLP.

Rule, per arm, with the rest of the exercise's start pose (yaw, rotation) kept:
* if the hand can reach the chest at the exercise's shoulder pitch, that pitch, and of
  the two elbow angles that touch the chest the one flexed past the forearm's highest
  point: it puts the bar over the lower chest (a few cm towards the feet of the shoulders),
  the other, extended one puts it on the belly;
* if the chest is above every hand position at that pitch (short arms, deep chest, or a
  pitch on its floor: planner.problems.poses.start_pose), the lowest higher pitch at
  which the hand's highest point touches it, with that elbow.
Both branches meet where the highest point touches the chest, so the pose changes
continuously with the subject's numbers.
"""
from __future__ import annotations

import numpy as np

import urdf
from ..inputs.settings import PlanningError
from ..model.arm import ArmModel

ELBOW = "elbow"
PITCH = "shoulder_pitch"
_REFINE = 40         # bisection steps (to ~1e-8 of the range)
_PITCH_SCAN = 13     # pitches scanned for the lowest one that reaches the chest (~11 deg)


def hand_height(arm: ArmModel, q: np.ndarray, elbow: int) -> float:
    """Torso-frame height (m, out of the chest) of the hand that `elbow` (chain index)
    moves."""
    return arm.frame_height(q, _hand_of(arm, elbow))


def _hand_of(arm: ArmModel, elbow: int) -> str:
    """The hand frame that `elbow` (chain index) moves."""
    name = arm.chain_names[elbow]
    if urdf.unsided(name) != name:    # a two-arm model: the hand on the elbow's side
        side = name[:-len(urdf.unsided(name))]
        return next(h for h in arm.layout.hands if h.startswith(side))
    return arm.layout.hands[0]


class _Reach:
    """One arm's hand heights over its elbow's range, other joints set per call: what
    on_chest's searches evaluate ~45 times a pose (a case-elbow plan's grip curve: 29k
    _highest calls, 115k kinematics). The hand, the elbow's range and one scratch pose
    are looked up once, not per call (the per-call lookups were 3/4 of a call's time);
    the heights are the same floats as hand_height's."""

    def __init__(self, arm: ArmModel, q: np.ndarray, elbow: int):
        self.arm, self.elbow, self.hand = arm, elbow, _hand_of(arm, elbow)
        self.low, self.high = arm.limits()[0][elbow], arm.limits()[1][elbow]
        self.q = np.array(q, dtype=float)

    def height(self, e) -> float:
        self.q[self.elbow] = e
        return self.arm.frame_height(self.q, self.hand)

    def highest(self) -> tuple[float, float]:
        """(elbow angle, height) of the hand's highest point over the elbow's range.

        Closed form: with the other joints held, the elbow turns everything beyond it
        rigidly about its own axis, so the hand's height is A + B cos(e) + C sin(e), and
        three evaluations (e = 0, pi/2, pi) give A, B and C exactly. Its maximum over the
        range is at e* = atan2(C, B) (or a 2 pi turn of it) when that is inside, else at
        the higher end. It replaced a 73-point scan refined by a golden section (154
        kinematics calls a call, 2x of them repeated): the chest start's pitch search
        calls this ~50 times a pose, and with the cited pitch floor a grip's yaw scan took
        94 s of case-shoulder's 108 s plan (cProfile, 2026-12-20); the answers agree to
        the section's 1e-8."""
        low, high, height = self.low, self.high, self.height
        h0, h1, h2 = height(0.0), height(0.5 * np.pi), height(np.pi)
        mean, b = 0.5 * (h0 + h2), 0.5 * (h0 - h2)
        c = h1 - mean
        top = float(np.arctan2(c, b))
        inside = [e for e in (top - 2 * np.pi, top, top + 2 * np.pi) if low <= e <= high]
        if inside:
            return inside[0], height(inside[0])
        ends = [(float(low), height(low)), (float(high), height(high))]
        return max(ends, key=lambda end: end[1])

    def highest_at(self, joint: int, value) -> tuple[float, float]:
        """highest() with one more joint (the shoulder pitch) set."""
        self.q[joint] = value
        return self.highest()


def _highest(arm, q, elbow) -> tuple[float, float]:
    """(elbow angle, height) of the hand's highest point over the elbow's range at pose q
    (its elbow ignored): _Reach.highest."""
    return _Reach(arm, q, elbow).highest()


def on_chest(arm: ArmModel, q: np.ndarray, pitch: int, elbow: int) -> tuple[float, float]:
    """(shoulder pitch, elbow) in rad that put the hand of `elbow` on the chest (the rule
    above); a chest no start pose of this arm touches is a PlanningError."""
    chest = arm.subject.chest_depth_m
    q_high = arm.limits()[1]
    reach = _Reach(arm, q, elbow)
    e_top, z_top = reach.highest()
    if z_top < chest:             # raise the upper arm until the highest point touches
        # The first pitch of a grid that reaches the chest brackets the lowest one: the
        # highest point need not rise all the way to the pitch's upper limit (with the arm
        # out sideways, yaw 90 deg, the pitch turns the arm about its own axis and the
        # hand is highest at pitch 0).
        grid = np.linspace(q[pitch], q_high[pitch], _PITCH_SCAN)
        first = next((i for i, p in enumerate(grid[1:], 1)
                      if reach.highest_at(pitch, p)[1] >= chest), None)
        if first is None:
            raise PlanningError(
                f"the chest (chest_depth_m = {chest:.3f} m above the shoulder joints) is "
                f"higher than this arm's hand can be at the start: check chest_depth_m "
                "and the arm lengths")
        p_low, p_high = grid[first - 1], grid[first]
        for _ in range(_REFINE):
            mid = 0.5 * (p_low + p_high)
            if reach.highest_at(pitch, mid)[1] < chest:
                p_low = mid
            else:
                p_high = mid
        # The highest point touches the chest: that elbow, not a bisection for the
        # height's root, which is a double root here (measured: grips off by 1.3e-5 %).
        return float(p_high), reach.highest_at(pitch, p_high)[0]
    height = lambda e: reach.height(e) - chest  # noqa: E731
    a, b = e_top, q_high[elbow]
    if height(b) > 0:
        raise PlanningError(
            f"the chest (chest_depth_m = {chest:.3f} m above the shoulder joints) is lower "
            f"than this arm's hand can be at the exercise's start shoulder pitch, even with "
            f"the elbow fully bent: check chest_depth_m and the arm lengths")
    for _ in range(2 * _REFINE):  # past the top the height falls monotonically
        mid = 0.5 * (a + b)
        a, b = (mid, b) if height(mid) > 0 else (a, mid)
    return float(q[pitch]), 0.5 * (a + b)
