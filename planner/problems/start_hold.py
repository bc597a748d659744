"""The start pose, among those the plan may choose, that holds the bar at rest most easily:
the smallest largest share of a joint's strength its gravity torques need (Pinocchio).
planner.problems.checks refuses a load only when even this pose cannot hold it.

The poses the plan chooses from (formulation.state_bounds): the start yaw when the grip
does not fix it (0-90 deg), the shoulder rotation when the model has one and the exercise
does not set it (Model C: its cited range), and, when the bar starts on the chest and the
start yaw is not fixed, the shoulder pitch from its cited floor up to the top of its range
(poses.start_pitch_range), each pose with the elbow that puts the hand on the chest
(poses.start_pose). A set grip is not imposed: a pose of another grip that holds the bar
only makes the check let a load through that the solver then refuses, never refuse one it
could plan.

Why the pitch is searched: the pose on the pitch's floor is the hardest to hold of its
range at most yaws. Measured on examples/loaded-shoulder-pain.yaml (Model B, 2026-12-20)
at 88.5 kg, 97 % of its 120 % grip's torque max-load (91.28 kg): the floor's poses need
at least 100.9 % of a joint's strength (the easiest at yaw 90 deg), the range's
best 83.8 % (yaw 75 deg, pitch -45.9 deg) on a 19 x 9 grid, so the floor alone refused
a load the planner can plan.
"""
from __future__ import annotations

import numpy as np

import urdf
from ..inputs.exercise import Exercise
from ..inputs.settings import PlanningError
from ..model.arm import ArmModel
from .chest_start import ELBOW, PITCH
from .poses import ROTATION, YAW, start_pitch_range, start_pose, starts_on_chest

# The search's grid (the pose's share of strength is continuous but has kinks where the
# hand stops reaching the chest, so a grid finds the basin and a simplex refines it): yaw
# in 5 deg steps, pitch in 4.7 deg steps over the cited -60..-22.5 deg, rotation in 40 deg
# steps over -70..90 deg (Model C: 855 poses).
YAW_POINTS, PITCH_POINTS, ROTATION_POINTS = 19, 9, 5
# The simplex stops within this of the pose (rad) or of the share (fraction of strength).
POSE_TOL_RAD, SHARE_TOL = 1e-4, 1e-6


class Hold:
    """A start pose and what holding the bar still in it needs: `share` (each joint's
    gravity torque over its strength, chain order), `torque_Nm`, `q` (chain order)."""

    def __init__(self, arm: ArmModel, q: np.ndarray):
        self.q = q
        self.torque_Nm = np.abs(arm.gravity_torques(q))
        self.share = self.torque_Nm / arm.limits()[3]

    @property
    def worst(self) -> float:
        return float(self.share.max())


def floor_holds(arm: ArmModel, exercise: Exercise, start_yaw) -> Hold:
    """The easiest of the start poses with the pitch on its floor (start_pose), rotation
    at the exercise's, over the yaws the plan may start at: the check before the floor's
    pitch was the plan's, and cheap (19 poses, cached chest poses)."""
    return min((Hold(arm, start_pose(arm, exercise, yaw)) for yaw in _yaws(arm, start_yaw)),
               key=lambda hold: hold.worst)


def easiest_hold(arm: ArmModel, exercise: Exercise, start_yaw,
                 enough: float | None = None) -> Hold:
    """The easiest start pose of the plan's own range (module docstring): the best of a
    grid over its free joints, refined by a bounded Nelder-Mead simplex from there; or the
    first pose of the grid whose largest share is at most `enough` (the check needs only
    one pose that holds the bar: measured on Model C, 2.1 s to refuse a load)."""
    axes = _free_axes(arm, exercise, start_yaw)
    if not axes:
        return floor_holds(arm, exercise, start_yaw)
    worst = lambda values: _worst(arm, exercise, start_yaw, axes, values)  # noqa: E731
    first, first_worst = None, np.inf
    for values in _grid(arm, exercise, start_yaw, axes):
        share = worst(values)
        if share < first_worst:
            first, first_worst = values, share
        if enough is not None and share <= enough:
            return Hold(arm, _pose(arm, exercise, start_yaw, axes, values))
    if first is None:       # no pose of the grid reaches the chest (start_pose raises why)
        return floor_holds(arm, exercise, start_yaw)
    # Here, not at the top: only a load the floor cannot hold gets this far, and a torque
    # plan's start-up imports no scipy.optimize (tests/test_startup.py).
    from scipy.optimize import minimize
    found = minimize(worst, first, method="Nelder-Mead",
                     bounds=[(low, high) for _, low, high, _ in axes],
                     options={"xatol": POSE_TOL_RAD, "fatol": SHARE_TOL})
    best = found.x if found.fun < first_worst else first
    return Hold(arm, _pose(arm, exercise, start_yaw, axes, best))


