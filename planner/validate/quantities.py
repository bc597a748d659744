"""Our number for each published quantity (issue 14, part 8), computed from plans the way
measurements.yaml's `model.computation` says. Each quantity names the conditions it needs
(planner.validate.conditions.Condition) and turns their plans into {check_id: number},
with a note per check saying how it was taken or why it was not computed.

A check whose plans are missing or failed, or whose dependency has not landed, gets no
number, only its reason: never a placeholder.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .bar_forces import sticking_lateral_pct
from .bar_motion import sticking_period, take_off
from .conditions import Condition, MaxLoadAt

FLAT, INCLINE = "flat-bench", "incline-45"

# measurements.yaml's emg_trends `model.computation`: the model muscles behind each EMG site.
EMG_SITES = {"triceps": ("TRIlong", "TRIlat", "TRImed"), "biceps": ("BIClong", "BICshort"),
             "pec_clavicular": ("PECM1",), "pec_sternal": ("PECM2",),
             "ant_delt": ("DELT1",)}

NO_JOINT_LOADS = "torque plans have no muscle forces, so no glenohumeral reaction"
NO_ACTIVATIONS = "torque plans have no muscle activations"
NO_TWO_ARM_MUSCLES = ("the push along the bar needs both arms on it, and two-arm (C2) "
                      "max-load is torque-driven only (the muscles drive one arm): see "
                      "the --actuation torque table")


@dataclass
class Numbers:
    """One quantity's numbers, each check's note, and the plans' details worth printing."""
    values: dict = field(default_factory=dict)
    notes: dict = field(default_factory=dict)
    details: dict = field(default_factory=dict)


class PlanMissing(Exception):
    """A condition's plan failed or could not be posed; the message says why."""


def relative(a: float, b: float) -> float:
    """(a - b) / b: the relative difference the sign checks compare."""
    return (a - b) / b


def _upward_knots(plan) -> slice:
    """The knots of the upward phase: from the bar leaving the chest to lockout."""
    rise = sticking_period(plan.time_s, plan.hand_path_m[:, 2])["upward_start_s"]
    return slice(int(np.searchsorted(plan.time_s, rise)), None)


def mean_activation(plan, muscles: tuple) -> float:
    """Mean activation over the upward phase, averaged over the site's model muscles."""
    names = plan.muscles["names"]
    a = np.asarray(plan.muscles["activation"])[_upward_knots(plan)]
    return float(np.mean([a[:, names.index(m)].mean() for m in muscles]))


def peak_shoulder_moment_Nm(plan) -> float:
    """Peak over the knots of the norm of the shoulder joints' torques."""
    cols = [i for i, j in enumerate(plan.joints) if j.startswith("shoulder")]
    return float(np.linalg.norm(np.asarray(plan.tau_Nm)[:, cols], axis=1).max())


def peak_elbow_moment_Nm(plan) -> float:
    return float(np.abs(np.asarray(plan.tau_Nm)[:, list(plan.joints).index("elbow")]).max())


def peak_gh_shear_N(plan) -> float:
    return float(np.max(plan.joint_loads["shoulder"]["shear_N"]))


class Quantity:
    """One row group of the table: what it needs solved (MaxLoadAt and Condition), and its
    numbers from the solved plans (`solved`: planner.validate.run.Solved)."""
    id = ""

    def needs(self, actuation: str) -> tuple:
        return ()

    def numbers(self, solved, actuation: str) -> Numbers:
        raise NotImplementedError


class NotAsked(Quantity):
    """A quantity left out of this run (validate's `only`)."""

    def __init__(self, quantity: Quantity):
        self.id = quantity.id

    def numbers(self, solved, actuation) -> Numbers:
        return Numbers()


def _all_missing(checks, missing) -> Numbers:
    return Numbers(notes={c: str(missing) for c in checks})


class OneRmByGrip(Quantity):
    """The barbell's 1RM ratios from one arm's max-loads (Model C, the whole bar's mass
    with half of it at the hand), as the other quantities' max-loads (the two-arm ones
    take 10-20 min each on 100 intervals and are used only where both hands are needed:
    LateralBarForce)."""
    id = "one_rm_by_grip"
    NARROW, MEDIUM, WIDE = (MaxLoadAt(FLAT, g) for g in (100.0, 140.0, 170.0))
    CHECKS = ("wide_over_narrow", "medium_over_narrow")

    def needs(self, actuation):
        return (self.NARROW, self.MEDIUM, self.WIDE)

    def numbers(self, solved, actuation):
        out = Numbers()
        try:
            narrow = solved.max_load(self.NARROW).max_load_kg
        except PlanMissing as missing:
            return _all_missing(self.CHECKS, missing)
        for check, other in (("wide_over_narrow", self.WIDE), ("medium_over_narrow", self.MEDIUM)):
            try:
                kg = solved.max_load(other).max_load_kg
            except PlanMissing as missing:
                out.notes[check] = str(missing)
                continue
            out.values[check] = kg / narrow
            out.notes[check] = (f"max-load {kg:.1f} kg at {other.grip_pct:g} % / {narrow:.1f} kg "
                                f"at 100 % grip, flat bench, one arm (Model C), {actuation} actuation")
        return out


