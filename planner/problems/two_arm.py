"""Both arms on one rigid bar (Models B2 and C2).

The bar is a rigid body of the subject's bar load, carried by the two hands. It stays
horizontal and square (equal hand heights and fore-aft positions at every knot, within
BAR_LEVEL_TOLERANCE_M) with a fixed hand separation (the grip). How its weight splits
between the hands is not fixed: each hand's wrench on the arm is a decision at every
knot and midpoint, tied to the bar's Newton-Euler equations:

    forces:  -(F_right + F_left) = m (a_bar - g)         (3 equations)
    moments: sum_i (p_i - c) x (-F_i) = 0                 (about the bar's fore-aft and
                                                           vertical axes)
    rigid:   a_left_hand,y - a_right_hand,y = 0           (along the bar)

Each hand pushes on the bar at one point with a force of three components: fore-aft,
vertical and along the bar (issue 14 part 7: lifters push the bar outward at wide grips
and inward at narrow ones). No twisting couple (the one-arm model has none). Along the
bar the hands may squeeze it or pull it apart: that internal force is the multiplier of
the bar's rigidity (its length between the hands), so the rigidity enters where the
dynamics do, at knots and midpoints, in its acceleration form (the last equation; the
grip itself is set at the start, where both arms are at rest). Held only as positions at
the knots, the rigidity left the knot and midpoint accelerations free in a direction the
collocation barely sees, and the squeeze balanced it: plans with 10 kN squeezes that
failed re-simulation. The six force components per knot follow from the bar's motion
through the six equations above: for a bar loaded at its centre the moment balance makes
the vertical forces equal (up to the level band's tilt times the pushes along the bar).
(Letting the hands twist the bar, with couples, was tried: even a symmetric lifter then
"bends the bar" with equal and opposite couples and the plan departs from the one-arm
model, so couples are left out.) The arm's torques satisfy RNEA(q, v, a) - J^T w = u.

With a symmetric subject each hand carries half the bar; the push along the bar
lets the plan cost less than two one-arm plans (tests/test_issue7.py). The bar's lateral
drift must be the soft band: with none ('exact') a symmetric plan ran into IPOPT's
iteration limit (3000), so 'exact' is refused.
"""
from __future__ import annotations

import functools
import math

import casadi as ca
import numpy as np

import urdf
from ..inputs.exercise import GRAVITY_M_S2
from ..inputs.settings import PlanningError, PlanSettings
from ..model.arm import ArmModel, dynamics_for
from ..ocp.problem import OptimalControlProblem
from ..report import quantities
from ..report.assemble import grip_flags, solution_plan
from ..report.closed_chain import ClosedChain
from ..report.plan import Plan
from .bar_inertia import tilt_report
from .bar_reach import check_bar_reach
from .grip_friction import friction_terms
from .checks import check_settings
from ..ocp.term import Parameter, constraint, equality
from . import bench_terms
from .formulation import BAR_TOLERANCE_M, plan_weights, state_bounds, trajectory_guess
from .kind import Context
from .poses import end_pose, start_pose
from .two_arm_guess import one_arm_guess
from .two_arm_leads import guess_yaw, lead_side, start_lead_side

# Per hand: the force the bar exerts on it along x, y (the bar's axis) and z (torso
# axes): rows 0-2 of its 6-vector wrench (force, moment).
FORCE_ROWS = (0, 1, 2)
WRENCH_PER_HAND = len(FORCE_ROWS)
SIDES = urdf.generator.SIDES

