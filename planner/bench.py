"""The flat bench press of the formulation, on the generic collocation problem.

`plan(subject, settings)` is the library's main entry: build the subject's arm, take
the (cached) NLP of its problem shape, set the numbers, solve, and report a `Plan`.
"""
from __future__ import annotations

import functools
import logging
import math
import time
from dataclasses import dataclass, asdict, field, replace

import casadi as ca
import numpy as np

from . import plan as report
import urdf

import pinocchio as pin

from . import solver_cache, strength, terms
from .exercise import Exercise, flat_bench
from .model import ArmModel, dynamics_for, side_of
from .ocp import OptimalControlProblem
from .transcription import transcription

# Boundary poses come from the exercise (planner/exercises/flat-bench.yaml is the
# formulation's). The end yaw is always free; the start yaw is fixed or free depending
# on the grip setting.
YAW = "shoulder_yaw"
ROTATION = "shoulder_rotation"
SPATIAL_MODELS = ("B", "C")
# Free grips are held to grips lifters use: 1-2 x biacromial width is the range studied
# by "Effects of bench press technique variations on musculoskeletal shoulder loads",
# Front. Physiol. 2024, doi:10.3389/fphys.2024.1393235. Green & Comfort 2007 (Strength
# Cond. J. 29(5):10-14) find grips over 1.5 x biacromial may raise shoulder-injury risk:
# plans wider than that are flagged.
FREE_GRIP_RANGE_PCT = (100.0, 200.0)
WIDE_GRIP_RISK_PCT = 150.0
# Yaw guesses of the default multi-start for free grips (the study's 0 first).
DEFAULT_STARTS = 3
SMOOTHNESS_WEIGHT = 0.1      # lambda_1
JOINT_SPEED_WEIGHT = 0.1     # lambda_2
BAR_TOLERANCE_M = 0.01       # the study's soft hand-on-bar band
# Weight of a protected joint (the study's values), others get 1.
PROTECTED_WEIGHT = {"planar": 10.0, "spatial": 5.0}
PART_JOINTS = {"shoulder": ("shoulder_yaw", "shoulder_pitch"), "elbow": ("elbow",)}
HAND_ON_BAR = ("soft", "exact")
MIN_INTERVALS, MAX_INTERVALS = 2, 2000
CONSTRAINT_TOLERANCE = 1e-5      # m, N·m, rad: beyond this a plan is marked failed
MAX_DURATION_S = 60.0


class PlanningError(ValueError):
    """A request the planner cannot pose (e.g. a grip the arm cannot reach)."""


@dataclass(frozen=True)
class PlanSettings:
    model: str = "B"
    grip: object = None              # 'free', a grip in % of biacromial, None = the exercise's
    start_yaw_rad: float | None = None   # fixes the start yaw directly (overrides grip)
    straight_path: bool = False
    hand_on_bar: str = "soft"
    inertia: str = "study"
    weights: tuple | None = None     # study joint order; None = from joint condition
    intervals: int = 100
    duration_s: float | None = None  # None = the exercise's duration
    scheme: str = "hermite-simpson"
    dynamics_form: str = "implicit"  # or 'explicit' (forward dynamics, as the study did)
    max_iterations: int = 3000       # IPOPT's limit (the study's)
    # Start value of the yaw in the initial guess when the start yaw is free (the
    # study's guess is 0); other values give the further starts of a multi-start.
    yaw_guess_rad: float | None = None
    exercise: Exercise = field(default_factory=flat_bench)
    # Free grips are bounded to this range (% of biacromial); None = unbounded (the study).
    grip_range_pct: tuple | None = FREE_GRIP_RANGE_PCT
    # Initial guesses tried when the start grip is free (3D models); the best is kept.
    starts: int = DEFAULT_STARTS
    # Start flare (deg, Model C): a fixed value, or None for free.
    start_flare_deg: float | None = None
    # A plan that converged but fails only the re-simulation check is re-solved once on
    # a finer mesh (see refined_intervals); off for the study and for cost-curve points.
    refine: bool = False

    @property
    def duration(self) -> float:
        return self.exercise.duration_s if self.duration_s is None else self.duration_s

    @property
    def grip_choice(self):
        """'free' or a grip in %: the setting, else the exercise's default grip."""
        if self.grip is not None:
            return self.grip
        return "free" if self.exercise.grip_pct is None else self.exercise.grip_pct

    def to_dict(self) -> dict:
        out = {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()
               if k != "exercise"}
        out.update(grip=self.grip_choice, duration_s=self.duration,
                   exercise=self.exercise.to_dict())
        return out


def default_weights(subject, arm: ArmModel) -> tuple:
    """Weights in study order: the study's protection weight on the joints whose side's
    condition asks for protection, else 1."""
    protect = PROTECTED_WEIGHT["planar" if arm.layout.planar else "spatial"]

    def protected(joint):
        parts = subject.side(side_of(joint, arm.layout)).protected_joints()
        return any(urdf.unsided(joint) in PART_JOINTS[part] for part in parts)

    return tuple(protect if protected(joint) else 1.0 for joint in arm.joint_names)


