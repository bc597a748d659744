"""Cost curves: how much a plan's effort changes if the lifter holds a different grip
(or, with Model C, a different elbow flare).

The objective is nearly flat in the grip (formulation, "Known weaknesses"), so one
"optimal grip" misleads. A curve re-solves the same problem with the grip fixed on a
grid, re-using the built NLP (a fixed grip is only a bound or constraint range), and
reports the objective, each joint's effort and share, the best grid point and the band
of grips whose objective is within `BAND_FRACTION` of the best.
"""
from __future__ import annotations

import functools
import logging
import math
from dataclasses import replace

import numpy as np

from ..inputs.settings import PlanningError, PlanSettings
from ..report.quantities import flare_sections
from .multistart import has_free_start_yaw, plan, solver_for
from .parallel import run_all
from .refine import refine
import urdf

GRIP_GRID_PCT = tuple(range(100, 201, 10))
# Two-arm points take 1-10 s each on 100 intervals, up to minutes for C2 on a refined
# mesh (against ~0.3 s for one arm): a coarser grid.
TWO_ARM_GRIP_GRID_PCT = tuple(range(100, 201, 20))
FLARE_GRID_DEG = tuple(range(10, 81, 10))
BAND_FRACTION = 0.02
# The plan's own grip joins its curve unless a grid point is this close (issue 17 item 11):
# a grip's width saturates as the start yaw nears its bound (measured on case-shoulder with
# a 40 kg bar, Model B: 185 % at 75 deg yaw, 187.9 % at 88 deg), so the last 15 deg of flare
# fit between two 10 % grid points and a free plan there looked like a cliff off the grid.
PLAN_POINT_MIN_GAP_PCT = 0.5
CURVE_LABELS = {"grip_pct": ("grip", "%"), "flare_deg": ("flare", "deg")}
log = logging.getLogger(__name__)


def with_cost_curves(result, subject, settings: PlanSettings):
    """A free-grip plan with its grip cost curve (and, for Model C, its flare curve); a
    better plan when a curve point beat the free-grip solve (see _adopt_better_point)."""
    if not has_free_start_yaw(settings):
        return result
    # The curve's points are solved on the plan's own mesh (it may have been refined) and
    # are not refined one by one: a failing point is reported as failed.
    refine_allowed = settings.refine
    settings = replace(settings, intervals=len(result.time_s) - 1, refine=False)
    kind = urdf.model_kind(settings.model)
    # The start flare is a decision of a one-arm model with shoulder rotation.
    grip, flare = independent_curves(
        [functools.partial(_grip_curve, subject, settings, result)]
        + ([functools.partial(_flare_curve, subject, settings, result)]
           if kind.shoulder_rotation and kind.arms == 1 else [None]))
    curves = [c for c in (grip, flare) if c]
    result = _adopt_better_point(result, subject, settings, curves)
    if refine_allowed:
        result = _refine_better_point(result, subject, replace(settings, refine=True), curves)
    result.grip_curve, result.flare_curve = grip and grip[0], flare and flare[0]
    return result


def independent_curves(calls: list) -> list:
    """The curves of `calls` (None: no such curve), each on its own core when one is free
    (planner.solve.parallel). A curve's points depend on each other (continuation from
    the nearest solved point: for the grip curve 10 of its 12 points lie on one chain),
    so a curve is one task; the grip and flare curves only share the free plan they start
    from, which both have already, so they are independent: the same curves either way.
    The NLP they re-solve was built for the free plan, before any fork."""
    tasks = [c for c in calls if c is not None]
    done = iter(run_all(tasks) if len(tasks) > 1 else [t() for t in tasks])
    return [None if c is None else next(done) for c in calls]


def _refine_better_point(result, subject, settings: PlanSettings, curves):
    """A curve point that beats the plan but fails only its re-simulation check (a fast
    transient too short for the mesh, as loaded wide grips of Model C show) seeds a free
    re-solve on a finer mesh (planner.solve.refine), kept when it solves: otherwise the
    plan would be worse than a point its own curve found."""
    points = [p for _, _, plans in curves for p in plans if p is not None]
    return refine(subject, settings, points, result, solver_for(settings))


