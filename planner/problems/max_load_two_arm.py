"""Both arms pressing the heaviest bar they can (issue 14 part 6, two-arm models B2 and C2,
torque-driven): the two-arm problem of planner.problems.two_arm with the bar's mass a
global decision (planner.ocp.decisions) instead of the subject's load.

The bar is already a body of its own in the two-arm problem (the URDF holds no load; the
hands' forces are variables tied to the bar's Newton-Euler equations), so the load enters
only there: m (a_bar - g) with m the decision. Both hands hold the same bar; how its
weight splits between them, and how hard each pushes along it (within the grip's friction
cone, planner.problems.grip_friction), is the optimiser's. The objective is -load plus
the plan's own terms, regularised as the one-arm max-load's (planner.problems.load_decision).
Joint torques are bounded by each joint's strength (both arms, each side its own).

The Plan is assembled on the subject holding the load found, so its self-checks (the
re-simulation of both arms with the plan's hand forces, by Pinocchio) check the answer.
Muscle-driven two-arm max-load is not posed (muscles drive one arm so far).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, fields, replace

import numpy as np

from ..inputs.settings import PlanningError, PlanSettings
from ..model.arm import ArmModel, dynamics_for
from ..ocp.term import cost
from ..report.plan import Plan
from .kind import Context
from .load_decision import LOAD_DECISION, MAX_LOAD_KG, regularised
from .two_arm import IPOPT_TWO_ARM, BimanualProblem, TwoArms, two_arm_terms

# The first guess of the load: this share of the heaviest bar the joint strengths hold
# still along the guessed path (ASSUMED, numerical, as planner.problems.max_load_arm's).
GUESS_FRACTION = 0.5
# The two-arm options with IPOPT's monotone barrier update: with the adaptive one (the
# plan's) loaded.yaml's C2 max-load at 100 %, 100 intervals, crawled once the bar's level
# rows were a band (33.3 -> 61.5 kg in 158 iterations, the barrier parameter at its floor
# 1e-11 from iteration 40 on, steps along the strength bounds); monotone: 98.40 kg,
# strength-limited, 807 iterations (Solved_To_Acceptable_Level). Measured with
# benchmarks/diagnose_c2_max_load.py; with the level rows as equalities neither converged.
IPOPT_MAX_LOAD = {"ipopt.mu_strategy": "monotone"}


def max_load_terms(ocp) -> list:
    """The two-arm constraints with the load decision in the bar's balance, and the
    objective -load + the plan's own terms, regularised."""
    load = ocp.decision(LOAD_DECISION)
    made = two_arm_terms(ocp, load)
    return ([t for t in made if t.kind != "cost"]
            + [regularised(t) for t in made if t.kind == "cost"]
            + [cost("max load", lambda ocp, p: -load)])


@functools.lru_cache(maxsize=4)
def max_load_two_arm_problem(topology, intervals, scheme, max_iterations) -> BimanualProblem:
    return BimanualProblem(dynamics_for(topology), intervals, scheme, max_iterations,
                           terms=max_load_terms, ipopt={**IPOPT_TWO_ARM, **IPOPT_MAX_LOAD})


def capacity_chain(arm: ArmModel) -> np.ndarray:
    """Each joint's strength (N·m, chain order, both arms): what bounds the torques."""
    return arm.from_study(arm.capacity_Nm())


def two_arm_load_guess(arm: ArmModel, q: np.ndarray) -> float:
    """The largest load (kg) both arms hold still at every pose of q (knots x joints, chain
    order), half on each hand, within the joints' strength: by the static torques of the
    arms alone and of 1 kg of bar (Pinocchio's gravity torques and hand Jacobians)."""
    half_kg = 0.5 * np.asarray(arm.pin_model.gravity.linear, float)   # the bar on a hand
    capacity, best = capacity_chain(arm), MAX_LOAD_KG
    for qk in q:
        base = arm.gravity_torques(qk)
        # Holding 1 kg more needs these torques: -J^T f for the bar's force f on each hand.
        per_kg = -sum(J[:3].T @ half_kg for J in arm.hand_jacobians(qk))
        for j in np.flatnonzero(np.abs(per_kg) > 1e-9):
            for limit in (capacity[j], -capacity[j]):
                load = (limit - base[j]) / per_kg[j]
                if load >= 0:
                    best = min(best, load)
    return float(max(best, 0.0))


@dataclass(frozen=True)
class LoadContext(Context):
    """A two-arm max-load's context: also the first guess of the load (kg), found once
    from the path guess (the guess and the decision's start both use it)."""
    first_load_kg: float = 0.0


def _holding(ctx: Context, load_kg: float) -> Context:
    """The context on the subject holding `load_kg` (the report's, and the guess's hold)."""
    subject = replace(ctx.subject, bar_load_kg=float(load_kg))
    arm = ArmModel.build(subject, ctx.settings.model, ctx.settings.inertia,
                         ctx.settings.exercise)
    return replace(ctx, subject=subject, arm=arm)


class MaxLoadTwoArms(TwoArms):
    """Both arms on one rigid bar, the heaviest bar (planner.problems.kind.ProblemKind,
    with `decisions`); torque-driven."""
    name = "two arms on a rigid bar, heaviest bar"

    def problem(self, arm: ArmModel, settings: PlanSettings) -> BimanualProblem:
        _check(settings)
        return max_load_two_arm_problem(arm.dynamics.topology, settings.intervals,
                                        settings.scheme, settings.max_iterations)

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> Context:
        _check(settings)
        ctx = super().context(subject, arm, settings, yaw_guess_rad)
        x = super().guess(ctx, None)[0]
        first = GUESS_FRACTION * two_arm_load_guess(ctx.arm, x[:, :ctx.arm.nq])
        return LoadContext(**{f.name: getattr(ctx, f.name) for f in fields(ctx)},
                           first_load_kg=first)

    def bounds(self, ctx: Context) -> tuple:
        x_bounds, _ = super().bounds(ctx)
        tau = np.tile(capacity_chain(ctx.arm), (ctx.settings.intervals + 1, 1))
        return x_bounds, (-tau, tau)

    def _first_load(self, ctx: LoadContext, warm_start) -> float:
        if warm_start is not None:
            return float(warm_start.subject["bar_load_kg"])
        return ctx.first_load_kg

    def guess(self, ctx: Context, warm_start) -> tuple:
        """The two-arm guess (or the warm start's) held still with the first load guess,
        torques clipped to the joints' strength."""
        x, u, w = super().guess(_holding(ctx, self._first_load(ctx, warm_start)), warm_start)
        cap = capacity_chain(ctx.arm)
        return x, np.clip(u, -cap, cap), w

    def decisions(self, ctx: Context, warm_start) -> dict:
        return {LOAD_DECISION: (0.0, MAX_LOAD_KG, self._first_load(ctx, warm_start))}

    def report(self, ctx: Context, solution, ocp, timings: dict) -> Plan:
        held = _holding(ctx, solution.decisions[LOAD_DECISION][0])
        plan = super().report(held, solution, ocp, timings)
        plan.strength["torque_bound"] = "joint strength (the load is the plan's decision)"
        return plan


def _check(settings: PlanSettings) -> None:
    if settings.actuation != "torque":
        raise PlanningError("two-arm max-load is torque-driven only so far (the muscles' "
                            "max-load is written for one arm): use --actuation torque, or "
                            "--model C with --actuation muscle")


MAX_LOAD_TWO_ARMS = MaxLoadTwoArms()