def posed_joints(arm: ArmModel, pose: dict) -> list:
    """(chain index, name, value) of every joint a pose sets; both arms of a two-arm model
    take the pose of their unsided name."""
    return [(j, name, pose[urdf.unsided(name)]) for j, name in enumerate(arm.chain_names)
            if urdf.unsided(name) in pose]


# --- the NLP of one problem shape, built once ---------------------------------------

class BenchProblem:
    """Flat-bench terms on a collocation problem; numbers come in at solve time."""

    def __init__(self, dynamics, planar: bool, intervals: int, scheme: str,
                 form: str = "implicit", max_iterations: int = 3000, use_cache: bool = True):
        self.planar = planar
        ocp = self.ocp = OptimalControlProblem(dynamics, intervals, scheme, form,
                                               max_iterations=max_iterations)
        N = ocp.N
        horizontal = add_formulation_objective(ocp, ocp.hand_at)
        ocp.add_constraint("hand not behind head",
                           {k: ca.dot(ocp.hand(k), horizontal) for k in range(N + 1)}, unit="m")
        elbow = dynamics.topology.joint_names.index("elbow")
        ocp.add_constraint("elbow above floor",
                           {k: ocp.joint_position(k, elbow)[2] for k in range(N + 1)}, unit="m")
        if not planar:
            ocp.add_constraint("hand on bar", {k: ocp.hand(k)[1] - ocp.hand(0)[1]
                                               for k in range(1, N + 1)}, unit="m")
            # The grip: the start lateral hand position, bounded (free grip) or fixed.
            ocp.add_constraint("start grip", {0: ocp.hand(0)[1]}, unit="m")
        if ROTATION in dynamics.topology.joint_names:
            shoulder = dynamics.topology.joint_names.index("shoulder_pitch")
            upper_arm = ocp.joint_position(0, elbow) - ocp.joint_position(0, shoulder)
            ocp.add_constraint("start flare", {0: flare_expr(upper_arm)}, unit="rad")
        self.key = solver_cache.problem_key((dynamics.topology, planar, intervals, scheme, form,
                                             max_iterations))   # = problem_shape(...)
        start = time.perf_counter()
        loaded = solver_cache.load(self.key, ocp.ipopt_options) if use_cache else None
        if loaded:
            ocp.use_compiled(*loaded, load_s=time.perf_counter() - start)
        else:
            ocp.build()

    def compile(self, optimize: int = solver_cache.DEFAULT_OPTIMIZE):
        """Compile this problem's NLP into the solver cache (planner.solver_cache).
        Needs the in-process build: a solver loaded from the cache has no symbols."""
        if self.ocp.compiled:
            raise solver_cache.CacheError("this problem was loaded from the cache already")
        return solver_cache.compile_problem(self.key, self.ocp._solver, self.ocp._cost_function,
                                            optimize)


def add_formulation_objective(ocp, bar_point) -> ca.SX:
    """The formulation's objective on `ocp`: weighted torque^2, torque smoothness, joint
    speed and the straight bar path of `bar_point(q)` in the side view. Returns the
    'horizontal_axis' parameter the 'not behind the head' constraint uses: for an
    inclined torso the world's horizontal is not the torso's x axis."""
    n = ocp.nq
    weights = ocp.parameter("torque_weights", n)
    smooth = ocp.parameter("smoothness_weight", 1)
    speed = ocp.parameter("joint_speed_weight", 1)
    straight = ocp.parameter("straight_path_weight", 1)
    # Straight-path reference end pose: joints flagged in `reference_from_start` take the
    # start knot's value (the formulation computes the end hand with the start yaw).
    q_end_ref = ocp.parameter("reference_end_q", n)
    from_start = ocp.parameter("reference_from_start", n)
    ocp.add_cost("torque", terms.torque_effort(ocp, weights))
    ocp.add_cost("smoothness", smooth * terms.torque_smoothness(ocp))
    ocp.add_cost("joint_speed", speed * terms.joint_speed(ocp))
    q_ref_end = from_start * ocp.q(0) + (1 - from_start) * q_end_ref
    ocp.add_cost("straight_path", straight * terms.straight_path(
        ocp, bar_point(ocp.q(0)), bar_point(q_ref_end), axes=(0, 2),
        point=lambda k: bar_point(ocp.q(k))))
    return ocp.parameter("horizontal_axis", 3)


def flare_expr(upper_arm):
    """Elbow flare (rad) of the right (-y) arm: the angle between the upper arm and the
    torso's long axis (+x, towards the feet) seen from above (in the bench plane):
    0 = elbow by the side, 90 deg = straight out sideways (see planner.plan.flare_deg)."""
    return ca.atan2(-upper_arm[1], upper_arm[0])


@functools.lru_cache(maxsize=16)
def bench_problem(topology, planar: bool, intervals: int, scheme: str,
                  form: str = "implicit", max_iterations: int = 3000) -> BenchProblem:
    return BenchProblem(dynamics_for(topology), planar, intervals, scheme, form, max_iterations)


# --- one plan -----------------------------------------------------------------------

