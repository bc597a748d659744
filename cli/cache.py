"""plan-lift cache warm|info|clear: compiled NLPs kept between runs (planner.ocp.solver_cache).

    plan-lift cache warm [--model B] [planner settings]   compile the NLP of that problem now
    plan-lift cache warm --actuation muscle [--subject S.yaml] [--weights NAME=W,..]
                                                           the muscle-driven NLP (its load
                                                           terms from the subject's joints)
    plan-lift cache info                                   where the cache is, what it holds
    plan-lift cache clear                                  remove every compiled NLP

A torque plan compiles its NLP in the background on first use anyway ($PLAN_LIFT_COMPILE=0
turns that off); a muscle plan only with $PLAN_LIFT_COMPILE=1 (O0, O1), its compile taking
minutes. `warm` is for a compile that would not finish within one run. It waits
for a background compile of the same NLP rather than compiling it a second time.
"""
from __future__ import annotations

import time

from .files import UserError


def cache_parser():
    from .args import Parser, add_settings_arguments
    parser = Parser(prog="plan-lift cache", description=(
        "Compile a problem's NLP once (C code, the system compiler) so that later runs "
        "load it in milliseconds instead of building it (~1.5 s for Model B)."))
    parser.add_argument("action", choices=("warm", "info", "clear"))
    parser.add_argument("--optimize", type=int, choices=(0, 1), default=1,
                        help="C optimisation level: 1 (default; Model B ~5.5 min to compile, "
                             "functions 3x faster) or 0 (~70 s, as fast as no compile)")
    add_settings_arguments(parser)
    parser.add_argument("--subject", default=None, metavar="FILE",
                        help="--actuation muscle: the subject whose protected joints (and "
                             "--weights) decide which joint-load terms the NLP has; default "
                             "the study's average subject (none)")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    return parser


def run(argv) -> int:
    args = cache_parser().parse_args(argv)
    from planner.ocp import solver_cache
    if args.action == "clear":
        print(f"removed {solver_cache.clear()} compiled NLP(s) from {solver_cache.cache_dir()}")
        return 0
    if args.action == "info":
        folder = solver_cache.cache_dir()
        files = sorted(folder.glob("plan_nlp_*.so")) if folder.exists() else []
        print(f"cache folder: {folder} (set {solver_cache.CACHE_ENV} to move it)")
        print(f"C compiler: {solver_cache.compiler() or 'none found'}")
        level = solver_cache.background_level()
        print("background compile on first use: " + (
            f"on, -O{level}" if level is not None else "off") +
            f" (${solver_cache.COMPILE_ENV}=0|O0|O1)")
        for path in files:
            sound = "" if solver_cache.is_sound(path) else "  (damaged: ignored, compiled again)"
            print(f"  {path.name}  {path.stat().st_size / 1e6:.1f} MB{sound}")
        print(f"{len(files)} compiled NLP(s)")
        return 0
    return _warm(args)


def _warm(args) -> int:
    from planner.ocp import solver_cache
    from planner.problems.one_arm import BenchProblem, bench_problem, nlp_key, problem_shape
    from planner.model.arm import ArmModel, dynamics_for
    from planner.inputs.subject import study_subject
    from .args import settings_from_args
    settings = settings_from_args(args)
    if settings.actuation == "muscle":
        from .files import read_subject
        subject = read_subject(args.subject) if args.subject else study_subject()
        key, make = _muscle_problem(subject, settings)
    else:
        arm = ArmModel.build(study_subject(), settings.model, settings.inertia)
        key = nlp_key(problem_shape(arm, settings))

        def make():
            bench_problem.cache_clear()
            return BenchProblem(dynamics_for(arm.dynamics.topology), arm.layout.planar,
                                settings.intervals, settings.scheme, settings.dynamics_form,
                                settings.max_iterations, use_cache=False)
    existing = solver_cache.library_path(key, args.optimize)
    if existing.exists() and solver_cache.is_sound(existing):
        print(f"already compiled: {existing}")
        return 0
    problem = make()
    what = "muscle-driven " if settings.actuation == "muscle" else ""
    print(f"compiling the {what}Model {settings.model} NLP (N={settings.intervals}, {settings.scheme}) "
          f"at -O{args.optimize}; this takes a while, once ...", flush=True)
    start = time.perf_counter()
    try:
        path = problem.compile(args.optimize)
    except solver_cache.CacheError as error:
        raise UserError(str(error)) from None
    print(f"compiled in {time.perf_counter() - start:.0f} s: {path}")
    return 0


def _muscle_problem(subject, settings) -> tuple:
    """(cache key, builder) of the muscle-driven NLP a plan of `subject` with `settings`
    uses (planner.problems.muscle_arm)."""
    from planner.model.arm import ArmModel
    from planner.problems import muscle_arm
    arm = ArmModel.build(subject, settings.model, settings.inertia, settings.exercise)
    muscle_arm.check_muscle_model(arm)
    load_terms = muscle_arm.present_load_terms(muscle_arm.muscle_terms.plan_weights(subject,
                                                                                    settings))
    actuation = muscle_arm.actuation_of(arm)
    shape = (arm.dynamics, actuation, settings.intervals, settings.scheme,
             settings.max_iterations, load_terms)
    return (muscle_arm.muscle_nlp_key(*shape),
            lambda: muscle_arm.MuscleProblem(*shape, use_cache=False))
