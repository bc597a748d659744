"""plan-lift score (issue 16): a recorded bar path against the lifter's optimal plan."""
import json

import numpy as np
import pinocchio as pin
import pytest

from cli.files import read_subject
from cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from planner.model.arm_fit import fit_arm
from planner.inputs.bar_kinematics import concentric_phases, smoothed
from planner.inputs.settings import PlanSettings
from planner.solve.multistart import plan
from planner.inputs.exercise import flat_bench
from planner.model.arm import ArmModel
from planner.report.quantities import efforts
from planner.inputs.recording import RecordingError, from_columns
from planner.output.synthetic_recording import bar_path_rows
from tests.conftest import EXAMPLES

SUBJECT = EXAMPLES / "case-elbow.yaml"


@pytest.fixture(scope="module")
def case_elbow():
    """The plan `plan-lift score` compares with (its settings), for the recorded 2 s."""
    subject = read_subject(SUBJECT)
    best = plan(subject, PlanSettings(model="B", inertia="anatomical", refine=True))
    assert best.status == "solved"
    return subject, best


def _csv(path, rows, header="frame,x_px,y_px"):
    path.write_text(header + "\n" + "".join(",".join(map(str, r)) + "\n" for r in rows))
    return path


def _score(tmp_path, csv, *extra):
    out = tmp_path / f"score-{csv.stem}"
    code = main(["score", str(SUBJECT), str(csv), "--out", str(out), "--json", "--quiet",
                 *extra])
    return code, out


def test_inverse_dynamics_of_the_plan_gives_the_plans_torques(case_elbow):
    """Physics check of the scoring chain on the plan itself: Pinocchio's RNEA on the
    plan's angles and velocities (accelerations by differences) gives its effort, and the
    inverse kinematics of its hand path gives back its angles."""
    subject, best = case_elbow
    arm = ArmModel.build(subject, "B", "anatomical", flat_bench())
    q, v = arm.from_study(best.q_rad), arm.from_study(best.v_rad_s)
    dt = best.time_s[1] - best.time_s[0]
    a = np.gradient(v, dt, axis=0, edge_order=2)
    data = arm.pin_model.createData()
    tau = arm.to_study(np.array([pin.rnea(arm.pin_model, data, *x) for x in zip(q, v, a)]))
    for joint, effort in efforts(tau, dt, best.joints).items():
        assert effort == pytest.approx(best.effort_Nms[joint], rel=5e-3)
    fitted = fit_arm(arm, best, flat_bench(), best.hand_path_m)
    assert fitted.fit_error_m < 1e-6
    assert np.degrees(np.abs(fitted.q_rad - best.q_rad)).max() < 0.05
    for joint, effort in efforts(fitted.tau_Nm, dt, best.joints).items():
        assert effort == pytest.approx(best.effort_Nms[joint], rel=1e-2)


def test_the_plans_own_path_scores_within_3_pct_and_a_worse_one_clearly_more(
        case_elbow, tmp_path, capsys):
    _, best = case_elbow
    own = _csv(tmp_path / "own.csv", bar_path_rows(best, fps=30, mm_per_px=1.0))
    assert all(isinstance(v, int) for row in bar_path_rows(best) for v in row)   # whole px
    code, out = _score(tmp_path, own, "--fps", "30", "--scale-mm-per-px", "1")
    assert code == EXIT_OK
    result = json.loads(capsys.readouterr().out)
    assert set(result) >= {"excess_effort_pct", "grip_width_pct", "max_path_difference_cm"}
    assert set(result["excess_effort_pct"]) == {*best.joints, "total"}
    assert abs(result["excess_effort_pct"]["total"]) <= 3.0
    assert result["max_path_difference_cm"] < 1.0
    assert (out / "score_overlay.png").stat().st_size > 20_000
    # The bar drifting 10 cm towards the feet in mid-lift (over the belly).
    worse = _csv(tmp_path / "worse.csv", bar_path_rows(best, fps=30, mm_per_px=1.0,
                                                       bow_cm=10.0))
    code, _ = _score(tmp_path, worse, "--fps", "30", "--scale-mm-per-px", "1")
    assert code == EXIT_OK
    bad = json.loads(capsys.readouterr().out)
    assert bad["excess_effort_pct"]["total"] >= 4.0 + abs(result["excess_effort_pct"]["total"])
    # Measured 7.90 cm for the 10 cm bow on case-elbow's 163.2 % plan (since the cited
    # pitch floor, 2026-12-20; more than 8 on the earlier 100 % plan): most of the bow.
    assert bad["max_path_difference_cm"] > 7.0
    assert bad["repetitions"][0]["path_difference_towards"] == "feet"
    assert "over your shoulders sooner" in bad["repetitions"][0]["advice"]


