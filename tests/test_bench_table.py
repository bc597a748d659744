"""benchmarks/bench_table.py: it covers every row of issue 15's table, and a --quick run of
one cheap row measures both trees and writes well-formed output. Nothing here looks at
how long anything took."""
import json
import pathlib
import subprocess
import sys

import pytest

BENCHMARKS = pathlib.Path(__file__).resolve().parents[1] / "benchmarks"
sys.path.insert(0, str(BENCHMARKS))

import bench_table  # noqa: E402

# The "what a user runs" column of issue 15's table, verbatim.
ISSUE_ROWS = (
    "`plan-lift examples/case-elbow.yaml` in a fresh process (3 starts, grip curve, figures, "
    "animation)",
    "default-problem solve, NLP built in-process (no separate cache step)",
    "`plan-lift examples/asymmetric.yaml` (B2, both arms, curves)",
    "`plan-lift examples/asymmetric.yaml --model C2`",
    "two-arm grip curve point",
    "`plan-lift study` (46 tests)",
    "`plan-lift sweep` of 200 population subjects, 2 workers",
    "`plan-lift cache warm` (compile the NLP's C code)",
)


def test_rows_cover_every_row_of_the_issue_table():
    issues = [row.issue for row in bench_table.ROWS]
    assert set(ISSUE_ROWS) <= set(issues)
    # + C2 --no-curves, + the plan again with the first run's compiled code, + --help and
    # a bad subject file in a fresh process
    assert len(issues) == len(set(issues)) == len(ISSUE_ROWS) + 4
    assert bench_table.BY_ID["plan-again"].reuses_cache
    assert "--no-curves" in bench_table.BY_ID["c2-no-curves"].argv
    assert all(row.target for row in bench_table.ROWS)


def test_selecting_the_grip_point_runs_its_source_rows():
    assert bench_table.selected("grip-point") == ["b2", "c2", "grip-point"]
    with pytest.raises(SystemExit):
        bench_table.selected("nonsense")


def _reference():
    """a311291 where the clone has it (a shallow CI clone may not): any other commit
    exercises the same machinery."""
    has = subprocess.run(["git", "cat-file", "-e", "a311291^{commit}"], cwd=bench_table.REPO,
                         capture_output=True).returncode == 0
    return "a311291" if has else "HEAD"


def test_quick_row_runs_both_trees(tmp_path):
    """--long-s 0: every first run is "long", so 2 repeats give one run each, marked."""
    out = tmp_path / "table.json"
    done = subprocess.run([sys.executable, str(BENCHMARKS / "bench_table.py"), "--rows", "study",
                           "--quick", "--repeats", "2", "--long-s", "0",
                           "--reference", _reference(), "--json", str(out)],
                          capture_output=True, text=True, check=True)
    data = json.loads(out.read_text())
    session, row = data["session"], data["rows"]["study"]
    assert list(data["rows"]) == ["study"]
    reference_tree = pathlib.Path(session["code"]["reference"]["planner"]).parents[1]
    assert reference_tree != bench_table.REPO
    assert not reference_tree.exists()                       # the worktree is gone
    assert str(reference_tree) not in subprocess.run(
        ["git", "worktree", "list"], cwd=bench_table.REPO, capture_output=True,
        text=True).stdout
    for name in ("current", "reference"):
        side = row[name]
        assert [r["exit"] for r in side["runs"]] == [0] and side["failed_runs"] == 0
        assert side["median"] > 0 and side["one_run"]
    assert row["ratio"] > 0 and row["target"] == "≤ 10 s"
    lines = done.stdout.splitlines()
    assert lines[0].startswith("row") and "issue target" in lines[0]
    assert lines[1].startswith("study") and "[1 run]" in lines[1] and "x" in lines[1]


def test_grip_point_row_takes_every_point_of_both_curves():
    def side(*runs):
        return bench_table.summarise([{"exit": 0, "s": 100.0, "grip_point_solve_s": list(p)}
                                      for p in runs], "s")
    measured = {"b2": {"current": side([1.0, 2.0]), "reference": side([5.0])},
                "c2": {"current": side([9.0]), "reference": side([])}}
    row = bench_table.grip_point_row(measured)
    assert (row["current"]["median"], row["current"]["max"], row["current"]["n"]) == (2.0, 9.0, 3)
    assert row["reference"]["n"] == 1 and row["current"]["one_run"]
    assert bench_table.fmt(row["current"]) == "2 (1-9) s [1 run]"
    assert bench_table.fmt(bench_table.summarise([], "s")) == "no data"
    failed = bench_table.summarise([{"exit": 1, "s": 0.5}, {"exit": 0, "s": 0.25}], "s")
    assert bench_table.fmt(failed) == "375 (250-500) ms [exit 1]"
    bad_input = bench_table.summarise([{"exit": 2, "s": 0.5}, {"exit": 0, "s": 0.25}], "s", 2)
    assert bench_table.fmt(bad_input) == "375 (250-500) ms [exit 0]"   # 2 was expected
