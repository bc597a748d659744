"""The muscle-driven arm's pieces on the collocation problem (issue 14, parts 3 and 5):
its actuation (controls = activations, one reserve torque per joint, and the activation
steps of planner.problems.activation_rate; joint torque R^T F(a, q, v) + reserve), its cost
terms (muscle effort, the reserve penalty, and the joint-load terms that protect a painful
or injured joint) and their weights.

Activations are the controls (no activation states): 20 ms intervals cannot resolve the
15/60 ms time constants (planner/muscles/README.md). Every number a term needs is an NLP
parameter filled from the solve's context, whose `muscles` is the subject's MuscleArm.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..ocp import terms
from ..muscles.force import joint_torques_expr
from ..muscles.loads import reaction_exprs
from ..ocp.intermediates import through
from ..ocp.term import Parameter, cost, integral
from .formulation import FORMULATION_INTERVALS
from ..validation import constant

# Cost of activation^p, p from the project's cited constants (Moco's default, 2).
EFFORT_EXPONENT = constant("effort_exponent", "activation_effort_exponent")
# Weight of the reserve penalty, per (N·m)^2 s: ASSUMED, chosen heavy against the
# effort (~1 for a lift) so that muscles carry the lift; a reserve over 1 N·m fails
# the plan anyway (RESERVE_LIMIT_NM).
RESERVE_WEIGHT = 1000.0
# The formulation's joint-speed term (its per-knot sum of |v|^2, rescaled with the mesh)
# is available as a named weight (`joint_speed=0.1` is the formulation's lambda_2) but off
# by default. Measured on loaded-shoulder-pain: without it the plan drives the elbow and
# the shoulder rotation to their 2 rad/s limits in the last 0.1 s and fails the
# re-simulation check there (3.8e-2); with the formulation's lambda_2 = 0.1 the error falls
# to 8.1e-3 (still failed) but the term is then 68 % of the objective and decides the
# plan, so it would no longer be a muscle-effort plan.
RESERVE_LIMIT_NM = 1.0          # issue 14: a plan needing more reserve than this failed
MAX_LOAD_RESERVE_NM = 1e-3      # max-load allows (practically) none
# Weight of a protected joint's load terms (ASSUMED: the study's 3D protection weight, 5,
# reused for the load terms; an unprotected joint's load terms are off).
PROTECTED_LOAD_WEIGHT = 5.0
# Named weights (--weights effort=1,shoulder_load=5): effort and reserve always apply,
# the load terms only when their weight is not zero (they shape the NLP).
WEIGHT_NAMES = ("effort", "reserve", "joint_speed", "shoulder_load", "shoulder_instability",
                "elbow_load")
LOAD_TERMS = ("shoulder_load", "shoulder_instability", "elbow_load")
LOAD_TERMS_OF = {"shoulder": ("shoulder_load", "shoulder_instability"),
                 "elbow": ("elbow_load",)}
# The instability ratio (limit-scaled shear over compression) is written
# limit_shear^2 / (compression^2 + (SOFT * body weight)^2): equal to the ratio^2 once the
# compression is well above 5 % of body weight, smooth and bounded at zero compression.
# SOFT is ASSUMED (a numerical choice, not physiology).
INSTABILITY_SOFT_FRACTION = 0.05
GRAVITY_M_S2 = 9.81
# The load terms are evaluated every LOAD_STRIDE knots (trapezoidal rule on that grid).
# They are `integral` terms, so the NLP maps one knot's function over those knots
# (planner.ocp.assembly). Every knot: a sparser grid is a quadrature the plan exploits.
# Measured on loaded-shoulder-pain (N = 100, one start, the activation-rate bound on,
# 2026-12-19): with every 5th knot the activations formed a sawtooth locked to the load
# knots (pectoralis major's sternal part jumped up at knots 70, 75, 80, ... and decayed
# at the fastest deactivation between them, raising the compression, and so lowering
# the instability ratio, only where it was costed); median knot-to-knot change 0.27, the
# re-simulation failing at intervals 80, 75, 70 (2.3e-3). With every knot: median change
# 0.085, a different optimum (grip 148 -> 108 %, start flare 81 -> 38 deg, objective
# 65.6 -> 52.6), the re-simulation failing only in the last 0.2 s (2.6e-3, passed on 140
# intervals). The price: each knot's exact Hessian of the loads is the NLP's largest
# piece (~230k instructions); 84-85 iterations either way, build 7.7 -> 18 s, solve
# 58 -> 109 s (one run each on the shared machine, so only indicative).
LOAD_STRIDE = 1


def default_weights(subject) -> dict:
    """Effort 1, the reserve penalty, and PROTECTED_LOAD_WEIGHT on the load terms of
    each joint the subject's condition protects (either side)."""
    weights = {"effort": 1.0, "reserve": RESERVE_WEIGHT, "joint_speed": 0.0,
               **{t: 0.0 for t in LOAD_TERMS}}
    parts = set()
    for side in ("right", "left"):
        parts |= set(subject.side(side).protected_joints())
    for part in parts:
        weights.update({t: PROTECTED_LOAD_WEIGHT for t in LOAD_TERMS_OF[part]})
    return weights


