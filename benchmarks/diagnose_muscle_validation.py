"""Diagnostics behind benchmarks/results/2026-12-20-validate-muscle.md, section 3 (the muscle
validation's failed and unexplained rows). Subject examples/loaded.yaml, Model C, muscles.

    python benchmarks/diagnose_muscle_validation.py hold EXERCISE GRIP_PCT
        no solve: the heaviest bar the muscles hold still (activations in [0, 1], no reserve)
        along the straight guess from the chest start to the end pose (section 3.3)
    python benchmarks/diagnose_muscle_validation.py modes GRIP_PCT BAR_KG [INTERVALS]
        one sub-maximal flat-bench plan, no refinement: each interval's re-simulation gap
        per state, the mass matrix's diagonal and the linearised dynamics' largest
        eigenvalue per knot (section 3.1)
    python benchmarks/diagnose_muscle_validation.py levers GRIP_PCT [BAR_KG]
        a flat-bench max-load (no BAR_KG) or sub-maximal plan, refined as validate's: the
        sticking point, limiting muscles, and each muscle's activation, fibre length,
        force-length and levers there (sections 3.2, 3.4)

Solves are muscle-driven: run them under the shared lock (flock /tmp/plan-lift-muscle.lock).
"""
from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin
from scipy.optimize import lsq_linear

from cli.files import read_subject
from planner.inputs.exercise import builtin
from planner.model.arm import ArmModel
from planner.muscles import curves
from planner.problems.muscle_arm import muscle_arm
from planner.problems.poses import end_pose, start_for_grip, start_pose
from planner.validate.conditions import ValidationSetup

SUBJECT = Path(__file__).resolve().parents[1] / "examples" / "loaded.yaml"
np.set_printoptions(linewidth=220, suppress=True)   # one knot a line
SHOWN = ("TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA", "PECM1", "PECM2",
         "PECM3", "DELT1", "DELT2", "DELT3", "CORB", "SUPSP", "INFSP", "SUBSC")


def _arm(subject, exercise, load_kg):
    arm = ArmModel.build(replace(subject, bar_load_kg=load_kg), "C", "anatomical", exercise)
    return arm, muscle_arm(arm)


def hold_residual(arm, muscles, q) -> float:
    """Largest joint torque (N·m) that no activation in [0, 1] supplies to hold pose q."""
    n, v = len(muscles.names), np.zeros(arm.nq)
    passive = muscles.torques_Nm(np.zeros(n), q, v)
    per_activation = muscles.moment_arms_m(q).T * (
        muscles.forces_N(np.ones(n), q, v) - muscles.forces_N(np.zeros(n), q, v))
    need = arm.gravity_torques(q)
    a = lsq_linear(per_activation, need - passive, bounds=(0.0, 1.0)).x
    return float(np.abs(per_activation @ a + passive - need).max())


def hold(exercise_name: str, grip: float) -> None:
    subject, exercise = read_subject(str(SUBJECT)), builtin(exercise_name)
    arm, _ = _arm(subject, exercise, 0.0)
    yaw, rotation = start_for_grip(arm, grip, exercise)
    q0, q1 = start_pose(arm, exercise, yaw, rotation=rotation), end_pose(arm, exercise)
    print(f"{exercise_name} at {grip:g} %: chain {arm.chain_names}")
    for s in np.linspace(0.0, 1.0, 11):
        q = (1 - s) * q0 + s * q1
        low, high = 0.0, 200.0
        for _ in range(12):                       # bisection on the bar (kg)
            mid = 0.5 * (low + high)
            low, high = (mid, high) if hold_residual(*_arm(subject, exercise, mid), q) < 1e-6 \
                else (low, mid)
        print(f"  q = {np.round(np.degrees(q), 1)} deg: held still up to {low:.1f} kg")


def _plan(grip: float, load_kg, intervals: int = 100, refine: bool = True):
    subject = read_subject(str(SUBJECT))
    settings = replace(ValidationSetup(subject, "muscle", intervals).settings("flat-bench", grip),
                       refine=refine)
    if load_kg is None:
        from planner.solve.max_load import max_load
        found = max_load(subject, settings, grip=grip)
        print(f"max-load {found.max_load_kg:.2f} kg; limiting {found.limiting_muscles}")
        return found.plan
    from planner.solve.multistart import plan
    return plan(replace(subject, bar_load_kg=load_kg), settings)