# Progress of long runs (several starts, a refined re-solve, cost curves): the CLI shows
# it on stderr; a library user or a sweep sees nothing unless they configure logging.
log = logging.getLogger(__name__)


def plan(subject, settings: PlanSettings = PlanSettings(), warm_start=None) -> report.Plan:
    """The best plan over `settings.starts` initial guesses when the start grip is free
    (a 3D model), else the plan of the study's initial guess. Each start's objective,
    status and solve time are kept in `plan.solver['starts']`: speed targets are per start.
    `warm_start` (a Plan of the same subject and model) replaces the first initial guess,
    as cost curves do between neighbouring grips. With `settings.refine` a start that
    converged but failed only the re-simulation check is re-solved on a finer mesh when
    it would beat the best solved start (see _refine)."""
    solve_one = _solver_for(settings)
    guesses = _yaw_guesses(settings)
    plans = []
    for i, g in enumerate(guesses):
        plans.append(solve_one(subject, replace(settings, yaw_guess_rad=g),
                               warm_start if i == 0 else None))
        if len(guesses) > 1:
            log.info("start %d/%d: %s, objective %.4f (%.1f s)", i + 1, len(guesses),
                     plans[-1].status, plans[-1].objective, plans[-1].solver["solve_s"])
    solved = [p for p in plans if p.status == "solved"]
    best = min(solved, key=lambda p: p.objective) if solved else plans[0]
    if settings.refine:
        best = _refine(subject, settings, plans, best, solve_one)
    if len(plans) > 1:
        best.solver["starts"] = [
            {"yaw_guess_deg": math.degrees(g or 0.0), "status": p.status,
             "objective": p.objective, "iterations": p.solver["iterations"],
             "solve_s": p.solver["solve_s"], "grip_width_pct": p.grip_width_pct}
            for g, p in zip(guesses, plans)]
        best.solver["all_starts_solve_s"] = sum(p.solver["solve_s"] for p in plans)
        spread = [p.objective for p in solved]
        if spread and max(spread) - min(spread) > 1e-6 * max(1.0, abs(min(spread))):
            best.bound_flags.append(f"starts reached different optima (objectives "
                                    f"{min(spread):.4f}-{max(spread):.4f}); the best is kept")
    return best


def _solver_for(settings: PlanSettings):
    """One solve from one guess: (subject, settings, warm_start) -> Plan."""
    if settings.model in urdf.BIMANUAL:
        from .bimanual import plan_bimanual
        return plan_bimanual
    return plan_once


def _refine(subject, settings: PlanSettings, plans: list, best, solve_one):
    """`best`, or a better plan found by re-solving on a finer mesh the best converged
    plan whose only fault is its re-simulation error (when it beats `best`, or nothing
    was solved). A fast transient (a loaded or injured arm leaving the start pose
    quickly) can be too short for the mesh: the collocation holds at the knots but the
    motion between them is not what the dynamics give. What was tried is kept in
    `solver['refinement']` of the plan returned."""
    beat = best.objective if best.status == "solved" else math.inf
    candidates = [p for p in plans if p.solver["success"] and p.objective < beat
                  and all(v[2] <= CONSTRAINT_TOLERANCE for v in p.violations)
                  and p.max_collocation_error <= report.COLLOCATION_TOLERANCE
                  and p.max_resimulation_error > p.resimulation_tolerance]
    if not candidates:
        return best
    coarse = min(candidates, key=lambda p: p.objective)
    intervals = refined_intervals(settings, coarse.max_resimulation_error,
                                  coarse.resimulation_tolerance)
    if intervals <= settings.intervals:
        return best
    log.info("re-solving on %d intervals: re-simulation error %.2e on %d intervals "
             "exceeds %.0e", intervals, coarse.max_resimulation_error, settings.intervals,
             coarse.resimulation_tolerance)
    fine = solve_one(subject, replace(settings, intervals=intervals), coarse)
    # The coarse start already beat `best` on the same mesh; the finer plan solves the
    # same continuous problem (mesh_scaled_weights), so a solved one is kept.
    improved = fine.status == "solved"
    kept = fine if improved else (best if best.status == "solved" else coarse)
    kept.solver["refinement"] = {
        "reason": f"re-simulation error {coarse.max_resimulation_error:.2e} on "
                  f"{settings.intervals} intervals exceeds {coarse.resimulation_tolerance:.0e}"
                  + (f" (a start better than the best solved one, {beat:.4f})"
                     if beat < math.inf else ""),
        "from_intervals": settings.intervals, "to_intervals": intervals,
        "coarse_objective": coarse.objective, "fine_status": fine.status,
        "fine_objective": fine.objective,
        "fine_max_resimulation_error": fine.max_resimulation_error,
        "fine_warnings": list(fine.warnings), "fine_solve_s": fine.solver["solve_s"],
        "fine_build_s": fine.solver["build_s"], "kept": "refined" if improved else "original mesh"}
    return kept


# Refinement aims a little below the tolerance, and at most doubles the mesh (the NLP's
# size, build time and solve time grow with it).
REFINE_MARGIN, MAX_REFINE_FACTOR = 1.1, 2.0


