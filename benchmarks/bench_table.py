"""Issue 15's speed table: every row, this tree beside a reference commit, in one session.

    python benchmarks/bench_table.py [--rows plan,solve,...] [--repeats 3] [--long-s 60]
                                     [--reference a311291] [--sweep-n 200] [--quick]
                                     [--study-baseline] [--json plan-lift-out/bench_table.json]

The reference commit is checked out into a temporary `git worktree` (removed afterwards)
and run from there with PYTHONPATH pointing at it (`python -m cli ...`): nothing is
installed, both trees share this interpreter's dependencies, and each tree's module
origins are checked before timing, so the reference's code is what runs. Both trees
read the same input files (this tree's examples/, one population CSV).

Every run gets its own empty compiled cache (PLAN_LIFT_CACHE in a temporary folder): a
user's cache never changes the numbers, and `cache warm` compiles from scratch; the
plan-again row alone reuses one cache per tree after an untimed first run, whose
background compile (where the tree has one) survives only as long as that run lasted. Runs of
the two trees alternate, so a change in the machine's load hits both alike. A row is
the median (min-max) of --repeats runs, or one run when the first took over --long-s
(marked "1 run"); a run that exited non-zero still counts (the user waited for it) and
its exit code is shown. The solve row is timed inside one process per tree (NLP built
once, then --repeats solves, split by where IPOPT's time went when the solver reports
it); every other row is a fresh process per run. The two-arm grip curve point row is
the median (min-max) over every point of the B2 and C2 rows' grip curves, read from
their plan.json, so selecting it runs those rows too. --study-baseline adds, beside the
solve row, the default problem in the study's own formulation (baseline_opti.py).

Fresh-process rows also show their CPU (user + system of the run and every child it
reaped: forked workers, a background compile killed with it), the number a loaded
shared machine distorts least.

A script, not a test: it prints a table and writes JSON; it never passes or fails on time.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from bench_common import argument_parser, stats, write_json    # noqa: E402
from reference_tree import code_origins, git, reference_tree, tree_env    # noqa: E402
from table_probes import probe_baseline, probe_solve    # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"
DEFAULT_REFERENCE = "a311291"
ONE_RUN = "1 run"
BAD_SUBJECT = "bad-subject.yaml"


@dataclasses.dataclass(frozen=True)
class Row:
    id: str
    issue: str            # the row's "what a user runs" cell in issue 15's table
    target: str
    argv: tuple = ()      # plan-lift arguments; {out}, {population} filled in per run
    quick: tuple = ()     # appended with --quick: tiny settings, the timings mean nothing
    sources: tuple = ()   # rows whose plan.json this row is read from
    # Runs in one compiled cache per tree after an untimed first run (which may compile
    # in the background): what a user's second plan of the same shape costs.
    reuses_cache: bool = False
    exit_code: int = 0    # what a run should exit with (bad input: 2)


ELBOW, ASYM = str(EXAMPLES / "case-elbow.yaml"), str(EXAMPLES / "asymmetric.yaml")
# --quick: case-elbow on 20 intervals still passes the re-simulation check (10 do not);
# asymmetric.yaml fails it on 20 and 40 (the row then shows exit 1), so no refining.
SMALL_PLAN = ("--intervals", "20", "--starts", "1", "--no-figures")
SMALL_TWO_ARM = ("--intervals", "20", "--starts", "1", "--no-figures", "--no-refine")
GRIP_POINT_SOURCES = ("b2", "c2")
ROWS = (
    Row("plan", "`plan-lift examples/case-elbow.yaml` in a fresh process (3 starts, grip curve, "
        "figures, animation)", "≤ 3 s", (ELBOW, "--out", "{out}"), SMALL_PLAN + ("--no-curves",)),
    Row("help", "`plan-lift --help` in a fresh process", "instant", ("--help",)),
    Row("bad-input", "`plan-lift` of a subject file with a bad field (upper_arm_m: 31) in a "
        "fresh process: the message, exit 2", "instant", ("{bad_subject}", "--out", "{out}"),
        exit_code=2),
    Row("plan-again", "the same, a second time: compiled code from the first run's "
        "background compile (if it finished) reused", "(≤ 3 s)", (ELBOW, "--out", "{out}"),
        SMALL_PLAN + ("--no-curves",), reuses_cache=True),
    Row("solve", "default-problem solve, NLP built in-process (no separate cache step)", "≤ 50 ms"),
    Row("b2", "`plan-lift examples/asymmetric.yaml` (B2, both arms, curves)", "≤ 15 s",
        (ASYM, "--out", "{out}"), SMALL_TWO_ARM),
    Row("c2", "`plan-lift examples/asymmetric.yaml --model C2`", "≤ 30 s",
        (ASYM, "--model", "C2", "--out", "{out}"), SMALL_TWO_ARM),
    Row("c2-no-curves", "`plan-lift examples/asymmetric.yaml --model C2` with `--no-curves`",
        "(in the C2 row's)", (ASYM, "--model", "C2", "--no-curves", "--out", "{out}"), SMALL_TWO_ARM),
    Row("grip-point", "two-arm grip curve point", "≤ 3 s each", sources=GRIP_POINT_SOURCES),
    Row("study", "`plan-lift study` (46 tests)", "≤ 10 s",
        ("study", "--out", "{out}"), ("--only", "A1.1", "--no-figures")),
    Row("sweep", "`plan-lift sweep` of 200 population subjects, 2 workers",
        "≤ 12 s (1,000 in ≤ 60 s)",
        ("sweep", "{population}", "--out", "{out}", "--workers", "2")),
    Row("cache", "`plan-lift cache warm` (compile the NLP's C code)",
        "compiled code built in the background on first use and reused, or not needed",
        ("cache", "warm"), ("--model", "A", "--optimize", "0", "--intervals", "4")),
)
BY_ID = {row.id: row for row in ROWS}


# -- one run --------------------------------------------------------------------------

def run_command(tree, argv, scratch, cache=None) -> dict:
    """Wall time of `python -m cli argv` in a fresh process, its exit code, and the
    plan.json it wrote (if any); in an empty compiled cache unless `cache` is given."""
    out = tempfile.mkdtemp(dir=scratch)
    argv = [a.format(out=f"{out}/out", population=f"{scratch}/population.csv",
                     bad_subject=f"{scratch}/{BAD_SUBJECT}") for a in argv]
    cache = cache or tempfile.mkdtemp(dir=scratch)
    start, used = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run([sys.executable, "-m", "cli", *argv], cwd=tree,
                          env=tree_env(tree, cache), capture_output=True, text=True)
    run = {"s": time.perf_counter() - start, "exit": done.returncode,
           "cpu_s": cpu_since(used)}
    if done.returncode:
        run["stderr_tail"] = done.stderr[-400:]
    plan_json = pathlib.Path(out) / "out" / "plan.json"
    if plan_json.exists():
        written = json.loads(plan_json.read_text())
        run["grip_point_solve_s"] = grip_point_times(written)
        run["nlp_compiled"] = written.get("solver", {}).get("nlp_compiled")
    return run


def cpu_since(before) -> float:
    """User + system CPU of the children (and theirs, reaped) since `before`: the plan's
    forked workers, and its background compile where one ran (it dies with the plan)."""
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def write_bad_subject(scratch: str) -> None:
    """case-elbow with its upper arm in centimetres: the bad-input row's file."""
    text = (EXAMPLES / "case-elbow.yaml").read_text()
    bad = "\n".join("upper_arm_m: 31" if line.startswith("upper_arm_m:") else line
                     for line in text.splitlines())
    pathlib.Path(scratch, BAD_SUBJECT).write_text(bad + "\n")


