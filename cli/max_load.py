"""plan-lift max-load SUBJECT.yaml: the heaviest bar (bar + plates) the subject can press
with the technique the plan's options describe (planner.solve.max_load)."""
from __future__ import annotations

import argparse
import json
import sys

from .args import EXIT_OK, EXIT_SOLVER_FAILED, Parser, add_settings_arguments, settings_from_args
from .files import UserError, read_subject
from .plan import progress_on_stderr
from .plan_checks import blamed_file
from .summary import build_line


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="plan-lift max-load",
                    description="The heaviest bar (bar + plates, kg) the lifter can press with "
                                "this technique: the load is the plan's decision, maximised "
                                "in one solve (the grip too unless --grip is given).")
    parser.add_argument("subject", help="subject YAML file (see examples/)")
    add_settings_arguments(parser)
    parser.add_argument("--json", action="store_true",
                        help="print max_load_kg, grip_width_pct, limiting_muscles, "
                             "limiting_joints_at_torque_limit and strength.sticking as JSON")
    parser.add_argument("--quiet", action="store_true", help="no progress messages on stderr")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    return parser


def run(argv) -> int:
    args = build_parser().parse_args(argv)
    subject = read_subject(args.subject)
    settings = settings_from_args(args, subject)
    from planner.inputs.settings import PlanningError
    from planner.solve.max_load import max_load
    with progress_on_stderr(not args.quiet):
        try:
            result = max_load(subject, settings)
        except PlanningError as error:
            raise UserError(f"{blamed_file(args, settings, error)}: {error}") from None
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
    else:
        print(summary(args.subject, settings, result))
    if result.status != "solved":
        print(f"plan-lift max-load: {args.subject}: no valid max-load plan: "
              + "; ".join(result.plan.warnings), file=sys.stderr)
        return EXIT_SOLVER_FAILED
    return EXIT_OK


def summary(source: str, settings, result) -> str:
    plan, s = result.plan, result.sticking
    grip = "free" if settings.grip_choice == "free" else f"{float(settings.grip_choice):g} %"
    lines = [f"plan-lift max-load: {plan.subject['name']} - {settings.exercise.name}, Model "
             f"{settings.model}, {settings.actuation} actuation, {settings.scheme} "
             f"N={settings.intervals}, T={settings.duration:g} s, grip {grip}",
             f"  max load        {result.max_load_kg:.1f} kg (bar + plates)"]
    if result.grip_width_pct is not None:
        lines.append(f"  grip width      {plan.grip_width_cm:.1f} cm "
                     f"({result.grip_width_pct:.1f} % of biacromial)")
    if settings.actuation == "muscle":
        lines.append("  limited by      muscles at full activation in the sticking region: "
                     + (", ".join(result.limiting_muscles) or "none"))
    else:
        lines.append("  limited by      joints at their torque limit: "
                     + (", ".join(result.limiting_joints) or "none"))
    lines += _bar_lines(plan)
    muscle = f", muscle {s['muscle']}" if s.get("muscle") else ""
    lines.append(f"  sticking region {s['joint']} at {s['pct_capacity']:.0f} % of its "
                 f"capacity, t={s['time_s']:.2f} s ({s['lift_pct']:.0f} % of the lift, bar "
                 f"{s['bar_height_cm']:.1f} cm above the start){muscle}")
    lines.append(f"  self-checks     collocation {plan.max_collocation_error:.1e}, "
                 f"re-simulation {plan.max_resimulation_error:.1e} (tolerance "
                 f"{plan.resimulation_tolerance:.0e}), violated constraints: "
                 f"{len(plan.violations)}")
    solver = plan.solver
    lines.append(f"  solver          {solver['status']}, {solver['iterations']} iterations, "
                 f"solve {solver['solve_s']:.2f} s ({build_line(solver)})")
    lines.append(f"  status          {result.status}")
    return "\n".join(lines)


def _bar_lines(plan) -> list:
    """Two-arm plans: each hand's share of the bar and its push along it."""
    bar = plan.bar or {}
    if "lateral_force_N" not in bar:
        return []
    share, push = bar["mean_share_pct"], bar["lateral_force_N"]
    text = "; ".join(f"{side} {share[side]:.0f} % of the weight, push along the bar "
                     f"{min(push[side]):+.0f} to {max(push[side]):+.0f} N"
                     for side in ("right", "left"))
    return [f"  both hands      {text} (+ outward)"]
