"""Mesh refinement: a plan that converged but fails only the re-simulation check (a fast
transient too short for the mesh) is re-solved on a finer mesh, and once more if that
finer plan still fails only its re-simulation (MAX_REFINE_STEPS)."""
from __future__ import annotations

import logging
import math
from dataclasses import replace

from ..inputs.settings import MAX_INTERVALS, PlanSettings
from ..ocp.transcription import transcription
from ..report.assemble import CONSTRAINT_TOLERANCE
from ..report.checks import COLLOCATION_TOLERANCE

log = logging.getLogger("planner.solve")

# Refinement aims a little below the tolerance, and at most doubles the mesh (the NLP's
# size, build time and solve time grow with it).
REFINE_MARGIN, MAX_REFINE_FACTOR = 1.1, 2.0
# At most this many re-solves, each from the one before and its measured error. A second
# step is taken only when the first one's plan fails nothing but its re-simulation: the
# doubling cap can stop short of the mesh the error asks for. Measured (validate, muscle
# plan at 100 % grip, 37.4 kg, 2026-12-20): 3.27e-2 on 100 intervals asks for 2.6x, the
# cap gave 200 (1.21e-3, one interval over), and the step from there asks for 240.
MAX_REFINE_STEPS = 2


def refine(subject, settings: PlanSettings, plans: list, best, solve_one):
    """`best`, or a better plan found by re-solving on a finer mesh the best converged
    plan whose only fault is its re-simulation error (when it beats `best`, or nothing
    was solved). A fast transient (a loaded or injured arm leaving the start pose
    quickly) can be too short for the mesh: the collocation holds at the knots but the
    motion between them is not what the dynamics give. What was tried is kept in
    `solver['refinement']` of the plan returned."""
    beat = best.objective if best.status == "solved" else math.inf
    candidates = [p for p in plans if p.objective < beat and _only_resimulation_fails(p)]
    if not candidates:
        return best
    coarse = min(candidates, key=lambda p: p.objective)
    steps, fine, start = [], coarse, settings
    while len(steps) < MAX_REFINE_STEPS:
        intervals = refined_intervals(start, fine.max_resimulation_error,
                                      fine.resimulation_tolerance)
        if intervals <= start.intervals:
            break
        log.info("re-solving on %d intervals: re-simulation error %.2e on %d intervals "
                 "exceeds %.0e", intervals, fine.max_resimulation_error, start.intervals,
                 fine.resimulation_tolerance)
        start = replace(settings, intervals=intervals)
        fine = solve_one(subject, start, fine)
        steps.append({"intervals": intervals, "status": fine.status,
                      "max_resimulation_error": fine.max_resimulation_error,
                      "solve_s": fine.solver["solve_s"], "build_s": fine.solver["build_s"]})
        if fine.status == "solved" or not _only_resimulation_fails(fine):
            break
    if not steps:
        return best
    # The coarse start already beat `best` on the same mesh; the finer plan solves the
    # same continuous problem (mesh_scaled_weights), so a solved one is kept.
    improved = fine.status == "solved"
    kept = fine if improved else (best if best.status == "solved" else coarse)
    kept.solver["refinement"] = {
        "reason": f"re-simulation error {coarse.max_resimulation_error:.2e} on "
                  f"{settings.intervals} intervals exceeds {coarse.resimulation_tolerance:.0e}"
                  + (f" (a start better than the best solved one, {beat:.4f})"
                     if beat < math.inf else ""),
        "from_intervals": settings.intervals, "to_intervals": steps[-1]["intervals"],
        "coarse_objective": coarse.objective, "fine_status": fine.status,
        "fine_objective": fine.objective,
        "fine_max_resimulation_error": fine.max_resimulation_error,
        "fine_warnings": list(fine.warnings), "fine_solve_s": fine.solver["solve_s"],
        "fine_build_s": fine.solver["build_s"], "steps": steps,
        "kept": "refined" if improved else "original mesh"}
    return kept


def _only_resimulation_fails(p) -> bool:
    """Converged, within its bounds and collocation tolerance, and failing nothing but its
    re-simulation: the one fault a finer mesh can mend (not, e.g., a muscle plan whose
    reserve exceeds its limit)."""
    return (p.solver["success"]
            and all(v[2] <= CONSTRAINT_TOLERANCE for v in p.violations)
            and p.max_collocation_error <= COLLOCATION_TOLERANCE
            and p.max_resimulation_error > p.resimulation_tolerance
            and all(w.startswith("re-simulation") for w in p.warnings))


def refined_intervals(settings: PlanSettings, error: float, tolerance: float) -> int:
    """The interval count expected to bring a re-simulation error down to the tolerance,
    with the scheme's error falling as dt**order: rounded up to a multiple of 10, but
    never more than twice the intervals (or MAX_INTERVALS)."""
    order = transcription(settings.scheme).order
    factor = REFINE_MARGIN * (error / tolerance) ** (1.0 / order)
    wanted = int(math.ceil(settings.intervals * max(factor, 1.0) / 10.0) * 10)
    return min(wanted, int(MAX_REFINE_FACTOR * settings.intervals), MAX_INTERVALS)