class StickingRegion(Quantity):
    id = "sticking_region"
    AT = MaxLoadAt(FLAT, 140.0)
    CHECKS = ("has_sticking_period", "sticking_start_s", "sticking_duration_s",
              "sticking_bar_height_cm")

    def needs(self, actuation):
        return (self.AT,)

    def numbers(self, solved, actuation):
        try:
            result = solved.max_load(self.AT)
        except PlanMissing as missing:
            return _all_missing(self.CHECKS, missing)
        p = result.plan
        period = sticking_period(p.time_s, p.hand_path_m[:, 2])
        out = Numbers(details={"bar_velocity": period, "plan_sticking": p.strength["sticking"]})
        how = (f"bar velocity of the {result.max_load_kg:.1f} kg max-load plan, "
               f"{self.AT.exercise} at {self.AT.grip_pct:g} % grip; the lift lasts "
               f"{p.time_s[-1]:g} s (the exercise's duration, not a measured tempo)")
        out.values["has_sticking_period"] = float(period["has_sticking_period"])
        out.notes["has_sticking_period"] = how
        for check in self.CHECKS[1:]:
            if period[check] is None:
                out.notes[check] = "no velocity minimum before lockout: " + how
            else:
                out.values[check] = period[check]
                out.notes[check] = how
        return out


class ShoulderLoads(Quantity):
    id = "shoulder_loads"
    REFERENCE = MaxLoadAt(FLAT, 150.0)
    NARROW = Condition(FLAT, 100.0, REFERENCE)
    MEDIUM = Condition(FLAT, 150.0, REFERENCE)
    WIDE = Condition(FLAT, 200.0, REFERENCE)
    CHECKS = ("gh_shear_wide_vs_narrow", "shoulder_moment_wide_vs_narrow",
              "elbow_moment_narrow_vs_wide")

    def needs(self, actuation):
        return (self.NARROW, self.MEDIUM, self.WIDE)

    def numbers(self, solved, actuation):
        out = Numbers()
        try:
            p_narrow, p_wide = solved.plan(self.NARROW), solved.plan(self.WIDE)
        except PlanMissing as missing:
            return _all_missing(self.CHECKS, missing)
        how = f"flat bench, 200 vs 100 % grip, {solved.load_note(self.WIDE)}"
        s_w, s_n = peak_shoulder_moment_Nm(p_wide), peak_shoulder_moment_Nm(p_narrow)
        e_w, e_n = peak_elbow_moment_Nm(p_wide), peak_elbow_moment_Nm(p_narrow)
        out.values["shoulder_moment_wide_vs_narrow"] = relative(s_w, s_n)
        out.notes["shoulder_moment_wide_vs_narrow"] = (
            f"peak |shoulder torque| {s_w:.1f} vs {s_n:.1f} N·m; {how}")
        out.values["elbow_moment_narrow_vs_wide"] = relative(e_n, e_w)
        out.notes["elbow_moment_narrow_vs_wide"] = (
            f"peak |elbow torque| {e_n:.1f} vs {e_w:.1f} N·m; {how}")
        if actuation != "muscle":
            out.notes["gh_shear_wide_vs_narrow"] = NO_JOINT_LOADS
        else:
            h_w, h_n = peak_gh_shear_N(p_wide), peak_gh_shear_N(p_narrow)
            out.values["gh_shear_wide_vs_narrow"] = relative(h_w, h_n)
            out.notes["gh_shear_wide_vs_narrow"] = (
                f"peak glenohumeral shear {h_w:.0f} vs {h_n:.0f} N; {how}")
        out.details = _per_grip(solved, (self.NARROW, self.MEDIUM, self.WIDE), actuation)
        return out


def _per_grip(solved, conditions, actuation) -> dict:
    """Each solved grip's peaks, printed beside the table (150 % is in the papers' design;
    the checks compare 200 with 100 %)."""
    rows = {}
    for c in conditions:
        try:
            p = solved.plan(c)
        except PlanMissing:
            continue
        row = {"peak_shoulder_moment_Nm": peak_shoulder_moment_Nm(p),
               "peak_elbow_moment_Nm": peak_elbow_moment_Nm(p)}
        if actuation == "muscle":
            row["peak_gh_shear_N"] = peak_gh_shear_N(p)
        rows[c.label()] = row
    return rows


def _own(exercise, grip) -> Condition:
    return Condition(exercise, grip, MaxLoadAt(exercise, grip))


