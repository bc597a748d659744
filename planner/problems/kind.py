"""A problem kind (one arm; two arms on a rigid bar; later muscle-driven) as a small
protocol, and the one solve every kind shares.

A kind says what its NLP is made of (a list of `Term`s on a collocation problem, built once
per problem shape), which requests it cannot pose, its state bounds and initial guess, and
what its plan reports beyond the common fields. `solve_once` does the rest, the same for
every kind: build the subject's arm, take the NLP, fill the numbers from the terms, solve,
report.
"""
from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

from ..inputs.settings import PlanSettings
from ..model.arm import ArmModel
from ..report.plan import Plan


@dataclass(frozen=True)
class Context:
    """What one solve's numbers are filled from: the terms' parameters and bounds, the
    state bounds and the guess."""
    subject: Any
    arm: ArmModel
    settings: PlanSettings
    weights: tuple                   # torque weights, study order
    start_yaw: float | None = None   # rad; None when the start yaw (the grip) is a decision
    # This start's yaw (rad) in the initial guess when the start yaw is free (the study's
    # guess: 0); a multi-start's further starts differ only in it.
    yaw_guess_rad: float | None = None
    # Whether a joint holds the exercise's pose at a boundary knot (0 start, -1 end): a
    # two-arm model's other arm meets the bar instead.
    holds_pose: Callable[[str, int], bool] = field(default=lambda joint, knot: True)


class ProblemKind(Protocol):
    name: str

    def problem(self, arm: ArmModel, settings: PlanSettings):
        """The (cached) built problem of this shape: an object with `.ocp`."""

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> Context:
        """Check what cannot be posed (raising PlanningError) and resolve the solve's
        context."""

    def bounds(self, ctx: Context) -> tuple:
        """((x_low, x_high), (u_low, u_high)), each (N+1, n)."""

    def guess(self, ctx: Context, warm_start: Plan | None) -> tuple:
        """(x, u, wrench or None) at the knots."""

    def report(self, ctx: Context, solution, ocp, timings: dict) -> Plan:
        """The Plan of a solution."""

    # Optional: `decisions(ctx, warm_start)` -> name -> (low, high, guess) of the NLP's
    # global decisions (planner.ocp.decisions), e.g. max-load's bar load.


def nlp_numbers(ocp, ctx: Context) -> tuple[dict, dict]:
    """(parameter values, constraint bounds) of a solve: the problem's own numbers (the
    model's, the time step) and its terms'."""
    values, bounds = ocp.term_numbers(ctx)
    values.update(model=ctx.arm.parameters, dt=ctx.settings.duration / ctx.settings.intervals)
    return values, bounds


def arm_model(subject, model_name: str, inertia: str, exercise) -> ArmModel:
    """One ArmModel per (subject, model, inertia, exercise) in a process (all immutable,
    compared by value), shared by a plan's starts and curve points: the chest start's
    kinematics are cached per ArmModel (planner.problems.poses), and a grip curve point
    with an arm of its own scanned the same 31 start yaws again (measured on case-elbow:
    the start poses took 2.65 s of the plan's ~10 s of CPU, now 0.94 s). The same inputs
    give the same floats, so plans are unchanged. An input that cannot be hashed (a
    caller's own subject type) gets an arm of its own, as before."""
    try:
        hash((subject, exercise))
    except TypeError:
        return ArmModel.build(subject, model_name, inertia, exercise)
    return _shared_arm_model(subject, model_name, inertia, exercise)


@functools.lru_cache(maxsize=16)
def _shared_arm_model(subject, model_name: str, inertia: str, exercise) -> ArmModel:
    return ArmModel.build(subject, model_name, inertia, exercise)


def solve_once(kind: ProblemKind, subject, settings: PlanSettings, warm_start=None,
               yaw_guess_rad=None) -> Plan:
    """One solve of `kind` from one initial guess (the kind's with this yaw guess, or
    `warm_start`'s trajectory)."""
    t0 = time.perf_counter()
    arm = arm_model(subject, settings.model, settings.inertia, settings.exercise)
    model_build_s = time.perf_counter() - t0
    ctx = kind.context(subject, arm, settings, yaw_guess_rad)
    t0 = time.perf_counter()
    problem = kind.problem(arm, settings)
    nlp_build_s = time.perf_counter() - t0
    x, u, w = kind.guess(ctx, warm_start)
    values, bounds = nlp_numbers(problem.ocp, ctx)
    decisions = kind.decisions(ctx, warm_start) if hasattr(kind, "decisions") else None
    solution = problem.ocp.solve(values, *kind.bounds(ctx), x, u, bounds, guess_wrench=w,
                                 decisions=decisions)
    timings = {"build_s": model_build_s + nlp_build_s, "model_build_s": model_build_s,
               "nlp_build_s": nlp_build_s, "nlp_compiled": problem.ocp.compiled,
               "nlp_first_build_s": problem.ocp.build_s, "yaw_guess_rad": yaw_guess_rad}
    return kind.report(ctx, solution, problem.ocp, timings)