# IPOPT's default gradient-based scaling shrinks every row whose gradient exceeds 100 at
# the guess; here that is the bar's balance and the inverse dynamics (N, N·m, against
# accelerations and hand forces of hundreds), and the scaled problem crawled: asymmetric
# B2, 100 intervals, first start took 365 iterations (97 with Hessian regularisation, up
# to 10^1.5; μ held at 0.1 for ~340 of them, steps of 1e-4 at ||d|| ~ 1e4, two
# restorations). Unscaled it took 160 to the same optimum (2491.685886926, 8e-13
# relative). From the study's guess, mu_strategy 'adaptive' took 78 but to another local
# optimum (2500.17); from the one-arm plan's guess (planner.problems.two_arm_guess) it
# takes 37 on each of the 3 starts to the same optimum (2491.6858783, 3.5e-9 relative;
# monotone μ from that guess: 89, 88, 82) and on C2 63 (2212.45952 against 2212.45956
# from the study's guess with monotone μ, 1.8e-8; 182 iterations). At IPOPT's default
# tol 1e-6 the adaptive update stopped a symmetric lifter's plan (tests/test_issue7.py,
# B2 at 140 %) with mirrored joints' efforts 1.5e-3 N·m·s apart; at 1e-8 they agree
# within 1e-3 and asymmetric B2 still takes 37 iterations (its last step already met it).
# Measured on a shared 2-core machine: benchmarks/bench_two_arm.py.
# The bar is level and square within this band (m) of the hands' height and fore-aft
# difference (ASSUMED, a modelling choice: a tilt of at most atan(0.1 mm / grip), 0.014
# deg at a 0.41 m grip, 0.007 deg at 0.82 m). Not exactly: near lockout both hands' heights
# are at their maximum over the joints (straight arms), so the height rows' gradients vanish
# (at the last knot, where the held pitches and elbows fix the hands, both rows have
# none): as equalities the equality Jacobian lost rank (loaded.yaml, C2 max-load, 100
# intervals: singular values 0, 0, then 2.5e-8..3e-6 on knots 70-99's height rows) and
# IPOPT failed. No equality avoids it (straight-armed hands at equal height form a cone,
# not a surface); a band's rows get IPOPT's slacks. What a tilt leaves out: bar_inertia.
BAR_LEVEL_TOLERANCE_M = 1e-4
IPOPT_TWO_ARM = {"ipopt.nlp_scaling_method": "none", "ipopt.mu_strategy": "adaptive",
                 "ipopt.tol": 1e-8}
# The initial guess without a warm start: from the lead arm's one-arm plan
# (planner.problems.two_arm_guess), else the study's. A switch so that benchmarks can
# measure both in one run (benchmarks/bench_two_arm.py --baseline).
GUESS_FROM_ONE_ARM = True


def _hand_wrenches(w):
    """6 decision values (symbols) -> 6 x 2 wrench matrix on the right and left hand."""
    columns = []
    for i in range(2):
        rows = [0] * 6
        for n, row in enumerate(FORCE_ROWS):
            rows[row] = w[WRENCH_PER_HAND * i + n]
        columns.append(ca.vertcat(*rows))
    return ca.horzcat(*columns)


def _hand_wrench_values(w_row) -> np.ndarray:
    """The same for numbers (the re-check with Pinocchio), without CasADi's overhead."""
    W = np.zeros((6, 2))
    W[list(FORCE_ROWS), :] = np.asarray(w_row, float).reshape(2, WRENCH_PER_HAND).T
    return W


def _hand_acceleration_function(dynamics):
    """(q, v, a, model) -> 3 x 2 hand accelerations: J a + (dJ/dt) v."""
    nq = dynamics.topology.nq
    q, v, a = (ca.SX.sym(s, nq) for s in "qva")
    model = ca.SX.sym("model", dynamics.topology.n_parameters)
    p = dynamics.frame_positions(q, model)
    columns = []
    for i in range(p.shape[1]):
        velocity = ca.jtimes(p[:, i], q, v)
        columns.append(ca.jtimes(p[:, i], q, a) + ca.jtimes(velocity, q, v))
    return ca.Function("hand_accelerations", [q, v, a, model], [ca.horzcat(*columns)])


