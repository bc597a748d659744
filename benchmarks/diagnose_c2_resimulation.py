"""Where and why a two-arm (C2) max-load plan fails its re-simulation check: one max-load
solve (no refinement), then per interval the re-simulation gap split by state component
(which joint, angle or velocity), the torques' and hand forces' roughness there, and the
same re-simulation with the torques and hand forces held as the transcription sees them.
A diagnosis, not a benchmark: nothing here is asserted.

    python benchmarks/diagnose_c2_resimulation.py GRIP_PCT INTERVALS [save=PATH.npz]
        [subject=NAME] [refine=1]

`save` keeps the solution (x, u, hand forces at knots and midpoints, load) for a re-run
of the analysis without the solve (`load=PATH.npz`); `refine=1` then re-solves on the mesh
planner.solve.refine asks for, warm-started from the coarse plan, and analyses that too.
"""
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import planner.problems.two_arm as two_arm                    # noqa: E402
from cli.files import read_subject                            # noqa: E402
from planner.inputs.settings import PlanSettings              # noqa: E402
from planner.problems.kind import solve_once                  # noqa: E402
from planner.problems.max_load_two_arm import MAX_LOAD_TWO_ARMS  # noqa: E402
from planner.report import checks                             # noqa: E402
from planner.solve.refine import refined_intervals            # noqa: E402

CAPTURED = {}


def _capture() -> None:
    made = two_arm._to_plan

    def to_plan(arm, settings, weights, solution, ocp, timings):
        CAPTURED.update(arm=arm, x=solution.x, u=solution.u,
                        w=ocp.wrench_values(solution),
                        w_mid=ocp.wrench_values(solution, midpoint=True),
                        dt=settings.duration / settings.intervals)
        return made(arm, settings, weights, solution, ocp, timings)

    two_arm._to_plan = to_plan


def gaps_by_component(arm, x, u, w, w_mid, dt, substeps=10) -> np.ndarray:
    """The replayed-force re-simulation (the hands' forces given in time: the two-arm
    check before 2026-12-20, which this script diagnosed; the plan's own check is now the
    closed chain of planner.report.closed_chain), every state component's gap
    (intervals x 2 nq)."""
    hand_torque = lambda q, k, s: two_arm._contact_tau(
        arm, q, two_arm._quadratic(w[k], w_mid[k], w[k + 1], s))
    return checks.resimulation_errors(arm, x, u, dt, substeps, extra_torque=hand_torque,
                                      per_component=True)


def fastest_growth(arm, x, u, w) -> np.ndarray:
    """Per knot: the largest real part (1/s) of the eigenvalues of the arms' dynamics
    linearised in the state, with the knot's torques and hand forces held (as the
    re-simulation holds them: the forces are given in time, so J(q)^T w changes with q),
    by central differences of Pinocchio's ABA. A straight arm under a compressive hand
    force is an inverted pendulum: its growth rate times the interval says how much a
    local error is amplified within one interval."""
    nq, out, modes = arm.nq, [], []
    for xk, uk, wk in zip(x, u, w):
        def rate(state):
            q, v = state[:nq], state[nq:]
            tau = uk + two_arm._contact_tau(arm, q, wk)
            return np.concatenate([v, arm.forward_dynamics(q, v, tau)])
        step = 1e-6
        A = np.column_stack([(rate(xk + step * e) - rate(xk - step * e)) / (2 * step)
                             for e in np.eye(2 * nq)])
        values, vectors = np.linalg.eig(A)
        i = int(np.argmax(values.real))
        out.append(values[i].real)
        modes.append(np.abs(vectors[:nq, i]) / np.abs(vectors[:nq, i]).max())
    return np.array(out), np.array(modes)


