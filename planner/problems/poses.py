"""Poses and grips of an arm: the exercise's boundary poses on the model's joints, and the
start yaw that gives a grip (Pinocchio's kinematics). No NLP here."""
from __future__ import annotations

import weakref

import numpy as np

import urdf
from ..inputs.chest import chest_contact
from ..inputs.exercise import Exercise, flat_bench
from ..inputs.settings import PlanningError
from ..model.arm import ArmModel
from ..report import quantities
from .chest_start import ELBOW, PITCH, on_chest

# Boundary poses come from the exercise (planner/inputs/exercises/flat-bench.yaml is the
# formulation's). The end yaw is always free; the start yaw is fixed or free depending
# on the grip setting.
YAW = "shoulder_yaw"
ROTATION = "shoulder_rotation"


def posed_joints(arm: ArmModel, pose: dict) -> list:
    """(chain index, name, value) of every joint a pose sets; both arms of a two-arm model
    take the pose of their unsided name."""
    return [(j, name, pose[urdf.unsided(name)]) for j, name in enumerate(arm.chain_names)
            if urdf.unsided(name) in pose]


def starts_on_chest(arm: ArmModel, exercise: Exercise) -> bool:
    """Whether this plan's bar starts on the chest (planner.inputs.chest): then the start
    pose is the one that puts the hand on the chest surface (planner.problems.chest_start)."""
    return chest_contact(exercise, arm.inertia) == "start"


def start_pose(arm: ArmModel, exercise: Exercise, yaw: float = 0.0,
               lowest: bool = True, rotation: float | None = None,
               pitch_rad: float | None = None) -> np.ndarray:
    """The exercise's start pose with this yaw (chain order); joints it does not set (the
    shoulder rotation) at 0, or the shoulder rotation at `rotation` (rad) when it is given
    (a Model C guess's start: start_for_grip). When the bar starts on the chest, each arm's
    pitch is the lowest of its range (the cited extension floor, planner.inputs.chest) at
    which its hand still reaches the chest, with the elbow that puts the hand there
    (chest_start.on_chest): the elbows as low as the shoulder's range and the forearm let
    them go. Raised above the floor, the forearm points straight out of the chest.
    `lowest=False`: from the top of the plan's start-pitch range instead (start_pitch_range:
    the exercise's pitch, the study's rule), the initial guesses of plans that choose it;
    `pitch_rad`: from this pitch instead (planner.problems.start_hold's search)."""
    q = _full_pose(arm, exercise.start_pose_rad(), yaw, rotation)
    if starts_on_chest(arm, exercise):
        for j, name in enumerate(arm.chain_names):
            if urdf.unsided(name) == ELBOW:
                pitch = arm.chain_index(name[:-len(ELBOW)] + PITCH)
                q[pitch] = start_pitch_range(arm, exercise, pitch, j)[0 if lowest else 1] \
                    if pitch_rad is None else pitch_rad
                q[pitch], q[j] = _on_chest(arm, q, pitch, j)
    return q


def start_pitch_range(arm: ArmModel, exercise: Exercise, pitch: int,
                      elbow: int) -> tuple[float, float]:
    """(low, high) rad of a chest start's shoulder pitch when the plan chooses it (a free
    start yaw, or a grip met by a constraint): from the floor of the arm's range up to the
    exercise's start pitch (the study's -22.5 deg), or to the pitch the hand needs at yaw
    0 when that is higher (short arms, a deep chest: chest_start.on_chest); `pitch` and
    `elbow` are one arm's chain indices.

    The top is kept, though it binds (case-shoulder's free plan sits on it, the multiplier
    asking for a higher pitch): ASSUMED, the study's start pose, not a cited limit. Measured
    without it (the top at the joint's 90 deg) the chest contact alone does hold the pose
    inside (case-shoulder: pitch -5.8 deg, yaw 79.6, 131.3 %, objective 102.84 against
    104.52), but the higher pitch moves the bar towards the head (the hand 2.7 cm towards
    the feet of the shoulder joints, not 6.4), and the chest is modelled as a plane at
    chest_depth_m whatever the bar's place along the body: no cited number says where on
    the chest the bar may touch, so the study's pose bounds it from above."""
    q = _full_pose(arm, exercise.start_pose_rad(), 0.0)
    return float(arm.limits()[0][pitch]), _on_chest(arm, q, pitch, elbow)[0]