def two_arm_terms(ocp, load=None) -> list:
    """What the two-arm NLP on `ocp` is made of: the one-arm objective and bench
    constraints on both arms (the bar's centre as the bar point), and the rigid bar: level
    and square, the grip at the start, a bounded lateral drift, its Newton-Euler balance
    and rigidity along its axis with the hands' forces at knots and midpoints, and the
    hands' friction on it (planner.problems.grip_friction). The bar's mass is the
    subject's load (a parameter), or `load`, a decision's symbol (kg: max-load)."""
    dynamics, N = ocp.dynamics, ocp.N
    names = dynamics.topology.joint_names
    hands = lambda q: dynamics.frame_positions(q, ocp.model)      # 3 x 2 (right, left)
    centre = lambda q: 0.5 * (hands(q)[:, 0] + hands(q)[:, 1])
    gap = lambda k: hands(ocp.q(k))[:, 1] - hands(ocp.q(k))[:, 0]   # right -> left hand
    accel = _hand_acceleration_function(dynamics)

    def bar_balance(q, v, a, w, p):
        h, acc = hands(q), accel(q, v, a, ocp.model)
        W = _hand_wrenches(w)
        c, a_bar = 0.5 * (h[:, 0] + h[:, 1]), 0.5 * (acc[:, 0] + acc[:, 1])
        mass = p["bar_mass_kg"] if load is None else load
        force = -(W[:3, 0] + W[:3, 1]) - mass * (a_bar - p["gravity"])
        moment = sum(ca.cross(h[:, i] - c, -W[:3, i]) for i in range(2))
        return ca.vertcat(force, moment[0], moment[2], acc[1, 1] - acc[1, 0])

    def at_midpoints(ocp, p):
        n = ocp.nq
        return {k: bar_balance(ocp.midpoint_state(k)[:n], ocp.midpoint_state(k)[n:],
                               ocp.acceleration(k, True), ocp.wrench(k, True), p)
                for k in range(N)}

    bar = [Parameter("gravity", 3,
                     lambda ctx: np.array(ctx.settings.exercise.gravity_in_torso_frame()))]
    if load is None:
        bar.append(Parameter("bar_mass_kg", 1, lambda ctx: ctx.arm.subject.bar_load_kg))
    made = bench_terms.objective_terms(centre) + [
        bench_terms.not_behind_head(lambda ocp, k, axis: ca.mtimes(hands(ocp.q(k)).T, axis)),
        bench_terms.elbow_above_floor([names.index(f"{side}_elbow") for side in SIDES]),
        # The bar is level (below), so its centre's height is each hand's.
        *bench_terms.chest_terms(lambda ocp, k: centre(ocp.q(k))[2],
                                 lambda ocp, k: [hands(ocp.q(k))[2, i] for i in range(2)],
                                 [names.index(f"{side}_elbow") for side in SIDES]),
        constraint("bar level and square", lambda ocp, p: {k: gap(k)[[0, 2]]
                                                            for k in range(N + 1)},
                   lambda ctx: (-BAR_LEVEL_TOLERANCE_M, BAR_LEVEL_TOLERANCE_M), "m"),
        constraint("bar lateral drift",
                   lambda ocp, p: {k: centre(ocp.q(k))[1] - centre(ocp.q(0))[1]
                                   for k in range(1, N + 1)},
                   lambda ctx: (-_drift(ctx), _drift(ctx)), "m"),
        constraint("start grip", lambda ocp, p: {0: gap(0)[1]}, _grip_bounds, "m"),
        equality("bar dynamics at knots",
                 lambda ocp, p: {k: bar_balance(ocp.q(k), ocp.v(k), ocp.acceleration(k),
                                                ocp.wrench(k), p) for k in range(N + 1)},
                 "N, N·m", bar)]
    if ocp.transcription.uses_midpoint:
        made.append(equality("bar dynamics at midpoints", at_midpoints, "N, N·m", bar))
    return made + friction_terms(ocp)


class BimanualProblem:
    """The two-arm NLP of one problem shape, built once: `terms(ocp)` its terms (the
    plan's; max-load's are planner.problems.max_load_two_arm's), `ipopt` its options."""

    def __init__(self, dynamics, intervals: int, scheme: str, max_iterations: int,
                 terms=two_arm_terms, ipopt=IPOPT_TWO_ARM):
        contact = dynamics.contact_torques
        ocp = self.ocp = OptimalControlProblem(
            dynamics, intervals, scheme, "implicit", max_iterations,
            wrench_size=2 * WRENCH_PER_HAND,
            wrench_torques=lambda q, w, model: contact(q, _hand_wrenches(w), model))
        for term in terms(ocp):
            ocp.add_term(term)
        ocp.ipopt_options.update(ipopt)
        ocp.build()


