"""The bar's load as a decision of the NLP (issue 14 part 6, `plan-lift max-load`): the
terms that let one solve find the heaviest bar a subject can press.

In a plan the bar is a point mass of half the load at the hand, inside the URDF (so in
the `model` parameter vector): a number, fixed before the NLP is built. Here the arm's
model holds no load; the hand instead carries a force variable f at every knot and
midpoint (the contact-wrench variables of planner.ocp.problem), tied by an equality to
the load, a global decision L (planner.ocp.decisions):

    f = (L / 2) (g - a_hand),    a_hand = J(q) a + (dJ/dt) v,    RNEA(q, v, a) - J^T f = u

which is exactly Newton's law for half the bar held at the hand: the same dynamics as
the loaded URDF for any L (a point mass has no rotational inertia). The plan's self-checks
re-run the solution on the URDF that holds the found load, with Pinocchio's ABA, so this
equivalence is checked on every plan, not assumed.

The objective is -L (kg) plus a small multiple of the plan's own objective (the
formulation's torque terms, or the muscles' effort), so that among the trajectories that
lift the heaviest bar one well-defined, smooth one is chosen (REGULARISATION, SMOOTHING).
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from ..ocp.term import Parameter, Term, cost, equality

LOAD_DECISION = "bar_load_kg"          # the decision's name: bar + plates, kg
HAND_FORCE_SIZE = 3                    # the bar's force on the hand, torso axes (N)
# Weights of the plan's own objective against the load in kg (ASSUMED, numerical): they
# only pick one trajectory among those that lift the heaviest bar. REGULARISATION weighs
# the effort terms; SMOOTHING the formulation's torque-smoothness term (a share of its
# lambda_1). At the heaviest bar the torques sit on their bounds, and with a negligible
# smoothness weight the knot torques chatter between +-limit (the midpoint sees their
# mean), which the collocation accepts and the re-simulation does not. Measured on
# loaded-shoulder-pain, Model B, grip 150 %, N = 100 (SMOOTHING: max load, re-simulation
# error; tolerance 1e-3): 1e-6: 70.17 kg, 2.3e-2 (chatters); 1e-2: 69.87 kg, 1.1e-3;
# 0.1: 69.49 kg, 3.7e-4; 1: 66.77 kg, 2.4e-4. 0.1 is the smallest of these whose plan
# passes its self-checks; it costs ~1 % of the load against no smoothing.
REGULARISATION = 1e-6
SMOOTHING = 0.1
MAX_LOAD_KG = 500.0                    # the decision's upper bound (no bar is heavier)


def hand_force_torques(dynamics):
    """wrench_torques of planner.ocp.problem for a force (3 values) at the one hand."""
    contact = dynamics.contact_torques
    return lambda q, w, model: contact(q, ca.vertcat(w, ca.DM.zeros(3)), model)


def hand_acceleration_function(dynamics) -> ca.Function:
    """(q, v, a, model) -> the hand's acceleration (torso axes): d/dt (J v) = J a + (dJ/dt) v,
    differentiated on symbols (a midpoint state is an expression, not a symbol)."""
    q, v, a = (ca.SX.sym(name, dynamics.topology.nq) for name in "qva")
    model = ca.SX.sym("model", dynamics.topology.n_parameters)
    p = dynamics.hand_position(q, model)
    return ca.Function("hand_acceleration", [q, v, a, model],
                       [ca.jtimes(p, q, a) + ca.jtimes(ca.jtimes(p, q, v), q, v)])


def load_terms(ocp, load) -> list:
    """The equalities tying the hand's force to the load decision `load` (symbol, kg) at
    knots and midpoints, and the cost -load."""
    gravity = [Parameter("gravity", 3,
                         lambda ctx: np.array(ctx.settings.exercise.gravity_in_torso_frame()))]
    n, accel = ocp.nq, hand_acceleration_function(ocp.dynamics)

    def held(q, v, a, force, p):
        return force - 0.5 * load * (p["gravity"] - accel(q, v, a, ocp.model))

    made = [equality("bar at the hand at knots",
                     lambda ocp, p: {k: held(ocp.q(k), ocp.v(k), ocp.acceleration(k),
                                             ocp.wrench(k), p) for k in range(ocp.N + 1)},
                     "N", gravity),
            cost("max load", lambda ocp, p: -load)]
    if ocp.transcription.uses_midpoint:
        made.append(equality(
            "bar at the hand at midpoints",
            lambda ocp, p: {k: held(ocp.midpoint_state(k)[:n], ocp.midpoint_state(k)[n:],
                                    ocp.acceleration(k, True), ocp.wrench(k, True), p)
                            for k in range(ocp.N)}, "N", gravity))
    return made


def regularised(term: Term) -> Term:
    """A cost term of the plan's objective, weighted by REGULARISATION, or by SMOOTHING for
    the torque-smoothness term (the same parameters, plus its weight)."""
    name = "smoothing" if term.name == "smoothness" else "regularisation"
    weight = Parameter(name, 1, lambda ctx: SMOOTHING if name == "smoothing" else REGULARISATION)
    return cost(term.name, lambda ocp, p: p[name] * term.build(ocp, p),
                tuple(term.parameters) + (weight,))


def load_guess(arm, settings, x, capacity_chain) -> float:
    """A load (kg) the arm can hold still at every knot of the guess x: the largest L with
    |gravity torque(q) + J^T (L/2) g-part| within the joint capacities, by the static
    torques of an unloaded arm and of a unit load (Pinocchio)."""
    gravity = np.asarray(settings.exercise.gravity_in_torso_frame(), float)
    best = MAX_LOAD_KG
    for state in x:
        q = state[:arm.nq]
        base = arm.gravity_torques(q)
        jac = arm.hand_jacobians(q)[0][:3]
        per_kg = -0.5 * jac.T @ gravity            # holding 1 kg more needs these torques
        for j in range(arm.nq):
            if abs(per_kg[j]) < 1e-9:
                continue
            for limit in (capacity_chain[j], -capacity_chain[j]):
                load = (limit - base[j]) / per_kg[j]
                if load >= 0:
                    best = min(best, load)
    return float(max(best, 0.0))


def static_hand_force(settings, load_kg: float, knots: int) -> np.ndarray:
    """(knots, 3) the bar's force on the hand when held still: half its weight."""
    gravity = np.asarray(settings.exercise.gravity_in_torso_frame(), float)
    return np.tile(0.5 * load_kg * gravity, (knots, 1))


def acceleration_smoothing() -> Term:
    """The muscle-driven max-load's smoothing: SMOOTHING times the formulation's
    smoothness weight (lambda_1 on this mesh) times sum_k |a_k+1 - a_k|^2 over the knots'
    joint accelerations (rad/s^2), the counterpart of the torque-driven max-load's
    smoothed torques (its controls are activations, whose torques are too costly to
    difference in one expression of the whole trajectory). ASSUMED: SMOOTHING is the
    torque kind's 0.1, reused on accelerations without a sweep of its own; with the still
    start it cost 0.7 % of the max-load (44.26 -> 43.95 kg, loaded-elbow-pain, N=100)."""
    from .formulation import mesh_scaled_weights
    weight = Parameter("acceleration_smoothing", 1, lambda ctx: SMOOTHING * mesh_scaled_weights(
        ctx.settings.intervals, False)["smoothness_weight"])
    return cost("acceleration smoothing",
                lambda ocp, p: p["acceleration_smoothing"] * sum(
                    ca.sumsqr(ocp.acceleration(k + 1) - ocp.acceleration(k))
                    for k in range(ocp.N)), (weight,))