def growth_with_the_bar_at_the_hand(arm, subject, load_kg, x, u, w) -> np.ndarray:
    """The same growth rate for the right arm alone as the one-arm model holds the bar
    (Model C, half the bar a point mass at the hand, moving with it): per knot, the
    torques that give the two-arm plan's right-arm acceleration on that model (RNEA),
    held while the state is perturbed. What the two-arm re-simulation leaves out is
    exactly that mass: its hand forces are given in time."""
    import pinocchio as pin
    from planner.model.arm import ArmModel
    one = ArmModel.build(replace(subject.side("right"), bar_load_kg=load_kg), "C",
                         arm.inertia, PlanSettings().exercise)   # the flat bench, as solved
    cols = [arm.chain_index(f"right_{n}") for n in one.chain_names]
    nq, n1, data, out = arm.nq, one.nq, one.pin_model.createData(), []
    for xk, uk, wk in zip(x, u, w):
        q, v = xk[:nq], xk[nq:]
        a = arm.forward_dynamics(q, v, uk + two_arm._contact_tau(arm, q, wk))[cols]
        tau = np.array(pin.rnea(one.pin_model, data, q[cols], v[cols], a))
        rate = lambda s: np.concatenate([s[n1:], one.forward_dynamics(s[:n1], s[n1:], tau)])
        xs, step = np.concatenate([q[cols], v[cols]]), 1e-6
        A = np.column_stack([(rate(xs + step * e) - rate(xs - step * e)) / (2 * step)
                             for e in np.eye(2 * n1)])
        out.append(np.linalg.eigvals(A).real.max())
    return np.array(out)