def grip_point_times(plan: dict) -> list:
    curve = plan.get("grip_curve") or {}
    return [p["solve_s"] for p in curve.get("points", []) if "solve_s" in p]


def run_probe(tree, probe_args, scratch) -> dict:
    """One of this script's --probe-* modes in a process of its own, the tree's code on
    PYTHONPATH and an empty compiled cache (so the NLP is built in-process)."""
    cache = tempfile.mkdtemp(dir=scratch)
    done = subprocess.run([sys.executable, __file__, *probe_args], cwd=tree,
                          env=tree_env(tree, cache), capture_output=True, text=True)
    if done.returncode:
        return {"exit": done.returncode, "stderr_tail": done.stderr[-400:]}
    result = json.loads(done.stdout.splitlines()[-1])
    if not pathlib.Path(result["planner"]).resolve().is_relative_to(tree.resolve()):
        raise SystemExit(f"bench_table: the probe ran {result['planner']}, not {tree}")
    return {"exit": 0, **result}


# -- a row on both trees --------------------------------------------------------------

def summarise(runs: list, key: str, exit_code: int = 0) -> dict:
    """Statistics over every run: a failed plan is still what the user waited for; the
    failures (an exit other than `exit_code`) are counted and shown beside the number."""
    out = {"runs": runs, "one_run": len(runs) == 1, "exit_code": exit_code,
           "failed_runs": sum(r["exit"] != exit_code for r in runs)}
    if runs:
        out.update(stats(r[key] for r in runs))
    return out


