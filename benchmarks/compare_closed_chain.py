"""The two re-simulation checks of two-arm plans side by side: the old one (the hands'
forces replayed in time, J(q)^T w(t), no bar on the arms) and the closed chain's (both
arms and the bar integrated together, the hands' forces solved from the bar at every RK4
stage; planner.report.closed_chain). Per solved mesh: the plan's status, both checks'
largest gap and status, and the largest difference between the plan's hand forces at the
knots and the chain's. A comparison, not a benchmark: nothing here is asserted.

    python benchmarks/compare_closed_chain.py EXAMPLE MODEL [grip=PCT] [intervals=N]
        [max_load=1] [refine=1] [starts=N]
    python benchmarks/compare_closed_chain.py kept PATH.pkl     (a validate_lateral result)
    python benchmarks/compare_closed_chain.py lateral GRIP_PCT [refine=1] [out=PATH.pkl]
                                 (validate's C2 max-load at that grip, validate's settings)
    python benchmarks/compare_closed_chain.py refine KEPT.pkl OUT.pkl
    python benchmarks/compare_closed_chain.py recheck KEPT.pkl OUT.pkl   (no refinement)

`refine` takes up a kept validate_lateral result where validate's max-load would go on
after its first mesh: the kept plan's re-simulation redone with the closed chain, then
planner.solve.refine on it (the finer mesh that error asks for, warm-started from the
plan), kept as validate_lateral keeps a result. The first mesh's solve is not repeated:
the chain changes the check, not the NLP.

`kept` re-checks a kept plan from its plan.json numbers alone (knot states, torques and
forces): the closed chain needs no midpoint forces, so only its gap is shown there.
"""
import os
import pickle
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
os.environ.setdefault("PLAN_LIFT_WORKERS", "1")     # every solve in this process: captured

import planner.problems.two_arm as two_arm                    # noqa: E402
from cli.files import read_subject                            # noqa: E402
from planner.inputs.settings import PlanSettings              # noqa: E402
from planner.model.arm import ArmModel                        # noqa: E402
from planner.report import checks                             # noqa: E402
from planner.report.closed_chain import ClosedChain           # noqa: E402

ROWS = []


def _capture() -> None:
    made = two_arm._to_plan

    def to_plan(arm, settings, weights, solution, ocp, timings):
        plan = made(arm, settings, weights, solution, ocp, timings)
        x, u, dt = solution.x, solution.u, settings.duration / settings.intervals
        w, w_mid = ocp.wrench_values(solution), ocp.wrench_values(solution, midpoint=True)
        replay = lambda q, k, s: two_arm._contact_tau(
            arm, q, two_arm._quadratic(w[k], w_mid[k], w[k + 1], s))
        old = checks.resimulation_errors(arm, x, u, dt, extra_torque=replay)
        chain = ClosedChain(arm, arm.subject.bar_load_kg)
        ROWS.append({"intervals": settings.intervals, "load_kg": arm.subject.bar_load_kg,
                     "objective": plan.objective, "status": plan.status,
                     "ipopt": solution.status, "tolerance": plan.resimulation_tolerance,
                     "old": old, "new": np.asarray(plan.resimulation_errors),
                     "force_diff_N": np.abs(chain.hand_forces(x, u) - w).max(),
                     "force_scale_N": np.abs(w).max()})
        return plan

    two_arm._to_plan = to_plan


def _verdict(gaps, tolerance) -> str:
    bad = np.flatnonzero(gaps > tolerance)
    if not len(bad):
        return f"{gaps.max():.2e} passes"
    return (f"{gaps.max():.2e} fails ({len(bad)} intervals over {tolerance:.0e}, "
            f"{bad[0]}-{bad[-1]}; worst {int(gaps.argmax())})")


def report(row) -> None:
    print(f"  N={row['intervals']}, load {row['load_kg']:.3f} kg, objective "
          f"{row['objective']:.6f}, plan {row['status']} ({row['ipopt']})")
    print(f"    old re-simulation (forces replayed): {_verdict(row['old'], row['tolerance'])}")
    print(f"    new re-simulation (closed chain):    {_verdict(row['new'], row['tolerance'])}")
    print(f"    hand forces at the knots, chain - plan: max {row['force_diff_N']:.2e} N "
          f"(largest force {row['force_scale_N']:.1f} N)")


def kept(path: str) -> None:
    with open(path, "rb") as f:
        saved = pickle.load(f)
    p = saved["result"].plan
    subject = read_subject(str(REPO / "examples" / "loaded.yaml"))
    from dataclasses import replace
    held = replace(subject, bar_load_kg=float(p.subject["bar_load_kg"]))
    settings = PlanSettings(**{k: p.settings[k] for k in ("model", "inertia")})
    arm = ArmModel.build(held, settings.model, settings.inertia, settings.exercise)
    x = np.hstack([arm.from_study(p.q_rad), arm.from_study(p.v_rad_s)])
    u = arm.from_study(p.tau_Nm)
    w = two_arm.torso_hand_forces(p.bar["hand_forces_N"], settings.exercise.torso_to_world())
    dt = p.time_s[1] - p.time_s[0]
    chain = ClosedChain(arm, held.bar_load_kg)
    started = time.perf_counter()
    gaps = checks.resimulation_errors(arm, x, u, dt, forward_dynamics=chain.accelerations)
    print(f"{path}: grip {saved['grip']:g} %, N={len(x) - 1}, {held.bar_load_kg:.3f} kg, "
          f"plan {p.status}; its own re-simulation {p.max_resimulation_error:.2e}; closed "
          f"chain {_verdict(gaps, p.resimulation_tolerance)} ({time.perf_counter() - started:.1f} s); "
          f"hand forces chain - plan max {np.abs(chain.hand_forces(x, u) - w).max():.2e} N")


