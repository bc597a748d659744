"""Time model build, NLP build and solve for the standard cases (median, min-max).

    python benchmarks/bench_solve.py [--repeats 5] [--json plan-lift-out/bench_solve.json]

A script, not a test: it prints a table and writes JSON; it never passes or fails on time.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import sys
import time

from cli.files import read_subject
from planner import bench
from planner.bench import BenchProblem, PlanSettings
from planner.model import ArmModel, dynamics_for
from planner.subject import study_subject

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def cases():
    yield "Model A, average subject (A1.1)", study_subject(), PlanSettings(model="A")
    yield ("Model B, fixed yaw 0, narrow grip (B1.1)", study_subject(),
           PlanSettings(model="B", start_yaw_rad=0.0))
    yield ("Model B, free yaw + straight path (B3.1)", study_subject(),
           PlanSettings(model="B", straight_path=True))
    for name in ("case-shoulder", "case-elbow"):
        yield f"Model B, {name} (default problem)", read_subject(EXAMPLES / f"{name}.yaml"), \
            PlanSettings()


def _timed(fn):
    start = time.perf_counter()
    result = fn()
    return time.perf_counter() - start, result


def measure(subject, settings, repeats):
    model_s, nlp_s, solve_s, iterations = [], [], [], []
    for _ in range(repeats):
        t, arm = _timed(lambda: ArmModel.build(subject, settings.model, settings.inertia))
        model_s.append(t)
        dynamics_for.cache_clear()           # time the symbolic build from scratch
        t, _ = _timed(lambda: BenchProblem(dynamics_for(arm.dynamics.topology),
                                           arm.layout.planar, settings.intervals, settings.scheme))
        nlp_s.append(t)
    bench.plan(subject, settings)            # warm the planner's own cache
    for _ in range(repeats):
        result = bench.plan(subject, settings)
        solve_s.append(result.solver["solve_s"])
        iterations.append(result.solver["iterations"])
    return {"model_build_s": _stats(model_s), "nlp_build_s": _stats(nlp_s),
            "solve_s": _stats(solve_s), "iterations": iterations,
            "effort_Nms": result.effort_Nms, "grip_width_pct": result.grip_width_pct,
            "max_collocation_error": result.max_collocation_error, "status": result.status}


def _stats(values):
    return {"median": statistics.median(values), "min": min(values), "max": max(values),
            "n": len(values)}


def _fmt(s):
    return f"{s['median']:.3f} ({s['min']:.3f}-{s['max']:.3f})"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", default="plan-lift-out/bench_solve.json")
    args = parser.parse_args(argv)
    rows = {}
    print(f"{'case':<46} {'model build s':>22} {'NLP build s':>22} {'solve s':>22} iters")
    for name, subject, settings in cases():
        r = rows[name] = measure(subject, settings, args.repeats)
        print(f"{name:<46} {_fmt(r['model_build_s']):>22} {_fmt(r['nlp_build_s']):>22} "
              f"{_fmt(r['solve_s']):>22} {statistics.median(r['iterations']):.0f}", flush=True)
    out = pathlib.Path(args.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps({"repeats": args.repeats, "cases": rows}, indent=1))
    tmp.replace(out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
