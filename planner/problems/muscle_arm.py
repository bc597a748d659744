"""One muscle-driven arm on the bench (issue 14, parts 3 and 5): Model C's skeleton moved by
the muscle layer's 22 muscles (activations as controls) plus a small reserve torque per
joint, inside the same implicit dynamics and the bench's own constraints; the objective
is muscle effort, the reserve penalty and the protected joints' load terms
(planner.problems.muscle_terms).

`MUSCLE_ARM` is the ProblemKind planner.problems.kind.solve_once solves when the settings
ask for `actuation='muscle'`.
"""
from __future__ import annotations

import functools
import hashlib
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.optimize import lsq_linear

from ..inputs.settings import PlanningError, PlanSettings
from ..model.arm import ArmModel
from ..muscles.arm import MuscleArm
from ..ocp import assembly, defects, derivatives, intermediates, solver_cache
from ..ocp.problem import OptimalControlProblem
from ..report.joint_loads import joint_loads
from ..report.muscle_strength import muscle_sticking
from ..report.plan import Plan
from . import bench_terms, muscle_terms
from .activation_rate import activation_rate, step_bounds, step_guess
from .still_ends import still_at_start
from .checks import check_settings, check_start_above_floor
from .formulation import initial_guess, state_bounds, trajectory_guess
from .kind import Context
from .one_arm import resolve_start_yaw, to_plan

# Least-squares weight of the activations in the static guess (ASSUMED, numerical: keeps
# the guess's activations small where muscles are redundant; not in the objective).
GUESS_ACTIVATION_WEIGHT = 0.1
# The muscle NLP's background compile is opt-in ($PLAN_LIFT_COMPILE=1, O0 or O1; or
# `plan-lift cache warm --actuation muscle`): it takes a 2 GB cc1 3-18 min on a shared
# 2-core machine and died unfinished with almost every plan (issue 15), costing the plan
# its memory and a core. Its level when $PLAN_LIFT_COMPILE names none: -O0. Measured (loaded-shoulder-pain, N=100, shared 2-core machine): -O0 compiles in
# 204 s (cc1 2.0 GB) and evaluates the Hessian 3.2x faster than the in-process NLP
# (5.7 s against 18.0 s of CPU over 85 iterations); -O1 (see README, Speed) takes far
# longer, so a first compile that helps the next run sooner comes first.
MUSCLE_BACKGROUND_OPTIMIZE = 0


@dataclass(frozen=True)
class MuscleContext(Context):
    muscles: MuscleArm = None
    muscle_weights: dict = field(default_factory=dict)   # planner.problems.muscle_terms
    reserve_limit_Nm: float = 0.0       # bound on every reserve (N·m)


@functools.lru_cache(maxsize=8)
def muscle_arm(arm: ArmModel) -> MuscleArm:
    """The subject's muscles on this arm (built once per ArmModel)."""
    return MuscleArm.build(arm.subject, arm.pin_model, arm.layout)


def check_muscle_model(arm: ArmModel) -> None:
    """Muscles cross the shoulder in three dimensions and need its rotation about the
    upper arm; the two-arm muscle problem is not written yet."""
    if not arm.layout.shoulder_rotation or arm.layout.planar:
        raise PlanningError(f"--actuation muscle needs a model with shoulder rotation (C); "
                            f"Model {arm.model_name} has none")
    if arm.layout.bimanual:
        raise PlanningError(f"--actuation muscle is written for one arm (Model C) so far; "
                            f"Model {arm.model_name} has two")


class MuscleProblem:
    """The muscle-driven NLP of one shape (skeleton, muscle functions and their parameter
    counts, mesh, which load terms are on), built (or loaded compiled) once; every
    subject of the shape shares it, the numbers come from the terms at solve time.

    Through the solver cache as the torque problems (planner.ocp.solver_cache): the
    compiled library when one is there, else built in-process and compiled in the
    background for later runs (measured, README Speed: the compiled functions evaluate
    the Hessian several times faster than CasADi's virtual machine)."""

    def __init__(self, dynamics, actuation, intervals: int, scheme: str,
                 max_iterations: int, load_terms: tuple, use_cache: bool = True,
                 still_start: bool = False):
        self.actuation, n = actuation, actuation.n_muscles
        ocp = self.ocp = OptimalControlProblem(dynamics, intervals, scheme, "implicit",
                                               max_iterations=max_iterations,
                                               actuation=actuation)
        constraints = [t for t in bench_terms.one_arm_terms(ocp, planar=False)
                       if t.kind != "cost"]
        # Activations change no faster than a muscle's (planner.problems.activation_rate).
        constraints.append(activation_rate(n, actuation.steps_from))
        if still_start:     # as max-load's lift (planner.problems.still_ends)
            constraints.append(still_at_start())
        for term in (constraints + muscle_terms.effort_terms(n)
                     + muscle_terms.load_terms(actuation, load_terms)):
            ocp.add_term(term)
        self.key = muscle_nlp_key(dynamics, actuation, intervals, scheme, max_iterations,
                                  load_terms, still_start)
        if use_cache:
            solver_cache.load_or_build(self.key, ocp, MUSCLE_BACKGROUND_OPTIMIZE, opt_in=True)
        else:
            ocp.build()

    def compile(self, optimize: int = solver_cache.DEFAULT_OPTIMIZE):
        """Compile this NLP into the solver cache (needs the in-process build)."""
        if self.ocp.compiled:
            raise solver_cache.CacheError("this problem was loaded from the cache already")
        return solver_cache.compile_problem(self.key, *self.ocp.built_functions(), optimize)