def analyse(c: dict, label: str) -> None:
    arm, x, u, w, w_mid, dt = (c[k] for k in ("arm", "x", "u", "w", "w_mid", "dt"))
    nq = arm.nq
    names = list(arm.chain_names)
    comp = [f"q {n}" for n in names] + [f"v {n}" for n in names]
    g = gaps_by_component(arm, x, u, w, w_mid, dt)
    per = g.max(axis=1)
    print(f"\n== {label}: N={len(x) - 1}, max replayed-force re-simulation gap {per.max():.3e} "
          f"(interval {int(per.argmax())}); intervals over 1e-3: "
          f"{np.flatnonzero(per > 1e-3).tolist()}")
    fine = gaps_by_component(arm, x, u, w, w_mid, dt, substeps=40).max(axis=1)
    print(f"  RK4 with 40 substeps instead of 10: max {fine.max():.3e} (the integrator "
          f"is {'not ' if abs(fine.max() - per.max()) < 0.01 * per.max() else ''}the cause)")
    for k in np.argsort(-per)[:8]:
        top = np.argsort(-g[k])[:3]
        # Roughness: how far the midpoint hand force departs from the knots' mean, and the
        # torque jump across the interval.
        w_dev = np.abs(w_mid[k] - 0.5 * (w[k] + w[k + 1])).max()
        du = np.abs(u[k + 1] - u[k])
        print(f"  interval {k:3d} (t {k * dt:.3f}-{(k + 1) * dt:.3f} s): gap {per[k]:.3e}; "
              + ", ".join(f"{comp[j]} {g[k, j]:.2e}" for j in top)
              + f"; |w_mid - mean(w_k, w_k+1)| {w_dev:.1f} N; largest torque jump "
              f"{du.max():.1f} N·m ({names[int(du.argmax())]})")
    # Where in the lift the gaps sit, by tenths.
    tenths = np.array_split(per, 10)
    print("  max gap per tenth of the lift: " + ", ".join(f"{t.max():.1e}" for t in tenths))
    # Chatter: the sign changes of the second difference of torques and hand forces.
    for what, values in (("torque", u), ("hand force", w)):
        d2 = np.diff(values, 2, axis=0)
        flips = (np.sign(d2[1:]) != np.sign(d2[:-1])).mean(axis=0)
        print(f"  {what}: share of knots where the 2nd difference flips sign, per "
              f"column: " + " ".join(f"{f:.2f}" for f in flips))
    growth, modes = fastest_growth(arm, x, u, w)
    tenth_growth = np.array_split(growth, 10)
    print(f"  fastest growth rate of the linearised arms (1/s), max per tenth: "
          + ", ".join(f"{t.max():.0f}" for t in tenth_growth)
          + f"; times the interval {dt:g} s, at most {growth.max() * dt:.2f} "
          f"(knot {int(growth.argmax())})")
    for k in (0, len(x) // 2, len(x) - 1):
        print(f"  fastest mode at knot {k} ({growth[k]:.0f}/s), joint angles' shares: "
              + ", ".join(f"{names[j]} {modes[k][j]:.2f}" for j in np.argsort(-modes[k])[:3]))
    if "subject" in c:
        held = growth_with_the_bar_at_the_hand(arm, c["subject"], c["load_kg"], x, u, w)
        print("  the right arm with half the bar as a point mass at its hand (one-arm "
              "Model C): fastest growth, max per tenth: "
              + ", ".join(f"{t.max():.0f}" for t in np.array_split(held, 10)) + " 1/s")
    wm_dev = np.abs(w_mid[:-1] - 0.5 * (w[:-1] + w[1:])).max(axis=1)
    print(f"  |w_mid - knot mean| per interval: median {np.median(wm_dev):.2f} N, max "
          f"{wm_dev.max():.1f} N at interval {int(wm_dev.argmax())}")


def main(argv) -> None:
    grip, intervals = float(argv[0]), int(argv[1])
    options = dict(a.split("=", 1) for a in argv[2:])
    subject = read_subject(REPO / "examples" / f"{options.get('subject', 'loaded')}.yaml")
    settings = PlanSettings(model="C2", grip=grip, intervals=intervals, starts=1, refine=False)
    _capture()
    if "load" in options:
        saved = np.load(options["load"])
        from planner.model.arm import ArmModel
        arm = ArmModel.build(replace(subject, bar_load_kg=float(saved["load_kg"])), "C2",
                             settings.inertia, settings.exercise)
        analyse({"arm": arm, **{k: saved[k] for k in ("x", "u", "w", "w_mid")},
                 "dt": float(saved["dt"]), "subject": subject,
                 "load_kg": float(saved["load_kg"])}, "saved")
        return
    started = time.perf_counter()
    plan = solve_once(MAX_LOAD_TWO_ARMS, subject, settings)
    load = float(plan.subject["bar_load_kg"])
    print(f"C2 max-load at {grip:g} %, N={intervals}: {load:.3f} kg, {plan.solver['status']}, "
          f"{plan.solver['iterations']} iterations, {time.perf_counter() - started:.1f} s; "
          f"re-simulation (closed chain) {plan.max_resimulation_error:.3e}; collocation "
          f"{plan.max_collocation_error:.2e}; warnings {plan.warnings}", flush=True)
    if "save" in options:
        np.savez(options["save"], load_kg=load, dt=CAPTURED["dt"],
                 **{k: CAPTURED[k] for k in ("x", "u", "w", "w_mid")})
    analyse(dict(CAPTURED, subject=subject, load_kg=load), "coarse")
    if options.get("refine") == "1":
        fine_n = refined_intervals(settings, plan.max_resimulation_error,
                                   plan.resimulation_tolerance)
        started = time.perf_counter()
        fine = solve_once(MAX_LOAD_TWO_ARMS, subject, replace(settings, intervals=fine_n), plan)
        print(f"\nrefined to {fine_n}: {float(fine.subject['bar_load_kg']):.3f} kg, "
              f"{fine.solver['status']}, {fine.solver['iterations']} iterations, "
              f"{time.perf_counter() - started:.1f} s; re-simulation "
              f"{fine.max_resimulation_error:.3e}; warnings {fine.warnings}", flush=True)
        if "save" in options:
            np.savez(options["save"].replace(".npz", f"-{fine_n}.npz"),
                     load_kg=float(fine.subject["bar_load_kg"]), dt=CAPTURED["dt"],
                     **{k: CAPTURED[k] for k in ("x", "u", "w", "w_mid")})
        analyse(dict(CAPTURED), "refined")


if __name__ == "__main__":
    main(sys.argv[1:])
