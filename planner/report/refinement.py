"""A plan's refinement record (planner.solve.refine's `solver['refinement']`) in words:
one home for the phrases the CLI's summary and the validation table's reasons both say.
Text only, importing nothing: the CLI's summary loads it without the solver layer."""
from __future__ import annotations


def step_phrase(intervals: int, status: str, error: float, digits: int) -> str:
    """'re-solved on N intervals: STATUS, re-simulation error E' (E with `digits`
    digits after the point, in e-notation)."""
    return (f"re-solved on {intervals} intervals: {status}, re-simulation error "
            f"{error:.{digits}e}")


def earlier_steps(refinement: dict, digits: int) -> list:
    """The phrases of the steps before the last (planner.solve.refine.MAX_REFINE_STEPS is
    2: the first of two steps, which did not solve), in order."""
    return [step_phrase(s["intervals"], s["status"], s["max_resimulation_error"], digits)
            for s in refinement.get("steps", ())[:-1]]


def last_step(refinement: dict, digits: int) -> str:
    """The phrase of the last re-solve (the one whose plan was kept or not)."""
    return step_phrase(refinement["to_intervals"], refinement["fine_status"],
                       refinement["fine_max_resimulation_error"], digits)
