"""Why a two-arm (C2) max-load stops short (README, max-load): one max-load solve with
IPOPT's log, then what held the answer and how close the equality Jacobian is to losing
rank. A diagnosis, not a benchmark: nothing here is asserted.

    python benchmarks/diagnose_c2_max_load.py GRIP_PCT INTERVALS [option=value ...]

options: `max_iter=K` (stop IPOPT after K iterations: the Jacobian is then taken at that
iterate; 0 = at the guess), `free_last_level=1` (the bar-level rows of the last knot
unbounded for a symmetric lifter: they have no gradient at lockout), `rank=1` (print the 8 smallest singular values of the
equality Jacobian on its free columns, and the rows they live on), `reg=1e-3` (the
effort regularisation of planner.problems.load_decision), any other IPOPT option
(`mu_strategy=monotone`, `nlp_scaling_method=gradient-based`). Subject:
examples/loaded.yaml (`subject=NAME` for examples/NAME.yaml); one start, no refinement.
Measured 2026-12-19 (C2, 100 %, 100 intervals): see README, max-load.
"""
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import planner.problems.load_decision as load_decision      # noqa: E402
import planner.problems.two_arm as two_arm                  # noqa: E402
from cli.files import read_subject                           # noqa: E402
from planner.inputs.settings import PlanSettings             # noqa: E402
from planner.ocp import problem as ocp_problem               # noqa: E402
from planner.solve.max_load import max_load                  # noqa: E402
from profile_muscle import _number as _value                 # noqa: E402  an option's value


def _capture() -> dict:
    """Keep the last IPOPT call's inputs, result and problem (lam_x, lam_g are not in
    OcpSolution)."""
    captured, solve = {}, ocp_problem.OptimalControlProblem.solve

    def wrapped(self, *args, **kwargs):
        inner = self._solver

        class Recorder:
            def __call__(_, **given):
                result = inner(**given)
                captured.update(result=result, given=given, ocp=self, solver=inner)
                return result

            def stats(_):
                return inner.stats()

        self._solver = Recorder()
        try:
            return solve(self, *args, **kwargs)
        finally:
            self._solver = inner

    ocp_problem.OptimalControlProblem.solve = wrapped
    return captured


def row_names(ocp) -> np.ndarray:
    return np.array([f"{b.name}|knot {k}|row {r}" for b in ocp._constraints
                     for k in b.knots for r in range(b.width)], dtype=object)


def free_last_level() -> None:
    """The last knot's bar-level rows unbounded when both arms hold the end pose (a
    symmetric lifter: the held poses meet them; their gradient is zero at lockout)."""
    made = two_arm.constraint

    def constraint(name, rows, bounds, *args, **kwargs):
        if name == "bar level and square":
            def bounds(ctx):
                low = np.zeros((ctx.settings.intervals + 1, 2))
                high = low.copy()
                if not ctx.subject.asymmetric:
                    low[-1], high[-1] = -np.inf, np.inf
                return low.ravel(), high.ravel()
        return made(name, rows, bounds, *args, **kwargs)

    two_arm.constraint = constraint


def active_set(captured, intervals: int) -> None:
    r, given, ocp = captured["result"], captured["given"], captured["ocp"]
    lam_g, g = np.array(r["lam_g"]).ravel(), np.array(r["g"]).ravel()
    lbg, ubg = np.array(given["lbg"]).ravel(), np.array(given["ubg"]).ravel()
    offset = 0
    for block in ocp._constraints:
        n = len(block.knots) * block.width
        lam, val = lam_g[offset:offset + n], g[offset:offset + n]
        at = (np.abs(lam) > 1e-6) & ((np.abs(val - lbg[offset:offset + n]) < 1e-5)
                                     | (np.abs(val - ubg[offset:offset + n]) < 1e-5))
        print(f"  {block.name:40s} rows {n:5d}  max|multiplier| {np.abs(lam).max():.3g}"
              + ("" if block.equality else f"  active {int(at.sum())}"))
        offset += n
    x, lam_x = np.array(r["x"]).ravel(), np.array(r["lam_x"]).ravel()
    print("  global decisions:", x[ocp.block * (intervals + 1):],
          "bound multipliers:", lam_x[ocp.block * (intervals + 1):])


def smallest_singular_values(captured, at_guess: bool) -> None:
    r, given, solver = captured["result"], captured["given"], captured["solver"]
    lbx, ubx = np.array(given["lbx"]).ravel(), np.array(given["ubx"]).ravel()
    x = np.clip(np.array(given["x0"]).ravel(), lbx, ubx) if at_guess else np.array(r["x"]).ravel()
    jac = solver.get_function("nlp_jac_g")(x, given["p"])[1]
    rows, cols = jac.sparsity().get_triplet()
    J = sp.csr_matrix((np.array(jac.nonzeros()).ravel(), (rows, cols)), shape=jac.shape)
    lbg, ubg = np.array(given["lbg"]).ravel(), np.array(given["ubg"]).ravel()
    equal = lbg == ubg                  # IPOPT treats lb = ub rows as equalities
    Je = J[equal][:, lbx < ubx].tocsr()  # fixed variables are removed by IPOPT
    names = row_names(captured["ocp"])[equal]
    print(f"  equality Jacobian on free columns: {Je.shape}")
    norms = np.sqrt(np.asarray(Je.multiply(Je).sum(axis=1)).ravel())
    print("  rows with no gradient:", list(names[norms < 1e-12]))
    values, vectors = sla.eigsh((Je @ Je.T).tocsc(), k=8, sigma=-1e-9, which="LM")
    for i in np.argsort(values):
        top = np.argsort(-np.abs(vectors[:, i]))[:6]
        print(f"  sigma {np.sqrt(max(values[i], 0.0)):.3e} on " + ", ".join(
            f"{names[j]} ({vectors[j, i]:+.2f})" for j in top))


def main(argv) -> None:
    grip, intervals = float(argv[0]), int(argv[1])
    options = dict(a.split("=", 1) for a in argv[2:])
    subject = read_subject(REPO / "examples" / f"{options.pop('subject', 'loaded')}.yaml")
    want_rank = options.pop("rank", "0") == "1"
    if options.pop("free_last_level", "0") == "1":
        free_last_level()
    if "reg" in options:
        load_decision.REGULARISATION = float(options.pop("reg"))
    two_arm.IPOPT_TWO_ARM["ipopt.print_level"] = 5
    for key, text in options.items():
        two_arm.IPOPT_TWO_ARM[f"ipopt.{key}"] = _value(text)
    captured = _capture()
    settings = PlanSettings(model="C2", grip=grip, intervals=intervals, starts=1, refine=False)
    started = time.perf_counter()
    found = max_load(subject, settings)
    plan = found.plan
    print(f"C2 at {grip:g} %, N={intervals}: {found.max_load_kg:.2f} kg, "
          f"{plan.solver.get('status')}, {plan.solver.get('iterations')} iterations, "
          f"{time.perf_counter() - started:.1f} s; at strength: {found.limiting_joints}; "
          f"re-simulation {plan.max_resimulation_error:.3g}")
    capacity, tau = plan.strength.get("capacity_Nm") or {}, np.abs(np.asarray(plan.tau_Nm))
    print("  peak torque / strength:", {j: round(float(tau[:, i].max() / capacity[j]), 4)
                                        for i, j in enumerate(plan.joints) if j in capacity})
    active_set(captured, intervals)
    if want_rank:
        smallest_singular_values(captured, at_guess=options.get("max_iter") == "0")


if __name__ == "__main__":
    main(sys.argv[1:])
