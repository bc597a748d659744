"""The conditions the validation plans are solved in (issue 14, part 8): which subject,
exercise, grip and bar load each published measurement asks for, and the PlanSettings that
pose them. The subject is the one measurements.yaml names for every quantity
(`model.subject`: examples/loaded.yaml as shipped, a man of 82 kg), chosen there before any
model number existed; it is not fitted to the papers' lifters, so quantities are compared
as ratios and signs between conditions of this one subject.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..inputs.exercise import builtin
from ..inputs.settings import PlanSettings

# The model every validation plan uses (measurements.yaml: `--model C`): one arm with
# shoulder rotation, the only model the muscles drive today.
VALIDATION_MODEL = "C"
# measurements.yaml (shoulder_loads, emg_trends): sub-maximal plans lift 70 % of the
# subject's own max-load (ASSUMED there: the papers used 60-80 % 1RM, 6-RM or holds).
LOAD_SHARE = 0.7


@dataclass(frozen=True)
class MaxLoadAt:
    """The heaviest bar the subject presses in this exercise at this grip (a max-load
    solve), and its plan."""
    exercise: str            # a shipped exercise's name
    grip_pct: float          # hand spacing, % of biacromial width (fixed, not free)
    # None: VALIDATION_MODEL; "C2" for what needs both hands on the bar (the push along it).
    model: str | None = None

    def label(self) -> str:
        both = "" if self.model is None else f", Model {self.model} (both arms)"
        return f"max-load, {self.exercise} at {self.grip_pct:g} % grip{both}"


@dataclass(frozen=True)
class Condition:
    """One sub-maximal plan: exercise, grip, and whose max-load sets its bar (LOAD_SHARE of
    it). The same condition asked by two quantities is solved once."""
    exercise: str
    grip_pct: float
    load_of: MaxLoadAt

    def label(self) -> str:
        return f"{self.exercise} at {self.grip_pct:g} % grip"

    def load_rule(self) -> str:
        own = self.load_of == MaxLoadAt(self.exercise, self.grip_pct)
        where = "its own" if own else f"the {self.load_of.grip_pct:g} % grip's"
        return f"{LOAD_SHARE:.0%} of {where} max-load"


@dataclass(frozen=True)
class ValidationSetup:
    """What every validation plan shares: the subject, actuation and mesh."""
    subject: object                  # planner.inputs.subject.Subject
    actuation: str = "muscle"
    intervals: int = 100

    def settings(self, exercise: str, grip_pct: float, model: str | None = None) -> PlanSettings:
        # The grip is fixed, so the start yaw is no decision and one start suffices.
        return PlanSettings(model=model or VALIDATION_MODEL, actuation=self.actuation,
                            grip=float(grip_pct), starts=1, exercise=builtin(exercise),
                            intervals=self.intervals)
