"""Mesh refinement of plans that fail only the re-simulation check, resampled warm starts,
and the two-arm initial guess that holds the bar still."""
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from planner.inputs.settings import PlanSettings
from planner.solve.refine import refine as _refine, refined_intervals
from planner.solve.multistart import plan
from planner.problems.two_arm import _static_hold
from planner.model.arm import ArmModel
from planner.report.quantities import resample
from planner.inputs.subject import study_subject

from .conftest import EXAMPLES


def test_resample_keeps_the_ends_and_interpolates_linearly():
    series = np.column_stack([np.linspace(0.0, 1.0, 11), np.linspace(0.0, 1.0, 11) ** 2])
    fine = resample(series, 21)
    assert fine.shape == (21, 2)
    assert fine[0] == pytest.approx(series[0]) and fine[-1] == pytest.approx(series[-1])
    assert fine[1, 0] == pytest.approx(0.05)                        # linear column: exact
    assert fine[1, 1] == pytest.approx(0.5 * series[1, 1])          # between knots 0 and 1
    assert np.array_equal(resample(series, 11), series)              # same mesh: unchanged


def test_refined_intervals_follow_the_schemes_order():
    hs = PlanSettings(intervals=100, inertia="study", refine=False)
    # Hermite-Simpson: error ~ dt^4, so 4.15x the tolerance needs 1.43x the intervals,
    # 1.1x margin, rounded up to a multiple of 10.
    assert refined_intervals(hs, 4.15e-3, 1e-3) == 160
    assert refined_intervals(hs, 1e-1, 1e-3) == 200                 # at most twice
    assert refined_intervals(PlanSettings(intervals=20, scheme="trapezoidal", inertia="study", refine=False), 2e-2, 1e-2) == 40


def test_a_plan_failing_only_the_resimulation_check_is_refined_and_solved():
    """Model A on 20 intervals converges but its re-simulation error is 1.4e-2 (> 1e-3);
    the refined re-solve on 40 intervals (the most allowed, twice) meets it."""
    coarse = plan(study_subject(), PlanSettings(model="A", intervals=20, inertia="study", refine=False))
    assert coarse.status == "failed" and coarse.solver["success"]
    assert coarse.max_resimulation_error > coarse.resimulation_tolerance
    fine = plan(study_subject(), PlanSettings(model="A", intervals=20, refine=True, inertia="study"))
    assert fine.status == "solved"
    assert fine.settings["intervals"] == 40 and len(fine.time_s) == 41
    assert fine.max_resimulation_error < fine.resimulation_tolerance
    refinement = fine.solver["refinement"]
    assert refinement["from_intervals"] == 20 and refinement["to_intervals"] == 40
    assert refinement["kept"] == "refined"
    assert refinement["coarse_objective"] == pytest.approx(coarse.objective)
    # The same plan as a direct solve on 40 intervals.
    direct = plan(study_subject(), PlanSettings(model="A", intervals=40, inertia="study", refine=False))
    assert fine.objective == pytest.approx(direct.objective, rel=1e-6)


def test_a_refinement_that_still_fails_keeps_the_coarse_plan_and_says_so():
    """5 intervals: twice the mesh (10, 0.85) and twice that (20, 1.4e-2, the second and
    last step) both fail, so the answer stays 'failed', with every attempt reported."""
    result = plan(study_subject(), PlanSettings(model="A", intervals=5, refine=True, inertia="study"))
    assert result.status == "failed" and len(result.time_s) == 6
    refinement = result.solver["refinement"]
    assert refinement["kept"] == "original mesh" and refinement["to_intervals"] == 20
    assert [s["intervals"] for s in refinement["steps"]] == [10, 20]
    assert all(s["status"] == "failed" for s in refinement["steps"])
    assert refinement["fine_status"] == "failed"
    assert refinement["fine_max_resimulation_error"] > 1e-3


def test_a_refinement_that_fails_only_its_resimulation_is_refined_once_more():
    """10 intervals (0.85): the first step's cap, twice the mesh (20, 1.4e-2), is not
    enough; the second step, from that plan and its error, solves on 40."""
    result = plan(study_subject(), PlanSettings(model="A", intervals=10, refine=True, inertia="study"))
    assert result.status == "solved" and len(result.time_s) == 41
    refinement = result.solver["refinement"]
    assert refinement["kept"] == "refined" and refinement["to_intervals"] == 40
    assert [(s["intervals"], s["status"]) for s in refinement["steps"]] == [
        (20, "failed"), (40, "solved")]
    assert refinement["steps"][0]["max_resimulation_error"] > 1e-3 > result.max_resimulation_error


