"""Exercises as data: what differs between the flat bench, an incline, an overhead press...

An exercise is a definition the planner reads (`planner/exercises/*.yaml`, or a user's
own file), never a copy of the planner. Angles are in the torso frame of the
formulation (x along the body towards the feet, z out of the chest), so the torso's
angle to the horizontal sets both the gravity seen by the arm and which direction is
"horizontal" for the hand-not-behind-the-head constraint:

* torso_angle_deg: 0 lying flat, +30 an incline (head up), -15 a decline, 90 upright.
* start_pose_deg: joint angles at the start (the yaw comes from the grip).
* end_pose: 'arm-vertical' (the arm straight up in the world: pitch = 90 deg + torso
  angle, elbow 0) or joint angles.
* bar: the hands hold one bar (lateral hand-on-bar band); false for dumbbells.
* grip_pct: default grip width (% of biacromial); none = the grip is a decision.
* joint_limits_deg: ranges that differ from the URDF's (e.g. a close grip needs a
  negative yaw, an overhead press a shoulder pitch up to 180 deg).
* elbow_floor_m: the elbow may not go below this height in the torso frame (floor press).
* chest: 'start' (the bar starts on the chest, at rest, and never goes below it),
  'above' (never below it; the start pose is the exercise's) or 'none' (the default: no
  chest under the bar); see planner/inputs/chest.py. Study mode has no chest.
* duration_s, weights: defaults for this exercise (weights in the study's joint order).
"""
from __future__ import annotations

import difflib
import functools
import math
import pathlib
from dataclasses import dataclass

from .chest import CHEST_CONTACTS
from .fields import check_mapping

EXERCISE_DIR = pathlib.Path(__file__).resolve().parent / "exercises"
JOINTS = ("shoulder_yaw", "shoulder_pitch", "elbow", "wrist")
GRAVITY_M_S2 = 9.81
# Torque weights above this only scale the objective until IPOPT loses precision (1e308
# ran 76 s and printed 18 MB of warnings); the study's largest is 10.
MAX_WEIGHT = 1e4
_FIELDS = ("name", "description", "torso_angle_deg", "start_pose_deg", "end_pose", "bar",
           "grip_pct", "joint_limits_deg", "elbow_floor_m", "chest", "duration_s", "weights")
_REQUIRED = ("name", "description", "start_pose_deg")


class ExerciseError(ValueError):
    """An exercise definition that cannot be planned; the message names the field."""


def _frozen(mapping) -> tuple:
    return tuple(sorted(mapping.items()))


@dataclass(frozen=True)
class Exercise:
    name: str
    description: str
    start_pose: tuple                 # ((joint, rad), ...)
    end_pose: tuple | None = None     # None: arm vertical in the world
    torso_angle_rad: float = 0.0
    bar: bool = True
    grip_pct: float | None = None
    joint_limits: tuple = ()          # ((joint, (low rad, high rad)), ...)
    elbow_floor_m: float | None = None
    chest: str = "none"               # planner.inputs.chest.CHEST_CONTACTS
    duration_s: float = 2.0
    weights: tuple | None = None

    # --- what the planner asks ----------------------------------------------------------
    def start_pose_rad(self) -> dict:
        return dict(self.start_pose)

    def end_pose_rad(self) -> dict:
        if self.end_pose is not None:
            return dict(self.end_pose)
        return {"shoulder_pitch": math.pi / 2 + self.torso_angle_rad, "elbow": 0.0, "wrist": 0.0}

    def gravity_in_torso_frame(self) -> tuple:
        """Gravity (m/s^2) in the torso frame: towards the feet as the head rises."""
        a = self.torso_angle_rad
        return (GRAVITY_M_S2 * math.sin(a), 0.0, -GRAVITY_M_S2 * math.cos(a))

    def horizontal_axis(self) -> tuple:
        """The world's horizontal direction away from the head, in the torso frame; the
        hand stays on its positive side ('not behind the head')."""
        a = self.torso_angle_rad
        return (math.cos(a), 0.0, math.sin(a))

    def torso_to_world(self) -> "np.ndarray":
        """Rotation from the torso frame to the world (z up): Ry(torso angle)."""
        import numpy as np       # here: `plan-lift --help` and bad input need no numpy
        c, s = math.cos(self.torso_angle_rad), math.sin(self.torso_angle_rad)
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])

    def limits(self) -> dict:
        return dict(self.joint_limits)

    def to_dict(self) -> dict:
        degrees = lambda pairs: {k: round(math.degrees(v), 9) for k, v in pairs}
        return {"name": self.name, "description": self.description,
                "torso_angle_deg": round(math.degrees(self.torso_angle_rad), 9),
                "start_pose_deg": degrees(self.start_pose),
                "end_pose": "arm-vertical" if self.end_pose is None else degrees(self.end_pose),
                "bar": self.bar, "grip_pct": self.grip_pct,
                "joint_limits_deg": {k: [round(math.degrees(x), 9) for x in v]
                                     for k, v in self.joint_limits},
                "elbow_floor_m": self.elbow_floor_m, "chest": self.chest,
                "duration_s": self.duration_s,
                "weights": None if self.weights is None else list(self.weights)}

    # --- reading ------------------------------------------------------------------------
    @classmethod
    def from_mapping(cls, data, source: str = "exercise") -> "Exercise":
        check_mapping(data, _FIELDS, _REQUIRED, source, "exercise", ExerciseError)
        text = lambda key: _text(data, key, source)
        values = {"name": text("name"), "description": text("description"),
                  "start_pose": _frozen(_full_pose(data["start_pose_deg"], "start_pose_deg",
                                                   source)),
                  "torso_angle_rad": math.radians(_number(data, "torso_angle_deg", source,
                                                          -60.0, 100.0, 0.0)),
                  "bar": _flag(data, "bar", source),
                  "joint_limits": _frozen(_limits(data.get("joint_limits_deg", {}), source)),
                  "duration_s": _number(data, "duration_s", source, 0.2, 60.0, 2.0)}
        end = data.get("end_pose", "arm-vertical")
        if end != "arm-vertical":
            values["end_pose"] = _frozen(_full_pose(end, "end_pose", source))
        if data.get("grip_pct") is not None:
            values["grip_pct"] = _number(data, "grip_pct", source, 50.0, 300.0, None)
        if data.get("elbow_floor_m") is not None:
            values["elbow_floor_m"] = _number(data, "elbow_floor_m", source, -0.5, 0.5, None)
            if values["torso_angle_rad"] != 0.0:
                raise ExerciseError(f"{source}: elbow_floor_m is a floor under a lying torso; "
                                    "it needs torso_angle_deg 0")
        if data.get("chest") is not None:
            values["chest"] = _chest(data["chest"], source)
        if data.get("weights") is not None:
            weights = data["weights"]
            if (not isinstance(weights, list) or not weights
                    or not all(_is_number(w) and 0 < w <= MAX_WEIGHT for w in weights)):
                raise ExerciseError(f"{source}: field 'weights' must be a list of positive "
                                    f"numbers, each at most {MAX_WEIGHT:g}")
            values["weights"] = tuple(float(w) for w in weights)
        return cls(**values)


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _text(data, key, source) -> str:
    value = data[key]
    if not isinstance(value, str) or not value.strip():
        raise ExerciseError(f"{source}: field '{key}' must be a non-empty text")
    return value.strip()


