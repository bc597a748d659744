"""plan-lift SUBJECT.yaml: plan one lifter, write the plan's folder, print its summary."""
from __future__ import annotations

import argparse
import contextlib
import json
import logging
import sys

from .args import (EXIT_OK, EXIT_SOLVER_FAILED, Parser, add_settings_arguments, positive,
                   settings_from_args)
from .drawing import DrawingAhead, drawn
from .files import (UserError, check_output_folder, folder_name, plan_files, read_subject,
                    write_folder)
from .plan_checks import blamed_file, check_flags, unused_strengths

DEFAULT_OUT = "plan-lift-out"


def build_parser(epilog: str = "") -> argparse.ArgumentParser:
    parser = Parser(prog="plan-lift", formatter_class=argparse.RawDescriptionHelpFormatter,
                    description="Plan the safest bench-press technique (bar path, grip) for "
                                "one lifter.",
                    epilog=epilog)
    parser.add_argument("subject", help="subject YAML file (see examples/)")
    add_settings_arguments(parser)
    parser.add_argument("--out", metavar="DIR",
                        help=f"output folder; default {DEFAULT_OUT}/<subject name>/")
    parser.add_argument("--force", action="store_true", help="replace an existing output folder")
    parser.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    parser.add_argument("--no-curves", action="store_true",
                        help="skip the grip (and Model C flare) cost curves of a free-grip "
                             "plan (11 and 8 more solves)")
    parser.add_argument("--json", action="store_true",
                        help="print plan.json to stdout instead of the summary")
    parser.add_argument("--view", action="store_true",
                        help="then play the plan in a live Meshcat viewer (see plan-lift view)")
    parser.add_argument("--seconds", type=positive(float), metavar="S",
                        help="with --view: stop serving after S seconds")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress messages on stderr (starts, refinement, curves)")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    return parser


def run_plan(argv, epilog: str = "") -> int:
    args = build_parser(epilog).parse_args(argv)
    with progress_on_stderr(not args.quiet):
        return _plan_and_write(args)


def _plan_and_write(args) -> int:
    from planner.inputs.settings import InfeasibleLoad, PlanningError

    check_flags(args)
    subject = read_subject(args.subject)
    out_dir = args.out if args.out is not None else f"{DEFAULT_OUT}/{folder_name(subject.name)}"
    check_output_folder(out_dir, args.force)          # before the work, not after
    settings = settings_from_args(args, subject)
    for warning in unused_strengths(subject, settings.model):
        print(f"plan-lift: warning: {args.subject}: {warning}", file=sys.stderr)
    # Only now (~0.5 s: pinocchio, CasADi): bad input above is answered at once.
    from planner.solve.multistart import plan as make_plan
    try:
        result = make_plan(subject, settings)
    except InfeasibleLoad as error:
        print(f"plan-lift: {args.subject}: {error}", file=sys.stderr)
        return EXIT_SOLVER_FAILED
    except PlanningError as error:
        raise UserError(f"{blamed_file(args, settings, error)}: {error}") from None
    if result.status != "solved":
        return _report_failure(result, out_dir, args)
    # Cost curves re-solve the plan 11 + 8 times: for muscle plans (minutes per solve) they
    # are not run.
    ahead = None
    if not args.no_curves and settings.actuation == "torque":
        from planner.solve.curves import with_cost_curves
        from planner.solve.multistart import has_free_start_yaw
        if has_free_start_yaw(settings):       # else there are no curves to wait for
            ahead = DrawingAhead(result, not args.no_figures)
        result = with_cost_curves(result, subject, settings)
    figures, animation = drawn(result, not args.no_figures, ahead)
    from .summary import summary        # here: it imports numpy, which --help needs not
    files = plan_files(result, figures)
    files["animation.html"] = animation
    written = write_folder(out_dir, files, force=args.force)
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
    else:
        print(summary(result, written, len(figures)))
    if args.view:
        from .view import serve
        return serve(result, args.seconds, stream=sys.stderr if args.json else sys.stdout)
    return EXIT_OK


class _ProgressHandler(logging.StreamHandler):
    """Writes to whatever sys.stderr is at the time (tests and callers may swap it)."""

    @property
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, value):
        pass


@contextlib.contextmanager
def progress_on_stderr(shown: bool = True):
    """The planner's progress messages (planner.* loggers, INFO) on stderr while one
    command runs; the logger is left as it was found."""
    logger = logging.getLogger("planner")
    handler, level = _ProgressHandler(), logger.level
    handler.setFormatter(logging.Formatter("plan-lift: %(message)s"))
    if shown:
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)


def _report_failure(result, out_dir, args) -> int:
    """A failed plan is written only as plan.json marked failed: no trajectory or
    figures that could be read as a plan."""
    from planner.report.quantities import describe_violation
    from .summary import refinement_line
    write_folder(out_dir, {"plan.json": plan_files(result, {})["plan.json"]}, force=args.force)
    lines = [f"plan-lift: no valid plan for {result.subject['name']}: "
             + "; ".join(result.warnings)]
    if "refinement" in result.solver:
        lines.append("  refined mesh: " + refinement_line(result.solver["refinement"]))
    if result.violations:
        lines.append("  most violated: " + "; ".join(describe_violation(*v)
                                                     for v in result.violations[:3]))
    lines.append(f"  wrote {out_dir}/plan.json marked \"status\": \"failed\"")
    print("\n".join(lines), file=sys.stderr)
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
    return EXIT_SOLVER_FAILED
