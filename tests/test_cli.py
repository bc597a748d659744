"""plan-lift end to end: examples, files, JSON, exit codes and error messages."""
import csv
import json

import numpy as np
import pytest

from cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from tests.conftest import EXAMPLES

EXAMPLE_FILES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))


def test_examples_shipped():
    assert {"case-shoulder.yaml", "case-elbow.yaml", "average.yaml"} <= set(EXAMPLE_FILES)


# The two-arm example's grip curve takes ~1 min (6 solves of 5-10 s); test_issue7.py
# tests two-arm curves on a short grid.
EXAMPLE_ARGS = {"asymmetric.yaml": ["--no-curves"]}


# Measured on a fresh clone beside the slow tier (2026-12-20, load 3-5): loaded-elbow-pain
# 257 s, asymmetric 224 s, loaded-shoulder-pain 102 s (the held-pitch start, the cited
# pitch floor's wider grips and the two-arm level band): the slow tier plans them.
SLOW_EXAMPLES = {"loaded-elbow-pain.yaml", "asymmetric.yaml", "loaded-shoulder-pain.yaml"}


@pytest.mark.parametrize("example", [
    pytest.param(name, marks=pytest.mark.slow) if name in SLOW_EXAMPLES else name
    for name in EXAMPLE_FILES])