# on_chest's answers per arm (an ArmModel hashes by identity and is immutable): it costs
# ~0.1 s of forward kinematics, a grip's yaw scan calls it ~180 times, and the pose at
# yaw 0 is the same every call. The same inputs give the same floats, so plans are
# unchanged.
_ON_CHEST = weakref.WeakKeyDictionary()


def _on_chest(arm: ArmModel, q: np.ndarray, pitch: int, elbow: int) -> tuple[float, float]:
    answers = _ON_CHEST.setdefault(arm, {})
    key = (pitch, elbow, q.tobytes())
    if key not in answers:
        answers[key] = on_chest(arm, q, pitch, elbow)
    return answers[key]


def end_pose(arm: ArmModel, exercise: Exercise, yaw: float = 0.0) -> np.ndarray:
    return _full_pose(arm, exercise.end_pose_rad(), yaw)


def _full_pose(arm: ArmModel, pose: dict, yaw: float,
               rotation: float | None = None) -> np.ndarray:
    q = np.zeros(arm.nq)
    # Only a given rotation overrides the pose's: 0 in its place would override an
    # exercise that sets one.
    extra = {YAW: yaw} if rotation is None else {YAW: yaw, ROTATION: rotation}
    for j, _, value in posed_joints(arm, dict(pose, **extra)):
        q[j] = value
    return q


def grip_at_yaw(arm: ArmModel, yaw: float, exercise: Exercise | None = None,
                lowest: bool = True, rotation: float | None = None) -> tuple[float, float]:
    """(cm, %) grip of the start pose with this yaw (start_pose's `lowest` and
    `rotation`), from Pinocchio's kinematics."""
    pose = start_pose(arm, exercise or flat_bench(), yaw, lowest, rotation)
    lateral = arm.hand_positions(pose)[0, 1]
    return quantities.grip_width(lateral, arm.subject.biacromial_m)


def yaw_for_grip(arm: ArmModel, grip_pct: float, exercise: Exercise | None = None,
                 near_rad: float | None = None, lowest: bool = True) -> float:
    """Start yaw that puts the hands at `grip_pct` of biacromial width. With the bar on the
    chest the grip is not monotonic in the yaw (the elbow bends to reach the chest: average
    peaks at 165 % near 70 deg and falls to 161.8 % at 90 deg), so a grip can have two
    yaws: the yaw range is scanned on a grid and each bracket that holds the grip bisected.
    Of these yaws the one nearest `near_rad` is returned (a warm start's yaw: the same
    branch as the plan it continues), else the smallest (the study's rising branch)."""
    roots = _cached(arm, ("yaw", float(grip_pct), exercise or flat_bench(), lowest),
                    lambda: _yaw_roots(arm, grip_pct, exercise, lowest))
    return min(roots, key=lambda y: abs(y - near_rad)) if near_rad is not None else roots[0]


# The pose scans' answers per arm (an ArmModel hashes by identity and is immutable), keyed
# by what the scan depends on: a grip curve point asks for the same (grip, exercise, branch)
# once per start (the held-pitch start: planner.problems.held_pitch), and again where it is
# re-solved from the study's guess (case-elbow: 24 scans for 12 curve points, 2.95 s of a
# 16.5 s cProfile, 2026-12-20; the repeated ones were mostly served by _ON_CHEST already).
# A refusal is kept too (its message), so an unreachable grip is refused as fast the second
# time. The same inputs give the same floats, so plans are unchanged.
_SCANS = weakref.WeakKeyDictionary()


def _cached(arm: ArmModel, key: tuple, scan):
    answers = _SCANS.setdefault(arm, {})
    if key not in answers:
        try:
            answers[key] = (scan(), None)
        except PlanningError as refusal:
            answers[key] = (None, str(refusal))
    answer, refusal = answers[key]
    if refusal is not None:
        raise PlanningError(refusal)
    return answer


