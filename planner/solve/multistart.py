"""The library's main entry: `plan(subject, settings)`, the best plan over several initial
guesses when the start grip is free, with a refined re-solve when the mesh is too coarse
(planner.solve.refine); `plan_until_solved` for sweeps (one start unless it fails)."""
from __future__ import annotations

import functools
import logging
import math
from dataclasses import replace

import urdf
from ..inputs.settings import PlanSettings, PlanningError
from ..model.arm import ArmModel
from ..inputs.chest import chest_contact
from ..problems.held_pitch import HeldStartPitch, warm_start_on_top
from ..problems.kind import arm_model, solve_once
from ..problems.one_arm import ONE_ARM
from ..problems.poses import start_yaw_guesses
from ..report.plan import Plan
from .parallel import run_all, worker_count
from .refine import refine

# Progress of long runs (several starts, a refined re-solve, cost curves): the CLI shows
# it on stderr; a library user or a sweep sees nothing unless they configure logging.
log = logging.getLogger("planner.solve")


def plan(subject, settings: PlanSettings = PlanSettings(), warm_start=None, kind=None,
         yaw_guess_rad=None) -> Plan:
    """The best plan over `settings.starts` initial guesses when the start grip is free
    (a 3D model), else the plan of the study's initial guess. Each start's objective,
    status and solve time are kept in `plan.solver['starts']`: speed targets are per start.
    `warm_start` (a Plan of the same subject and model) replaces the first initial guess,
    as cost curves do between neighbouring grips. With `settings.refine` a start that
    converged but failed only the re-simulation check is re-solved on a finer mesh when
    it would beat the best solved start (planner.solve.refine). `kind` (a ProblemKind, e.g.
    OneArm with extra terms) replaces the settings' model's own; `yaw_guess_rad` sets the
    yaw of the one start to try."""
    solve_one = solver_for(settings, kind)
    guesses = _yaw_guesses(settings, yaw_guess_rad)
    calls = [functools.partial(solve_one, subject, settings, warm_start if i == 0 else None, g)
             for i, g in enumerate(guesses)]
    if holds_a_chosen_start_pitch(settings) and (
            len(guesses) > 1 or warm_start is not None
            and _warm_start_on_top(subject, settings, warm_start)):
        # One more start with the start pitch held on the top of its range, from the
        # study's guess or the warm start: the old optima that the free pitch's starts miss
        # (planner.problems.held_pitch), and a warm start whose pitch is on that top, which
        # IPOPT's barrier start leaves (average's curve point at the free plan's own grip,
        # 161.58 %, from the free plan itself: 45.6176, not its 45.2585). Not for a warm
        # start below the top (held_pitch.warm_start_on_top says why): 12 of case-elbow's
        # 12 warm-started curve points, 6 of case-shoulder's 12, 7 of average's 12, 6 of
        # loaded's 11, 9 and 6 of loaded-elbow-pain's and loaded-shoulder-pain's 12 (Model B).
        guesses.append(yaw_guess_rad if warm_start is not None else None)
        calls.append(functools.partial(solve_once, HeldStartPitch(kind_for(settings, kind)),
                                       subject, settings, warm_start, guesses[-1]))
    plans = solve_starts(subject, settings, kind, calls)
    for i, p in enumerate(plans if len(plans) > 1 else ()):
        log.info("start %d/%d: %s, objective %.4f (%.1f s)", i + 1, len(plans), p.status,
                 p.objective, p.solver["solve_s"])
    # A held start's plan is an optimum of the plan's problem only if the held pitch's
    # multiplier says so (held_pitch); else it is not a candidate.
    solved = [p for p in plans if p.status == "solved"
              and p.solver.get("start_pitch_held", {}).get("optimum_of_free_pitch", True)]
    best = min(solved, key=lambda p: p.objective) if solved else plans[0]
    # Muscle plans are refined too since the NLP is mapped (build 18-29 s for 100-140
    # intervals, measured 2026-12-19): loaded-shoulder-pain fails re-simulation on 100
    # intervals (2.6e-3, the last 0.2 s) and passes on the 140 refinement asks for
    # (7.0e-4, objective 52.622 -> 52.612: the same optimum).
    if settings.refine:
        best = refine(subject, settings, plans, best, solve_one)
    if len(plans) > 1:
        best.solver["starts"] = [
            {"yaw_guess_deg": math.degrees(g or 0.0), "status": p.status,
             "objective": p.objective, "iterations": p.solver["iterations"],
             "solve_s": p.solver["solve_s"], "grip_width_pct": p.grip_width_pct,
             **({"start_pitch_held": p.solver["start_pitch_held"]}
                if "start_pitch_held" in p.solver else {})}
            for g, p in zip(guesses, plans)]
        best.solver["all_starts_solve_s"] = sum(p.solver["solve_s"] for p in plans)
        spread = [p.objective for p in solved]
        if spread and max(spread) - min(spread) > 1e-6 * max(1.0, abs(min(spread))):
            best.bound_flags.append(f"starts reached different optima (objectives "
                                    f"{min(spread):.4f}-{max(spread):.4f}); the best is kept")
    return best