def grip_curve(subject, settings: PlanSettings, best=None, grid=None) -> dict:
    """Effort against a fixed grip width (% of biacromial) on `grid`; each point starts
    from `best` (the free-grip plan), which is much faster than a cold start."""
    return _grip_curve(subject, settings, best, grid)[0]


def flare_curve(subject, settings: PlanSettings, best=None, grid=FLARE_GRID_DEG) -> dict:
    """Effort against a fixed start elbow flare (deg, Model C), the grip left free."""
    return _flare_curve(subject, settings, best, grid)[0]


def _grip_curve(subject, settings, best=None, grid=None):
    """The grid asked for, or the default grid and the plan's own grip."""
    default_grid = grid is None
    if default_grid:
        grid = TWO_ARM_GRIP_GRID_PCT if urdf.model_kind(settings.model).arms == 2 else GRIP_GRID_PCT
    at = best.grip_width_pct if best is not None else None
    own = default_grid and best is not None and best.status == "solved" and all(
        abs(g - at) >= PLAN_POINT_MIN_GAP_PCT for g in grid)
    grid = sorted([*grid, at]) if own else list(grid)
    curve, best_plan, plans = _curve(subject, [replace(settings, grip=float(g), starts=1)
                                               for g in grid],
                                     "grip_pct", grid, best, at, own_value=at if own else None)
    for point in curve["points"]:
        # Added at the free solve's grip (which a better curve point may still replace).
        point["added_at_plan_grip"] = bool(own and point["grip_pct"] == at)
        if point["status"] == "solved":
            point["grip_cm"] = point["grip_pct"] * subject.biacromial_m
    return curve, best_plan, plans


def _flare_curve(subject, settings, best=None, grid=FLARE_GRID_DEG):
    at = _start_flare(best) if best is not None else None
    return _curve(subject, [replace(settings, start_flare_deg=float(f), starts=1) for f in grid],
                  "flare_deg", grid, best, at if isinstance(at, float) else None)


def _curve(subject, fixed_settings, key, values, warm, warm_at, own_value=None):
    """(summary, best solved Plan or None) of the plans of `fixed_settings`.

    Continuation: grid points are solved outwards from `warm_at` (the value of `warm`,
    the free plan), each starting from the nearest grid point already solved. The point at
    `own_value` (the free plan's own value, when it joins the curve) is solved last, from
    the free plan itself, so that it changes none of the grid's warm starts (the problem
    has several local optima: a grid point's answer can depend on where it starts)."""
    values = list(values)
    own = [i for i in range(len(values)) if values[i] == own_value]
    order = sorted((i for i in range(len(values)) if i not in own),
                   key=lambda i: abs(values[i] - warm_at) if warm_at is not None else i) + own
    points, plans = [None] * len(values), [None] * len(values)
    for n, i in enumerate(order, 1):
        done = [j for j in range(len(values)) if plans[j] is not None
                and plans[j].status == "solved" and j not in own]
        nearest = min(done, key=lambda j: abs(values[j] - values[i]), default=None)
        start = warm if i in own or nearest is None else plans[nearest]
        points[i], plans[i] = _point(subject, fixed_settings[i], key, values[i], start)
        if points[i]["status"] == "failed" and start is not None:
            # A plan (a neighbour's, or the free plan) can be a poor start across a change
            # of the start pose (the chest start's pitch, free since its cited floor).
            # Measured on case-shoulder: from the free plan (134.7 %, yaw 83.8 deg, pitch on
            # the top of its range) the 130 % point ended Infeasible_Problem_Detected on the
            # 90 deg yaw bound, the start grip 0.93 cm off: near that yaw a narrower grip
            # needs a higher pitch than the top; from the study's guess it solves on the
            # rising branch (yaw 44.1 deg, objective 124.11, as before the floor).
            points[i], plans[i] = _point(subject, fixed_settings[i], key, values[i], None)
        label, unit = CURVE_LABELS[key]
        log.info("%s curve: %g %s %s, %d of %d (%.1f s)", label, values[i], unit,
                 points[i]["status"], n, len(values), points[i].get("solve_s", 0.0))
    summary = _summarise(points, key)
    solved = [p for p in plans if p is not None and p.status == "solved"]
    return summary, min(solved, key=lambda p: p.objective) if solved else None, plans