def measure_row(row, trees, args, scratch) -> dict:
    if row.id == "solve":
        out = {name: solve_summary(run_probe(tree, ["--probe-solve", str(args.repeats)], scratch))
               for name, tree in trees.items()}
        if args.study_baseline:
            probe = run_probe(REPO, ["--probe-baseline", str(args.repeats), str(args.long_s)],
                              scratch)
            out["study_baseline"] = ({**stats(probe["solve_s"]), **probe} if not probe["exit"]
                                     else probe)
        return out
    runs = {name: [] for name in trees}
    argv = list(row.argv) + quick_args(row, args)
    caches = {name: tempfile.mkdtemp(dir=scratch) if row.reuses_cache else None
              for name in trees}
    for name, tree in trees.items() if row.reuses_cache else ():
        run_command(tree, argv, scratch, caches[name])        # the first use, untimed
    for i in range(args.repeats):
        for name, tree in trees.items():
            if i and runs[name][0]["s"] > args.long_s:
                continue                       # a long row: one run is the measurement
            runs[name].append(run_command(tree, argv, scratch, caches[name]))
    out = {name: summarise(r, "s", row.exit_code) for name, r in runs.items()}
    for name, r in runs.items():
        out[name]["cpu_s"] = stats(run["cpu_s"] for run in r)
    for name, r in runs.items() if row.reuses_cache else ():
        out[name]["nlp_compiled_runs"] = sum(bool(run.get("nlp_compiled")) for run in r)
    return out


def quick_args(row, args) -> list:
    return list(row.quick) if args.quick else []


def solve_summary(probe: dict) -> dict:
    if probe["exit"]:
        return {"runs": [probe], "one_run": False, "failed_runs": 1}
    split = {k: stats(s[k] for s in probe["time_split_s"]) for k in probe["time_split_s"][0]}
    cpu = {k: stats(s[k] for s in probe["cpu_split_s"]) for k in probe["cpu_split_s"][0]}
    return {**stats(probe["solve_s"]), "runs": [probe], "one_run": len(probe["solve_s"]) == 1,
            "failed_runs": 0, "time_split_s": split, "cpu_split_s": cpu,
            "nlp_compiled": probe["nlp_compiled"]}


def grip_point_row(measured: dict) -> dict:
    """Every grip-curve point of the B2 and C2 runs (its solve time, from their plan.json):
    the median point and, as max, the slowest, which is what "each" in the target asks."""
    out = {}
    for name in ("current", "reference"):
        points = [{"exit": 0, "s": t, "row": source, "run": i}
                  for source in GRIP_POINT_SOURCES
                  for i, run in enumerate(measured[source][name]["runs"])
                  for t in run.get("grip_point_solve_s", [])]
        out[name] = summarise(points, "s")
        out[name]["one_run"] = all(measured[s][name]["one_run"] for s in GRIP_POINT_SOURCES)
    return out


# -- output ---------------------------------------------------------------------------

