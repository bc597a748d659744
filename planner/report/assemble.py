"""The Plan of a solution: what every problem kind reports (trajectory, efforts, the bar
path's shape, the self-checks, strength use) and the reasons a plan must not be read as a
solution. A problem kind adds its own fields (grip, yaw, flags, bar forces)."""
from __future__ import annotations

import numpy as np

import urdf
from ..inputs import strength
from ..inputs.settings import WIDE_GRIP_RISK_PCT, PlanSettings
from . import checks, quantities
from .chest import chest_report
from .plan import Plan

CONSTRAINT_TOLERANCE = 1e-5      # m, N·m, rad: beyond this a plan is marked failed


def solution_plan(arm, settings: PlanSettings, weights, solution, ocp, timings, bar_path_m,
                  extra_torque=None, torque_of=None, resimulation_dynamics=None,
                  **fields) -> Plan:
    """The Plan of a solution, with what every model reports: the trajectory, efforts,
    the bar path's shape (`bar_path_m`, world axes), the self-checks (collocation,
    re-simulation, constraints; `extra_torque` and `torque_of` as in
    planner.report.checks: `torque_of(q, v, u)` the joint torques (chain order) of
    controls that are not torques) and the strength report. `resimulation_dynamics(q, v,
    tau)`: the accelerations the re-simulation integrates instead of the arm's ABA with
    `extra_torque` (two-arm plans: both arms and the bar as one closed chain, whose hand
    forces follow the state; planner.report.closed_chain). `fields` are the model's own
    (grip, yaw, flags, ...)."""
    dt = settings.duration / settings.intervals
    nq, joints = arm.nq, arm.joint_names
    q, v = solution.x[:, :nq], solution.x[:, nq:]
    errors = checks.collocation_errors(arm, ocp.transcription, solution.x, solution.u, dt,
                                       extra_torque, torque_of)
    gaps = checks.resimulation_errors(
        arm, solution.x, solution.u, dt, torque_of=torque_of,
        extra_torque=extra_torque if resimulation_dynamics is None else None,
        forward_dynamics=resimulation_dynamics)
    tolerance = ocp.transcription.resimulation_tolerance
    violations = ocp.violations(solution, dt)
    tau = arm.to_study(solution.u if torque_of is None else
                       np.array([torque_of(s[:nq], s[nq:], u) for s, u in zip(solution.x, solution.u)]))
    time_s = np.linspace(0.0, settings.duration, settings.intervals + 1)
    deviation = quantities.path_deviation(bar_path_m)
    return Plan(
        subject=arm.subject.to_dict(), model=arm.model_name, inertia=arm.inertia,
        settings=settings.to_dict(), joints=joints,
        weights=dict(zip(joints, map(float, weights))), time_s=time_s,
        q_rad=arm.to_study(q), v_rad_s=arm.to_study(v), tau_Nm=tau, hand_path_m=bar_path_m,
        effort_Nms=quantities.efforts(tau, dt, joints),
        peak_torque_Nm=quantities.peak_torques(tau, joints),
        path_deviation_cm=100.0 * deviation, path_shape=quantities.path_shape(deviation),
        path_bows_towards=quantities.path_bows_towards(bar_path_m),
        skeleton_m=arm.skeleton(q) @ settings.exercise.torso_to_world().T,
        urdf_text=arm.urdf_text, collocation_errors=errors, resimulation_errors=gaps,
        resimulation_tolerance=tolerance, violations=violations,
        objective=solution.objective, cost_terms=solution.cost_terms,
        solver={"status": solution.status, "success": solution.success,
                "iterations": solution.iterations, "solve_s": solution.solve_s,
                "time_split_s": solution.time_split_s, **timings},
        warnings=plan_warnings(solution, errors, gaps, tolerance, violations,
                               arm.subject.bar_load_kg, dt,
                               "joint strength" if torque_of is None else "muscles"),
        strength=strength_report(arm, tau, time_s, bar_path_m[:, 2]),
        chest=chest_report(bar_path_m, settings.exercise, arm.inertia, arm.subject.chest_depth_m),
        **fields)


