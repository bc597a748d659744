"""The chest under the bar: its default height from body proportions, and whether a plan
puts the bar on it.

The chest is modelled as a plane in the torso frame, `chest_depth_m` above the shoulder
joint centres of the lying lifter (z out of the chest): the bar rests on it at the start
of a bench press and never goes through it. The default depth is the cited rule of
planner/validation/constants.yaml, entry `chest_depth` (ANSUR II chest depth on body
mass by sex, times an ASSUMED fraction for where the joint centre sits in that depth).
"""
from __future__ import annotations

import functools
import math

import urdf

from ..validation import constant, load_constants

# What an exercise's `chest` field may say (planner/inputs/exercises/*.yaml):
# 'start' the bar starts on the chest, at rest, and never goes below it (bench presses);
# 'above' it never goes below it but starts where the exercise's pose puts it (the floor
#         press, whose elbows meet the floor before the bar meets the chest);
# 'none'  no chest under the bar (dumbbells pass beside it; an overhead press's bar
#         passes the face and goes over the head, where the chest plane is not).
CHEST_CONTACTS = ("start", "above", "none")
# The study's formulation has no chest: its inertia mode keeps its problem exactly.
STUDY_INERTIA = "study"


@functools.lru_cache(maxsize=1)
def _constants() -> dict:
    return load_constants()


def default_chest_depth_m(body_mass_kg: float, sex: str) -> float:
    """The constants file's rule: fraction x (slope x body mass + intercept) / 1000, with
    the coefficients of `sex` ('male' | 'female'); the fraction is ASSUMED there."""
    value = lambda key: constant("chest_depth", f"{sex}_{key}", _constants())  # noqa: E731
    fraction = constant("chest_depth", "gh_centre_depth_fraction_ratio", _constants())
    depth_mm = value("slope_mm_per_kg") * body_mass_kg + value("intercept_mm")
    return fraction * depth_mm / 1000.0


def chest_contact(exercise, inertia: str) -> str:
    """'start', 'above' or 'none' for a plan of this exercise; 'none' in study mode (the
    study's inertia), whose formulation stays unchanged."""
    return "none" if inertia == STUDY_INERTIA else exercise.chest


def shoulder_pitch_floor_rad() -> float:
    """The lowest shoulder pitch (rad) of a plan whose bar starts on the chest: the cited
    shoulder extension limit (constants.yaml, entry `shoulder_extension_rom`, with its
    mapping onto the pitch), in place of the study's -22.5 deg, which is its start pose,
    not an anatomical limit. Study mode never starts on the chest and keeps the study's."""
    return math.radians(constant("shoulder_extension_rom", "pitch_low_deg", _constants()))


def joint_limits(exercise, inertia: str) -> dict | None:
    """The joint ranges (rad) a plan of this exercise sets over the URDF's: the exercise's
    own, and when its bar starts on the chest the pitch's floor above."""
    limits = exercise.limits() if exercise is not None else None
    if exercise is None or chest_contact(exercise, inertia) != "start":
        return limits
    high = limits.get("shoulder_pitch", urdf.generator.RANGE_OF_MOTION_RAD["shoulder_pitch"])[1]
    return {**limits, "shoulder_pitch": (shoulder_pitch_floor_rad(), high)}
