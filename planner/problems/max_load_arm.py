"""One arm pressing the heaviest bar it can (issue 14 part 6): the problem kinds that
planner.solve.max_load solves, torque-driven (Models A, A3, B, C: the subject's joint
strength bounds the torques) and muscle-driven (Model C: the muscles, with reserves of at
most muscle_terms.MAX_LOAD_RESERVE_NM).

Both are the plan's own problem (the bench's constraints, the same mesh and bounds) with
the bar's load a decision (planner.problems.load_decision) instead of a number in the
arm's URDF; the arm they solve on holds no load, and the Plan they report is assembled on
the arm that holds the load found, so the self-checks run the load through Pinocchio.
Two-arm models (B2, C2) carry the bar in planner.problems.two_arm; their max-load is
planner.problems.max_load_two_arm's.
"""
from __future__ import annotations

import functools
from dataclasses import replace

import numpy as np

from ..inputs.settings import PlanningError, PlanSettings
from ..model.arm import ArmModel, dynamics_for
from ..ocp.problem import OptimalControlProblem
from ..report.plan import Plan
from . import bench_terms, muscle_terms
from .activation_rate import activation_rate
from .checks import check_settings, check_start_above_floor
from .formulation import initial_guess, plan_weights, state_bounds, trajectory_guess
from .kind import Context
from .load_decision import (HAND_FORCE_SIZE, LOAD_DECISION, MAX_LOAD_KG, hand_force_torques,
                            acceleration_smoothing, load_guess, load_terms, regularised,
                            static_hand_force)
from .muscle_arm import (MuscleOneArm, actuation_of, check_muscle_model, muscle_arm,
                         report_muscle_plan, static_guess)
from .still_ends import still_at_start
from .one_arm import resolve_start_yaw, to_plan

# The first guess of the load: this fraction of the heaviest bar the joint strengths hold
# still along the guessed path (ASSUMED, numerical: a start inside the feasible set).
GUESS_FRACTION = 0.5


def check_max_load_model(arm: ArmModel) -> None:
    if arm.layout.bimanual:
        raise PlanningError(f"this max-load kind is one arm's (Models A, A3, B, C); Model "
                            f"{arm.model_name} has two (planner.problems.max_load_two_arm)")


@functools.lru_cache(maxsize=8)
def unloaded_arm(subject, model: str, inertia: str, exercise) -> ArmModel:
    """The subject's arm without the bar in its URDF (the load is the NLP's decision)."""
    return ArmModel.build(replace(subject, bar_load_kg=0.0), model, inertia, exercise)


def loaded_arm(subject, settings: PlanSettings, load_kg: float) -> ArmModel:
    """The subject's arm holding `load_kg` (bar + plates) as every plan's arm does."""
    return ArmModel.build(replace(subject, bar_load_kg=float(load_kg)), settings.model,
                          settings.inertia, settings.exercise)


def _capacity_chain(arm: ArmModel) -> np.ndarray:
    """Each joint's strength (N·m, chain order): what bounds a torque-driven max load."""
    return arm.from_study(arm.capacity_Nm())


class MaxLoadProblem:
    """The max-load NLP of one shape: a hand-force variable at knots and midpoints, the
    load decision, the bench's constraints, and the objective -load + regularisation
    (torque: the formulation's four terms; muscle: effort and reserve)."""

    def __init__(self, dynamics, planar: bool, intervals: int, scheme: str,
                 max_iterations: int, actuation=None):
        ocp = self.ocp = OptimalControlProblem(
            dynamics, intervals, scheme, "implicit", max_iterations=max_iterations,
            wrench_size=HAND_FORCE_SIZE, wrench_torques=hand_force_torques(dynamics),
            actuation=actuation)
        load = ocp.decision(LOAD_DECISION)
        made = bench_terms.one_arm_terms(ocp, planar)
        constraints = [t for t in made if t.kind != "cost"]
        smoothing = []
        if actuation is None:
            objective = [t for t in made if t.kind == "cost"]
        else:
            objective = muscle_terms.effort_terms(actuation.n_muscles)
            # As in every muscle plan: activations no faster than a muscle's
            # (planner.problems.activation_rate); so muscle forces are continuous, and a
            # paused press starts in static equilibrium (planner.problems.still_ends; its
            # lockout cannot: the model's elbow flexors have almost no lever at full
            # extension, README).
            constraints += [activation_rate(actuation.n_muscles, actuation.steps_from),
                            still_at_start()]
            # Its knots' accelerations smoothed as the torque kind's torques are
            # (load_decision.acceleration_smoothing, weighted on its own).
            smoothing = [acceleration_smoothing()]
        for term in (constraints + [regularised(t) for t in objective] + smoothing
                     + load_terms(ocp, load)):
            ocp.add_term(term)
        ocp.build()


@functools.lru_cache(maxsize=8)
def max_load_problem(dynamics, planar: bool, intervals: int, scheme: str, max_iterations: int,
                     actuation=None) -> MaxLoadProblem:
    return MaxLoadProblem(dynamics, planar, intervals, scheme, max_iterations, actuation)


def _check_form(settings: PlanSettings) -> None:
    if settings.dynamics_form != "implicit":
        raise PlanningError("max-load needs the implicit dynamics form (the bar's force at "
                            "the hand is a variable of it)")


def _load_of(warm_start: Plan | None):
    return None if warm_start is None else float(warm_start.subject["bar_load_kg"])


