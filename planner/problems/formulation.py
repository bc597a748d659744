"""The formulation's numbers and guesses that every bench problem shares, one arm or two:
the objective's weights on any mesh, the joint weights from the subject's condition, the
state bounds and the initial guesses. (Its terms are in planner.problems.bench_terms.)"""
from __future__ import annotations

import numpy as np

import urdf
from ..inputs.settings import PlanningError, PlanSettings
from ..model.arm import ArmModel, side_of
from ..report import quantities
from .chest_start import PITCH
from .poses import (ELBOW, YAW, end_pose, posed_joints, start_for_grip, start_pitch_range,
                    start_pose, starts_on_chest, yaw_for_grip)

SMOOTHNESS_WEIGHT = 0.1      # lambda_1
JOINT_SPEED_WEIGHT = 0.1     # lambda_2
BAR_TOLERANCE_M = 0.01       # the study's soft hand-on-bar band
# Weight of a protected joint (the study's values), others get 1.
PROTECTED_WEIGHT = {"planar": 10.0, "spatial": 5.0}
PART_JOINTS = {"shoulder": ("shoulder_yaw", "shoulder_pitch"), "elbow": ("elbow",)}
# The formulation's smoothness, joint-speed and straight-path terms are sums over the
# knots of its N = 100 intervals, not integrals. On another mesh (--intervals, a refined
# re-solve) their weights are rescaled so that the same continuous problem is solved:
# the mesh changes the resolution, not the balance between the terms.
FORMULATION_INTERVALS = 100


def default_weights(subject, arm: ArmModel) -> tuple:
    """Weights in study order: the study's protection weight on the joints whose side's
    condition asks for protection, else 1."""
    protect = PROTECTED_WEIGHT["planar" if arm.layout.planar else "spatial"]

    def protected(joint):
        parts = subject.side(side_of(joint, arm.layout)).protected_joints()
        return any(urdf.unsided(joint) in PART_JOINTS[part] for part in parts)

    return tuple(protect if protected(joint) else 1.0 for joint in arm.joint_names)


def plan_weights(subject, arm: ArmModel, settings: PlanSettings) -> tuple:
    """The torque weights of a plan: the user's, else the exercise's, else from condition."""
    return settings.weights or settings.exercise.weights or default_weights(subject, arm)


def mesh_scaled_weights(intervals: int, straight_path: bool) -> dict:
    """Weights of the knot-sum terms on `intervals` intervals (the formulation's at 100).
    sum |v_k|^2 and sum |path error|^2 grow as N; sum |u_k+1 - u_k|^2 falls as 1/N."""
    per_knot = FORMULATION_INTERVALS / intervals
    return {"smoothness_weight": SMOOTHNESS_WEIGHT / per_knot,
            "joint_speed_weight": JOINT_SPEED_WEIGHT * per_knot,
            "straight_path_weight": per_knot if straight_path else 0.0}


def state_bounds(arm: ArmModel, settings: PlanSettings, start_yaw,
                 holds_pose=lambda joint, knot: True):
    """Limits at every knot; the exercise's start and end poses on the joints for which
    `holds_pose(name, knot)` (a two-arm model's other arm meets the bar instead). When the bar
    starts on the chest the start elbow is left free: the chest term (bench_terms.
    bar_on_chest) puts the hand on the chest with it, whatever the yaw and rotation."""
    q_low, q_high, v_max, tau_max = arm.limits()
    knots = settings.intervals + 1
    x_low = np.tile(np.concatenate([q_low, -v_max]), (knots, 1))
    x_high = np.tile(np.concatenate([q_high, v_max]), (knots, 1))
    nq = arm.nq
    # (chain index, value) of each posed joint at the start and at the end.
    start = [(j, value) for j, _, value in posed_joints(arm, settings.exercise.start_pose_rad())]
    chosen = []        # (chain index, low, high): start joints the plan chooses in a range
    if starts_on_chest(arm, settings.exercise):
        # A set start yaw: each arm's chest start pose of that yaw (poses.start_pose).
        # Else (a free grip, or a set grip met by a constraint) each arm's start pitch is
        # the plan's, from the cited extension floor up to the exercise's start pitch.
        # The elbows are left to the chest term.
        q_chest = start_pose(arm, settings.exercise, start_yaw) if start_yaw is not None \
            else None
        start = [(j, q_chest[j]) for j, _ in start if q_chest is not None
                 and urdf.unsided(arm.chain_names[j]) != ELBOW]
        if q_chest is None:
            chosen = [(j, *start_pitch_range(arm, settings.exercise, j, e))
                      for j, e in pitch_elbow_pairs(arm)]
    end = [(j, value) for j, _, value in posed_joints(arm, settings.exercise.end_pose_rad())]
    for knot, pose in ((0, start), (-1, end)):
        for j, value in pose:
            if holds_pose(arm.chain_names[j], knot):
                x_low[knot, j] = x_high[knot, j] = value
        x_low[knot, nq:] = x_high[knot, nq:] = 0.0          # at rest at both ends
    for j, low, high in chosen:
        if holds_pose(arm.chain_names[j], 0):
            x_low[0, j], x_high[0, j] = low, high
    if start_yaw is not None:
        x_low[0, arm.chain_index(YAW)] = x_high[0, arm.chain_index(YAW)] = start_yaw
    u_high = np.tile(tau_max, (knots, 1))
    return (x_low, x_high), (-u_high, u_high)


