"""Requests the planner cannot pose, found before the solver is asked: settings out of
range, poses outside the joints' ranges, travel too far for the time, an elbow below the
floor, a load the arm cannot even hold at the start."""
from __future__ import annotations

import math

import numpy as np

import urdf
from ..inputs import strength
from ..inputs.settings import (HAND_ON_BAR, MAX_DURATION_S, MAX_INTERVALS, MIN_INTERVALS,
                               InfeasibleLoad, PlanningError, PlanSettings)
from ..model.arm import ArmModel
from .poses import posed_joints, start_pose
from .start_hold import easiest_hold, floor_holds


def check_settings(settings: PlanSettings, arm: ArmModel) -> None:
    if settings.hand_on_bar not in HAND_ON_BAR:
        raise PlanningError(f"hand_on_bar must be one of {', '.join(HAND_ON_BAR)}, "
                            f"got {settings.hand_on_bar!r}")
    if not MIN_INTERVALS <= settings.intervals <= MAX_INTERVALS:
        raise PlanningError(f"intervals must be {MIN_INTERVALS}-{MAX_INTERVALS}, "
                            f"got {settings.intervals}")
    if not (math.isfinite(settings.duration) and 0 < settings.duration <= MAX_DURATION_S):
        raise PlanningError(f"duration must be more than 0 and at most {MAX_DURATION_S:g} s, "
                            f"got {settings.duration} s")
    _check_poses_in_range(settings, arm)
    _check_reachable_in_time(settings, arm)
    weights = settings.weights or settings.exercise.weights
    if weights is not None:
        origin = "" if settings.weights else f" (from exercise '{settings.exercise.name}')"
        if len(weights) != arm.nq:
            raise PlanningError(f"Model {arm.model_name} needs {arm.nq} weights "
                                f"({', '.join(arm.joint_names)}), got {len(weights)}{origin}")
        if any(not (w > 0 and math.isfinite(w)) for w in weights):
            raise PlanningError(f"weights must be positive numbers, got {weights}{origin}")
    if arm.layout.planar and (settings.grip_choice not in ("free", 100, 100.0)
                              or settings.start_yaw_rad is not None):
        raise PlanningError(f"Model {arm.model_name} is planar: its grip is the shoulder "
                            "width (100 %); use Model B to set a grip")


def _check_reachable_in_time(settings: PlanSettings, arm: ArmModel) -> None:
    """A joint whose fixed travel exceeds its velocity limit times the duration cannot
    make the lift at all: say so before asking the solver."""
    v_max = arm.limits()[2]
    end = {j: value for j, _, value in posed_joints(arm, settings.exercise.end_pose_rad())}
    # The start as the plan poses it (a bar on the chest moves the start elbow).
    q_start = start_pose(arm, settings.exercise)
    for j, name, _ in posed_joints(arm, settings.exercise.start_pose_rad()):
        if j in end:
            travel = abs(end[j] - q_start[j])
            fastest = travel / v_max[j]
            if fastest >= settings.duration:
                raise PlanningError(
                    f"{name} must turn {math.degrees(travel):.1f} deg; at its velocity limit "
                    f"({v_max[j]:g} rad/s) that takes at least {fastest:.2f} s, "
                    f"so a {settings.duration:g} s lift is impossible")


def check_start_above_floor(settings: PlanSettings, arm: ArmModel, start_yaw) -> None:
    floor = settings.exercise.elbow_floor_m
    if floor is None:
        return
    q = start_pose(arm, settings.exercise, start_yaw or 0.0)
    elbow_z = arm.frame_placements(q, "forearm")[0, 2, 3]
    if elbow_z < floor - 1e-9:
        raise PlanningError(f"exercise '{settings.exercise.name}': the start pose puts the elbow "
                            f"{100 * (floor - elbow_z):.1f} cm below the floor for this arm")


def _check_poses_in_range(settings: PlanSettings, arm: ArmModel) -> None:
    """The exercise's start and end poses must lie in the arm's (exercise's) joint ranges."""
    q_low, q_high = arm.limits()[:2]
    exercise = settings.exercise
    for label, pose in (("start", exercise.start_pose_rad()), ("end", exercise.end_pose_rad())):
        for j, name, value in posed_joints(arm, pose):
            if not q_low[j] - 1e-9 <= value <= q_high[j] + 1e-9:
                raise PlanningError(
                    f"exercise '{exercise.name}': the {label} pose puts {name} at "
                    f"{math.degrees(value):.1f} deg, outside its range "
                    f"{math.degrees(q_low[j]):.1f}..{math.degrees(q_high[j]):.1f} deg "
                    "(widen joint_limits_deg or change the pose)")


def check_load_holdable(arm: ArmModel, settings: PlanSettings, start_yaw) -> None:
    """At the start the bar is at rest, so every joint must at least hold it statically:
    if gravity alone needs more than a joint's strength at every start pose the plan may
    choose (planner.problems.start_hold), the lift is not feasible and the solver is not
    asked. The floor pitch's poses are tried first (cheap); only a load they cannot hold
    is searched for over the plan's whole start range."""
    if not strength.uses_strength_limits(arm.subject):
        return
    hold = floor_holds(arm, settings.exercise, start_yaw)
    if hold.worst > 1.0:
        hold = easiest_hold(arm, settings.exercise, start_yaw, enough=1.0)
    if hold.worst > 1.0:
        tau_max = arm.limits()[3]
        j = int(np.argmax(hold.share))
        name = arm.chain_names[j]
        raise InfeasibleLoad(
            f"not feasible: holding the {arm.subject.bar_load_kg:g} kg bar (bar_load_kg) still "
            f"at the start needs, at the easiest start pose the plan may choose, "
            f"{hold.torque_Nm[j]:.1f} N·m at {name}, {100 * hold.share[j]:.0f} % of its "
            f"strength ({tau_max[j]:.1f} N·m, "
            f"{strength.capacity_source(arm.side_subject(name), urdf.unsided(name))}); "
            "lighten the bar, or give a measured strength with max_torque_Nm")