def _number(data, key, source, low, high, default):
    if key not in data:
        return default
    value = data[key]
    if not _is_number(value):
        raise ExerciseError(f"{source}: field '{key}' must be a finite number, got {value!r}")
    if not low <= value <= high:
        raise ExerciseError(f"{source}: field '{key}' = {value:g} is outside {low:g}..{high:g}")
    return float(value)


def _flag(data, key, source) -> bool:
    value = data.get(key, True)
    if not isinstance(value, bool):
        raise ExerciseError(f"{source}: field '{key}' must be true or false, got {value!r}")
    return value


def _chest(value, source) -> str:
    if value not in CHEST_CONTACTS:
        raise ExerciseError(f"{source}: field 'chest' must be one of "
                            f"{', '.join(CHEST_CONTACTS)}, got {value!r}")
    return value


def _full_pose(value, key, source) -> dict:
    """A pose with the shoulder pitch and elbow given (the wrist defaults to 0)."""
    pose = _pose(value, key, source)
    missing = [j for j in ("shoulder_pitch", "elbow") if j not in pose]
    if missing:
        raise ExerciseError(f"{source}: {key} must give {' and '.join(missing)}")
    pose.setdefault("wrist", 0.0)
    return pose


def _pose(value, key, source) -> dict:
    if not isinstance(value, dict) or not value:
        extra = " (or 'arm-vertical')" if key == "end_pose" else ""
        raise ExerciseError(f"{source}: field '{key}' must map joint names to angles in "
                            f"degrees{extra}")
    pose = {}
    for joint, angle in value.items():
        if joint not in JOINTS:
            raise ExerciseError(f"{source}: {key}: unknown joint '{joint}'; joints: "
                                f"{', '.join(JOINTS)}")
        if joint == "shoulder_yaw":
            raise ExerciseError(f"{source}: {key}: the shoulder yaw follows from the grip "
                                "(grip_pct), it is not a pose angle")
        if not _is_number(angle) or abs(angle) > 360:
            raise ExerciseError(f"{source}: {key}: '{joint}' must be an angle in degrees, "
                                f"got {angle!r}")
        pose[joint] = math.radians(angle)
    return pose


def _limits(value, source) -> dict:
    if not isinstance(value, dict):
        raise ExerciseError(f"{source}: field 'joint_limits_deg' must map joints to [low, high]")
    limits = {}
    for joint, pair in value.items():
        if joint not in JOINTS:
            raise ExerciseError(f"{source}: joint_limits_deg: unknown joint '{joint}'")
        if (not isinstance(pair, list) or len(pair) != 2 or not all(map(_is_number, pair))
                or not pair[0] < pair[1]):
            raise ExerciseError(f"{source}: joint_limits_deg: '{joint}' must be [low, high] "
                                f"in degrees with low < high, got {pair!r}")
        limits[joint] = (math.radians(pair[0]), math.radians(pair[1]))
    return limits


def builtin_names() -> list:
    return sorted(p.stem for p in EXERCISE_DIR.glob("*.yaml"))


@functools.lru_cache(maxsize=None)
def builtin(name: str) -> Exercise:
    """A shipped exercise by name (the planner's own data, not a user file)."""
    if name not in builtin_names():      # a name, never a path: '../x' must not escape
        close = difflib.get_close_matches(name, builtin_names(), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise ExerciseError(f"unknown exercise '{name}'{hint}; shipped: "
                            f"{', '.join(builtin_names())}")
    path = EXERCISE_DIR / f"{name}.yaml"
    import yaml              # here, as numpy above
    return Exercise.from_mapping(yaml.safe_load(path.read_text()), source=str(path))


def flat_bench() -> Exercise:
    """The default exercise: the study's flat bench press."""
    return builtin("flat-bench")