class MaxLoadOneArm:
    """Torque-driven (planner.problems.kind.ProblemKind, with `decisions`): joint torques
    within the subject's joint strength."""
    name = "one arm, heaviest bar"

    def problem(self, arm: ArmModel, settings: PlanSettings) -> MaxLoadProblem:
        check_max_load_model(arm)
        _check_form(settings)
        return max_load_problem(dynamics_for(arm.dynamics.topology), arm.layout.planar,
                                settings.intervals, settings.scheme, settings.max_iterations)

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> Context:
        check_max_load_model(arm)
        _check_form(settings)
        free = unloaded_arm(subject, settings.model, settings.inertia, settings.exercise)
        check_settings(settings, free)
        start_yaw = resolve_start_yaw(free, settings)
        check_start_above_floor(settings, free, start_yaw)
        ctx = Context(subject, free, settings, plan_weights(subject, free, settings),
                      start_yaw, yaw_guess_rad)
        self._trajectory(ctx, None)     # a set grip the arm cannot reach: refused before the build
        return ctx

    def bounds(self, ctx: Context) -> tuple:
        x_bounds, _ = state_bounds(ctx.arm, ctx.settings, ctx.start_yaw)
        tau = np.tile(_capacity_chain(ctx.arm), (ctx.settings.intervals + 1, 1))
        return x_bounds, (-tau, tau)

    def _trajectory(self, ctx: Context, warm_start):
        if warm_start is None:
            return initial_guess(ctx.arm, ctx.settings, ctx.start_yaw, ctx.yaw_guess_rad)[0]
        return trajectory_guess(ctx.arm, warm_start, ctx.settings.intervals + 1)[0]

    def _first_load(self, ctx: Context, x, warm_start) -> float:
        warm = _load_of(warm_start)
        if warm is not None:
            return warm
        return GUESS_FRACTION * load_guess(ctx.arm, ctx.settings, x, _capacity_chain(ctx.arm))

    def guess(self, ctx: Context, warm_start) -> tuple:
        """The path guess, held still with the first load guess (torques within strength)."""
        x = self._trajectory(ctx, warm_start)
        load = self._first_load(ctx, x, warm_start)
        hold = loaded_arm(ctx.subject, ctx.settings, load)
        u = np.array([hold.gravity_torques(s[:ctx.arm.nq]) for s in x])
        cap = _capacity_chain(ctx.arm)
        return x, np.clip(u, -cap, cap), static_hand_force(ctx.settings, load, len(x))

    def decisions(self, ctx: Context, warm_start) -> dict:
        x = self._trajectory(ctx, warm_start)
        return {LOAD_DECISION: (0.0, MAX_LOAD_KG, self._first_load(ctx, x, warm_start))}

    def report(self, ctx: Context, solution, ocp, timings: dict) -> Plan:
        load = float(solution.decisions[LOAD_DECISION][0])
        arm = loaded_arm(ctx.subject, ctx.settings, load)
        plan = to_plan(arm, ctx.settings, ctx.weights, solution, ocp, timings, ctx.start_yaw)
        plan.strength["torque_bound"] = "joint strength (the load is the plan's decision)"
        return plan


class MaxLoadMuscleArm(MaxLoadOneArm):
    """Muscle-driven (Model C): activations in [0, 1], reserves within
    muscle_terms.MAX_LOAD_RESERVE_NM."""
    name = "one arm, muscles, heaviest bar"
    muscles = MuscleOneArm(reserve_limit_Nm=muscle_terms.MAX_LOAD_RESERVE_NM)

    def problem(self, arm: ArmModel, settings: PlanSettings) -> MaxLoadProblem:
        check_muscle_model(arm)
        _check_form(settings)
        free = unloaded_arm(arm.subject, settings.model, settings.inertia, settings.exercise)
        return max_load_problem(dynamics_for(arm.dynamics.topology), False, settings.intervals,
                                settings.scheme, settings.max_iterations, actuation_of(free))

    def context(self, subject, arm: ArmModel, settings: PlanSettings, yaw_guess_rad=None):
        check_muscle_model(arm)
        _check_form(settings)
        free = unloaded_arm(subject, settings.model, settings.inertia, settings.exercise)
        ctx = self.muscles.context(subject, free, settings, yaw_guess_rad)
        self._trajectory(ctx, None)     # a set grip the arm cannot reach: refused before the build
        return ctx

    def bounds(self, ctx) -> tuple:
        return self.muscles.bounds(ctx)

    def guess(self, ctx, warm_start) -> tuple:
        """The path guess; activations and reserves that hold it still with the first
        load guess (muscle_arm.static_guess on the arm that holds it)."""
        x = self._trajectory(ctx, warm_start)
        load = self._first_load(ctx, x, warm_start)
        held = replace(ctx, arm=loaded_arm(ctx.subject, ctx.settings, load))
        return x, static_guess(held, x), static_hand_force(ctx.settings, load, len(x))

    def report(self, ctx, solution, ocp, timings: dict) -> Plan:
        load = float(solution.decisions[LOAD_DECISION][0])
        arm = loaded_arm(ctx.subject, ctx.settings, load)
        loaded = replace(ctx, subject=arm.subject, arm=arm, muscles=muscle_arm(arm))
        return report_muscle_plan(loaded, solution, ocp, timings)


MAX_LOAD_TORQUE = MaxLoadOneArm()
MAX_LOAD_MUSCLE = MaxLoadMuscleArm()
