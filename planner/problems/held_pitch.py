"""A start whose chest start pitch is held on the top of its range: the exercise's (the
study's) start pitch, the pose every plan had before the pitch's cited floor.

Why: with the pitch free (formulation.state_bounds) the problem keeps the old optimum,
but IPOPT does not find it. Measured on examples/average.yaml (Model B, free grip): the
old plan (start pitch -21.5 deg on the top, elbow 135.7 deg, yaw 54.4 deg, objective
45.2585) is a local optimum of the free-pitch problem too (re-solved from itself with a
warm-start IPOPT, mu_init 1e-6, it stays: 45.2585), yet every cold start, and that plan
itself as the guess with the default barrier start (mu_init 0.1, bound_push 1e-2: the
first step is 101 long), ends in another one: pitch -25.9 deg, elbow 110.5, yaw 39.9,
45.5112. The start pose has two elbow branches (flexed, and near the forearm's highest
point) and the barrier's first steps jump between them.

Held, the pitch is the old problem's, so this start finds the old optima; its plan is a
plan of the free problem (the top is inside its range) and counts as one of its optima
only if it is one: the held pitch's bound multiplier says the objective would fall by
raising the pitch (which the range forbids), not by lowering it."""
from __future__ import annotations

import math

import numpy as np

from .formulation import pitch_elbow_pairs
from .poses import start_pitch_range, starts_on_chest


class HeldStartPitch:
    """A problem kind (planner.problems.kind.ProblemKind) that is `kind` with each arm's
    chosen chest start pitch held on the top of its range."""

    def __init__(self, kind):
        self.kind = kind
        self.name = f"{kind.name}, start pitch held on its top"
        self._held = {}     # id(ctx) -> (context, held chain indices, their pitch, rad)

    def __getattr__(self, name):           # problem, context, guess, decisions: the kind's
        if name == "kind":                 # not set yet (a copy being made): no recursion
            raise AttributeError(name)
        return getattr(self.kind, name)

    def bounds(self, ctx) -> tuple:
        (x_low, x_high), u_bounds = self.kind.bounds(ctx)
        held = chosen_pitches(ctx.arm, ctx.settings, x_low, x_high)
        for j in held:
            x_low[0, j] = x_high[0, j]
        # The report says which pitches were held and where: kept, not the bounds rebuilt
        # (the context too, so that its id is not another's).
        self._held[id(ctx)] = (ctx, held, [float(x_high[0, j]) for j in held])
        return (x_low, x_high), u_bounds

    def report(self, ctx, solution, ocp, timings: dict):
        plan = self.kind.report(ctx, solution, ocp, timings)
        if id(ctx) not in self._held:       # reported without bounds asked (not by solve_once)
            self.bounds(ctx)
        _, held, pitches = self._held.pop(id(ctx))
        multipliers = [float(solution.state_multipliers[0, j]) for j in held]
        plan.solver["start_pitch_held"] = {
            "pitch_deg": [math.degrees(pitch) for pitch in pitches],
            "bound_multipliers": multipliers,
            # A multiplier within IPOPT's tolerance of 0 is a bound that does not bind.
            "optimum_of_free_pitch": all(m >= -ocp.ipopt_options["ipopt.tol"]
                                         for m in multipliers)}
        return plan


def chosen_pitches(arm, settings, x_low, x_high) -> list:
    """Chain indices of the start pitches the plan chooses in a range (state bounds)."""
    if not starts_on_chest(arm, settings.exercise):
        return []
    return [j for j, _ in pitch_elbow_pairs(arm) if x_low[0, j] < x_high[0, j]]


# How near (rad) its top a start pitch counts as on it. IPOPT leaves a pitch that its top
# binds within ~1e-8 rad of it (measured on the shipped examples' warm starts: 1.2e-7 to
# 5.7e-7 deg above); the nearest pitch measured off the top was 0.0545 deg (9.5e-4 rad,
# average's 110 % curve point), 10x this tolerance.
ON_TOP_TOL_RAD = 1e-4


def on_top(arm, exercise, plan) -> list:
    """Whether each arm's start pitch of `plan` (a Plan of this arm) is on the top of its
    chest start range (poses.start_pitch_range), arm by arm."""
    start = arm.from_study(np.asarray(plan.q_rad)[0])
    return [abs(start[p] - start_pitch_range(arm, exercise, p, e)[1]) <= ON_TOP_TOL_RAD
            for p, e in pitch_elbow_pairs(arm)]


def warm_start_on_top(arm, exercise, warm) -> bool:
    """Whether a warm start (a Plan of this arm) has a start pitch on the top of its range:
    only then does a warm-started plan get the held start beside its free solve
    (planner.solve.multistart). The held start is there for such a warm start, which
    IPOPT's barrier start moves off the top (average's curve point at its plan's own grip:
    45.6176 free, 45.2585 held). From a warm start below the top the held start begins
    away from its guess (its pitch moved to the top): a cold start of the narrower problem,
    which the free plan's multi-start holds already. Measured on the shipped one-arm
    examples (2026-12-20, every start logged): of the 50 held starts from a warm start
    below the top (case-elbow, case-shoulder, average, loaded, loaded-elbow-pain,
    loaded-shoulder-pain with Model B: 46; loaded with Model C: 4, its other 74 and the
    other examples' Model C warm starts sit on the top) one gave a candidate, worse than
    its free solve (loaded-elbow-pain 130 %: 1393.93726 against 1393.93718); the rest
    failed, or their multipliers refused them.

    A free solve that stays on the top does not make the held start redundant: case-elbow's
    Model C flare points at 20 and 10 deg (warm start and free plan on the top) held 39.0910
    and 39.5204 against the free 39.8969 and 39.6813, two optima on the top."""
    return any(on_top(arm, exercise, warm))
