"""Independent solves on forked workers (issue 15): the same plans, bit for bit, whatever
the number of workers; the NLP is built once, before the fork, and inherited."""
import os

import numpy as np
import pytest

from planner.inputs.settings import PlanSettings
from planner.inputs.subject import study_subject
from planner.solve import parallel
from planner.solve.curves import with_cost_curves
from planner.solve.multistart import plan


def test_run_all_keeps_the_order_and_raises_what_a_call_raised(monkeypatch):
    calls = [lambda i=i: (i, os.getpid()) for i in range(5)]
    for workers in (1, 2, 3):
        results = parallel.run_all(calls, workers)
        assert [r[0] for r in results] == list(range(5))
        # forked workers (a pool may hand two shares to one of them)
        assert 1 < len({r[1] for r in results}) <= workers or workers == 1
        assert results[0][1] == os.getpid()               # this process takes the first

    def boom():
        raise ValueError("a call's own error")
    with pytest.raises(ValueError, match="a call's own error"):
        parallel.run_all([lambda: 1, boom], 2)


def test_a_worker_does_not_fork_again(monkeypatch):
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    assert parallel.worker_count() == 2
    # neither a worker nor this process, while it does its own share, forks again
    counts = parallel.run_all([parallel.worker_count, parallel.worker_count], 2)
    assert counts == [1, 1]
    assert parallel.worker_count() == 2


def test_the_worker_count_follows_the_environment_and_the_idle_cores(monkeypatch):
    monkeypatch.setenv(parallel.WORKERS_ENV, "3")
    assert parallel.worker_count() == 3
    monkeypatch.delenv(parallel.WORKERS_ENV)
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.setattr(os, "getloadavg", lambda: (1.0, 1.0, 1.0))      # only us
    assert parallel.worker_count() == 2
    monkeypatch.setattr(os, "getloadavg", lambda: (7.0, 7.0, 7.0))      # a busy machine
    assert parallel.worker_count() == 1


def test_a_running_background_worker_takes_a_core(monkeypatch):
    """Forked a moment ago it is not in the load average yet: the idle core it took is not
    counted again (the grip curve solving beside the figures drawn ahead)."""
    import time
    monkeypatch.delenv(parallel.WORKERS_ENV, raising=False)
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.setattr(os, "getloadavg", lambda: (1.0, 1.0, 1.0))      # only us
    ahead = parallel.start_in_background([lambda: time.sleep(1.0)])
    assert ahead is not None
    assert parallel.worker_count() == 1
    assert ahead.result() == [None]
    assert parallel.worker_count() == 2


def _same_plan(a, b):
    assert a.objective == b.objective
    np.testing.assert_array_equal(a.q_rad, b.q_rad)
    np.testing.assert_array_equal(a.tau_Nm, b.tau_Nm)


@pytest.mark.parametrize("model", ["B"])
def test_multistart_gives_the_same_plan_on_one_or_two_workers(monkeypatch, model):
    settings = PlanSettings(model=model, intervals=40, inertia="study", refine=False, starts=3)
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    one = plan(study_subject(), settings)
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    two = plan(study_subject(), settings)
    _same_plan(one, two)
    untimed = [[{k: v for k, v in s.items() if k != "solve_s"} for s in p.solver["starts"]]
               for p in (one, two)]
    assert untimed[0] == untimed[1] and len(untimed[0]) == 3


def test_grip_and_flare_curves_are_the_same_on_one_or_two_workers(monkeypatch):
    """Model C: its grip and flare curves run side by side."""
    settings = PlanSettings(model="C", intervals=20, inertia="study", refine=False, starts=1)
    free = plan(study_subject(), settings)
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    one = with_cost_curves(free, study_subject(), settings)
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    two = with_cost_curves(free, study_subject(), settings)
    for a, b in ((one.grip_curve, two.grip_curve), (one.flare_curve, two.flare_curve)):
        assert _untimed(a) == _untimed(b)
    assert one.flare_curve is not None
    _same_plan(one, two)


def _untimed(curve):
    return {k: ([{f: v for f, v in p.items() if f != "solve_s"} for p in v] if k == "points"
                else v) for k, v in curve.items() if k != "solve_s"}


def test_figures_drawn_on_workers_are_the_same_bytes(monkeypatch):
    from cli.drawing import drawn
    result = plan(study_subject(), PlanSettings(model="B", intervals=20, inertia="study",
                                                refine=False, starts=1))
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    one, animation_one = drawn(result)
    monkeypatch.setenv(parallel.WORKERS_ENV, "3")
    three, animation_three = drawn(result)
    assert one == three and len(one) >= 5
    # (the animation holds meshcat's time-based uuids: its size, not its bytes, repeats)
    assert abs(len(animation_one) - len(animation_three)) < 100


def _free_grip_plan():
    return plan(study_subject(), PlanSettings(model="B", intervals=20, inertia="study",
                                              refine=False, starts=1))


def test_drawing_ahead_of_the_curves_serves_only_its_own_plan(monkeypatch):
    """cli.drawing.DrawingAhead: what a worker drew while the curves solved is used for
    the plan it was drawn from, and not for another (a curve point that beat the plan)."""
    import copy
    from cli.drawing import ANIMATION, DrawingAhead
    result = _free_grip_plan()
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    assert DrawingAhead(result, with_figures=False).future is None    # no idle core
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    ahead = DrawingAhead(result, with_figures=False)
    assert ahead.drawn_for(copy.copy(result)) == {}
    assert set(ahead.drawn_for(result)) == {ANIMATION}
    assert b"<html" in ahead.drawn_for(result)[ANIMATION].lower()


@pytest.mark.slow
def test_figures_drawn_ahead_of_the_curves_are_the_bytes_drawn_after(monkeypatch):
    """Every figure but the curves' is drawn ahead, and they are the bytes drawn here."""
    from cli.drawing import CURVE_FIGURES, DrawingAhead, drawn
    result = _free_grip_plan()
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    here, _ = drawn(result)
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    ahead = DrawingAhead(result)
    assert set(ahead.tasks) - {"animation.html"} == set(here) - set(CURVE_FIGURES)
    assert drawn(result, True, ahead)[0] == here


def test_study_figures_drawn_on_workers_are_the_same_bytes(monkeypatch):
    from cli.study import drawn
    from planner.solve import study
    tests = study.select_tests(study.study_tests(intervals=20), ["A2.1"])
    results, _ = study.run_study(tests)
    monkeypatch.setenv(parallel.WORKERS_ENV, "1")
    one = drawn(results)
    monkeypatch.setenv(parallel.WORKERS_ENV, "3")
    assert drawn(results) == one and len(one) == 2


def test_a_background_call_raises_here_and_a_plan_lift_that_ends_does_not_wait(monkeypatch):
    """parallel.start_in_background: a call's exception is raised by result(); a process
    that ends (an error while its curves solved) ends its worker instead of waiting."""
    import subprocess
    import sys
    monkeypatch.setenv(parallel.WORKERS_ENV, "2")
    failing = parallel.start_in_background([lambda: 1 / 0])
    with pytest.raises(ZeroDivisionError):
        failing.result()
    code = ("import time\nfrom planner.solve.parallel import start_in_background\n"
            "ahead = start_in_background([lambda: time.sleep(120)])\n"
            "assert ahead is not None\nraise SystemExit(3)\n")
    done = subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True,
                          env=dict(os.environ, **{parallel.WORKERS_ENV: "2"}))
    assert done.returncode == 3
