"""The two-arm solves the bar's level band was made for, with the band as shipped or as the
equalities it replaced (`--level-tol 0`), so that both are measured in one session: IPOPT's
iterations and status, the objective, wall and CPU seconds, the bar's largest height and
fore-aft difference between the hands.

    python benchmarks/bench_bar_level.py symmetric [--model B2] [--intervals 40] [--level-tol M]
    python benchmarks/bench_bar_level.py curve-point [--model C2] [--grip 100] [--level-tol M]

`symmetric`: the study's subject with a 20 kg bar at a 140 % grip (tests/test_issue7.py's
symmetric two-arm test), one start, no refinement. `curve-point`: examples/asymmetric.yaml,
the free-grip plan (one start, no refinement), then one grip-curve point solved from it
as planner.solve.curves solves them. A script, not a test: it prints and never passes or
fails on time.
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from cli.files import read_subject                             # noqa: E402
from planner.inputs.settings import PlanSettings               # noqa: E402
from planner.inputs.subject import study_subject               # noqa: E402
from planner.problems import two_arm                           # noqa: E402
from planner.solve.curves import grip_curve                    # noqa: E402
from planner.solve.multistart import plan                      # noqa: E402
from diagnose_c2_max_load import bar_tilt                      # noqa: E402

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "asymmetric.yaml"


def timed(label, solve):
    cpu, wall = time.process_time(), time.perf_counter()
    made = solve()
    print(f"{label}: wall {time.perf_counter() - wall:.1f} s, CPU {time.process_time() - cpu:.1f} s",
          flush=True)
    return made


def describe(p) -> None:
    print(f"  status {p.status} ({p.solver['status']}), {p.solver['iterations']} iterations, "
          f"objective {p.objective!r}, grip {p.grip_width_pct:.3f} %, re-simulation "
          f"{p.max_resimulation_error:.3g}", flush=True)
    bar_tilt(p)
    mirrored = [abs(p.effort_Nms[j] - p.effort_Nms["left" + j[5:]]) for j in p.effort_Nms
                if j.startswith("right_")]
    right, left = (np.array(p.bar["vertical_force_N"][s]) for s in ("right", "left"))
    print(f"  mirror: effort right - left max {max(mirrored):.3g} N·m·s, vertical forces "
          f"max {np.abs(right - left).max():.3g} N", flush=True)


def main(argv) -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=("symmetric", "curve-point"))
    parser.add_argument("--model", default=None)
    parser.add_argument("--intervals", type=int, default=None)
    parser.add_argument("--grip", type=float, default=100.0, help="the curve point's grip, %%")
    parser.add_argument("--level-tol", type=float, default=None, help="m; 0: equalities")
    args = parser.parse_args(argv)
    if args.level_tol is not None:
        two_arm.BAR_LEVEL_TOLERANCE_M = args.level_tol
    # A tree from before the band (3020d5e) has none: its level rows are equalities.
    print(f"bar level band: +-{getattr(two_arm, 'BAR_LEVEL_TOLERANCE_M', 0.0):g} m", flush=True)
    if args.case == "symmetric":
        settings = PlanSettings(model=args.model or "B2", grip=140.0, inertia="anatomical",
                                refine=False, starts=1, intervals=args.intervals or 40)
        p = timed("symmetric plan", lambda: plan(study_subject(bar_load_kg=20.0), settings))
        describe(p)
        return
    subject = read_subject(str(EXAMPLE))
    settings = PlanSettings(model=args.model or "C2", inertia="anatomical", starts=1,
                            refine=False, intervals=args.intervals or 100)
    free = timed("free-grip plan", lambda: plan(subject, settings))
    describe(free)
    curve = timed(f"curve point at {args.grip:g} %",
                  lambda: grip_curve(subject, settings, free, grid=(args.grip,)))
    point = curve["points"][0]
    print(f"  status {point['status']}, objective {point.get('objective')!r}")


if __name__ == "__main__":
    main(sys.argv[1:])
