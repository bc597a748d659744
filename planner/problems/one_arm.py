"""One arm on the bench (Models A, A3, B, C): the formulation's terms and constraints on
the generic collocation problem, one solve from one initial guess, and its Plan.

`ONE_ARM` is the kind planner.problems.kind.solve_once solves; `OneArm(extra_terms)` adds
terms of your own (examples/custom_term.py).
"""
from __future__ import annotations

import functools
import math

import numpy as np

from ..inputs.settings import PlanSettings, PlanningError
from ..model.arm import ArmModel, dynamics_for
from ..ocp import solver_cache
from ..ocp import terms as ocp_terms
from ..ocp.problem import OptimalControlProblem
from ..report import quantities
from ..report.assemble import grip_flags, solution_plan
from ..report.plan import Plan
from .checks import check_load_holdable, check_settings, check_start_above_floor
from . import bench_terms
from .formulation import initial_guess, plan_weights, state_bounds, trajectory_guess
from .kind import Context
from .chest_start import PITCH
from .poses import ROTATION, YAW, start_pitch_range, starts_on_chest, yaw_for_grip


class BenchProblem:
    """The one-arm NLP of one problem shape, built (or loaded compiled) once; numbers
    come in at solve time from its terms."""

    def __init__(self, dynamics, planar: bool, intervals: int, scheme: str,
                 form: str = "implicit", max_iterations: int = 3000, use_cache: bool = True,
                 extra_terms: tuple = ()):
        self.planar = planar
        ocp = self.ocp = OptimalControlProblem(dynamics, intervals, scheme, form,
                                               max_iterations=max_iterations)
        for term in bench_terms.one_arm_terms(ocp, planar) + list(extra_terms):
            ocp.add_term(term)
        self.key = nlp_key((dynamics.topology, planar, intervals, scheme, form, max_iterations),
                           extra_terms)
        if use_cache:       # compiled, or built here and compiled in the background
            solver_cache.load_or_build(self.key, ocp)
        else:
            ocp.build()

    def compile(self, optimize: int = solver_cache.DEFAULT_OPTIMIZE):
        """Compile this problem's NLP into the solver cache (planner.ocp.solver_cache).
        Needs the in-process build: a solver loaded from the cache has no symbols."""
        if self.ocp.compiled:
            raise solver_cache.CacheError("this problem was loaded from the cache already")
        return solver_cache.compile_problem(self.key, *self.ocp.built_functions(), optimize)


def nlp_key(shape: tuple, extra_terms: tuple = ()) -> str:
    """The solver cache's key of the NLP of `shape` (problem_shape): the shape, the names
    of any extra terms, and the code that writes this problem's terms."""
    return solver_cache.problem_key(
        shape + tuple(t.name for t in extra_terms),
        builders=(bench_terms.one_arm_terms, ocp_terms.torque_effort)
        + tuple(t.build for t in extra_terms))


@functools.lru_cache(maxsize=16)
def bench_problem(topology, planar: bool, intervals: int, scheme: str,
                  form: str = "implicit", max_iterations: int = 3000,
                  extra_terms: tuple = ()) -> BenchProblem:
    return BenchProblem(dynamics_for(topology), planar, intervals, scheme, form, max_iterations,
                        extra_terms=extra_terms)


def problem_shape(arm: ArmModel, settings: PlanSettings) -> tuple:
    """Everything that makes one NLP differ from another (the rest are parameters)."""
    return (arm.dynamics.topology, arm.layout.planar, settings.intervals, settings.scheme,
            settings.dynamics_form, settings.max_iterations)


class OneArm:
    """One arm on the bench (planner.problems.kind.ProblemKind); `extra_terms` (Term
    objects) are added to the formulation's, e.g. a cost term of your own."""
    name = "one arm"

    def __init__(self, extra_terms=()):
        self.extra_terms = tuple(extra_terms)

    def problem(self, arm: ArmModel, settings: PlanSettings) -> BenchProblem:
        return bench_problem(*problem_shape(arm, settings), extra_terms=self.extra_terms)

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> Context:
        check_settings(settings, arm)
        start_yaw = resolve_start_yaw(arm, settings, yaw_guess_rad)
        check_start_above_floor(settings, arm, start_yaw)
        check_load_holdable(arm, settings, start_yaw)
        return Context(subject, arm, settings, plan_weights(subject, arm, settings), start_yaw,
                       yaw_guess_rad)

    def bounds(self, ctx: Context) -> tuple:
        return state_bounds(ctx.arm, ctx.settings, ctx.start_yaw)

    def guess(self, ctx: Context, warm_start) -> tuple:
        if warm_start is None:
            x, u = initial_guess(ctx.arm, ctx.settings, ctx.start_yaw, ctx.yaw_guess_rad)
        else:
            x, u = trajectory_guess(ctx.arm, warm_start, ctx.settings.intervals + 1)
        return x, u, None

    def report(self, ctx: Context, solution, ocp, timings: dict) -> Plan:
        return to_plan(ctx.arm, ctx.settings, ctx.weights, solution, ocp, timings,
                       ctx.start_yaw)