def refined_intervals(settings: PlanSettings, error: float, tolerance: float) -> int:
    """The interval count expected to bring a re-simulation error down to the tolerance,
    with the scheme's error falling as dt**order: rounded up to a multiple of 10, but
    never more than twice the intervals (or MAX_INTERVALS)."""
    order = transcription(settings.scheme).order
    factor = REFINE_MARGIN * (error / tolerance) ** (1.0 / order)
    wanted = int(math.ceil(settings.intervals * max(factor, 1.0) / 10.0) * 10)
    return min(wanted, int(MAX_REFINE_FACTOR * settings.intervals), MAX_INTERVALS)


def _yaw_guesses(settings: PlanSettings) -> list:
    """The study's guess (yaw 0, or the set guess) first, then further spread guesses."""
    if settings.yaw_guess_rad is not None or settings.starts <= 1 \
            or not has_free_start_yaw(settings):
        return [settings.yaw_guess_rad]
    return [None] + start_yaw_guesses(settings.starts - 1, settings.exercise)


def plan_once(subject, settings: PlanSettings = PlanSettings(), warm_start=None) -> report.Plan:
    """One solve from one initial guess (the study's, or `warm_start`'s trajectory)."""
    t0 = time.perf_counter()
    arm = ArmModel.build(subject, settings.model, settings.inertia, settings.exercise)
    model_build_s = time.perf_counter() - t0
    check_settings(settings, arm)
    t0 = time.perf_counter()
    problem = bench_problem(*problem_shape(arm, settings))
    nlp_build_s = time.perf_counter() - t0
    weights = settings.weights or settings.exercise.weights or default_weights(subject, arm)
    start_yaw = resolve_start_yaw(arm, settings)
    _check_start_above_floor(settings, arm, start_yaw)
    check_load_holdable(arm, settings, start_yaw)
    solution = problem.ocp.solve(nlp_parameters(arm, settings, weights),
                                 *state_bounds(arm, settings, start_yaw),
                                 *(initial_guess(arm, settings, start_yaw) if warm_start is None
                                   else trajectory_guess(arm, warm_start, settings.intervals + 1)),
                                 _constraint_bounds(arm, settings, start_yaw))
    timings = {"build_s": model_build_s + nlp_build_s, "model_build_s": model_build_s,
               "nlp_build_s": nlp_build_s, "nlp_compiled": problem.ocp.compiled,
               "nlp_first_build_s": problem.ocp.build_s}
    return _to_plan(arm, settings, weights, solution, problem, timings, start_yaw)


class InfeasibleLoad(PlanningError):
    """The subject cannot even hold the load at the start pose: no plan exists."""


def check_load_holdable(arm: ArmModel, settings: PlanSettings, start_yaw) -> None:
    """At the start the bar is at rest, so every joint must at least hold it statically:
    if gravity alone needs more than a joint's strength at every start pose the grip
    allows, the lift is not feasible and the solver is not asked."""
    if not strength.uses_strength_limits(arm.subject):
        return
    tau_max = arm.limits()[3]
    if start_yaw is not None or YAW not in arm.chain_names:
        yaws = [start_yaw]
    else:                   # a free grip: the easiest start pose decides
        low, high = (limit[arm.chain_index(YAW)] for limit in arm.limits()[:2])
        yaws = np.linspace(low, high, 19)
    best = None
    for yaw in yaws:
        q = start_pose(arm, settings.exercise, yaw or 0.0)
        hold = np.abs(np.array(pin.computeGeneralizedGravity(arm.pin_model, arm._data, q)))
        ratio = hold / tau_max
        if best is None or ratio.max() < best[0].max():
            best = (ratio, hold)
    ratio, hold = best
    if ratio.max() > 1.0:
        j = int(np.argmax(ratio))
        name = arm.chain_names[j]
        raise InfeasibleLoad(
            f"not feasible: holding the {arm.subject.bar_load_kg:g} kg bar at the start pose "
            f"needs {hold[j]:.1f} N·m at {name}, {100 * ratio[j]:.0f} % of its strength "
            f"({tau_max[j]:.1f} N·m, {strength.capacity_source(arm.side_subject(name), urdf.unsided(name))}); "
            "lighten the bar, or give a measured strength with max_torque_Nm")


def has_free_start_yaw(settings: PlanSettings) -> bool:
    """Whether the start yaw (the grip) is a decision: only then do yaw guesses differ."""
    return ((settings.model in SPATIAL_MODELS or settings.model in urdf.BIMANUAL)
            and settings.grip_choice == "free" and settings.start_yaw_rad is None)


def problem_shape(arm: ArmModel, settings: PlanSettings) -> tuple:
    """Everything that makes one NLP differ from another (the rest are parameters)."""
    return (arm.dynamics.topology, arm.layout.planar, settings.intervals, settings.scheme,
            settings.dynamics_form, settings.max_iterations)