def plan_weights(subject, settings) -> dict:
    """The named weights of a muscle plan: the defaults, with the user's over them."""
    return {**default_weights(subject), **dict(settings.load_weights or ())}


@dataclass(frozen=True)
class MuscleActuation:
    """planner.ocp.problem's actuation: u = (activations, reserves, activation steps);
    tau = R^T F + r. The steps (planner.problems.activation_rate) set how the next knot's
    activations follow from these; they make no torque."""
    functions: object            # planner.muscles.arm.MuscleFunctions
    n_muscles: int
    nq: int
    n_paths: int                 # path-parameter count (3 per path point)
    n_props: int                 # muscle-property count (planner.muscles.force.PROPERTIES)

    @property
    def size(self) -> int:
        return 2 * self.n_muscles + self.nq

    @property
    def steps_from(self) -> int:
        """The first control column of the activation steps."""
        return self.n_muscles + self.nq

    @property
    def parameters(self) -> tuple:
        return (Parameter("muscle_paths", self.n_paths, lambda ctx: ctx.muscles.paths),
                Parameter("muscle_props", self.n_props, lambda ctx: ctx.muscles.props))

    def torques(self, q, v, u, p):
        a, reserve = u[:self.n_muscles], u[self.n_muscles:self.steps_from]
        # R^T F + reserve, as forces.torques, on the geometry (see geometry_forces)
        arms, forces = geometry_forces(self.functions, a, q, v, p["model"], p["muscle_paths"],
                                       p["muscle_props"])
        return joint_torques_expr(arms, forces, reserve)


def geometry_forces(functions, a, q, v, model, paths, props) -> tuple:
    """(moment arms R, muscle forces F(a, l, -R v)) as forces.forces gives them, with the
    path geometry (lengths and moment arms: functions of q alone) an intermediate of the
    Hessians (planner.ocp.intermediates)."""
    lengths, arms = through(functions.geometry.shape, [q, model, paths])
    return arms, functions.forces.of_lengths(a, lengths, -ca.mtimes(arms, v), props)


def _weight(name):
    return Parameter(f"{name}_weight", 1, lambda ctx: ctx.muscle_weights[name])


def _body_weight():
    return Parameter("body_weight_N", 1,
                     lambda ctx: ctx.subject.body_mass_kg * GRAVITY_M_S2)


def effort_terms(n_muscles: int) -> list:
    """Muscle effort: integral of sum activation^p; the reserve penalty: integral of
    sum reserve^2 (Simpson's rule on Hermite-Simpson, the transcription's own); the
    formulation's joint-speed term (a sum over knots, weight rescaled with the mesh)."""
    return [
        cost("muscle_effort", lambda ocp, p: p["effort_weight"] * ocp.integrate_control_cost(
            lambda u: ca.sum1(u[:n_muscles] ** EFFORT_EXPONENT)), [_weight("effort")]),
        cost("reserve", lambda ocp, p: p["reserve_weight"] * ocp.integrate_control_cost(
            lambda u: ca.sumsqr(u[n_muscles:n_muscles + ocp.nq])), [_weight("reserve")]),
        cost("joint_speed", lambda ocp, p: p["joint_speed_weight"] * terms.joint_speed(ocp),
             [Parameter("joint_speed_weight", 1, lambda ctx: ctx.muscle_weights["joint_speed"]
                        * FORMULATION_INTERVALS / ctx.settings.intervals)]),
    ]