def test_plan_each_example(example, planned_example):
    # The run the plan-on-its-curve and regression tests read too (tests/conftest.py).
    run = planned_example(example.removesuffix(".yaml"), *EXAMPLE_ARGS.get(example, []))
    out, tmp_path = run.out, run.folder
    assert run.code == EXIT_OK
    printed = run.printed
    assert "grip width" in printed and "effort" in printed and "Solve_Succeeded" in printed
    files = {p.name for p in out.iterdir()}
    name = example.removesuffix(".yaml")
    assert {"plan.json", "trajectory.csv", f"{name}-model-{'B2' if name == 'asymmetric' else 'B'}.urdf", "bar_path_3d.png",
            "bar_path_projections.png", "joint_angles.png", "torques.png",
            "collocation_error.png"} <= files
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]   # no staging left
    plan = json.loads((out / "plan.json").read_text())
    with open(out / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    # 100 intervals, or more where a start was re-solved on a finer mesh (asymmetric.yaml's
    # best start, on 150).
    knots = plan["settings"]["intervals"] + 1
    assert len(rows) == len(plan["time_s"]) == knots
    assert knots == 101 or plan["solver"]["refinement"]["kept"] == "refined"
    for j, joint in enumerate(plan["joints"]):
        assert np.allclose([float(r[f"tau_{joint}_Nm"]) for r in rows],
                           np.array(plan["tau_Nm"])[:, j], atol=1e-11)
        assert np.allclose([float(r[f"q_{joint}_rad"]) for r in rows],
                           np.array(plan["q_rad"])[:, j], atol=1e-11)
        dt = plan["settings"]["duration_s"] / plan["settings"]["intervals"]
        effort = np.sum(np.abs([float(r[f"tau_{joint}_Nm"]) for r in rows])) * dt
        assert effort == pytest.approx(plan["effort_Nms"][joint], rel=1e-9)
    assert np.allclose([[float(r[f"hand_{a}_m"]) for a in "xyz"] for r in rows],
                       plan["hand_path_m"], atol=1e-11)
    for key in ("model", "weights", "time_s", "q_rad", "v_rad_s", "tau_Nm", "hand_path_m",
                "effort_Nms", "peak_torque_Nm", "yaw_start_deg", "yaw_end_deg", "grip_width_cm",
                "grip_width_pct", "path_deviation_cm", "path_shape", "max_collocation_error",
                "solver"):
        assert key in plan
    assert set(plan["solver"]) >= {"status", "iterations", "model_build_s", "nlp_build_s",
                                   "solve_s"}
    # The arm and NLP this process built (a later start reuses them and builds nothing).
    assert plan["solver"]["model_first_build_s"] > 0 and plan["solver"]["nlp_first_build_s"] > 0
    assert plan["status"] == "solved" and plan["max_collocation_error"] < 1e-7
    assert (out / f"{name}-model-{'B2' if name == 'asymmetric' else 'B'}.urdf").read_text().startswith("<?xml")


def test_json_to_stdout_and_switches(tmp_path, capsys):
    code = main([str(EXAMPLES / "average.yaml"), "--model", "A", "--weights", "10,1",
                 "--intervals", "40", "--duration", "1.5", "--no-figures", "--json",
                 "--out", str(tmp_path / "a")])
    assert code == EXIT_OK
    plan = json.loads(capsys.readouterr().out)
    assert plan["model"] == "A" and plan["weights"] == {"shoulder_pitch": 10.0, "elbow": 1.0}
    assert len(plan["time_s"]) == 41 and plan["time_s"][-1] == 1.5
    assert plan["yaw_start_deg"] is None and plan["grip_width_pct"] == 100.0


def test_existing_output_folder_needs_force(tmp_path, capsys):
    out = tmp_path / "kept"
    out.mkdir()
    (out / "mine.txt").write_text("precious")
    args = [str(EXAMPLES / "average.yaml"), "--model", "A", "--no-figures", "--out", str(out)]
    assert main(args) == EXIT_BAD_INPUT
    assert "exists; use --force" in capsys.readouterr().err
    assert (out / "mine.txt").read_text() == "precious"
    assert main(args + ["--force"]) == EXIT_OK
    assert (out / "plan.json").exists() and not (out / "mine.txt").exists()


@pytest.mark.parametrize("args, message", [
    ([], "give a subject YAML file"),
    (["missing.yaml"], "no such file"),
    (["{examples}/average.yaml", "--grip", "wide"], "expected 'free' or a percentage"),
    (["{examples}/average.yaml", "--weights", "1,x,1"], "comma-separated numbers"),
    (["{examples}/average.yaml", "--weights", "1,1"], "needs 3 weights"),
    (["{examples}/average.yaml", "--model", "Z"], "invalid choice"),
    (["{examples}/average.yaml", "--intervals", "0"], "must be positive"),
    (["{examples}/average.yaml", "--grip", "290"], "not reachable"),
    (["{examples}/average.yaml", "--model", "A", "--grip", "150"], "planar"),
    (["{examples}"], "is a directory"),
])
def test_bad_input_exits_2_with_a_clear_message(args, message, tmp_path, capsys):
    args = [a.format(examples=EXAMPLES) for a in args]
    if args:
        args += ["--out", str(tmp_path / "o")]
    assert main(args) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_bad_subject_file_names_file_and_field(tmp_path, capsys):
    subject = tmp_path / "s.yaml"
    subject.write_text((EXAMPLES / "average.yaml").read_text().replace("0.2342", "23.42"))
    assert main([str(subject), "--out", str(tmp_path / "o")]) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert str(subject) in err and "forearm_m" in err and "centimetres" in err


def test_help_exits_0(capsys):
    assert main(["--help"]) == EXIT_OK
    assert "--grip" in capsys.readouterr().out


def test_progress_goes_to_stderr_and_quiet_silences_it(tmp_path, capsys):
    args = [str(EXAMPLES / "average.yaml"), "--no-figures", "--no-curves"]
    assert main(args + ["--out", str(tmp_path / "a")]) == EXIT_OK
    out, err = capsys.readouterr()
    # The default 3 starts and one with the chest start pitch held on its top
    # (planner.problems.held_pitch).
    assert "plan-lift: start 1/4: solved, objective" in err and "start 4/4" in err
    assert "start 1/4" not in out
    assert main(args + ["--quiet", "--out", str(tmp_path / "b")]) == EXIT_OK
    assert capsys.readouterr().err == ""


def test_curve_line_says_when_the_plan_beats_every_grid_point():
    from cli.summary import _curve_line
    curve = {"points": [{"status": "solved"}, {"status": "failed"}], "best": 140.0,
             "best_objective": 6109.0, "band": [140.0, 160.0], "band_fraction": 0.02,
             "solve_s": 69.0}
    line = _curve_line(curve, "%", "grip curve", 5931.6)
    assert "best grid point 140 %" in line and "1 solved, 1 failed" in line
    assert "the plan itself (objective 5931.6) is more than 2 % better" in line
    assert "the plan itself" not in _curve_line(curve, "%", "grip curve", 6100.0)