def start_yaw_guesses(k: int, exercise: Exercise | None = None) -> list[float]:
    """K yaw guesses spread evenly inside the yaw range (the formulation's 0-90 deg, or
    the exercise's), for multi-start."""
    low, high = (exercise.limits() if exercise else {}).get(
        YAW, urdf.generator.RANGE_OF_MOTION_RAD[YAW])
    return [low + (high - low) * (i + 1) / (k + 1) for i in range(k)]


def plan_until_solved(subject, settings: PlanSettings = PlanSettings(),
                      extra_starts: int = 4) -> report.Plan:
    """The study's initial guess first; if that plan fails, further yaw guesses until
    one is solved (for sweeps: one start per subject unless it fails). Returns the first
    solved plan, or, after refining the best attempt when `settings.refine`, the last
    failed one."""
    attempt = replace(settings, starts=1, refine=False)
    attempts = [plan(subject, attempt)]
    if attempts[-1].status != "solved" and has_free_start_yaw(settings):
        for guess in start_yaw_guesses(extra_starts, settings.exercise):
            attempts.append(plan(subject, replace(attempt, yaw_guess_rad=guess)))
            if attempts[-1].status == "solved":
                break
    result = attempts[-1]
    if result.status != "solved" and settings.refine:
        result = _refine(subject, settings, attempts, result, _solver_for(settings))
    return result


def check_settings(settings: PlanSettings, arm: ArmModel) -> None:
    if settings.hand_on_bar not in HAND_ON_BAR:
        raise PlanningError(f"hand_on_bar must be one of {', '.join(HAND_ON_BAR)}, "
                            f"got {settings.hand_on_bar!r}")
    if not MIN_INTERVALS <= settings.intervals <= MAX_INTERVALS:
        raise PlanningError(f"intervals must be {MIN_INTERVALS}-{MAX_INTERVALS}, "
                            f"got {settings.intervals}")
    if not (math.isfinite(settings.duration) and 0 < settings.duration <= MAX_DURATION_S):
        raise PlanningError(f"duration must be more than 0 and at most {MAX_DURATION_S:g} s, "
                            f"got {settings.duration} s")
    _check_poses_in_range(settings, arm)
    _check_reachable_in_time(settings, arm)
    weights = settings.weights or settings.exercise.weights
    if weights is not None:
        origin = "" if settings.weights else f" (from exercise '{settings.exercise.name}')"
        if len(weights) != arm.nq:
            raise PlanningError(f"Model {arm.model_name} needs {arm.nq} weights "
                                f"({', '.join(arm.joint_names)}), got {len(weights)}{origin}")
        if any(not (w > 0 and math.isfinite(w)) for w in weights):
            raise PlanningError(f"weights must be positive numbers, got {weights}{origin}")
    if arm.layout.planar and (settings.grip_choice not in ("free", 100, 100.0)
                              or settings.start_yaw_rad is not None):
        raise PlanningError(f"Model {arm.model_name} is planar: its grip is the shoulder "
                            "width (100 %); use Model B to set a grip")


def _check_reachable_in_time(settings: PlanSettings, arm: ArmModel) -> None:
    """A joint whose fixed travel exceeds its velocity limit times the duration cannot
    make the lift at all: say so before asking the solver."""
    v_max = arm.limits()[2]
    end = {j: value for j, _, value in posed_joints(arm, settings.exercise.end_pose_rad())}
    for j, name, start in posed_joints(arm, settings.exercise.start_pose_rad()):
        if j in end:
            travel = abs(end[j] - start)
            fastest = travel / v_max[j]
            if fastest >= settings.duration:
                raise PlanningError(
                    f"{name} must turn {math.degrees(travel):.1f} deg; at its velocity limit "
                    f"({v_max[j]:g} rad/s) that takes at least {fastest:.2f} s, "
                    f"so a {settings.duration:g} s lift is impossible")


def _check_start_above_floor(settings: PlanSettings, arm: ArmModel, start_yaw) -> None:
    floor = settings.exercise.elbow_floor_m
    if floor is None:
        return
    q = start_pose(arm, settings.exercise, start_yaw or 0.0)
    elbow_z = arm.frame_placements(q, "forearm")[0, 2, 3]
    if elbow_z < floor - 1e-9:
        raise PlanningError(f"exercise '{settings.exercise.name}': the start pose puts the elbow "
                            f"{100 * (floor - elbow_z):.1f} cm below the floor for this arm")


def _check_poses_in_range(settings: PlanSettings, arm: ArmModel) -> None:
    """The exercise's start and end poses must lie in the arm's (exercise's) joint ranges."""
    q_low, q_high = arm.limits()[:2]
    exercise = settings.exercise
    for label, pose in (("start", exercise.start_pose_rad()), ("end", exercise.end_pose_rad())):
        for j, name, value in posed_joints(arm, pose):
            if not q_low[j] - 1e-9 <= value <= q_high[j] + 1e-9:
                raise PlanningError(
                    f"exercise '{exercise.name}': the {label} pose puts {name} at "
                    f"{math.degrees(value):.1f} deg, outside its range "
                    f"{math.degrees(q_low[j]):.1f}..{math.degrees(q_high[j]):.1f} deg "
                    "(widen joint_limits_deg or change the pose)")