def muscle_nlp_key(dynamics, actuation, intervals: int, scheme: str, max_iterations: int,
                   load_terms: tuple, still_start: bool = False) -> str:
    """The solver cache's key of a muscle-driven NLP: its shape; the code that writes it
    (the bench constraints, the muscle terms, the activation rate, and the mapped
    structure's assembly, defects and derivatives); and the muscle functions themselves,
    by their serialised expressions, which hold what their build folds in as constants
    (the path layout, the force curves' constants of muscles/data)."""
    functions = actuation.functions
    expressions = hashlib.sha256()
    for f in (functions.forces.torques, functions.forces.forces, functions.loads.reactions,
              functions.loads.glenoid, functions.geometry.shape, functions.forces.of_lengths,
              functions.loads.pulls, functions.loads.inertial):
        expressions.update(f.serialize().encode())
    shape = ("muscle", dynamics.topology, intervals, scheme, max_iterations, load_terms,
             actuation.n_muscles, actuation.n_paths, actuation.n_props,
             muscle_terms.EFFORT_EXPONENT, expressions.hexdigest())
    builders = (bench_terms.one_arm_terms, muscle_terms.effort_terms, activation_rate,
                assembly.assemble, defects.residual, derivatives.structured_derivatives,
                intermediates.chain_hessian)
    if still_start:     # (the ordinary plans' key stays as it was)
        shape, builders = shape + ("still start",), builders + (still_at_start,)
    return solver_cache.problem_key(shape, builders=builders)


@functools.lru_cache(maxsize=8)
def muscle_problem(dynamics, actuation, intervals: int, scheme: str, max_iterations: int,
                   load_terms: tuple, still_start: bool = False) -> MuscleProblem:
    return MuscleProblem(dynamics, actuation, intervals, scheme, max_iterations, load_terms,
                         still_start=still_start)


def actuation_of(arm: ArmModel) -> muscle_terms.MuscleActuation:
    muscles = muscle_arm(arm)
    return muscle_terms.MuscleActuation(muscles.functions, len(muscles.names), arm.nq,
                                        len(muscles.paths), len(muscles.props))


def present_load_terms(weights: dict) -> tuple:
    return tuple(t for t in muscle_terms.LOAD_TERMS if weights.get(t, 0.0) != 0.0)


class MuscleOneArm:
    """One muscle-driven arm (planner.problems.kind.ProblemKind)."""
    name = "one arm, muscles"

    def __init__(self, reserve_limit_Nm: float | None = None, still_start: bool = False):
        # None: the joint's torque limit (the reserve is penalised and checked after);
        # max-load passes muscle_terms.MAX_LOAD_RESERVE_NM. still_start: the lift starts
        # in static equilibrium as max-load's does (planner.problems.still_ends), to
        # compare the two on the same physics.
        self.reserve_limit_Nm, self.still_start = reserve_limit_Nm, still_start

    def problem(self, arm: ArmModel, settings: PlanSettings) -> MuscleProblem:
        check_muscle_model(arm)
        weights = muscle_terms.plan_weights(arm.subject, settings)
        return muscle_problem(arm.dynamics, actuation_of(arm), settings.intervals,
                              settings.scheme, settings.max_iterations,
                              present_load_terms(weights), self.still_start)

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> MuscleContext:
        check_muscle_model(arm)
        check_settings(settings, arm)
        start_yaw = resolve_start_yaw(arm, settings, yaw_guess_rad)
        check_start_above_floor(settings, arm, start_yaw)
        weights = muscle_terms.plan_weights(subject, settings)
        unknown = set(weights) - set(muscle_terms.WEIGHT_NAMES)
        if unknown:
            raise PlanningError(f"unknown weight {sorted(unknown)[0]!r}; muscle plans take "
                                f"{', '.join(muscle_terms.WEIGHT_NAMES)}")
        limit = self.reserve_limit_Nm
        return MuscleContext(subject, arm, settings, tuple(0.0 for _ in arm.joint_names),
                             start_yaw, yaw_guess_rad, muscles=muscle_arm(arm),
                             muscle_weights=weights,
                             reserve_limit_Nm=np.inf if limit is None else limit)

    def bounds(self, ctx: MuscleContext) -> tuple:
        (x_low, x_high), (tau_low, tau_high) = state_bounds(ctx.arm, ctx.settings,
                                                            ctx.start_yaw)
        reserve = np.minimum(tau_high, ctx.reserve_limit_Nm)
        knots, n = len(x_low), len(ctx.muscles.names)
        step_low, step_high = step_bounds(knots, n)
        low = np.hstack([np.zeros((knots, n)), -reserve, step_low])
        high = np.hstack([np.ones((knots, n)), reserve, step_high])
        return (x_low, x_high), (low, high)

    def guess(self, ctx: MuscleContext, warm_start) -> tuple:
        if warm_start is not None and warm_start.muscles:
            x, _ = trajectory_guess(ctx.arm, warm_start, ctx.settings.intervals + 1)
        else:
            x, _ = initial_guess(ctx.arm, ctx.settings, ctx.start_yaw, ctx.yaw_guess_rad)
        return x, static_guess(ctx, x), None

    def report(self, ctx: MuscleContext, solution, ocp, timings: dict) -> Plan:
        return report_muscle_plan(ctx, solution, ocp, timings)