def test_cli_refines_by_default_and_not_with_no_refine(tmp_path):
    base = [sys.executable, "-m", "cli", str(EXAMPLES / "average.yaml"), "--model", "A",
            "--intervals", "20", "--no-figures"]
    run = subprocess.run(base + ["--out", str(tmp_path / "a")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "refined mesh    re-simulation error" in run.stdout and "N=40" in run.stdout
    run = subprocess.run(base + ["--no-refine", "--out", str(tmp_path / "b")],
                         capture_output=True, text=True)
    assert run.returncode == 1
    assert "re-simulation error" in run.stderr and "refined mesh" not in run.stderr


def test_two_arm_guess_holds_arms_and_bar_still():
    """The two-arm initial guess: each hand carries half the bar, and the torques with
    the hands' forces give zero joint acceleration at rest (forward dynamics, Pinocchio)."""
    subject = study_subject(bar_load_kg=40.0)
    arm = ArmModel.build(subject, "B2", "anatomical")
    q = np.array([[0.2, -0.3, 1.6] * 2, [0.5, 0.4, 0.9] * 2])
    u, w = _static_hold(arm, q)
    assert w[:, 2] + w[:, 5] == pytest.approx(np.full(2, -40.0 * 9.81))   # bar's weight, down
    assert not w[:, [1, 4]].any()        # no push along the bar at rest
    data = arm.pin_model.createData()
    for qk, uk, wk in zip(q, u, w):
        pin.computeJointJacobians(arm.pin_model, data, qk)
        pin.updateFramePlacements(arm.pin_model, data)
        contact = np.zeros(arm.nq)
        for i, hand in enumerate(arm.layout.hands):
            J = pin.getFrameJacobian(arm.pin_model, data, arm.pin_model.getFrameId(hand),
                                     pin.LOCAL_WORLD_ALIGNED)
            contact += J[:3].T @ wk[3 * i:3 * i + 3]
        a = pin.aba(arm.pin_model, data, qk, np.zeros(arm.nq), uk + contact)
        assert np.abs(a).max() < 1e-9


def _fake_plan(objective, status, resimulation_error=1e-5, success=True):
    return SimpleNamespace(objective=objective, status=status, warnings=[],
                           max_collocation_error=1e-12,
                           solver={"success": success, "solve_s": 1.0, "build_s": 2.0},
                           violations=[], max_resimulation_error=resimulation_error,
                           resimulation_tolerance=1e-3)


def test_refinement_is_tried_only_for_a_start_that_would_beat_the_best_solved_one():
    solved = _fake_plan(10.0, "solved")
    better_but_rough = _fake_plan(8.0, "failed", resimulation_error=4e-3)
    worse_and_rough = _fake_plan(12.0, "failed", resimulation_error=4e-3)
    not_converged = _fake_plan(7.0, "failed", resimulation_error=4e-3, success=False)
    calls = []

    def solve(result):
        def solve_one(subject, settings, warm):
            calls.append((settings.intervals, warm))
            return result
        return solve_one

    settings = PlanSettings(intervals=100, refine=True, inertia="study")
    # Nothing better to refine: the solved plan, untouched, and no solve.
    kept = _refine(None, settings, [solved, worse_and_rough, not_converged], solved,
                   solve(None))
    assert kept is solved and "refinement" not in solved.solver and not calls
    # The better start is re-solved from itself on 160 intervals; its finer plan wins.
    fine = _fake_plan(8.2, "solved")
    kept = _refine(None, settings, [solved, better_but_rough], solved, solve(fine))
    assert kept is fine and calls == [(160, better_but_rough)]
    assert fine.solver["refinement"]["kept"] == "refined"
    # A finer plan that fails: the best solved plan stays, saying what was tried.
    kept = _refine(None, settings, [solved, better_but_rough], solved,
                   solve(_fake_plan(8.2, "failed")))
    assert kept is solved and solved.solver["refinement"]["kept"] == "original mesh"
    # Failing something a finer mesh cannot mend too (a muscle plan's reserve): not tried.
    calls.clear()
    too_weak = _fake_plan(8.0, "failed", resimulation_error=4e-3)
    too_weak.warnings = ["re-simulation error 4.00e-03 exceeds 1e-03",
                         "reserve torque 3.10 N·m at elbow exceeds 1 N·m: the muscles "
                         "cannot make this lift alone"]
    fresh = _fake_plan(10.0, "solved")
    assert _refine(None, settings, [fresh, too_weak], fresh, solve(None)) is fresh
    assert not calls



def test_a_second_refinement_step_starts_from_the_first_and_is_the_last():
    """The muscle plan of validate's shoulder loads, as fakes: 3.27e-2 on 100 intervals asks
    for 2.6x, the cap gives 200 (1.21e-3, only its re-simulation fails), and the second
    step re-solves from that plan on 240; a third is never tried."""
    coarse = _fake_plan(3.3553, "failed", resimulation_error=3.27e-2)
    first = _fake_plan(3.3554, "failed", resimulation_error=1.21e-3)
    second = _fake_plan(3.3554, "failed", resimulation_error=1.05e-3)
    answers, calls = [first, second], []

    def solve_one(subject, settings, warm):
        calls.append((settings.intervals, warm))
        return answers[len(calls) - 1]

    settings = PlanSettings(intervals=100, refine=True, inertia="study")
    kept = _refine(None, settings, [coarse], coarse, solve_one)
    assert calls == [(200, coarse), (240, first)]
    assert kept is coarse and coarse.solver["refinement"]["kept"] == "original mesh"
    steps = coarse.solver["refinement"]["steps"]
    assert [s["intervals"] for s in steps] == [200, 240]
    assert steps[-1]["max_resimulation_error"] == pytest.approx(1.05e-3)
    # A first step that fails something else (here its collocation): no second step.
    calls.clear()
    rough = _fake_plan(3.3554, "failed", resimulation_error=1.21e-3)
    rough.max_collocation_error = 1e-3
    answers[0] = rough
    coarse = _fake_plan(3.3553, "failed", resimulation_error=3.27e-2)
    _refine(None, settings, [coarse], coarse, solve_one)
    assert calls == [(200, coarse)]


def test_knot_sum_terms_are_rescaled_so_the_mesh_does_not_change_the_problem():
    """The formulation's smoothness / joint-speed / straight-path sums are over its 100
    intervals: on 200 the per-knot weights halve (speed, path) or double (smoothness),
    and a smooth trajectory's cost terms then agree between meshes."""
    from planner.problems.formulation import mesh_scaled_weights
    at_100, at_200 = mesh_scaled_weights(100, True), mesh_scaled_weights(200, True)
    assert at_100 == {"smoothness_weight": 0.1, "joint_speed_weight": 0.1, "straight_path_weight": 1.0}
    assert at_200["joint_speed_weight"] == pytest.approx(0.05)
    assert at_200["straight_path_weight"] == pytest.approx(0.5)
    assert at_200["smoothness_weight"] == pytest.approx(0.2)
    coarse = plan(study_subject(), PlanSettings(model="B", intervals=100, inertia="study", refine=False))
    fine = plan(study_subject(), PlanSettings(model="B", intervals=200, inertia="study", refine=False))
    assert coarse.status == fine.status == "solved"
    for term in ("torque", "smoothness", "joint_speed"):
        assert fine.cost_terms[term] == pytest.approx(coarse.cost_terms[term], rel=0.02), term


@pytest.mark.parametrize("scheme", ["hermite-simpson", "trapezoidal"])
def test_two_arm_initial_guess_meets_the_dynamics_and_the_bar_balance(scheme):
    """The guess as the NLP sees it (accelerations and hand forces packed at knots and
    midpoints by planner.ocp.numeric.extra_guess): inverse dynamics with the hands'
    forces holds at knots and midpoints, and the bar's Newton-Euler equations at the knots,
    so the solver starts from a bar held still instead of one in free fall. (At midpoints
    the averaged torques are not a static hold, so the bar balance is only approximate.)"""
    import casadi as ca
    from planner.ocp import numeric
    from planner.problems.kind import nlp_numbers
    from planner.problems.two_arm import TWO_ARMS, _guess, bimanual_problem
    subject = study_subject(bar_load_kg=40.0)
    settings = PlanSettings(model="B2", inertia="anatomical", grip=140.0, intervals=4,
                            scheme=scheme, refine=False)
    arm = ArmModel.build(subject, "B2", "anatomical", settings.exercise)
    ocp = bimanual_problem(arm.dynamics.topology, 4, scheme, 100).ocp
    parameters, _ = nlp_numbers(ocp, TWO_ARMS.context(subject, arm, settings))
    x, u, w = _guess(arm, settings)
    e = numeric.extra_guess(ocp, x, u, parameters, w)
    blocks = {b.name: b.expr for b in ocp._constraints}
    names = ["inverse dynamics at knots", "bar dynamics at knots"]
    if scheme == "hermite-simpson":
        names += ["inverse dynamics at midpoints"]
    residual = ca.Function("r", [ocp.X, ocp.U, ocp.E, *ocp._parameters.values()],
                           [blocks[n] for n in names])
    values = residual(x.T, u.T, e.T, *[np.atleast_1d(parameters[k]) for k in ocp._parameters])
    for name, value in zip(names, values):
        assert np.abs(np.array(value)).max() < 1e-9, name


def test_the_summary_names_a_failed_first_refinement_step():
    from cli.summary import refinement_line
    line = refinement_line({
        "reason": "re-simulation error 3.27e-02 on 100 intervals exceeds 1e-03",
        "from_intervals": 100, "to_intervals": 240, "fine_status": "solved",
        "fine_max_resimulation_error": 5.5e-4, "fine_solve_s": 135.7, "fine_build_s": 12.8,
        "steps": [{"intervals": 200, "status": "failed", "max_resimulation_error": 1.21e-3},
                  {"intervals": 240, "status": "solved", "max_resimulation_error": 5.5e-4}],
        "kept": "refined"})
    assert ("exceeds 1e-03; re-solved on 200 intervals: failed, re-simulation error 1.2e-03; "
            "re-solved on 240 intervals: solved, re-simulation error 5.5e-04") in line