@functools.lru_cache(maxsize=4)
def bimanual_problem(topology, intervals, scheme, max_iterations) -> BimanualProblem:
    return BimanualProblem(dynamics_for(topology), intervals, scheme, max_iterations)


# --- one plan -----------------------------------------------------------------------

class TwoArms:
    """Both arms on one rigid bar (planner.problems.kind.ProblemKind)."""
    name = "two arms on a rigid bar"

    def problem(self, arm: ArmModel, settings: PlanSettings) -> BimanualProblem:
        return bimanual_problem(arm.dynamics.topology, settings.intervals, settings.scheme,
                                settings.max_iterations)

    def context(self, subject, arm: ArmModel, settings: PlanSettings,
                yaw_guess_rad=None) -> Context:
        if settings.dynamics_form != "implicit":
            raise PlanningError("two-arm models need the implicit dynamics form")
        if settings.hand_on_bar != "soft":
            raise PlanningError("two-arm models need --hand-on-bar soft: with the hands "
                                "pushing along the bar and no lateral drift a symmetric "
                                "plan did not converge in 3000 iterations")
        if settings.start_yaw_rad is not None or settings.start_flare_deg is not None:
            raise PlanningError("two-arm models set the grip with --grip, not a start yaw "
                                "or flare")
        check_settings(settings, arm)
        leads = {0: start_lead_side(arm, settings.exercise), -1: lead_side(subject)}
        ctx = Context(subject, arm, settings, plan_weights(subject, arm, settings),
                      yaw_guess_rad=yaw_guess_rad,
                      holds_pose=lambda joint, knot: (joint.startswith(leads[knot])
                                                      or not subject.asymmetric))
        if settings.grip_choice != "free":
            # A grip the other arm cannot meet is refused here, not after minutes of IPOPT.
            width = float(settings.grip_choice) / 100.0 * subject.biacromial_m
            guess_q = _guess(arm, settings, yaw_guess_rad)[0][:, :arm.nq]
            check_bar_reach(arm, settings.exercise, self.bounds(ctx)[0], width, guess_q,
                            float(settings.grip_choice), leads)
        return ctx

    def bounds(self, ctx: Context) -> tuple:
        return state_bounds(ctx.arm, ctx.settings, None, ctx.holds_pose)

    def guess(self, ctx: Context, warm_start) -> tuple:
        if warm_start is None:
            made = GUESS_FROM_ONE_ARM and one_arm_guess(
                ctx.arm, ctx.settings, lead_side(ctx.subject),
                lambda q, w: _contact_tau(ctx.arm, q, w), FORCE_ROWS, ctx.yaw_guess_rad)
            return made or _guess(ctx.arm, ctx.settings, ctx.yaw_guess_rad)
        return warm_start_guess(ctx.arm, warm_start, ctx.settings.intervals + 1,
                                ctx.settings.exercise.torso_to_world())

    def report(self, ctx: Context, solution, ocp, timings: dict) -> Plan:
        return _to_plan(ctx.arm, ctx.settings, ctx.weights, solution, ocp, timings)


TWO_ARMS = TwoArms()


def _guess(arm, settings, yaw_guess_rad=None):
    """Both arms as the one-arm study guess; the start yaw that gives the set grip, or,
    when the grip is free, the multi-start's yaw guess (the narrow grip first). The bar
    starts held still: each hand carries half its weight and the torques hold the arms
    and bar against gravity (a guess the bar's dynamics accept, unlike zero forces)."""
    knots = settings.intervals + 1
    yaw = yaw_guess_rad or 0.0
    if settings.grip_choice != "free":
        one = ArmModel.build(arm.subject.side("right"), arm.layout.arm_model, arm.inertia,
                             settings.exercise)
        yaw = guess_yaw(one, float(settings.grip_choice), settings.exercise, yaw_guess_rad,
                        arm.subject.asymmetric)
    q = np.linspace(start_pose(arm, settings.exercise, yaw),
                    end_pose(arm, settings.exercise, yaw / 2), knots)
    x = np.hstack([q, np.zeros_like(q)])
    return (x, *_static_hold(arm, q))