class EmgTrends(Quantity):
    id = "emg_trends"
    # check id -> (site, condition A, condition B): our number is (mean_A - mean_B) / mean_B.
    PAIRS = {
        "triceps_narrow_vs_wide": ("triceps", _own(FLAT, 100.0), _own(FLAT, 170.0)),
        "biceps_wide_vs_narrow": ("biceps", _own(FLAT, 170.0), _own(FLAT, 100.0)),
        "pec_clavicular_narrow_vs_wide": ("pec_clavicular", _own(FLAT, 100.0),
                                          _own(FLAT, 170.0)),
        "pec_sternal_flat_vs_incline45": ("pec_sternal", _own(FLAT, 140.0),
                                          _own(INCLINE, 140.0)),
        "ant_delt_incline45_vs_flat": ("ant_delt", _own(INCLINE, 140.0), _own(FLAT, 140.0)),
    }

    def needs(self, actuation):
        if actuation != "muscle":
            return ()
        return tuple(dict.fromkeys(c for _, a, b in self.PAIRS.values() for c in (a, b)))

    def numbers(self, solved, actuation):
        out = Numbers()
        for check, (site, a, b) in self.PAIRS.items():
            if actuation != "muscle":
                out.notes[check] = NO_ACTIVATIONS
                continue
            try:
                mean_a = mean_activation(solved.plan(a), EMG_SITES[site])
                mean_b = mean_activation(solved.plan(b), EMG_SITES[site])
            except PlanMissing as missing:
                out.notes[check] = str(missing)
                continue
            out.values[check] = relative(mean_a, mean_b)
            out.notes[check] = (f"mean activation of {'+'.join(EMG_SITES[site])} over the "
                                f"upward phase {mean_a:.4f} ({a.label()}) vs {mean_b:.4f} "
                                f"({b.label()}); {solved.load_note(a)}")
        return out


class BarPathShape(Quantity):
    id = "bar_path_shape"
    AT = MaxLoadAt(FLAT, 140.0)
    CHECKS = ("take_off_angle_deg", "horizontal_travel_toward_head_cm")

    def needs(self, actuation):
        return (self.AT,)

    def numbers(self, solved, actuation):
        try:
            result = solved.max_load(self.AT)
        except PlanMissing as missing:
            return _all_missing(self.CHECKS, missing)
        p, which = result.plan, f"the {result.max_load_kg:.1f} kg max-load plan"
        shape = take_off(p.time_s, p.hand_path_m)
        knot = shape.pop("take_off_knot")
        out = Numbers(values=shape)
        how = (f"{which}, one arm (Model C), flat bench at 140 % grip; the bar starts at "
               f"rest on the chest")
        out.notes["take_off_angle_deg"] = (f"chord from the first knot to the first peak of "
                                           f"vertical bar velocity (t = {p.time_s[knot]:.2f} s) "
                                           f"on " + how)
        out.notes["horizontal_travel_toward_head_cm"] = "chest to lockout on " + how
        return out


class LateralBarForce(Quantity):
    """Each hand's push along the bar, % of its vertical push, over the sticking period
    of a two-arm (Model C2) max-load plan at the paper's grip (Larsen et al. 2021 measured
    at 1RM; planner.validate.bar_forces). Torque-driven only: the muscles drive one arm."""
    id = "lateral_bar_force"
    MODEL = "C2"
    CHECKS = {"narrow_lateral_pct": 100.0, "medium_lateral_pct": 140.0,
              "wide_lateral_pct": 170.0}

    def _at(self, grip) -> MaxLoadAt:
        return MaxLoadAt(FLAT, grip, self.MODEL)

    def needs(self, actuation):
        if actuation != "torque":
            return ()
        return tuple(self._at(g) for g in self.CHECKS.values())

    def numbers(self, solved, actuation):
        out = Numbers()
        for check, grip in self.CHECKS.items():
            if actuation != "torque":
                out.notes[check] = NO_TWO_ARM_MUSCLES
                continue
            try:
                result = solved.max_load(self._at(grip))
            except PlanMissing as missing:
                out.notes[check] = str(missing)
                continue
            found = sticking_lateral_pct(result.plan)
            out.details[f"{grip:g} %"] = {"max_load_kg": result.max_load_kg, **found}
            how = (f"the {result.max_load_kg:.1f} kg two-arm (C2) max-load plan, flat bench at "
                   f"{grip:g} % grip, {actuation} actuation")
            if found["value"] is None:
                out.notes[check] = (f"no sticking period (no velocity minimum before lockout) "
                                    f"on {how}; over its upward phase the push along the bar "
                                    f"is {found['upward_phase_pct']['mean']:+.1f} % of the "
                                    f"vertical (not the papers' window)")
                continue
            t0, t1 = found["period_s"]
            hands = found["hands"]
            out.values[check] = found["value"]
            out.notes[check] = (f"mean over the sticking period (t {t0:.2f}-{t1:.2f} s) of "
                                f"{how}: right {hands['right']:+.1f} %, left "
                                f"{hands['left']:+.1f} % (+ outward)")
        return out


def quantities() -> list:
    """The six quantities in measurements.yaml's order."""
    return [OneRmByGrip(), StickingRegion(),
            LateralBarForce(),
            BarPathShape(), ShoulderLoads(), EmgTrends()]