def _yaw_roots(arm: ArmModel, grip_pct: float, exercise: Exercise | None,
               lowest: bool) -> tuple:
    """Every start yaw (rad) whose pose has this grip, in the scan's order (yaw_for_grip)."""
    low, high = arm.limits()[0][arm.chain_index(YAW)], arm.limits()[1][arm.chain_index(YAW)]
    yaws = np.linspace(low, high, YAW_SCAN_POINTS)
    grips = [_grip_or_nan(arm, y, exercise, lowest) for y in yaws]
    # The bracket's direction from its own ends: taken from `grips[i] < grip_pct` a grip
    # equal to the end's (100 % at yaw 0) bisected the wrong way, to the other end (106 %).
    roots = [_bisect(arm, grip_pct, exercise, yaws[i], yaws[i + 1], grips[i] < grips[i + 1],
                     lowest)
             for i in range(len(yaws) - 1)
             if min(grips[i], grips[i + 1]) <= grip_pct <= max(grips[i], grips[i + 1])]
    # A scan end that has the grip within the solver's tolerance is a root too: a free plan
    # whose yaw stopped on its 90 deg bound (IPOPT leaves it 3e-7 deg outside) has a grip
    # just beyond the bound's, which no bracket holds, and its curve point then re-solved
    # the other branch's yaw (a 40 kg case-shoulder plan 3653.2 against its own point 3894.3).
    roots += [y for y, g in ((yaws[0], grips[0]), (yaws[-1], grips[-1]))
              if abs(g - grip_pct) <= GRIP_AT_BOUND_TOL_PCT
              and all(abs(y - r) > 1e-9 for r in roots)]
    if not roots:
        narrowest, widest = np.nanmin(grips), np.nanmax(grips)
        hint = (" (a grip inside shoulder width needs a negative yaw, outside the "
                "formulation's range)" if grip_pct < narrowest else "")
        raise PlanningError(f"grip {grip_pct:g} % is not reachable by this arm at the start "
                            f"pose: possible {narrowest:.1f}-{widest:.1f} % of biacromial{hint}")
    return tuple(roots)


def _grip_or_nan(arm, yaw, exercise, lowest, rotation=None) -> float:
    """The grip (%) of the start pose at this yaw, NaN where no start pose puts the hand on
    the chest (at the widest yaws with the pitch on its floor the forearm, turned towards
    the feet, keeps the hand above the chest): no bracket is found across it."""
    try:
        return grip_at_yaw(arm, yaw, exercise, lowest, rotation)[1]
    except PlanningError:
        return float("nan")


# Grid of the yaw scan: 3 deg steps over the formulation's 0-90 deg; the measured grip
# curves have one maximum (near 70 deg), so no bracket holds more than one crossing.
YAW_SCAN_POINTS = 31
# How far (% of biacromial) a yaw bound's grip may miss the grip asked for and still give
# it: the free plans' grips sit within 1e-5 % of their bound's (IPOPT's bound tolerance).
GRIP_AT_BOUND_TOL_PCT = 1e-4


def _bisect(arm, grip_pct, exercise, low, high, rising, lowest=True, rotation=None,
            steps=60) -> float:
    """The yaw in [low, high] with this grip, the grip rising (or falling) over it."""
    for _ in range(steps):
        mid = 0.5 * (low + high)
        below = grip_at_yaw(arm, mid, exercise, lowest, rotation)[1] < grip_pct
        low, high = (mid, high) if below == rising else (low, mid)
    return 0.5 * (low + high)


def start_for_grip(arm: ArmModel, grip_pct: float, exercise: Exercise | None = None,
                   lowest: bool = True) -> tuple[float, float | None]:
    """(start yaw, start shoulder rotation) rad of a start pose with this grip; rotation
    None is the exercise's (0). First yaw_for_grip with the rotation held, so every grip
    that scan reaches gets the same yaw and pose as before; only an arm that has a
    shoulder rotation (one arm: Model C) then tries others within its cited range (AAOS,
    urdf RANGE_OF_MOTION_RAD), the smallest first, so that the pose stays nearest the held
    one. The rotation turns the bent forearm about the upper arm: measured on
    examples/loaded.yaml (rom's chest start) the held scan reaches 100.0-222.4 %, with
    70 deg of external rotation 214-341 % (yaw 0-60 deg). Such an arm is first refused,
    without a scan, a grip wider than its straight arm could be at the chest's height."""
    exercise = exercise or flat_bench()
    return _cached(arm, ("start", float(grip_pct), exercise, lowest),
                   lambda: _start_for_grip(arm, grip_pct, exercise, lowest))