def _static_hold(arm, q, load_kg=None) -> tuple[np.ndarray, np.ndarray]:
    """Joint torques and hand forces (knots x joints, knots x 6) that hold the arms and the
    bar (`load_kg`, default the subject's) still at each pose in q, the bar's weight split
    evenly between the hands (gravity as the arm feels it, in the torso frame)."""
    gravity = np.asarray(arm.pin_model.gravity.linear, float)
    load_kg = arm.subject.bar_load_kg if load_kg is None else load_kg
    share = 0.5 * load_kg * gravity[list(FORCE_ROWS)]
    w = np.tile(share, (len(q), 2))
    hold = lambda qk, wk: arm.gravity_torques(qk) - _contact_tau(arm, qk, wk)
    return np.array([hold(qk, wk) for qk, wk in zip(q, w)]), w


def warm_start_guess(arm, warm: Plan, knots: int, to_world: np.ndarray):
    """A two-arm plan's trajectory and hand forces as the initial guess (on `knots`), for
    the same exercise (`to_world`: its torso-to-world rotation)."""
    forces = torso_hand_forces(warm.bar["hand_forces_N"], to_world)
    return (*trajectory_guess(arm, warm, knots), quantities.resample(forces, knots))


def torso_hand_forces(world_forces, to_world: np.ndarray) -> np.ndarray:
    """A plan's `bar.hand_forces_N` (world axes; knots x 6) as the NLP's hand-force
    variables (torso axes). Plans written before the hands could push along the bar hold
    4 numbers per knot (torso x, z): their along-bar force was zero."""
    f = np.asarray(world_forces, float)
    if f.shape[1] == 4:
        return np.insert(f, [1, 3], 0.0, axis=1)
    # Rows are vectors: world = torso R^T, so torso = world R.
    return np.hstack([f[:, :3] @ to_world, f[:, 3:] @ to_world])


def _grip_bounds(ctx) -> tuple:
    """Bounds of the hand separation (m) at the start: the set grip, or the free-grip range."""
    width, settings = lambda pct: pct / 100.0 * ctx.arm.subject.biacromial_m, ctx.settings
    if settings.grip_choice != "free":
        return (width(float(settings.grip_choice)),) * 2
    if settings.grip_range_pct:
        return tuple(width(p) for p in settings.grip_range_pct)
    return (0.0, np.inf)


def _drift(ctx) -> float:
    """How far (m) the bar's centre may drift sideways: the study's soft band, or none."""
    return BAR_TOLERANCE_M if ctx.settings.hand_on_bar == "soft" else 0.0


# --- report -------------------------------------------------------------------------

def _contact_tau(arm, q, w_row) -> np.ndarray:
    W = _hand_wrench_values(w_row)
    return sum(J.T @ W[:, i] for i, J in enumerate(arm.hand_jacobians(q)))