def _validation_settings(grip: float, refine: bool = True):
    from dataclasses import replace
    from planner.validate.conditions import ValidationSetup
    from planner.validate.quantities import FLAT, LateralBarForce
    setup = ValidationSetup(read_subject(str(REPO / "examples" / "loaded.yaml")),
                            actuation="torque")
    return setup.subject, replace(setup.settings(FLAT, grip, LateralBarForce.MODEL),
                                  refine=refine)


def refine_kept(path: str, out: str, refining: bool = True) -> None:
    import types
    from dataclasses import replace
    from planner.problems.max_load_two_arm import MAX_LOAD_TWO_ARMS
    from planner.report.assemble import plan_warnings
    from planner.solve import max_load as ml
    from planner.solve.multistart import solver_for
    from planner.solve.refine import refine
    with open(path, "rb") as f:
        saved = pickle.load(f)
    grip, p = saved["grip"], saved["result"].plan
    subject, settings = _validation_settings(grip)
    load = float(p.subject["bar_load_kg"])
    arm = ArmModel.build(replace(subject, bar_load_kg=load), settings.model,
                         settings.inertia, settings.exercise)
    x = np.hstack([arm.from_study(p.q_rad), arm.from_study(p.v_rad_s)])
    dt = p.time_s[1] - p.time_s[0]
    old = p.max_resimulation_error
    # A refinement kept with the plan was asked for by the old check's error: not this one's.
    p.solver.pop("refinement", None)
    p.resimulation_errors = checks.resimulation_errors(
        arm, x, arm.from_study(p.tau_Nm), dt,
        forward_dynamics=ClosedChain(arm, load).accelerations)
    solution = types.SimpleNamespace(success=p.solver["success"], status=p.solver["status"])
    p.warnings = plan_warnings(solution, p.collocation_errors, p.resimulation_errors,
                               p.resimulation_tolerance, p.violations, load, dt)
    print(f"{path}: {grip:g} %, {load:.3f} kg on {len(x) - 1} intervals; re-simulation "
          f"{old:.2e} (as kept) -> {p.max_resimulation_error:.2e} (closed chain); "
          f"{p.status}: {p.warnings}", flush=True)
    started = time.perf_counter()
    best = (refine(subject, settings, [p], p, solver_for(settings, MAX_LOAD_TWO_ARMS))
            if refining else p)
    wall = time.perf_counter() - started
    found = ml.MaxLoadResult(
        max_load_kg=float(best.subject["bar_load_kg"]), grip_width_pct=best.grip_width_pct,
        actuation="torque", limiting_muscles=[], limiting_joints=ml.limiting_joints(best),
        sticking=dict(best.strength["sticking"]), plan=best)
    print(f"  after refinement ({wall:.0f} s): {found.max_load_kg:.3f} kg, {best.status} on "
          f"{len(best.time_s) - 1} intervals, {best.solver.get('status')}, "
          f"{best.solver.get('iterations')} iterations, re-simulation "
          f"{best.max_resimulation_error:.2e}; refinement {best.solver.get('refinement')}")
    with open(out, "wb") as f:
        pickle.dump({"grip": grip, "result": found, "wall_s": saved["wall_s"] + wall}, f)


def lateral(grip: float, refine: bool, out: str | None) -> None:
    from planner.solve.max_load import max_load
    subject, settings = _validation_settings(grip, refine)
    _capture()
    started = time.perf_counter()
    found = max_load(subject, settings, grip=grip)
    print(f"validate's C2 max-load at {grip:g} % (refine {refine}): {found.max_load_kg:.3f} kg, "
          f"{found.plan.status}, wall {time.perf_counter() - started:.0f} s; every solve:")
    for row in ROWS:
        report(row)
    if out:                 # as benchmarks/validate_lateral.py keeps it, for its `table`
        with open(out, "wb") as f:
            pickle.dump({"grip": grip, "result": found,
                         "wall_s": time.perf_counter() - started}, f)


def main(argv) -> None:
    if argv[0] in ("refine", "recheck"):
        refine_kept(argv[1], argv[2], argv[0] == "refine")
        return
    if argv[0] == "kept":
        for path in argv[1:]:
            kept(path)
        return
    example, model = argv[0], argv[1]
    options = dict(a.split("=", 1) for a in argv[2:])
    if example == "lateral":
        lateral(float(model), options.get("refine") == "1", options.get("out"))
        return
    subject = read_subject(str(REPO / "examples" / f"{example}.yaml"))
    changes = {"model": model, "refine": options.get("refine") == "1"}
    if "grip" in options:
        changes["grip"] = float(options["grip"])
    for key in ("intervals", "starts"):
        if key in options:
            changes[key] = int(options[key])
    settings = PlanSettings(**changes)
    _capture()
    started = time.perf_counter()
    if options.get("max_load") == "1":
        from planner.solve.max_load import max_load
        found = max_load(subject, settings, grip=changes.get("grip"))
        final = found.plan
    else:
        from planner.solve.multistart import plan
        final = plan(subject, settings)
    print(f"{example} {model} {options}: final plan N={len(final.time_s) - 1}, objective "
          f"{final.objective:.6f}, {final.status}, wall {time.perf_counter() - started:.0f} s; "
          f"every solve:")
    for row in ROWS:
        report(row)


if __name__ == "__main__":
    main(sys.argv[1:])