def resolve_start_yaw(arm: ArmModel, settings: PlanSettings):
    """The fixed start yaw (rad), or None when it is a decision of the plan."""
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
    return yaw_for_grip(arm, float(settings.grip_choice), settings.exercise)


def start_pose(arm: ArmModel, exercise: Exercise, yaw: float = 0.0) -> np.ndarray:
    """The exercise's start pose with this yaw (chain order); joints it does not set (the
    shoulder rotation) at 0."""
    return _full_pose(arm, exercise.start_pose_rad(), yaw)


def end_pose(arm: ArmModel, exercise: Exercise, yaw: float = 0.0) -> np.ndarray:
    return _full_pose(arm, exercise.end_pose_rad(), yaw)


def _full_pose(arm: ArmModel, pose: dict, yaw: float) -> np.ndarray:
    q = np.zeros(arm.nq)
    for j, _, value in posed_joints(arm, dict(pose, **{YAW: yaw})):
        q[j] = value
    return q


def grip_at_yaw(arm: ArmModel, yaw: float, exercise: Exercise | None = None) -> tuple[float, float]:
    """(cm, %) grip of the start pose with this yaw, from Pinocchio's kinematics."""
    lateral = arm.hand_positions(start_pose(arm, exercise or flat_bench(), yaw))[0, 1]
    return report.grip_width(lateral, arm.subject.biacromial_m)


def yaw_for_grip(arm: ArmModel, grip_pct: float, exercise: Exercise | None = None) -> float:
    """Start yaw that puts the hands at `grip_pct` of biacromial width (bisection: the
    lateral hand offset grows monotonically with the yaw over its range)."""
    low, high = arm.limits()[0][arm.chain_index(YAW)], arm.limits()[1][arm.chain_index(YAW)]
    narrowest, widest = grip_at_yaw(arm, low, exercise)[1], grip_at_yaw(arm, high, exercise)[1]
    if not narrowest <= grip_pct <= widest:
        hint = (" (a grip inside shoulder width needs a negative yaw, outside the "
                "formulation's range)" if grip_pct < narrowest else "")
        raise PlanningError(f"grip {grip_pct:g} % is not reachable by this arm at the start "
                            f"pose: possible {narrowest:.1f}-{widest:.1f} % of biacromial{hint}")
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if grip_at_yaw(arm, mid, exercise)[1] < grip_pct else (low, mid)
    return 0.5 * (low + high)


# The formulation's smoothness, joint-speed and straight-path terms are sums over the
# knots of its N = 100 intervals, not integrals. On another mesh (--intervals, a refined
# re-solve) their weights are rescaled so that the same continuous problem is solved:
# the mesh changes the resolution, not the balance between the terms.
FORMULATION_INTERVALS = 100


def mesh_scaled_weights(intervals: int, straight_path: bool) -> dict:
    """Weights of the knot-sum terms on `intervals` intervals (the formulation's at 100).
    sum |v_k|^2 and sum |path error|^2 grow as N; sum |u_k+1 - u_k|^2 falls as 1/N."""
    per_knot = FORMULATION_INTERVALS / intervals
    return {"smoothness_weight": SMOOTHNESS_WEIGHT / per_knot,
            "joint_speed_weight": JOINT_SPEED_WEIGHT * per_knot,
            "straight_path_weight": per_knot if straight_path else 0.0}


def nlp_parameters(arm: ArmModel, settings: PlanSettings, weights) -> dict:
    from_start = np.array([1.0 if urdf.unsided(name) in (YAW, ROTATION) else 0.0
                           for name in arm.chain_names])
    return {"model": arm.parameters,
            "dt": settings.duration / settings.intervals,
            "torque_weights": arm.from_study(np.asarray(weights, float)),
            **mesh_scaled_weights(settings.intervals, settings.straight_path),
            "reference_end_q": end_pose(arm, settings.exercise),
            "horizontal_axis": np.array(settings.exercise.horizontal_axis()),
            "reference_from_start": from_start}


def state_bounds(arm: ArmModel, settings: PlanSettings, start_yaw,
                 holds_pose=lambda joint: True):
    """Limits at every knot; the exercise's start and end poses on the joints for which
    `holds_pose(name)` (a two-arm model's other arm meets the bar instead)."""
    q_low, q_high, v_max, tau_max = arm.limits()
    knots = settings.intervals + 1
    x_low = np.tile(np.concatenate([q_low, -v_max]), (knots, 1))
    x_high = np.tile(np.concatenate([q_high, v_max]), (knots, 1))
    nq = arm.nq
    for knot, pose in ((0, settings.exercise.start_pose_rad()),
                       (-1, settings.exercise.end_pose_rad())):
        for j, name, value in posed_joints(arm, pose):
            if holds_pose(name):
                x_low[knot, j] = x_high[knot, j] = value
        x_low[knot, nq:] = x_high[knot, nq:] = 0.0          # at rest at both ends
    if start_yaw is not None:
        x_low[0, arm.chain_index(YAW)] = x_high[0, arm.chain_index(YAW)] = start_yaw
    u_high = np.tile(tau_max, (knots, 1))
    return (x_low, x_high), (-u_high, u_high)