def _rebuilt(p):
    from planner.inputs.subject import Subject
    arm, muscles = _arm(Subject.from_mapping(p.subject, "plan"), builtin(
        p.settings["exercise"]["name"]), p.subject["bar_load_kg"])
    n = len(muscles.names)
    x = np.hstack([arm.from_study(p.q_rad), arm.from_study(p.v_rad_s)])
    u = np.hstack([np.asarray(p.muscles["activation"]),
                   arm.from_study(np.asarray(p.muscles["reserve_Nm"]))])
    rate = lambda s, c: np.concatenate([s[arm.nq:], arm.forward_dynamics(   # noqa: E731
        s[:arm.nq], s[arm.nq:], muscles.torques_Nm(c[:n], s[:arm.nq], s[arm.nq:], c[n:]))])
    return arm, muscles, x, u, rate


def modes(grip: float, load_kg: float, intervals: int = 100) -> None:
    p = _plan(grip, load_kg, intervals, refine=False)
    arm, _, x, u, rate = _rebuilt(p)
    dt, nq, substeps = p.time_s[1], arm.nq, 10
    print(f"{p.status}, re-simulation {p.max_resimulation_error:.2e}; states: q then v of "
          f"{arm.chain_names}")
    data = arm.pin_model.createData()
    for k in range(len(x) - 1):
        state, h = x[k].copy(), dt / substeps
        for i in range(substeps):                 # RK4, controls linear in the interval
            c = lambda s: u[k] + (u[k + 1] - u[k]) * s          # noqa: E731
            s0, s1, s2 = i / substeps, (i + 0.5) / substeps, (i + 1) / substeps
            k1 = rate(state, c(s0))
            k2 = rate(state + h / 2 * k1, c(s1))
            k3 = rate(state + h / 2 * k2, c(s1))
            k4 = rate(state + h * k3, c(s2))
            state = state + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        mass = pin.crba(arm.pin_model, data, x[k, :nq])
        jac = np.column_stack([(rate(x[k] + e, u[k]) - rate(x[k] - e, u[k])) / 2e-6
                               for e in 1e-6 * np.eye(2 * nq)])
        lam = np.linalg.eigvals(jac)
        big = lam[np.argmax(np.abs(lam))]
        print(f"  {k:3d} t={p.time_s[k]:.2f} gap {np.round(state - x[k + 1], 5)} M_diag "
              f"{np.round(np.diag(mass), 4)} eig {big:.1f} |eig|*dt {abs(big) * dt:.2f}")


def levers(grip: float, load_kg=None) -> None:
    p = _plan(grip, load_kg)
    arm, muscles, x, u, _ = _rebuilt(p)
    stick, names = p.strength["sticking"], list(muscles.names)
    k, nq = stick["knot"], arm.nq
    q, v, a = x[k, :nq], x[k, nq:], u[k, :len(names)]
    print(f"{p.status}, N={len(p.time_s) - 1}; sticking {stick['joint']} t={stick['time_s']:.2f} "
          f"s, {stick['bar_height_cm']:.1f} cm up, {stick['muscle']}; q {np.round(np.degrees(q), 1)}")
    arms = muscles.moment_arms_m(q)
    lengths = np.asarray(muscles.functions.forces.fibres(q, v, muscles.model, muscles.paths,
                                                         muscles.props)[0]).ravel()
    print(f"  muscle   activation  l/l_opt  f_L   levers cm {arm.chain_names}")
    for m in SHOWN:
        i = names.index(m)
        print(f"  {m:8s} {a[i]:6.2f} {lengths[i]:8.2f} {float(curves.active_force_length(lengths[i])):5.2f}"
              f"   {np.round(100 * arms[i], 2)}")


if __name__ == "__main__":
    what, args = sys.argv[1], [float(a) for a in sys.argv[3 if sys.argv[1] == "hold" else 2:]]
    if what == "hold":
        hold(sys.argv[2], args[0])
    elif what == "modes":
        modes(args[0], args[1], int(args[2]) if len(args) > 2 else 100)
    else:
        levers(*args)
