"""The lifter: body numbers and joint condition, validated once, then frozen.

All values are SI (kg, m). The CLI reads the YAML file; this module only turns a
mapping into a `Subject`, so the library never touches user files.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, asdict

from .fields import check_mapping

CONDITIONS = ("none", "pain", "injury")

# Segment mass fractions of body mass and the study's default lengths (formulation,
# "Anthropometry").
UPPER_ARM_MASS_FRACTION = 0.030695
FOREARM_MASS_FRACTION = 0.017035
HAND_MASS_FRACTION = 0.008065
STUDY_UPPER_ARM_M = 0.3012
STUDY_UPPER_ARM_SD_M = 0.0166
STUDY_FOREARM_M = 0.2342
STUDY_HAND_M = 0.0586
STUDY_BODY_MASS_KG = 67.8
STUDY_BIACROMIAL_M = 0.35306
# Without a measured hand, scale the study's hand by forearm length (hand/forearm
# = 0.0586/0.2342 in the study's anthropometry).
HAND_TO_FOREARM_RATIO = STUDY_HAND_M / STUDY_FOREARM_M

# field -> (plausible min, max, unit); a value outside is rejected, with a hint
# when it looks like the wrong unit.
_RANGES = {
    "body_mass_kg": (30.0, 250.0, "kg"),
    "upper_arm_m": (0.15, 0.50, "m"),
    "forearm_m": (0.15, 0.50, "m"),
    "biacromial_m": (0.25, 0.60, "m"),
    "hand_m": (0.03, 0.15, "m"),
}
_REQUIRED = ("name", "body_mass_kg", "upper_arm_m", "forearm_m", "biacromial_m")
_OPTIONAL = ("shoulder", "elbow", "hand_m")


class SubjectError(ValueError):
    """A subject mapping that cannot describe a lifter; the message names the field."""


@dataclass(frozen=True)
class Subject:
    name: str
    body_mass_kg: float
    upper_arm_m: float
    forearm_m: float
    biacromial_m: float
    shoulder: str = "none"
    elbow: str = "none"
    hand_m: float = field(default=float("nan"))

    def __post_init__(self):
        if math.isnan(self.hand_m):
            object.__setattr__(self, "hand_m", HAND_TO_FOREARM_RATIO * self.forearm_m)

    @property
    def upper_arm_mass_kg(self) -> float:
        return UPPER_ARM_MASS_FRACTION * self.body_mass_kg

    @property
    def forearm_mass_kg(self) -> float:
        return FOREARM_MASS_FRACTION * self.body_mass_kg

    @property
    def hand_mass_kg(self) -> float:
        return HAND_MASS_FRACTION * self.body_mass_kg

    @property
    def brachial_index(self) -> float:
        return self.forearm_m / self.upper_arm_m

    def protected_joints(self) -> tuple[str, ...]:
        """Body parts ('shoulder', 'elbow') whose condition asks for protection."""
        return tuple(part for part in ("shoulder", "elbow") if getattr(self, part) != "none")

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_mapping(cls, data, source: str = "subject") -> "Subject":
        """Validate a mapping (e.g. from ``yaml.safe_load``); errors name `source` and the field."""
        check_mapping(data, _REQUIRED + _OPTIONAL, _REQUIRED, source, "subject", SubjectError)
        values = {"name": _name(data["name"], source)}
        for key, (low, high, unit) in _RANGES.items():
            if key in data:
                values[key] = _number_in_range(data[key], key, low, high, unit, source)
        for part in ("shoulder", "elbow"):
            if part in data:
                values[part] = _condition(data[part], part, source)
        return cls(**values)


MAX_NAME_LENGTH = 100


def _name(value, source: str) -> str:
    """The name becomes a folder name, so it must be a short, printable, single segment."""
    if not isinstance(value, (str, int)) or isinstance(value, bool) or not str(value).strip():
        raise SubjectError(f"{source}: field 'name' must be a non-empty text, got {value!r}")
    name = str(value).strip()
    if any(ch in name for ch in "/\\") or name in (".", ".."):
        raise SubjectError(f"{source}: field 'name' must not contain path separators: {name!r}")
    if any(not ch.isprintable() for ch in name):
        raise SubjectError(f"{source}: field 'name' must not contain control characters: {name!r}")
    if len(name) > MAX_NAME_LENGTH:
        raise SubjectError(f"{source}: field 'name' is {len(name)} characters long; the most "
                           f"is {MAX_NAME_LENGTH}")
    return name


def _number_in_range(value, key, low, high, unit, source) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SubjectError(f"{source}: field '{key}' must be a number in {unit}, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise SubjectError(f"{source}: field '{key}' must be a finite number in {unit}, "
                           f"got {value!r}")
    if not low <= value <= high:
        hint = ""
        if unit == "m" and low <= value / 100 <= high:
            hint = f" (it looks like centimetres: did you mean {value / 100:g}?)"
        elif unit == "m" and low <= value / 1000 <= high:
            hint = f" (it looks like millimetres: did you mean {value / 1000:g}?)"
        raise SubjectError(f"{source}: field '{key}' = {value:g} {unit} is outside the "
                           f"plausible range {low:g}-{high:g} {unit}{hint}")
    return value


def _condition(value, key, source) -> str:
    if not isinstance(value, str) or value not in CONDITIONS:
        raise SubjectError(f"{source}: field '{key}' must be one of {', '.join(CONDITIONS)}, "
                           f"got {value!r}")
    return value


def study_subject(**changes) -> Subject:
    """The study's average subject, optionally with some fields changed."""
    base = dict(name="average", body_mass_kg=STUDY_BODY_MASS_KG, upper_arm_m=STUDY_UPPER_ARM_M,
                forearm_m=STUDY_FOREARM_M, biacromial_m=STUDY_BIACROMIAL_M, hand_m=STUDY_HAND_M)
    base.update(changes)
    return Subject(**base)