def _to_plan(arm, settings, weights, solution, ocp, timings) -> Plan:
    q = solution.x[:, :arm.nq]
    w, w_mid = ocp.wrench_values(solution), ocp.wrench_values(solution, midpoint=True)
    to_world = settings.exercise.torso_to_world()
    hands = {h: arm.hand_positions(q, h) @ to_world.T for h in arm.layout.hands}
    right, left = hands["right_hand"], hands["left_hand"]
    width = float(left[0, 1] - right[0, 1])
    grip_pct = 100.0 * width / arm.subject.biacromial_m
    yaw, chain = arm.chain_index("right_shoulder_yaw"), ClosedChain(arm, arm.subject.bar_load_kg)
    # The NLP's hand wrenches (knot, midpoint, knot) for collocation; re-simulation: the chain's.
    hand_torque = lambda q, k, s: _contact_tau(arm, q, _quadratic(w[k], w_mid[k], w[k + 1], s))
    result = solution_plan(
        arm, settings, weights, solution, ocp, timings, 0.5 * (right + left), hand_torque,
        resimulation_dynamics=chain.accelerations, grip_width_cm=100.0 * width,
        yaw_start_deg=math.degrees(q[0, yaw]), yaw_end_deg=math.degrees(q[-1, yaw]),
        grip_width_pct=grip_pct, bound_flags=grip_flags(settings, grip_pct, None),
        bar=_bar_report(arm, hands, w, to_world, arm.hand_positions(q, "left_hand")
                        - arm.hand_positions(q, "right_hand")))
    result.bar["tilt"] = tilt_report(result.bar["hands_m"], result.time_s, arm.subject.bar_load_kg)
    sticking = result.strength["sticking"]["knot"]
    result.flare = {}
    for side, sign in (("right", -1.0), ("left", 1.0)):
        upper = arm.joint_origins(q, f"{side}_elbow") - arm.joint_origins(q, f"{side}_shoulder_pitch")
        result.flare[side] = quantities.flare_report(quantities.flare_deg(upper, sign), sticking)
    return result


def _bar_report(arm, hands: dict, w: np.ndarray, to_world, right_to_left) -> dict:
    """Hand positions and the forces the bar puts on each hand (world axes), each hand's
    push along the bar (positive outward) and its share of the bar's weight. `w`: the
    NLP's hand forces (torso axes); `right_to_left`: the torso-frame vector from the right
    hand to the left, per knot."""
    weight = arm.subject.bar_load_kg * GRAVITY_M_S2
    up = FORCE_ROWS.index(2)        # the bar pushes the hand down: the hand carries -F_z
    vertical = {side: -w[:, WRENCH_PER_HAND * i + up] for i, side in enumerate(SIDES)}
    share = {side: (100.0 * vertical[side] / weight).tolist() if weight > 0 else None
             for side in SIDES}
    return {"hands_m": {h: p.tolist() for h, p in hands.items()},
            "vertical_force_N": {s: f.tolist() for s, f in vertical.items()},
            "share_of_bar_weight_pct": share,
            "mean_share_pct": {s: (float(np.mean(v)) if v else None) for s, v in share.items()},
            "hand_forces_N": np.hstack([w[:, :3] @ to_world.T, w[:, 3:] @ to_world.T]).tolist(),
            "lateral_force_N": lateral_pushes(w, right_to_left),
            "hand_separation_m": np.linalg.norm(right_to_left, axis=1).tolist(),
            "note": "hand_forces_N: force of the bar on each hand in world axes (x towards "
                    "the lifter's feet, y to the lifter's left, z up): x, y, z of the right "
                    "hand then of the left, per knot; lateral_force_N: each hand's push on "
                    "the bar along it, positive outward (away from the other hand), "
                    "negative a squeeze; point contacts"}


def lateral_pushes(w: np.ndarray, right_to_left: np.ndarray) -> dict:
    """Each hand's push on the bar along the bar (N, positive outward), per knot. A hand
    pushes the bar with -F (F: the bar's force on it, torso axes, w's rows); outward is
    -u for the right hand and +u for the left (u: the unit vector right -> left hand)."""
    u = right_to_left / np.linalg.norm(right_to_left, axis=1, keepdims=True)
    right = np.sum(w[:, :3] * u, axis=1)            # (-F_right) . (-u)
    left = -np.sum(w[:, 3:] * u, axis=1)            # (-F_left) . u
    return {"right": right.tolist(), "left": left.tolist()}


def _quadratic(w0, wm, w1, s):
    """The wrench through its knot, midpoint and next-knot values at fraction s."""
    return (w0 * (1 - s) * (1 - 2 * s) + wm * 4 * s * (1 - s) + w1 * s * (2 * s - 1))