def pitch_elbow_pairs(arm: ArmModel) -> list:
    """(pitch, elbow) chain indices of each arm."""
    return [(arm.chain_index(name[:-len(ELBOW)] + PITCH), j)
            for j, name in enumerate(arm.chain_names) if urdf.unsided(name) == ELBOW]


def _guess_yaw(arm: ArmModel, grip_pct: float, exercise) -> tuple[float, bool, float | None]:
    """(start yaw, whether its pose is start_pose's lowest, start rotation or None) of a
    set grip's guess: the rotation is turned only where no held-rotation pose gives the
    grip (poses.start_for_grip; Model C)."""
    try:
        return yaw_for_grip(arm, grip_pct, exercise, lowest=False), False, None
    except PlanningError:
        yaw, rotation = start_for_grip(arm, grip_pct, exercise)
        return yaw, True, rotation


def initial_guess(arm: ArmModel, settings: PlanSettings, start_yaw, yaw_guess_rad=None):
    """The study's initial guess (formulation, "Transcription and solver"): joints
    linear from start to end; the yaw from its start value to half of it, its start
    value being the fixed one, else `yaw_guess_rad` (the study's: 0)."""
    knots = settings.intervals + 1
    exercise = settings.exercise
    yaw = start_yaw if start_yaw is not None else (yaw_guess_rad or 0.0)
    # A start pitch the plan chooses (on the chest: state_bounds) is guessed on top of its
    # range, the study's pitch, in the study's guess (the pose of yaw 0, the yaw column set
    # below), unless no such pose gives a set grip: then the pose of the grip's yaw that
    # does (its pitch lower, start_pose). The same guesses as before the floor, so plans
    # that need no lower pitch start where they did.
    pose_yaw, lowest, rotation = start_yaw or 0.0, start_yaw is not None, None
    if YAW in arm.chain_names and start_yaw is None and settings.grip_choice != "free" \
            and yaw_guess_rad is None:     # a set grip met by a constraint
        yaw, lowest, rotation = _guess_yaw(arm, float(settings.grip_choice), exercise)
        pose_yaw = yaw if lowest else 0.0
    q = np.linspace(start_pose(arm, exercise, pose_yaw, lowest, rotation),
                    end_pose(arm, exercise, 0.0), knots)
    if YAW in arm.chain_names:
        q[:, arm.chain_index(YAW)] = np.linspace(yaw, yaw / 2.0, knots)
    if arm.layout.planar:
        pitch = arm.chain_index("shoulder_pitch")
        rising = knots // 2
        start, end = exercise.start_pose_rad(), exercise.end_pose_rad()
        q[:rising, pitch] = np.linspace(start["shoulder_pitch"], end["shoulder_pitch"], rising)
        q[rising:, pitch] = end["shoulder_pitch"]
    x = np.hstack([q, np.zeros_like(q)])
    return x, np.zeros((knots, arm.nq))


def trajectory_guess(arm: ArmModel, warm, knots: int):
    """A plan's own trajectory as the initial guess (chain order), resampled onto `knots`
    evenly spaced knots when its mesh differs (a refined re-solve starts from a coarser
    plan)."""
    q, v, tau = (quantities.resample(series, knots)
                 for series in (warm.q_rad, warm.v_rad_s, warm.tau_Nm))
    return np.hstack([arm.from_study(q), arm.from_study(v)]), arm.from_study(tau)