def initial_guess(arm: ArmModel, settings: PlanSettings, start_yaw):
    """The study's initial guess (formulation, "Transcription and solver"): joints
    linear from start to end; the yaw from its start value to half of it, its start
    value being the fixed one, else `settings.yaw_guess_rad` (the study's: 0)."""
    knots = settings.intervals + 1
    exercise = settings.exercise
    q = np.linspace(start_pose(arm, exercise, start_yaw or 0.0), end_pose(arm, exercise, 0.0),
                    knots)
    if YAW in arm.chain_names:
        yaw = start_yaw if start_yaw is not None else (settings.yaw_guess_rad or 0.0)
        if start_yaw is None and settings.grip_choice != "free" and settings.yaw_guess_rad is None:
            yaw = yaw_for_grip(arm, float(settings.grip_choice), exercise)   # Model C
        q[:, arm.chain_index(YAW)] = np.linspace(yaw, yaw / 2.0, knots)
    if arm.layout.planar:
        pitch = arm.chain_index("shoulder_pitch")
        rising = knots // 2
        start, end = exercise.start_pose_rad(), exercise.end_pose_rad()
        q[:rising, pitch] = np.linspace(start["shoulder_pitch"], end["shoulder_pitch"], rising)
        q[rising:, pitch] = end["shoulder_pitch"]
    x = np.hstack([q, np.zeros_like(q)])
    return x, np.zeros((knots, arm.nq))


def trajectory_guess(arm: ArmModel, warm: report.Plan, knots: int):
    """A plan's own trajectory as the initial guess (chain order), resampled onto `knots`
    evenly spaced knots when its mesh differs (a refined re-solve starts from a coarser
    plan)."""
    q, v, tau = (report.resample(series, knots) for series in (warm.q_rad, warm.v_rad_s, warm.tau_Nm))
    return np.hstack([arm.from_study(q), arm.from_study(v)]), arm.from_study(tau)


def _constraint_bounds(arm: ArmModel, settings: PlanSettings, start_yaw) -> dict:
    band = BAR_TOLERANCE_M if settings.hand_on_bar == "soft" else 0.0
    if not settings.exercise.bar:              # dumbbells: each hand moves freely sideways
        band = np.inf
    floor = settings.exercise.elbow_floor_m
    flare = (-np.inf, np.inf)
    if settings.start_flare_deg is not None:
        flare = (math.radians(settings.start_flare_deg),) * 2
    return {"hand not behind head": (0.0, np.inf), "hand on bar": (-band, band),
            "elbow above floor": (-np.inf if floor is None else floor, np.inf),
            "start grip": start_grip_bounds(arm, settings, start_yaw), "start flare": flare}


def hand_y_for_grip(grip_pct: float, biacromial_m: float) -> float:
    """Lateral position (m) of the modelled (-y) hand for a grip in % of biacromial: the
    inverse of planner.plan.grip_width."""
    return 0.5 * biacromial_m * (1.0 - grip_pct / 100.0)


def start_grip_bounds(arm: ArmModel, settings: PlanSettings, start_yaw) -> tuple:
    """Bounds of the start lateral hand position: none when the yaw fixes the grip, the
    grip itself for Model C, else the free-grip range."""
    b = arm.subject.biacromial_m
    if start_yaw is not None:
        return (-np.inf, np.inf)
    if settings.grip_choice != "free":
        y = hand_y_for_grip(float(settings.grip_choice), b)
        return (y, y)
    if settings.grip_range_pct is None:
        return (-np.inf, np.inf)
    low, high = settings.grip_range_pct
    return (hand_y_for_grip(high, b), hand_y_for_grip(low, b))


def _to_plan(arm, settings, weights, solution, problem, timings, start_yaw) -> report.Plan:
    q = solution.x[:, :arm.nq]
    # Reported in the world (z up), so heights and 'horizontal' mean what they say for an
    # inclined or upright torso too; for the flat bench the world is the torso frame.
    hand = arm.hand_positions(q) @ settings.exercise.torso_to_world().T
    grip_cm, grip_pct = report.grip_width(hand[0, 1], arm.subject.biacromial_m)
    yaw = arm.chain_index(YAW) if YAW in arm.chain_names else None
    result = solution_plan(
        arm, settings, weights, solution, problem.ocp, timings, hand,
        yaw_start_deg=None if yaw is None else math.degrees(q[0, yaw]),
        yaw_end_deg=None if yaw is None else math.degrees(q[-1, yaw]),
        grip_width_cm=grip_cm, grip_width_pct=grip_pct,
        bound_flags=_bound_flags(arm, q, start_yaw_free=yaw is not None and start_yaw is None)
        + grip_flags(settings, grip_pct, start_yaw))
    if not arm.layout.planar:
        skeleton = arm.skeleton(q)
        result.flare = report.flare_report(report.flare_deg(skeleton[:, 1] - skeleton[:, 0]),
                                           result.strength["sticking"]["knot"])
    return result


