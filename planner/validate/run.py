"""`validate(setup)`: the validation table of issue 14 part 8 with our numbers in it.

Every condition the quantities need is solved once (a condition two quantities share is
one plan) and in one process, so each distinct NLP shape is built once and reused across
its plans (planner.problems.muscle_arm caches the muscle NLP per shape). The published
numbers, bands and verdict logic are planner.validation's; this module only supplies our
numbers, says for every check how it was taken or why it was not, and times the plans.
"""
from __future__ import annotations

import logging
import time
from dataclasses import replace

from ..inputs.settings import PlanningError
from ..report.refinement import earlier_steps, last_step
from ..solve.max_load import max_load as solve_max_load
from ..solve.multistart import plan as solve_plan
from ..validation import NO_MODEL_NUMBER, evaluate, load_measurements
from .conditions import LOAD_SHARE, VALIDATION_MODEL, Condition, MaxLoadAt, ValidationSetup
from .quantities import NotAsked, PlanMissing, quantities

log = logging.getLogger("planner.validate")

NOT_COMPUTED = "not computed"
NOT_ASKED = "not asked for in this run (only: the other quantities)"


class Solved:
    """Every max-load and plan the quantities need, each solved once, in order: max-loads
    first (they set the sub-maximal bars). `plan(c)` / `max_load(m)` return the result or
    raise the PlanMissing that says why there is none."""

    def __init__(self, setup: ValidationSetup, needs, solve, find_max_load):
        self.setup, self.timings, self.results = setup, [], {}
        needs = list(dict.fromkeys(needs))
        conditions = [n for n in needs if isinstance(n, Condition)]
        max_loads = list(dict.fromkeys([n for n in needs if isinstance(n, MaxLoadAt)]
                                       + [c.load_of for c in conditions]))
        total = len(max_loads) + len(conditions)
        for i, need in enumerate(max_loads + conditions, 1):
            log.info("validate: %d/%d %s, %s actuation, N=%d ...", i, total, need.label(),
                     setup.actuation, setup.intervals)
            self.results[need] = self._solve(need, solve, find_max_load)

    def _solve(self, need, solve, find_max_load):
        started = time.perf_counter()
        try:
            if isinstance(need, MaxLoadAt):
                settings = self.setup.settings(need.exercise, need.grip_pct, need.model)
                found = find_max_load(self.setup.subject, settings, grip=need.grip_pct)
                plan, load = found.plan, found.max_load_kg
            else:
                load = self.load_kg(need)
                subject = replace(self.setup.subject, bar_load_kg=load)
                plan = found = solve(subject, self.setup.settings(need.exercise, need.grip_pct))
        except (PlanningError, PlanMissing) as error:
            self.timings.append({"what": need.label(), "status": "not planned", "why": str(error),
                                 "wall_s": time.perf_counter() - started})
            return PlanMissing(f"{need.label()}: {error}")
        wall = time.perf_counter() - started
        why = "; ".join(plan.warnings) or plan.solver.get("status", "failed")
        why += _refinement_note(plan)
        # A refined plan's mesh differs from the asked one: its interval count says so.
        self.timings.append({"what": need.label(), "status": plan.status, "bar_load_kg": load,
                             "intervals": len(plan.time_s) - 1, "objective": plan.objective,
                             "iterations": plan.solver.get("iterations"),
                             "build_s": plan.solver.get("build_s"),
                             "solve_s": plan.solver.get("solve_s"), "wall_s": wall,
                             "why": None if plan.status == "solved" else why})
        log.info("validate: %s %s in %.1f s (bar %.1f kg, objective %.6g, %s iterations)",
                 need.label(), plan.status, wall, load, plan.objective,
                 plan.solver.get("iterations"))
        if plan.status != "solved":
            return PlanMissing(f"the plan for {need.label()} failed: {why}")
        return found

    def _get(self, need):
        found = self.results[need]
        if isinstance(found, PlanMissing):
            raise found
        return found

    plan = max_load = _get

    def load_kg(self, condition: Condition) -> float:
        """LOAD_SHARE of the reference max-load."""
        return LOAD_SHARE * self.max_load(condition.load_of).max_load_kg

    def load_note(self, condition: Condition) -> str:
        return f"bar {self.load_kg(condition):.1f} kg ({condition.load_rule()})"


def _refinement_note(plan) -> str:
    """What the re-solve on a finer mesh gave when it was not kept (planner.solve.refine):
    without it a failed plan's reason says only that more intervals may help, when they
    were tried."""
    tried = plan.solver.get("refinement")
    if not tried or tried.get("kept") == "refined":
        return ""
    said = "; ".join(tried.get("fine_warnings", ()))
    # Two steps (planner.solve.refine.MAX_REFINE_STEPS): the first one's outcome too.
    return ("".join(f"; {step}" for step in earlier_steps(tried, 2)) + "; "
            + last_step(tried, 2) + (f" ({said})" if said else "")
            + f"; the {tried['from_intervals']}-interval plan is the one reported")


def _papers(measurements: dict) -> dict:
    return {s["key"]: {k: s["citation"][k] for k in ("authors", "year", "journal", "doi")}
            for q in measurements["quantities"] for s in q["sources"] if "citation" in s}


def validate(setup: ValidationSetup, measurements: dict | None = None, solve=solve_plan,
             find_max_load=solve_max_load, only=None) -> dict:
    """The table as data: evaluate()'s rows, each with `note` (how our number was taken,
    or why it was not computed) and `papers`; `plans` (each condition's status and times),
    `details` (per-condition numbers behind the checks) and `setup`. `only` (quantity ids)
    computes just those; the other rows say they were not asked for."""
    measurements = load_measurements() if measurements is None else measurements
    started = time.perf_counter()
    qs = quantities()
    if only is not None:
        unknown = set(only) - {q.id for q in qs}
        if unknown:
            raise ValueError(f"unknown quantity {sorted(unknown)[0]!r}; the quantities are "
                             f"{', '.join(q.id for q in qs)}")
        qs = [q if q.id in only else NotAsked(q) for q in qs]
    solved = Solved(setup, [n for q in qs for n in q.needs(setup.actuation)], solve,
                    find_max_load)
    ours, notes, details = {}, {}, {}
    for q in qs:
        numbers = q.numbers(solved, setup.actuation)
        ours[q.id], notes[q.id] = numbers.values, numbers.notes
        if numbers.details:
            details[q.id] = numbers.details
    result = evaluate(ours, measurements)
    sources = {q["id"]: q["checks"] for q in measurements["quantities"]}
    papers = _papers(measurements)
    for row in result["rows"]:
        row["note"] = notes[row["quantity"]].get(row["check"], "")
        if only is not None and row["quantity"] not in only:
            row["note"] = NOT_ASKED
        if row["verdict"] == NO_MODEL_NUMBER:
            row["verdict"] = NOT_COMPUTED
        check = next(c for c in sources[row["quantity"]] if c["id"] == row["check"])
        row["papers"] = [dict(key=k, **papers[k]) for k in check["sources"]]
    for q in result["quantities"]:
        if q["verdict"] == NO_MODEL_NUMBER:
            q["verdict"] = NOT_COMPUTED
    result.update(plans=solved.timings, details=details, wall_s=time.perf_counter() - started,
                  setup={"subject": setup.subject.name, "model": VALIDATION_MODEL,
                         "actuation": setup.actuation, "intervals": setup.intervals,
                         "load_share_of_max_load_ratio": LOAD_SHARE})
    return result