def test_repetitions_and_pauses_are_split(case_elbow):
    _, best = case_elbow
    rows = np.array(bar_path_rows(best, fps=30, mm_per_px=1.6, repetitions=3, pause_s=0.6,
                                  jitter_px=0.7, seed=3), float)
    recording = from_columns({"frame": rows[:, 0], "x_px": rows[:, 1], "y_px": rows[:, 2]},
                             "rec.csv", fps=30, scale_mm_per_px=1.6)
    phases = concentric_phases(smoothed(recording, "rec.csv"), "rec.csv")
    assert len(phases) == 3
    rise = best.hand_path_m[-1, 2] - best.hand_path_m[0, 2]
    for phase in phases:
        # The pauses are not the press (2.0 s = 60 frames). Durations are whole frames,
        # compared as frames (as float seconds 63 frames came out 2.1000000000000005).
        # Measured: 58, 55, 58 frames, each phase starting on the frame its press does (the
        # pause at the chest counted on both sides of its lowest sample); before, the
        # second kept 8 frames of its pause (63 frames).
        assert 51 <= round(phase.duration_s * 30) <= 63
        assert phase.rise_m == pytest.approx(rise, abs=0.01)


def test_the_shipped_recording_scores(tmp_path, capsys):
    csv = EXAMPLES / "recorded-case-elbow.csv"
    assert "SYNTHETIC" in csv.read_text().splitlines()[0]
    out = tmp_path / "ex"
    assert main(["score", str(SUBJECT), str(csv), "--fps", "30", "--plate-mm", "450",
                 "--out", str(out), "--quiet"]) == EXIT_OK
    text = capsys.readouterr().out
    assert "2 repetition(s)" in text and "rep 2" in text
    assert (out / "score_overlay.png").exists() and (out / "score.json").exists()


@pytest.mark.parametrize("content, extra, message", [
    ("frame,x_px,y_px\n" + "".join(f"{k},1,{k}\n" for k in range(5)), ["--fps", "30",
     "--scale-mm-per-px", "1"], "5 rows; a bar path needs at least 10"),
    ("time_s,x_mm,y_mm\n" + "".join(f"{t},0,{k}\n" for k, t in
                                    enumerate([0, .1, .2, .2, .4, .5, .6, .7, .8, .9, 1])), [],
     "column 'time_s' must increase from row to row; it does not at row 5"),
    ("frame,x_px,y_px\n" + "".join(f"{k},1,{k}\n" for k in range(20)), ["--fps", "30"],
     "the scale is missing"),
    ("frame,x_px,y_px\n" + "".join(f"{k},1,{k}\n" for k in range(20)),
     ["--fps", "30", "--plate-mm", "450"],
     "needs a column 'plate_px'"),
    ("frame,x_mm,y_mm\n" + "".join(f"{k},1,{k}\n" for k in range(20)), [],
     "column 'frame' needs the frame rate: give --fps"),
    ("frame,u,v\n" + "".join(f"{k},1,{k}\n" for k in range(20)), ["--fps", "30"],
     "no bar position columns"),
    ("time_s,x_mm,y_mm\n" + "".join(f"{k / 30},0,{np.sin(k / 5)}\n" for k in range(90)), [],
     "the bar rises at most"),
    ("time_s,x_mm,y_mm\n" + "".join(f"{k},0,{k}\n" for k in range(20)), [],
     "samples per second is too few"),
    ("time_s,x_mm,y_mm\n0,1\n" + "".join(f"{k},0,{k}\n" for k in range(20)), [],
     "row 2 has 2 values for 3 columns"),
    ("time_s,x_mm,x_mm\n" + "".join(f"{k},0,{k}\n" for k in range(20)), [],
     "a column name is given twice"),
])
def test_a_csv_that_cannot_be_a_bar_path_exits_2(tmp_path, capsys, content, extra, message):
    csv = tmp_path / "rec.csv"
    csv.write_text(content)
    code, out = _score(tmp_path, csv, *extra)
    err = capsys.readouterr().err
    assert code == EXIT_BAD_INPUT
    assert message in err and str(csv) in err and "Traceback" not in err
    assert not out.exists()


def test_y_axis_from_the_files_comment():
    columns = {"time_s": np.arange(12) / 30, "x_mm": np.zeros(12), "y_mm": np.arange(12.0)}
    up = from_columns(columns, "r", y_axis="up")
    down = from_columns(columns, "r", y_axis="down")
    assert up.z_m[-1] == pytest.approx(0.011) and down.z_m[-1] == pytest.approx(-0.011)
    with pytest.raises(RecordingError, match="scale is missing"):
        from_columns({"frame": np.arange(12.0), "x_px": np.zeros(12), "y_px": np.zeros(12)},
                     "r", fps=30)