def _start_for_grip(arm: ArmModel, grip_pct: float, exercise: Exercise,
                    lowest: bool) -> tuple[float, float | None]:
    turns = ROTATION in arm.chain_names and len(arm.layout.hands) == 1
    widest = _widest_grip_pct(arm, exercise) if turns else np.inf
    if grip_pct > widest:
        raise PlanningError(f"grip {grip_pct:g} % is not reachable by this arm at the start "
                            f"pose: its hand cannot be {grip_pct:g} % of biacromial out "
                            f"with the bar on the chest (at most {widest:.1f} %, the arm "
                            "straight)")
    try:
        return yaw_for_grip(arm, grip_pct, exercise, lowest=lowest), None
    except PlanningError as held:
        if not turns:
            raise
        refusal = str(held)
    low, high = arm.limits()[:2]
    yaw, turn = arm.chain_index(YAW), arm.chain_index(ROTATION)
    yaws = np.linspace(low[yaw], high[yaw], ROTATION_SCAN_YAWS)
    rotations = sorted((r for r in np.linspace(low[turn], high[turn], ROTATION_SCAN_POINTS)
                        if abs(r) > 1e-9), key=lambda r: (abs(r), -r))
    seen = []
    for rotation in rotations:
        grips = [_grip_or_nan(arm, y, exercise, lowest, rotation) for y in yaws]
        seen += grips
        for i in range(len(yaws) - 1):
            if min(grips[i], grips[i + 1]) <= grip_pct <= max(grips[i], grips[i + 1]):
                return _bisect(arm, grip_pct, exercise, yaws[i], yaws[i + 1],
                               grips[i] < grips[i + 1], lowest, rotation,
                               steps=ROTATION_BISECT_STEPS), float(rotation)
    raise PlanningError(f"{refusal}; with the shoulder rotation turned within its range "
                        f"too: {np.nanmin(seen):.1f}-{np.nanmax(seen):.1f} %")


def _widest_grip_pct(arm: ArmModel, exercise: Exercise) -> float:
    """The widest grip (%) any start pose of a one-arm model could have: the straight
    arm's length (Pinocchio, all joints 0) as the hypotenuse over the chest's height when
    the bar starts on it, else the length itself."""
    length = float(np.linalg.norm(arm.hand_positions(np.zeros(arm.nq))[0]))
    height = arm.subject.chest_depth_m if starts_on_chest(arm, exercise) else 0.0
    out = np.sqrt(max(length ** 2 - height ** 2, 0.0))
    return 100.0 * (1.0 + 2.0 * out / arm.subject.biacromial_m)


# The rotation scan (start_for_grip): 20 deg steps of Model C's -70-90 deg rotation, each
# on a 10 deg yaw grid (0-80 deg); each grip costs ~0.2-0.5 s of chest-start kinematics,
# so a coarse grid, then 40 bisection steps (~2e-13 rad on a 10 deg bracket).
ROTATION_SCAN_POINTS = 9
ROTATION_SCAN_YAWS = 9
ROTATION_BISECT_STEPS = 40


def hand_y_for_grip(grip_pct: float, biacromial_m: float) -> float:
    """Lateral position (m) of the modelled (-y) hand for a grip in % of biacromial: the
    inverse of planner.report.quantities.grip_width."""
    return 0.5 * biacromial_m * (1.0 - grip_pct / 100.0)


def start_yaw_guesses(k: int, exercise: Exercise | None = None) -> list[float]:
    """K yaw guesses spread evenly inside the yaw range (the formulation's 0-90 deg, or
    the exercise's), for multi-start."""
    low, high = (exercise.limits() if exercise else {}).get(
        YAW, urdf.generator.RANGE_OF_MOTION_RAD[YAW])
    return [low + (high - low) * (i + 1) / (k + 1) for i in range(k)]