def fmt(side: dict) -> str:
    if "median" not in side:
        return "no data"
    scale, unit = (1000, "ms") if side["max"] < 1 else (1, "s")
    text = (f"{side['median'] * scale:.3g} ({side['min'] * scale:.3g}-{side['max'] * scale:.3g})"
            f" {unit}")
    if side["one_run"]:
        text += f" [{ONE_RUN}]"
    if side["failed_runs"]:
        # The exits that were failures: a bad-input row expects 2, the others 0.
        wrong = {str(r["exit"]) for r in side["runs"] if r["exit"] != side.get("exit_code", 0)}
        text += " [exit " + ",".join(sorted(wrong)) + "]"
    return text


HEADER = (f"{'row':<13} {'current median (min-max)':<40} {'reference median (min-max)':<40} "
          f"{'ratio':>6}  issue target")


def row_lines(row_id: str, r: dict, sweep_n: int) -> list:
    ratio = f"{r['ratio']:.2f}x" if r.get("ratio") else "-"
    lines = [f"{row_id:<13} {fmt(r['current']):<40} {fmt(r['reference']):<40} {ratio:>6}  "
             f"{r['target']}"]
    for name in ("current", "reference"):
        side = r[name]
        if side.get("nlp_compiled"):     # the row is about the NLP built in-process
            lines.append(f"{'':<13}   {name}: the NLP was compiled, not built in-process")
        if side.get("time_split_s"):
            lines.append(f"{'':<13}   {name} solve split (median ms): " + ", ".join(
                f"{k.removesuffix('_s')} {1000 * v['median']:.0f}"
                for k, v in side["time_split_s"].items()))
        if side.get("cpu_split_s"):
            lines.append(f"{'':<13}   {name} CPU per solve, every start (median ms): " + ", ".join(
                f"{k.removesuffix('_s')} {1000 * v['median']:.0f}"
                for k, v in side["cpu_split_s"].items()))
        if side.get("cpu_s"):
            cpu = {**side["cpu_s"], "one_run": False, "failed_runs": 0}
            lines.append(f"{'':<13}   {name} CPU (user + system, children included): {fmt(cpu)}")
        if "nlp_compiled_runs" in side:
            lines.append(f"{'':<13}   {name}: the compiled NLP was loaded in "
                         f"{side['nlp_compiled_runs']} of {len(side['runs'])} runs")
        if row_id == "sweep" and "median" in side:
            lines.append(f"{'':<13}   {name}: {sweep_n} subjects, "
                         f"{sweep_n / side['median']:.1f} per s")
    base = r.get("study_baseline")
    if base:
        text = (f"{base['median']:.3g} s ({'-'.join(map(str, base['iterations']))} iterations, "
                f"{base['status']}, objective {base.get('objective') or float('nan'):.10g} against "
                f"{(r['current']['runs'][0].get('objective') or [float('nan')])[-1]:.10g}), "
                f"{base['median'] / r['current']['median']:.0f}x the current "
                "solve" if "median" in base and "median" in r["current"]
                else f"failed (exit {base['exit']})")
        lines.append(f"{'':<13}   study-style baseline (baseline_opti.py, this tree): {text}")
    return lines


def selected(text: str | None) -> list:
    """The rows asked for, plus those they are read from, in the issue's order."""
    ids = [r.id for r in ROWS] if text is None else text.split(",")
    unknown = [i for i in ids if i not in BY_ID]
    if unknown:
        raise SystemExit(f"bench_table: unknown rows {unknown}; rows are {list(BY_ID)}")
    needed = {s for i in ids for s in BY_ID[i].sources} | set(ids)
    return [r.id for r in ROWS if r.id in needed]


def make_population(n: int, scratch: str) -> None:
    """One population CSV, drawn by this tree, for both trees: the same subjects."""
    subprocess.run([sys.executable, "-m", "cli", "population", "--n", str(n), "--seed", "1",
                    "--out", f"{scratch}/population.csv"], cwd=REPO, check=True,
                   env=tree_env(REPO, scratch), capture_output=True)