def solution_plan(arm, settings: PlanSettings, weights, solution, ocp, timings, bar_path_m,
                  extra_torque=None, **fields) -> report.Plan:
    """The Plan of a solution, with what every model reports: the trajectory, efforts,
    the bar path's shape (`bar_path_m`, world axes), the self-checks (collocation,
    re-simulation, constraints; `extra_torque` as in planner.plan.collocation_errors)
    and the strength report. `fields` are the model's own (grip, yaw, flags, ...)."""
    dt = settings.duration / settings.intervals
    nq, joints = arm.nq, arm.joint_names
    q, v = solution.x[:, :nq], solution.x[:, nq:]
    errors = report.collocation_errors(arm, ocp.transcription, solution.x, solution.u, dt,
                                       extra_torque)
    gaps = report.resimulation_errors(arm, solution.x, solution.u, dt, extra_torque=extra_torque)
    tolerance = ocp.transcription.resimulation_tolerance
    violations = ocp.violations(solution, dt)
    tau = arm.to_study(solution.u)
    time_s = np.linspace(0.0, settings.duration, settings.intervals + 1)
    deviation = report.path_deviation(bar_path_m)
    return report.Plan(
        subject=arm.subject.to_dict(), model=arm.model_name, inertia=arm.inertia,
        settings=settings.to_dict(), joints=joints,
        weights=dict(zip(joints, map(float, weights))), time_s=time_s,
        q_rad=arm.to_study(q), v_rad_s=arm.to_study(v), tau_Nm=tau, hand_path_m=bar_path_m,
        effort_Nms=report.efforts(tau, dt, joints), peak_torque_Nm=report.peak_torques(tau, joints),
        path_deviation_cm=100.0 * deviation, path_shape=report.path_shape(deviation),
        path_bows_towards=report.path_bows_towards(bar_path_m),
        skeleton_m=arm.skeleton(q) @ settings.exercise.torso_to_world().T,
        urdf_text=arm.urdf_text, collocation_errors=errors, resimulation_errors=gaps,
        resimulation_tolerance=tolerance, violations=violations,
        objective=solution.objective, cost_terms=solution.cost_terms,
        solver={"status": solution.status, "success": solution.success,
                "iterations": solution.iterations, "solve_s": solution.solve_s,
                "time_split_s": solution.time_split_s, **timings},
        warnings=plan_warnings(solution, errors, gaps, tolerance, violations,
                               arm.subject.bar_load_kg),
        strength=strength_report(arm, tau, time_s, bar_path_m[:, 2]), **fields)


def strength_report(arm: ArmModel, tau_study: np.ndarray, time_s, bar_height_m) -> dict:
    """Torques (study order) against the arm's joint strength (planner.plan)."""
    bound = ("joint strength" if strength.uses_strength_limits(arm.subject)
             else f"the study's {urdf.generator.EFFORT_LIMIT_NM:g} N·m")
    return report.strength_report(np.abs(tau_study), arm.capacity_Nm(), arm.joint_names,
                                  time_s, bar_height_m, bound)


def plan_warnings(solution, collocation_errors, resimulation_gaps, gap_tolerance,
                   violations, bar_load_kg: float = 0.0) -> list:
    """Reasons the plan must not be read as a solution. IPOPT's 'acceptable' level can
    leave constraints off by up to 1e-2, so the constraints are checked here as well."""
    from .plan import describe_violation
    warnings = []
    worst = [v for v in violations if v[2] > CONSTRAINT_TOLERANCE]
    if worst:
        warnings.append("constraint violated: " + describe_violation(*worst[0]))
    if not solution.success:
        warnings.append(f"IPOPT did not converge: {solution.status}")
    if np.max(collocation_errors) > report.COLLOCATION_TOLERANCE:
        warnings.append(f"collocation error {np.max(collocation_errors):.2e} exceeds "
                        f"{report.COLLOCATION_TOLERANCE:.0e}")
    if np.max(resimulation_gaps) > gap_tolerance:
        warnings.append(f"re-simulation error {np.max(resimulation_gaps):.2e} exceeds "
                        f"{gap_tolerance:.0e}")
    if warnings and bar_load_kg > 0:
        warnings.append(f"with a {bar_load_kg:g} kg bar the lift may be more than this "
                        "subject's joint strength allows")
    return warnings


def grip_flags(settings: PlanSettings, grip_pct: float, start_yaw) -> list:
    """A free grip resting on its range's edge, or wider than the injury-risk guideline."""
    flags = []
    if settings.grip_choice == "free" and start_yaw is None and settings.grip_range_pct:
        for edge in settings.grip_range_pct:
            if abs(grip_pct - edge) < 0.05:
                flags.append(f"grip on the edge of its allowed range ({edge:g} % of "
                             "biacromial): see the grip cost curve")
    if settings.grip_choice == "free" and grip_pct > WIDE_GRIP_RISK_PCT + 0.05:
        flags.append(f"grip {grip_pct:.0f} % of biacromial is wider than 150 %, which "
                     "Green & Comfort 2007 link to shoulder-injury risk")
    return flags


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