def _grid(arm, exercise, start_yaw, axes):
    """The grid's points (values in the order of `axes`). The pitch, when searched (the
    last axis), runs down from its top, and stops at the first pitch from which the hand
    does not reach the chest: start_pose raises it to the lowest pitch that does, so every
    lower one is that same pose again (and the dearest to find: ~50 kinematics scans)."""
    grids = [np.linspace(low, high, points) for _, low, high, points in axes]
    searched = axes[-1][0] == PITCH
    others = grids[:-1] if searched else grids
    for fixed in np.stack(np.meshgrid(*others, indexing="ij"), -1).reshape(-1, len(others)):
        if not searched:
            yield fixed
            continue
        for pitch in grids[-1][::-1]:
            values = np.append(fixed, pitch)
            yield values
            try:
                raised = _pose(arm, exercise, start_yaw, axes, values)
            except PlanningError:
                break
            if any(raised[j] > pitch + 1e-12 for j, name in enumerate(arm.chain_names)
                   if urdf.unsided(name) == PITCH):
                break


def _yaws(arm: ArmModel, start_yaw) -> list:
    if start_yaw is not None or YAW not in arm.chain_names:
        return [start_yaw or 0.0]
    low, high = (limit[arm.chain_index(YAW)] for limit in arm.limits()[:2])
    return list(np.linspace(low, high, YAW_POINTS))


def _free_axes(arm: ArmModel, exercise: Exercise, start_yaw) -> list:
    """(joint, low, high, grid points) of each start joint the plan chooses."""
    low, high = arm.limits()[:2]
    axes = []
    if start_yaw is None and YAW in arm.chain_names:
        j = arm.chain_index(YAW)
        axes.append((YAW, low[j], high[j], YAW_POINTS))
    if ROTATION in arm.chain_names and ROTATION not in exercise.start_pose_rad():
        j = arm.chain_index(ROTATION)
        axes.append((ROTATION, low[j], high[j], ROTATION_POINTS))
    if start_yaw is None and starts_on_chest(arm, exercise):
        elbow = next(j for j, name in enumerate(arm.chain_names) if urdf.unsided(name) == ELBOW)
        pitch = arm.chain_index(arm.chain_names[elbow][:-len(ELBOW)] + PITCH)
        axes.append((PITCH, *start_pitch_range(arm, exercise, pitch, elbow), PITCH_POINTS))
    return axes


def _pose(arm, exercise, start_yaw, axes, values) -> np.ndarray:
    chosen = {name: float(value) for (name, *_), value in zip(axes, values)}
    return start_pose(arm, exercise, chosen.get(YAW, start_yaw or 0.0),
                      rotation=chosen.get(ROTATION), pitch_rad=chosen.get(PITCH))


def _worst(arm, exercise, start_yaw, axes, values) -> float:
    """The pose's largest share of strength; infinite where no pose of the range has
    these values (the hand cannot reach the chest, or only above the pitch's top)."""
    try:
        q = _pose(arm, exercise, start_yaw, axes, values)
    except PlanningError:
        return np.inf
    top = {name: high for name, _, high, _ in axes}.get(PITCH)
    if top is not None and any(q[arm.chain_index(name)] > top + 1e-9
                               for name in arm.chain_names if urdf.unsided(name) == PITCH):
        return np.inf
    return Hold(arm, q).worst
