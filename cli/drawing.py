"""A plan's figures and animation, drawn on the idle cores: while its cost curves solve,
the figures that do not show the curves are drawn in a forked worker (DrawingAhead), and
the rest after the curves (drawn).

Profiled on case-elbow (one core, 845f507): the grip curve took 4.3 s of CPU and the
figures and animation 4.0 s, one after the other; only the curve figures need the curves.
The PNG bytes are the same whichever process draws them."""
from __future__ import annotations

import functools

# The figures drawn from the curves (planner.output.figures.plan_figure_makers): drawn
# only once the curves are solved.
CURVE_FIGURES = ("grip_curve", "flare_curve")
ANIMATION = "animation.html"


class DrawingAhead:
    """The figures of `plan` that show no cost curve, and its animation, drawn in a forked
    worker while this process solves the curves (planner.solve.parallel.start_in_background).
    Used only if the curves leave the plan as it was: a curve point that beats the plan
    gives another plan (planner.solve.curves._adopt_better_point), drawn anew."""

    def __init__(self, plan, with_figures: bool = True):
        from planner.solve.parallel import start_in_background
        self.plan = plan
        self.tasks = _tasks(plan, with_figures, skip=CURVE_FIGURES)
        if with_figures and self.tasks:
            _pyplot()        # before the fork: the worker, and this process later, have it
        self.future = start_in_background(list(self.tasks.values()))   # or None

    def drawn_for(self, plan) -> dict:
        """{name: bytes} drawn ahead that `plan` can use: all of them when it is the plan
        they were drawn from, else none (its worker is still waited for: it is not left
        drawing after plan-lift is done)."""
        if self.future is None:
            return {}
        done = dict(zip(self.tasks, self.future.result()))
        return done if plan is self.plan else {}


def drawn(result, with_figures: bool = True, ahead: DrawingAhead | None = None) -> tuple:
    """({name: PNG bytes}, animation.html bytes) of a plan. What `ahead` drew for this very
    plan is taken; each other figure and the animation are drawn on their own, on the idle
    cores (planner.solve.parallel): profiled on case-elbow, drawing took about as long as
    all 15 solves. pyplot is imported before the fork, so that no worker pays for it
    again; the bytes are the same either way."""
    from planner.solve.parallel import run_all
    done = ahead.drawn_for(result) if ahead is not None else {}
    tasks = {name: task for name, task in _tasks(result, with_figures).items()
             if name not in done}
    if any(name != ANIMATION for name in tasks):
        _pyplot()
    # A muscle plan's process holds gigabytes of NLP: drawn here, not forked.
    out = dict(zip(tasks, run_all(list(tasks.values()),
                                  workers=1 if result.joint_loads else None)))
    out.update(done)
    animation = out.pop(ANIMATION)
    makers = _makers(result, with_figures)
    return {name: out[name] for name in makers}, animation


def _tasks(plan, with_figures: bool, skip=()) -> dict:
    """name -> a callable drawing it: the animation first, then each figure."""
    from planner.output.figures import drawn_png
    tasks = {ANIMATION: functools.partial(_animation, plan)}
    tasks.update({name: functools.partial(drawn_png, make)
                  for name, make in _makers(plan, with_figures).items() if name not in skip})
    return tasks


def _makers(plan, with_figures: bool) -> dict:
    from planner.output.figures import plan_figure_makers
    return plan_figure_makers(plan) if with_figures else {}


def _pyplot():
    from planner.output.figures import pyplot
    pyplot()


def _animation(result) -> bytes:
    from planner.output.viz import animation_html, plan_scene, plan_title
    return animation_html(plan_scene(result), plan_title(result)).encode()