ONE_ARM = OneArm()


def resolve_start_yaw(arm: ArmModel, settings: PlanSettings, near_rad=None):
    """The fixed start yaw (rad), or None when it is a decision of the plan; a set grip
    that two yaws give takes the one nearest `near_rad` (poses.yaw_for_grip)."""
    if arm.layout.planar:
        return None
    if settings.start_yaw_rad is not None:
        low, high = (limit[arm.chain_index(YAW)] for limit in arm.limits()[:2])
        if not low <= settings.start_yaw_rad <= high:
            raise PlanningError(f"start yaw {math.degrees(settings.start_yaw_rad):.1f} deg is "
                                f"outside its range {math.degrees(low):g}-{math.degrees(high):g} deg")
        return float(settings.start_yaw_rad)
    if settings.grip_choice == "free" or ROTATION in arm.chain_names:
        return None     # a decision; Model C meets a set grip by a constraint (yaw and rotation)
    yaw = yaw_for_grip(arm, float(settings.grip_choice), settings.exercise, near_rad)
    # On the chest the start pitch is the plan's too (formulation.state_bounds), so the
    # grip is met by a constraint as Model C's; yaw_for_grip has refused a grip no start
    # pose of this arm reaches (its widest poses have the lowest pitches).
    return None if starts_on_chest(arm, settings.exercise) else yaw


def to_plan(arm, settings, weights, solution, ocp, timings, start_yaw,
            torque_of=None) -> Plan:
    """The one-arm Plan of a solution; `torque_of` as in planner.report.assemble (the
    joint torques of controls that are not torques: a muscle-driven arm's)."""
    q = solution.x[:, :arm.nq]
    # Reported in the world (z up), so heights and 'horizontal' mean what they say for an
    # inclined or upright torso too; for the flat bench the world is the torso frame.
    hand = arm.hand_positions(q) @ settings.exercise.torso_to_world().T
    grip_cm, grip_pct = quantities.grip_width(hand[0, 1], arm.subject.biacromial_m)
    yaw = arm.chain_index(YAW) if YAW in arm.chain_names else None
    result = solution_plan(
        arm, settings, weights, solution, ocp, timings, hand,
        yaw_start_deg=None if yaw is None else math.degrees(q[0, yaw]),
        yaw_end_deg=None if yaw is None else math.degrees(q[-1, yaw]),
        grip_width_cm=grip_cm, grip_width_pct=grip_pct,
        bound_flags=_bound_flags(arm, q, start_yaw_free=yaw is not None and start_yaw is None)
        + _start_pitch_flags(arm, settings, q, start_yaw)
        + grip_flags(settings, grip_pct, start_yaw), torque_of=torque_of)
    if not arm.layout.planar:
        skeleton = arm.skeleton(q)
        result.flare = quantities.flare_report(
            quantities.flare_deg(skeleton[:, 1] - skeleton[:, 0]),
            result.strength["sticking"]["knot"])
    return result


def _start_pitch_flags(arm, settings, q, start_yaw) -> list:
    """A chest start's pitch that the plan chose (formulation.state_bounds) on an end of
    its range: the cited extension floor, or the exercise's (the study's) start pitch."""
    if start_yaw is not None or not starts_on_chest(arm, settings.exercise):
        return []
    pitch, elbow = arm.chain_index(PITCH), arm.chain_index("elbow")
    low, high = start_pitch_range(arm, settings.exercise, pitch, elbow)
    for end, what in ((low, "the shoulder's cited extension floor"),
                      (high, "the exercise's start pitch, the top of its range")):
        if abs(q[0, pitch] - end) < 1e-4:
            return [f"start pitch on its bound ({math.degrees(end):.1f} deg, {what})"]
    return []


def _bound_flags(arm, q, start_yaw_free: bool) -> list:
    """Free decisions that ended on a bound: often a degenerate local optimum."""
    q_low, q_high = arm.limits()[:2]
    flags = []
    if start_yaw_free:
        yaw = arm.chain_index(YAW)
        if min(abs(q[0, yaw] - q_low[yaw]), abs(q[0, yaw] - q_high[yaw])) < 1e-4:
            flags.append(f"start yaw on its bound ({math.degrees(q[0, yaw]):.0f} deg): the "
                         "grip is at the edge of the allowed range")
    interior = q[1:-1]
    for j, name in enumerate(arm.chain_names):
        at_bound = np.sum((interior[:, j] - q_low[j] < 1e-4) | (q_high[j] - interior[:, j] < 1e-4))
        if at_bound:
            flags.append(f"{name} on its range-of-motion bound at {at_bound} interior knots")
    return flags