def static_guess(ctx: MuscleContext, x: np.ndarray) -> np.ndarray:
    """Activations that hold each knot's pose against gravity (bounded least squares on
    R^T F(a) = gravity torque, force affine in a), the reserve that closes the gap, and
    the activation steps between them (planner.problems.activation_rate)."""
    muscles, nq = ctx.muscles, ctx.arm.nq
    out = []
    for state in x:
        q, v = state[:nq], np.zeros(nq)
        needed = ctx.arm.gravity_torques(q)
        passive = muscles.torques_Nm(np.zeros(len(muscles.names)), q, v)
        per_activation = muscles.moment_arms_m(q).T * (
            muscles.forces_N(np.ones(len(muscles.names)), q, v)
            - muscles.forces_N(np.zeros(len(muscles.names)), q, v))
        n = per_activation.shape[1]
        A = np.vstack([per_activation, GUESS_ACTIVATION_WEIGHT * np.eye(n)])
        b = np.concatenate([needed - passive, np.zeros(n)])
        a = lsq_linear(A, b, bounds=(0.0, 1.0)).x
        reserve = needed - muscles.torques_Nm(a, q, v)
        limit = min(ctx.reserve_limit_Nm, 1e9)
        out.append(np.concatenate([a, np.clip(reserve, -limit, limit)]))
    out = np.array(out)
    dt = ctx.settings.duration / ctx.settings.intervals
    return np.hstack([out, step_guess(out[:, :len(muscles.names)], dt)])


def report_muscle_plan(ctx: MuscleContext, solution, ocp, timings: dict) -> Plan:
    """The one-arm Plan with the muscles' torques as its joint torques (self-checks
    included), the activations and reserves, the joint loads, each cost term's share of
    the objective; a reserve over RESERVE_LIMIT_NM anywhere fails the plan."""
    muscles, arm, n = ctx.muscles, ctx.arm, len(ctx.muscles.names)
    # The activations and reserves (the steps only tie consecutive activations).
    solution = replace(solution, u=solution.u[:, :n + arm.nq])

    def torque_of(q, v, u):
        return muscles.torques_Nm(u[:n], q, v, u[n:])

    plan = to_plan(arm, ctx.settings, ctx.weights, solution, ocp, timings, ctx.start_yaw,
                   torque_of=torque_of)
    reserve = arm.to_study(solution.u[:, n:])
    worst = np.abs(reserve).max(axis=0)
    total = sum(solution.cost_terms.values())
    plan.muscles = {
        "names": list(muscles.names), "activation": solution.u[:, :n].round(12).tolist(),
        "reserve_Nm": reserve.round(12).tolist(),
        "max_reserve_Nm": dict(zip(arm.joint_names, map(float, worst))),
        "reserve_limit_Nm": muscle_terms.RESERVE_LIMIT_NM,
        "weights": dict(ctx.muscle_weights),
        "objective_share": {k: (v / total if total else 0.0)
                            for k, v in solution.cost_terms.items()},
        "effort_exponent": muscle_terms.EFFORT_EXPONENT,
    }
    plan.joint_loads = joint_loads(arm, muscles, solution.x, solution.u, plan.time_s)
    # Where the muscles, not a constant torque limit, run out (issue 14 part 6).
    plan.strength["sticking"] = muscle_sticking(arm, muscles, solution.x, solution.u[:, :n],
                                                plan.time_s, plan.hand_path_m[:, 2])
    plan.strength["torque_bound"] += "; sticking region from the muscles' capacity"
    if worst.max() > muscle_terms.RESERVE_LIMIT_NM:
        joint = arm.joint_names[int(worst.argmax())]
        plan.warnings.append(f"reserve torque {worst.max():.2f} N·m at {joint} exceeds "
                             f"{muscle_terms.RESERVE_LIMIT_NM:g} N·m: the muscles cannot "
                             "make this lift alone")
    return plan


MUSCLE_ARM = MuscleOneArm()