def main(argv=None) -> int:
    parser = argument_parser(__doc__, "plan-lift-out/bench_table.json")
    parser.set_defaults(repeats=None)         # 3, or 1 with --quick
    parser.add_argument("--rows", help=f"comma-separated, of: {', '.join(BY_ID)} (default all)")
    parser.add_argument("--reference", default=DEFAULT_REFERENCE,
                        help=f"commit to compare with (default {DEFAULT_REFERENCE})")
    parser.add_argument("--long-s", type=float, default=60.0,
                        help="a row whose first run takes longer is run once (default 60)")
    parser.add_argument("--sweep-n", type=int, default=200,
                        help="population size for the sweep row (default 200; the issue's "
                             "other figure is 1000)")
    parser.add_argument("--quick", action="store_true",
                        help="smoke run of the harness: one repeat unless --repeats, tiny "
                             "problems, 4-subject sweep (the numbers mean nothing)")
    parser.add_argument("--study-baseline", action="store_true",
                        help="also solve the default problem in the study's formulation "
                             "(baseline_opti.py; about a minute per solve), beside the solve row")
    parser.add_argument("--probe-solve", type=int, help=argparse.SUPPRESS)       # internal
    parser.add_argument("--probe-baseline", nargs=2, type=float, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.probe_solve is not None:
        print(json.dumps(probe_solve(args.probe_solve)))
        return 0
    if args.probe_baseline is not None:
        print(json.dumps(probe_baseline(int(args.probe_baseline[0]), args.probe_baseline[1])))
        return 0
    if args.repeats is None:
        args.repeats = 1 if args.quick else 3
    if args.quick:
        args.sweep_n = 4
    ids = selected(args.rows)
    session = {"quick": args.quick, "repeats": args.repeats, "long_s": args.long_s,
               "sweep_n": args.sweep_n, "cpus": os.cpu_count(), "python": sys.version.split()[0],
               "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
               "load_average_start": os.getloadavg(),
               "current": {"tree": str(REPO), "commit": git("rev-parse", "HEAD"),
                           "uncommitted_changes": bool(git("status", "--porcelain"))}}
    measured = {}
    with tempfile.TemporaryDirectory(prefix="bench_table_") as scratch:
        with reference_tree(args.reference, pathlib.Path(scratch)) as ref:
            trees = {"current": REPO, "reference": ref}
            session["reference"] = {"asked": args.reference,
                                    "commit": git("rev-parse", "HEAD", cwd=ref)}
            session["code"] = {name: code_origins(tree, scratch) for name, tree in trees.items()}
            for tree in trees.values():     # untimed: a first run would pay for the bytecode
                subprocess.run([sys.executable, "-m", "compileall", "-q", "cli", "planner",
                                "urdf"], cwd=tree, check=True, capture_output=True)
            if "sweep" in ids:
                make_population(args.sweep_n, scratch)
            write_bad_subject(scratch)
            print(HEADER, flush=True)
            for row_id in ids:
                row = BY_ID[row_id]
                r = grip_point_row(measured) if row.sources else measure_row(row, trees, args,
                                                                            scratch)
                if all("median" in r[t] and not r[t]["failed_runs"] for t in trees):
                    r["ratio"] = r["current"]["median"] / r["reference"]["median"]
                r.update(issue=row.issue, target=row.target,
                         argv=list(row.argv) + quick_args(row, args))
                measured[row_id] = r
                print("\n".join(row_lines(row_id, r, args.sweep_n)), flush=True)
    session["load_average_end"] = os.getloadavg()
    print(f"current {session['current']['commit'][:7]}"
          f"{' + uncommitted changes' if session['current']['uncommitted_changes'] else ''}, "
          f"reference {session['reference']['commit'][:7]}; ratio = current / reference median; "
          f"[{ONE_RUN}]: its first run took over {args.long_s:g} s, or --repeats 1; load "
          f"average {session['load_average_start'][0]:.1f} at start, "
          f"{session['load_average_end'][0]:.1f} at end ({session['cpus']} CPUs)")
    if args.quick:
        print("--quick: tiny problems; these are not the issue's rows' numbers")
    out = write_json(args.json, {"session": session, "rows": measured})
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