def _warm_start_on_top(subject, settings: PlanSettings, warm_start) -> bool:
    arm = arm_model(subject, settings.model, settings.inertia, settings.exercise)
    return warm_start_on_top(arm, settings.exercise, warm_start)


def kind_for(settings: PlanSettings, kind=None):
    """The problem kind: `kind`, else the settings' model's and actuation's."""
    if kind is None and settings.actuation == "muscle":
        # Imported here: the muscle layer (and scipy.optimize) costs a fresh process ~1 s
        # that a torque plan does not need (python -X importtime -m cli ...).
        from ..problems.muscle_arm import MUSCLE_ARM
        kind = MUSCLE_ARM
    if kind is None:
        if urdf.model_kind(settings.model).arms == 2:
            # Imported here too: the two-arm kind's bar reach uses scipy.optimize
            from ..problems.two_arm import TWO_ARMS
            return TWO_ARMS
        kind = ONE_ARM
    return kind


def solver_for(settings: PlanSettings, kind=None):
    """One solve from one guess of the problem kind (`kind`, else the settings' model's):
    (subject, settings, warm_start) -> Plan."""
    kind = kind_for(settings, kind)
    return lambda subject, settings, warm_start=None, yaw_guess_rad=None: solve_once(
        kind, subject, settings, warm_start, yaw_guess_rad)


def solve_starts(subject, settings: PlanSettings, kind, calls: list) -> list:
    """The plans of independent solves (`calls`, each a Plan of one initial guess), on the
    machine's cores (planner.solve.parallel) once this process has built the NLP that
    every worker then inherits; in order, the same plans as one after the other. Torque
    plans only: a muscle NLP's solve takes gigabytes, one at a time is enough."""
    if len(calls) <= 1 or settings.actuation != "torque" or worker_count() <= 1 \
            or not build_nlp(subject, settings, kind):
        return [call() for call in calls]      # an error is raised there, as a user expects
    return run_all(calls)


def build_nlp(subject, settings: PlanSettings, kind=None) -> bool:
    """Build (once per process: the problems' caches) the NLP that planning `subject` with
    `settings` solves, so that forked workers inherit it; False if it cannot be posed."""
    try:
        kind_for(settings, kind).problem(ArmModel.build(subject, settings.model,
                                                        settings.inertia, settings.exercise),
                                         settings)
    except PlanningError:
        return False
    return True


def _yaw_guesses(settings: PlanSettings, yaw_guess_rad=None) -> list:
    """The study's guess (yaw 0, or the set guess) first, then further spread guesses."""
    if yaw_guess_rad is not None or settings.starts <= 1 or not has_free_start_yaw(settings):
        return [yaw_guess_rad]
    return [None] + start_yaw_guesses(settings.starts - 1, settings.exercise)


def holds_a_chosen_start_pitch(settings: PlanSettings) -> bool:
    """Whether a multi-start or a warm start adds the start with the chest start pitch
    held on its top: a torque plan whose bar starts on the chest without a set start yaw
    (then the plan chooses the start pitch: planner.problems.formulation.state_bounds).
    Not muscle plans: each of their starts takes minutes and gigabytes, and no muscle plan
    was measured to miss an optimum so."""
    return (settings.actuation == "torque" and settings.start_yaw_rad is None
            and chest_contact(settings.exercise, settings.inertia) == "start")


def has_free_start_yaw(settings: PlanSettings) -> bool:
    """Whether the start yaw (the grip) is a decision: only then do yaw guesses differ."""
    return (not urdf.layout(settings.model).planar and settings.grip_choice == "free"
            and settings.start_yaw_rad is None)


def plan_until_solved(subject, settings: PlanSettings = PlanSettings(),
                      extra_starts: int = 4) -> Plan:
    """The study's initial guess first; if that plan fails, further yaw guesses until
    one is solved (for sweeps: one start per subject unless it fails). Returns the first
    solved plan, or, after refining the best attempt when `settings.refine`, the last
    failed one."""
    attempt = replace(settings, starts=1, refine=False)
    attempts = [plan(subject, attempt)]
    if attempts[-1].status != "solved" and has_free_start_yaw(settings):
        for guess in start_yaw_guesses(extra_starts, settings.exercise):
            attempts.append(plan(subject, attempt, yaw_guess_rad=guess))
            if attempts[-1].status == "solved":
                break
    result = attempts[-1]
    if result.status != "solved" and settings.refine:
        result = refine(subject, settings, attempts, result, solver_for(settings))
    return result
