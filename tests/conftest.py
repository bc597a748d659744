import os
import pathlib
import tempfile

import pytest

# Tests build their NLPs in-process: a user's compiled cache must not change what they
# exercise (the cache has its own test, which sets its own folder).
os.environ["PLAN_LIFT_CACHE"] = tempfile.mkdtemp(prefix="plan-lift-test-cache-")
# ... and compile nothing in the background (minutes of a core per NLP on a shared
# machine); tests/test_solver_cache.py turns it on where it tests it.
os.environ["PLAN_LIFT_COMPILE"] = "0"

from planner.inputs.subject import study_subject

REPO = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"


@pytest.fixture(scope="session")
def average():
    return study_subject()


class ExampleRun:
    """One `plan-lift EXAMPLE --out DIR [flags]` run: its exit code, what it printed, the
    folder holding its output folder (`folder`), the output folder (`out`, named as the
    example: compare labels a plan by its folder's name) and its plan.json (`plan`)."""

    def __init__(self, code: int, printed: str, folder: pathlib.Path, out: pathlib.Path):
        self.code, self.printed, self.folder, self.out = code, printed, folder, out

    @property
    def plan(self) -> dict:
        import json
        return json.loads((self.out / "plan.json").read_text())


@pytest.fixture(scope="session")
def planned_example(tmp_path_factory):
    """`planned_example(name, *flags)`: the shipped example planned by the command as a
    user runs it (figures, curves), once per session however many tests read it. The plan
    each-example test, the plan-on-its-curve test and the regression cases on the default
    model read the same run: each was its own 20-30 s run of the same plan (figures or
    not, --json or not: the same plan.json)."""
    import contextlib
    import io
    from cli.main import main
    runs = {}

    def run(example: str, *flags: str) -> ExampleRun:
        key = (example, flags)
        if key not in runs:
            folder = tmp_path_factory.mktemp("planned")
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                code = main([str(EXAMPLES / f"{example}.yaml"), "--out", str(folder / example),
                             *flags])
            runs[key] = ExampleRun(code, printed.getvalue(), folder, folder / example)
        return runs[key]
    return run
