"""Solver failure, interruption, determinism, and fuzzing of the loader and the CLI."""
import contextlib
import io
import json
import pathlib
import subprocess
import sys

import pytest
import yaml
from hypothesis import HealthCheck, assume, given, settings, strategies as st

from cli.files import UserError, read_subject
from cli.main import EXIT_OK, EXIT_SOLVER_FAILED, main
from planner.inputs.subject import Subject, SubjectError
from tests.conftest import EXAMPLES, REPO

AVERAGE = str(EXAMPLES / "average.yaml")


def test_solver_failure_is_visible(tmp_path, capsys):
    out = tmp_path / "out"
    code = main([AVERAGE, "--max-iterations", "3", "--out", str(out)])
    assert code == EXIT_SOLVER_FAILED
    err = capsys.readouterr().err
    assert "no valid plan" in err and "Maximum_Iterations_Exceeded" in err
    assert "most violated: " in err and " at t=" in err
    assert sorted(p.name for p in out.iterdir()) == ["plan.json"]     # nothing that reads as a plan
    plan = json.loads((out / "plan.json").read_text())
    assert plan["status"] == "failed" and plan["warnings"]
    assert plan["violations"] and {"constraint", "time_s", "amount", "unit"} <= set(plan["violations"][0])


def test_failed_plan_flags_collocation_and_resimulation():
    from planner.inputs.settings import PlanSettings
    from planner.solve.multistart import plan
    from planner.inputs.subject import study_subject
    failed = plan(study_subject(), PlanSettings(max_iterations=3, inertia="study", refine=False))
    assert failed.status == "failed"
    assert any("collocation error" in w for w in failed.warnings)
    assert any("re-simulation error" in w for w in failed.warnings)


def test_resimulation_detects_a_broken_trajectory():
    from planner.inputs.settings import PlanSettings
    from planner.solve.multistart import plan
    from planner.model.arm import ArmModel
    from planner.report.checks import resimulation_errors
    from planner.inputs.subject import study_subject
    good = plan(study_subject(), PlanSettings(model="A", inertia="study", refine=False))
    arm = ArmModel.build(study_subject(), "A", inertia="study")
    x = __import__("numpy").hstack([good.q_rad, good.v_rad_s])
    assert resimulation_errors(arm, x, good.tau_Nm, 0.02).max() < 1e-5
    x[50, 0] += 1e-3
    errors = resimulation_errors(arm, x, good.tau_Nm, 0.02)
    assert errors[49] > 5e-4 and errors[50] > 5e-4


class _Interrupt(BaseException):
    pass


@pytest.mark.parametrize("existing", [False, True])
def test_interrupted_write_leaves_no_half_written_output(tmp_path, monkeypatch, existing):
    out = tmp_path / "out"
    if existing:
        out.mkdir()
        (out / "plan.json").write_text("old plan")
    calls = []
    real = pathlib.Path.write_bytes

    def flaky(self, data):
        calls.append(self.name)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real(self, data)

    monkeypatch.setattr(pathlib.Path, "write_bytes", flaky)
    code = main([AVERAGE, "--model", "A", "--no-figures", "--out", str(out), "--force"])
    assert code == 130
    if existing:
        assert [p.name for p in out.iterdir()] == ["plan.json"]
        assert (out / "plan.json").read_text() == "old plan"
    else:
        assert not out.exists()
    assert [p.name for p in tmp_path.iterdir()] == (["out"] if existing else [])


def _run_json(tmp_path, name):
    result = subprocess.run([sys.executable, "-m", "cli", "examples/case-elbow.yaml", "--json",
                             "--no-figures", "--out", str(tmp_path / name)],
                            cwd=REPO, capture_output=True, text=True, check=True)
    return _comparable(json.loads(result.stdout))


def _comparable(plan):
    """The plan without its timings (which differ run to run)."""
    for key in ("solve_s", "build_s", "model_build_s", "nlp_build_s", "nlp_first_build_s",
                "model_first_build_s",
                "time_split_s", "all_starts_solve_s"):
        plan["solver"].pop(key, None)
    for start in plan["solver"].get("starts", []):
        start.pop("solve_s")
    for curve in ("grip_curve", "flare_curve"):
        if plan.get(curve):
            plan[curve].pop("solve_s")
            for point in plan[curve]["points"]:
                point.pop("solve_s", None)
    return plan


def test_same_input_gives_the_same_plan(tmp_path, planned_example):
    """A fresh process plans case-elbow as this one did (the run the other tests share,
    tests/conftest.py; its figures change no number): the same plan.json, bit for bit."""
    run = planned_example("case-elbow")
    assert run.code == 0
    assert _run_json(tmp_path, "again") == _comparable(run.plan)


# --- fuzzing ----------------------------------------------------------------------

scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True),
                    st.text(max_size=20))
documents = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=12), inner, max_size=6)),
    max_leaves=20)
FIELDS = ["name", "body_mass_kg", "upper_arm_m", "forearm_m", "biacromial_m", "shoulder",
          "elbow", "hand_m"]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(document=documents)
def test_arbitrary_yaml_documents_load_or_fail_clearly(document, tmp_path):
    path = tmp_path / "fuzz.yaml"
    path.write_text(yaml.safe_dump(document))
    try:
        assert isinstance(read_subject(path), Subject)
    except UserError as error:
        assert str(path) in str(error)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=300))
def test_arbitrary_text_loads_or_fails_clearly(text, tmp_path):
    path = tmp_path / "fuzz.yaml"
    path.write_bytes(text.encode("utf-8", errors="replace"))   # lone surrogates -> '?' 
    try:
        read_subject(path)
    except UserError as error:
        assert str(path) in str(error)


@settings(max_examples=200, deadline=None)
@given(field=st.sampled_from(FIELDS), value=scalars)
def test_arbitrary_field_values_are_validated(field, value):
    data = dict(name="x", body_mass_kg=70, upper_arm_m=0.3, forearm_m=0.25, biacromial_m=0.4)
    data[field] = value
    try:
        subject = Subject.from_mapping(data, source="fuzz")
    except SubjectError as error:
        assert "fuzz" in str(error)
    else:
        assert 30 <= subject.body_mass_kg <= 250 and 0.15 <= subject.forearm_m <= 0.5


TOKENS = ["--model", "A", "B", "A3", "Z", "--grip", "free", "150", "-1", "--weights", "1,1,1",
          "--intervals", "0", "10", "--duration", "nan", "--scheme", "trapezoidal", "--json",
          "--out", "--force", "--straight-path", "--hand-on-bar", "exact", "--inertia", "--",
          "-h", "--bogus", "x"]


@settings(max_examples=200, deadline=None)
@given(tokens=st.lists(st.one_of(st.sampled_from(TOKENS), st.text(max_size=8)), max_size=8))
def test_arbitrary_arguments_never_crash(tokens):
    # The subject file does not exist, so no argument list can start a solve. --debug asks
    # for tracebacks on purpose; Hypothesis finds it among the CLI's string constants.
    assume("--debug" not in tokens)
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        code = main(["/nonexistent/subject.yaml"] + tokens)
    assert code in (EXIT_OK, 2)
    assert "Traceback" not in err.getvalue() and "internal error" not in err.getvalue()