def strength_report(arm, tau_study: np.ndarray, time_s, bar_height_m) -> dict:
    """Torques (study order) against the arm's joint strength (planner.report.quantities)."""
    bound = ("joint strength" if strength.uses_strength_limits(arm.subject)
             else f"the study's {urdf.generator.EFFORT_LIMIT_NM:g} N·m")
    return quantities.strength_report(np.abs(tau_study), arm.capacity_Nm(), arm.joint_names,
                                      time_s, bar_height_m, bound)


def plan_warnings(solution, collocation_errors, resimulation_gaps, gap_tolerance,
                  violations, bar_load_kg: float = 0.0, dt: float = None,
                  strength_of: str = "joint strength") -> list:
    """Reasons the plan must not be read as a solution. IPOPT's 'acceptable' level can
    leave constraints off by up to 1e-2, so the constraints are checked here as well.
    A loaded plan that did not converge or broke a constraint may ask for more than
    `strength_of` (the subject's joint strength, or muscles) can give; one that fails only
    its re-simulation does not say that (a converged plan met every bound): its mesh does
    not resolve how fast the plan changes there, and the hint says where."""
    warnings = []
    worst = [v for v in violations if v[2] > CONSTRAINT_TOLERANCE]
    if worst:
        warnings.append("constraint violated: " + quantities.describe_violation(*worst[0]))
    if not solution.success:
        warnings.append(f"IPOPT did not converge: {solution.status}")
    infeasible = bool(warnings)
    if np.max(collocation_errors) > checks.COLLOCATION_TOLERANCE:
        warnings.append(f"collocation error {np.max(collocation_errors):.2e} exceeds "
                        f"{checks.COLLOCATION_TOLERANCE:.0e}")
    gaps = np.asarray(resimulation_gaps)
    if np.max(gaps) > gap_tolerance:
        warnings.append(f"re-simulation error {np.max(gaps):.2e} exceeds "
                        f"{gap_tolerance:.0e}")
        if not infeasible:
            warnings.append(mesh_hint(gaps, gap_tolerance, dt))
    if infeasible and bar_load_kg > 0:
        allows = "allow" if strength_of.endswith("s") else "allows"
        warnings.append(f"with a {bar_load_kg:g} kg bar the lift may be more than this "
                        f"subject's {strength_of} {allows}")
    return warnings


def mesh_hint(gaps: np.ndarray, tolerance: float, dt: float = None) -> str:
    """Where a converged plan's re-simulation fails, and what that means: the dynamics
    between the knots are not the collocated ones (controls or motion changing faster
    than the mesh resolves), not a lift beyond the subject's strength."""
    bad = np.flatnonzero(gaps > tolerance)
    where = (f"{len(bad)} of {len(gaps)} intervals, {bad[0]}-{bad[-1]}" if len(bad) > 1
             else f"interval {bad[0]}")
    if dt is not None:
        where += f", t = {bad[0] * dt:.2f}-{(bad[-1] + 1) * dt:.2f} s"
    return (f"re-simulation fails in {where}: the plan converged and met its bounds, but "
            "it changes faster there than the mesh resolves (more --intervals may help); "
            "this is not a sign of too little strength")


def grip_flags(settings: PlanSettings, grip_pct: float, start_yaw) -> list:
    """A free grip resting on its range's edge, or wider than the injury-risk guideline."""
    flags = []
    if settings.grip_choice == "free" and start_yaw is None and settings.grip_range_pct:
        for edge in settings.grip_range_pct:
            if abs(grip_pct - edge) < 0.05:
                flags.append(f"grip on the edge of its allowed range ({edge:g} % of "
                             "biacromial): see the grip cost curve")
    if settings.grip_choice == "free" and grip_pct > WIDE_GRIP_RISK_PCT + 0.05:
        flags.append(f"grip {grip_pct:.0f} % of biacromial is wider than "
                     f"{WIDE_GRIP_RISK_PCT:g} %, which Green & Comfort 2007 link to "
                     "shoulder-injury risk")
    return flags
