"""Sweep throughput: plan-lift sweep on a random population, local processes and Dask.

    python benchmarks/bench_sweep.py [--n 1000] [--workers 2] [--no-dask]

Prints subjects per second for each executor (wall time of the whole command, worker
start-up and NLP builds included). A script, not a test.
"""
from __future__ import annotations

import argparse
import csv
import pathlib
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[1]


def _plan_lift(*args):
    return subprocess.run([sys.executable, "-m", "cli", *args], cwd=REPO, check=True,
                          capture_output=True, text=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-dask", action="store_true")
    args = parser.parse_args(argv)
    executors = ["local"] + ([] if args.no_dask else ["dask"])
    with tempfile.TemporaryDirectory() as tmp:
        population = f"{tmp}/pop.csv"
        _plan_lift("population", "--n", str(args.n), "--seed", "1", "--out", population)
        for executor in executors:
            out = f"{tmp}/{executor}"
            start = time.perf_counter()
            _plan_lift("sweep", population, "--out", out, "--workers", str(args.workers),
                       "--executor", executor)
            elapsed = time.perf_counter() - start
            with open(f"{out}/results.csv") as f:
                rows = list(csv.DictReader(f))
            solved = sum(r["status"] == "solved" for r in rows)
            print(f"{executor:<6} {args.n} subjects, {args.workers} workers: {elapsed:6.1f} s, "
                  f"{args.n / elapsed:5.1f} subjects/s, {solved}/{len(rows)} solved", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