def knot_loads(ocp, p, functions, n_muscles: int, knot) -> dict:
    """Joint loads at one knot (planner.ocp.term.Knot: its q, v, u, a symbols): the
    glenohumeral reaction's norm, its compression and limit-scaled shear, and the elbow
    reaction's norm (N)."""
    q, v, a, u = knot.q, knot.v, knot.a, knot.u
    # one intermediate of the knot's Hessian (planner.ocp.intermediates): the six
    # reaction components, through which the load terms depend on the knot; they in turn
    # go through the path geometry (lengths, moment arms, the crossing segments' pulls)
    shoulder, elbow = through(functools.partial(_reactions, functions),
                              [u[:n_muscles], q, v, a, ocp.model, p["muscle_paths"],
                               p["muscle_props"], p["muscle_bodies"], p["muscle_gravity"]],
                              "muscle_reactions")
    compression, _, _, _, limit_shear = functions.loads.glenoid(
        shoulder, q, ocp.model, p["muscle_paths"], ca.reshape(p["glenoid_frame"], 3, 3),
        p["glenoid_limits"])
    return {"shoulder": ca.norm_2(shoulder), "compression": compression,
            "limit_shear": limit_shear, "elbow": ca.norm_2(elbow)}


def _reactions(functions, a, q, v, acc, model, paths, props, bodies, gravity) -> list:
    """(shoulder, elbow) reactions (N, torso frame) of activations a, no hand force: the
    muscle layer's loads.reactions on forces.forces, written on the geometry."""
    loads = functions.loads
    _, forces = geometry_forces(functions, a, q, v, model, paths, props)
    pulls = through(loads.pulls, [q, model, paths])
    return reaction_exprs(loads.pulled, pulls, loads.inertial(q, v, acc, model, bodies, gravity),
                          forces, ca.DM.zeros(3))


def load_weights(intervals: int, stride: int = None) -> np.ndarray:
    """Trapezoidal weights (without dt) over every `stride`-th knot and the last."""
    stride = LOAD_STRIDE if stride is None else stride
    knots = sorted(set(range(0, intervals + 1, stride)) | {intervals})
    weights = np.zeros(intervals + 1)
    for k0, k1 in zip(knots, knots[1:]):
        weights[k0] += 0.5 * (k1 - k0)
        weights[k1] += 0.5 * (k1 - k0)
    return weights


def load_terms(actuation: MuscleActuation, present: tuple) -> list:
    """The joint-load costs in `present` (of LOAD_TERMS), each an integral over the lift
    (trapezoidal over every LOAD_STRIDE-th knot, where the accelerations are variables)
    of a load over body weight, squared; the instability one as
    INSTABILITY_SOFT_FRACTION says. Each is a planner.ocp.term.integral: written on one
    knot's symbols, mapped over the knots by the problem."""
    functions, n_muscles, nq = actuation.functions, actuation.n_muscles, actuation.nq
    # The actuation's path and property parameters are shared with it (by name).
    shared = list(actuation.parameters) + [
              Parameter("muscle_bodies", 4 * nq, lambda ctx: ctx.muscles.bodies),
              Parameter("muscle_gravity", 3, lambda ctx: ctx.muscles.gravity),
              Parameter("glenoid_frame", 9, lambda ctx: ctx.muscles.glenoid.flatten(order="F")),
              Parameter("glenoid_limits", 2, lambda ctx: ctx.muscles.glenoid_limits),
              _body_weight()]
    running = {
        "shoulder_load": lambda l, bw: (l["shoulder"] / bw) ** 2,
        "shoulder_instability": lambda l, bw: l["limit_shear"] ** 2 / (
            l["compression"] ** 2 + (INSTABILITY_SOFT_FRACTION * bw) ** 2),
        "elbow_load": lambda l, bw: (l["elbow"] / bw) ** 2,
    }

    def term(name):
        def value(ocp, knot, p):
            loads = knot_loads(ocp, p, functions, n_muscles, knot)
            return p[f"{name}_weight"] * running[name](loads, p["body_weight_N"])
        return integral(name, value, lambda ocp: load_weights(ocp.N), shared + [_weight(name)])

    return [term(name) for name in present]