def _point(subject, settings, key, value, warm):
    # A grip that two start yaws give (the chest start: poses.yaw_for_grip) takes the yaw
    # nearest the warm start's, so a point continues the branch of the plan it starts from.
    near = (math.radians(warm.yaw_start_deg) if key == "grip_pct" and warm is not None
            and isinstance(warm.yaw_start_deg, float) else None)
    try:
        p = plan(subject, settings, warm_start=warm, yaw_guess_rad=near)
    except PlanningError as error:          # e.g. a grip this arm cannot reach
        return {key: float(value), "status": "not posable", "reason": str(error)}, None
    total = sum(p.effort_Nms.values())
    return {key: float(value), "status": p.status, "objective": p.objective,
            "effort_Nms": p.effort_Nms, "total_effort_Nms": total,
            "effort_share": {j: e / total for j, e in p.effort_Nms.items()},
            "grip_width_pct_actual": p.grip_width_pct,
            "start_flare_deg": _start_flare(p),
            "solve_s": p.solver["solve_s"]}, p


def _start_flare(p):
    """The start flare (deg): one number, or one per side for two arms."""
    sections = flare_sections(p.flare)
    if list(sections) == [""]:
        return sections[""]["start_deg"]
    return {side: section["start_deg"] for side, section in sections.items()} or None


def _summarise(points, key) -> dict:
    solved = [p for p in points if p["status"] == "solved"]
    out = {"variable": key, "band_fraction": BAND_FRACTION, "points": points,
           "solve_s": float(sum(p.get("solve_s", 0.0) for p in points))}
    if not solved:
        return {**out, "best": None, "band": None}
    best = min(solved, key=lambda p: p["objective"])
    limit = best["objective"] * (1.0 + BAND_FRACTION)
    inside = [p[key] for p in solved if p["objective"] <= limit]
    return {**out, "best": best[key], "best_objective": best["objective"],
            "band": [float(np.min(inside)), float(np.max(inside))],
            "band_is_contiguous": _contiguous(points, key, limit)}


def _contiguous(points, key, limit) -> bool:
    """Whether the grid points inside the band form one run (no worse point between)."""
    flags = [p["status"] == "solved" and p["objective"] <= limit for p in points]
    runs = sum(1 for i, f in enumerate(flags) if f and (i == 0 or not flags[i - 1]))
    return runs <= 1


def _adopt_better_point(result, subject, settings: PlanSettings, curves):
    """A curve point whose objective beats the free solve shows the free solve stopped at a
    local optimum: re-solve the free problem from that point and keep the better plan."""
    seeds = [(curve, best) for curve, best, _ in curves if best is not None]
    if not seeds:
        return result
    curve, seed = min(seeds, key=lambda cb: cb[1].objective)
    if seed.objective >= result.objective - 1e-6 * max(1.0, abs(result.objective)):
        return result
    label, unit = CURVE_LABELS[curve["variable"]]
    log.info("re-solving the free problem from the %s curve's best point", label)
    again = plan(subject, replace(settings, starts=1), warm_start=seed)
    if again.status != "solved" or again.objective >= result.objective:
        return result
    for kept in ("starts", "all_starts_solve_s", "refinement"):
        if kept in result.solver:
            again.solver[kept] = result.solver[kept]
    again.bound_flags.append(
        f"the free-grip solves stopped at a local optimum (objective {result.objective:.4f}); "
        f"re-solved from the {label} curve's best point ({curve['best']:g} {unit}): "
        f"{again.objective:.4f}")
    return again
