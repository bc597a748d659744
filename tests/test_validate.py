"""plan-lift validate (issue 14, part 8): the bar-motion measures, the table machinery on
the real measurements.yaml rows, the CLI's --json shape and exit codes; one real quantity
end to end (slow).

The fast tests replace the planner by FAKE plans whose trends are set here (TEST INPUTS,
not model results): they check that each quantity reads the right plans and fields, that
a number outside its band disagrees, and that a failed plan or a missing dependency gives
"not computed" with its reason, never a number.
"""
import functools
import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

import planner.validate.run as run_module
from cli.main import EXIT_BAD_INPUT, EXIT_OK, EXIT_SOLVER_FAILED, main
from planner.validate.bar_forces import sticking_lateral_pct
from planner.validate.bar_motion import MOVING_UP_M_S, sticking_period, take_off, vertical_velocity
from planner.validate.conditions import LOAD_SHARE, ValidationSetup
from planner.validate.run import NOT_COMPUTED, validate
from planner.validation import AGREES, DISAGREES, NOT_ASSESSABLE
from tests.conftest import EXAMPLES
from cli.files import read_subject

SUBJECT = EXAMPLES / "loaded.yaml"
T = np.linspace(0.0, 2.0, 201)


# --- bar motion on profiles whose answer is known ------------------------------------

def _height(velocity):
    """Bar height (m) from a velocity profile, integrated exactly enough (trapezoid on 201
    knots of a smooth profile)."""
    v = velocity(T)
    return np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(T))])


def dip(t):
    """Up fast, a dip, up again, rest at lockout: peak near 0.3 s, minimum near 1.2 s."""
    return (0.6 * np.sin(np.pi * t / 2.0) ** 2 * (1.0 + 0.0 * t)
            + 0.5 * np.exp(-((t - 0.3) / 0.15) ** 2) - 0.25 * np.exp(-((t - 1.2) / 0.2) ** 2)
            ) * np.sin(np.pi * t / 2.0)


def test_velocity_is_the_height_derivative():
    z = 0.1 * np.sin(T)
    assert np.max(np.abs(vertical_velocity(T, z) - 0.1 * np.cos(T))) < 1e-4


def test_sticking_period_of_a_dip():
    period = sticking_period(T, _height(dip))
    v = dip(T)
    peak = next(i for i in range(1, len(T) - 1) if v[i - 1] <= v[i] > v[i + 1])
    low = next(i for i in range(peak + 1, len(T) - 1) if v[i - 1] > v[i] <= v[i + 1])
    rise = np.flatnonzero(v > MOVING_UP_M_S)[0] - 1       # the bar leaves the chest
    assert period["has_sticking_period"] == 1
    assert period["upward_start_s"] == pytest.approx(T[rise], abs=0.011)
    assert period["sticking_start_s"] == pytest.approx(T[peak] - T[rise], abs=0.021)
    assert period["sticking_duration_s"] == pytest.approx(T[low] - T[peak], abs=0.021)
    assert period["sticking_bar_height_cm"] == pytest.approx(100 * _height(dip)[low], abs=0.1)


def test_no_sticking_period_without_a_dip():
    period = sticking_period(T, _height(lambda t: np.sin(np.pi * t / 2.0)))
    assert period["has_sticking_period"] == 0 and period["sticking_start_s"] is None


def test_the_rest_at_lockout_is_no_sticking_period():
    """Up and slowing to rest, the bar sinking 2 um at the knot before the end and
    settling 1 um back (the rest's undershoot, as on the 140 % muscle max-load): a local
    minimum of the velocity before the last knot, but the bar never speeds up again after
    it, so it is the lockout, not a sticking point."""
    z = _height(lambda t: np.sin(np.pi * t / 2.0) ** 2)
    z[-2], z[-1] = z[-3] - 2e-6, z[-3] - 1e-6
    v = vertical_velocity(T, z)
    assert v[-2] < min(v[-3], v[-1]) and v[-2] < 0       # the minimum the old rule took
    assert sticking_period(T, z)["has_sticking_period"] == 0
    assert sticking_period(T, _height(dip))["has_sticking_period"] == 1


@pytest.mark.parametrize("angle_deg", [30.0, 60.3, 90.0, 110.0])
def test_take_off_angle_of_a_straight_path(angle_deg):
    # A straight path at a known angle towards the head (-x), then straight up.
    z = _height(dip)
    s = np.minimum(z, z[60])
    a = math.radians(angle_deg)
    path = np.column_stack([0.27 - s * math.cos(a) / math.sin(a), np.zeros_like(z), z])
    shape = take_off(T, path)
    assert shape["take_off_angle_deg"] == pytest.approx(angle_deg, abs=1e-6)
    assert shape["horizontal_travel_toward_head_cm"] == pytest.approx(
        100 * (0.27 - path[-1, 0]), abs=1e-9)


# --- the table on FAKE plans ---------------------------------------------------------

MUSCLES = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "PECM1", "PECM2", "DELT1"]
JOINTS = ("shoulder_yaw", "shoulder_pitch", "shoulder_rotation", "elbow")


def fake_plan(grip, incline, load, status="solved", flip=False):
    """A FAKE plan with the published trends built in (flip=True reverses the grip
    trends): TEST INPUTS for the table machinery."""
    w = grip / 100.0 if not flip else 100.0 / grip
    knots = len(T)
    act = {"TRIlong": 1 / w, "TRIlat": 1 / w, "TRImed": 1 / w, "BIClong": w, "BICshort": w,
           "PECM1": 1 / w, "PECM2": 0.5 if incline else 0.6, "DELT1": 0.6 if incline else 0.5}
    tau = np.tile([0.0, 10.0 * w, 1.0, 5.0 / w], (knots, 1)) * (load / 60.0)
    z = _height(dip)
    path = np.column_stack([0.27 * (1 - z / z[-1]), np.zeros(knots), z])
    return SimpleNamespace(
        status=status, objective=1.0, warnings=[] if status == "solved" else ["FAKE failure"],
        solver={"iterations": 1, "build_s": 0.0, "solve_s": 0.0}, time_s=T, hand_path_m=path,
        joints=JOINTS, tau_Nm=tau, strength={"sticking": {"time_s": 1.0}},
        muscles={"names": MUSCLES, "activation": np.tile([act[m] for m in MUSCLES], (knots, 1))},
        joint_loads={"shoulder": {"shear_N": list(100.0 * w * np.ones(knots))}})


class FakePlanner:
    """Records what was asked; answers with FAKE plans."""

    def __init__(self, fail_grip=None, flip=False, max_load_kg=None):
        self.asked, self.max_loads, self.models = [], [], []
        self.fail_grip, self.flip, self.max_load_kg = fail_grip, flip, max_load_kg

    def solve(self, subject, settings):
        self.asked.append((settings.exercise.name, settings.grip, subject.bar_load_kg))
        self.models.append(settings.model)
        status = "failed" if settings.grip == self.fail_grip else "solved"
        return fake_plan(settings.grip, settings.exercise.name.startswith("incline"),
                         subject.bar_load_kg, status, self.flip)

    def max_load(self, subject, settings, grip=None):
        two_arms = settings.model == "C2"
        self.max_loads.append((settings.exercise.name, grip) + (("C2",) if two_arms else ()))
        self.models.append(settings.model)
        kg = self.max_load_kg(grip)
        plan = fake_plan(grip, settings.exercise.name.startswith("incline"), kg)
        if two_arms:
            plan.bar = fake_bar(FAKE_LATERAL_PCT[grip], kg)
        return SimpleNamespace(max_load_kg=kg, plan=plan)


# TEST INPUTS (% of the vertical push, + outward): each hand's push along the bar over the
# sticking period of the FAKE two-arm max-loads, inside each band (narrow, medium, wide).
FAKE_LATERAL_PCT = {100.0: -9.0, 140.0: -1.0, 170.0: 14.0}


def fake_bar(pct, kg, knots=None):
    """FAKE two-arm bar forces: each hand's vertical push varies over the lift; its push
    along the bar is `pct` % of it within the sticking period of `dip` and three times
    that outside it, so a number taken over the wrong knots is off."""
    period = sticking_period(T, _height(dip))
    first, last = period["knots"] if knots is None else knots
    vertical = 0.5 * kg * 9.81 * (1.0 + 0.3 * np.sin(3.0 * T))
    share = np.full(len(T), 3.0 * pct / 100.0)
    share[first:last + 1] = pct / 100.0
    forces = np.zeros((len(T), 6))
    forces[:, 2] = forces[:, 5] = -vertical          # the bar pushes each hand down
    lateral = (share * vertical).tolist()
    return {"hand_forces_N": forces.tolist(), "lateral_force_N": {"right": lateral,
                                                                  "left": lateral}}


# TEST INPUTS (kg): the FAKE max-loads by grip (flat and incline alike).
FAKE_MAX_LOAD_KG = {100.0: 50.0, 140.0: 54.0, 150.0: 55.0, 170.0: 52.0}


def _validate(fake, actuation="muscle", **kw):
    return validate(_setup(actuation), solve=fake.solve, find_max_load=fake.max_load, **kw)


def _fake(**kw):
    return FakePlanner(max_load_kg=FAKE_MAX_LOAD_KG.get, **kw)


def _setup(actuation="muscle"):
    return ValidationSetup(read_subject(SUBJECT), actuation=actuation, intervals=40)


def _rows(result):
    return {(r["quantity"], r["check"]): r for r in result["rows"]}


def test_each_condition_is_planned_once_at_a_share_of_its_reference_max_load():
    fake = _fake()
    result = _validate(fake)
    # EMG: flat 100/140/170 and incline-45 at 140, each at its own max-load's share;
    # shoulder loads: flat 100/150/200 at the 150 % grip's. Each once (150 % is both).
    own = lambda e, g: (e, g, pytest.approx(LOAD_SHARE * FAKE_MAX_LOAD_KG[g]))
    at_150 = lambda g: ("flat-bench", g, pytest.approx(LOAD_SHARE * 55.0))
    expected = [own("flat-bench", g) for g in (100.0, 140.0, 170.0)] + [
        own("incline-45", 140.0)] + [at_150(g) for g in (100.0, 150.0, 200.0)]
    assert len(fake.asked) == len(expected) == 7
    assert sorted(fake.asked) == sorted(expected, key=lambda t: (t[0], t[1], t[2].expected))
    rows = _rows(result)
    for key in [("shoulder_loads", c) for c in ("gh_shear_wide_vs_narrow",
                                                "shoulder_moment_wide_vs_narrow",
                                                "elbow_moment_narrow_vs_wide")] + \
               [("emg_trends", c) for c in ("triceps_narrow_vs_wide", "biceps_wide_vs_narrow",
                                            "pec_clavicular_narrow_vs_wide",
                                            "pec_sternal_flat_vs_incline45",
                                            "ant_delt_incline45_vs_flat")]:
        assert rows[key]["verdict"] == AGREES, key
        assert f"{LOAD_SHARE:.0%} of" in rows[key]["note"] and "max-load" in rows[key]["note"]
    # |(0, 10 w, 1)|, w = 2 vs 1, both grips at the same (150 % grip's) bar.
    assert rows[("shoulder_loads", "shoulder_moment_wide_vs_narrow")]["ours"] == pytest.approx(
        math.hypot(20.0, 1.0) / math.hypot(10.0, 1.0) - 1.0)
    # The push along the bar needs two-arm max-loads, torque-driven only: none asked for.
    for check in ("narrow_lateral_pct", "medium_lateral_pct", "wide_lateral_pct"):
        row = rows[("lateral_bar_force", check)]
        assert row["verdict"] == NOT_COMPUTED and "torque-driven only" in row["note"]
    assert all(settings_model == "C" for settings_model in fake.models)
    verdicts = {q["quantity"]: q["verdict"] for q in result["quantities"]}
    assert verdicts["shoulder_loads"] == verdicts["emg_trends"] == AGREES
    assert verdicts["lateral_bar_force"] == NOT_COMPUTED
    assert "max_load_available" not in result["setup"]


def test_reversed_trends_disagree():
    result = _validate(_fake(flip=True))
    rows = _rows(result)
    assert rows[("emg_trends", "triceps_narrow_vs_wide")]["verdict"] == DISAGREES
    assert rows[("shoulder_loads", "shoulder_moment_wide_vs_narrow")]["verdict"] == DISAGREES
    assert {q["quantity"]: q["verdict"] for q in result["quantities"]}["emg_trends"] == DISAGREES


def test_a_failed_plan_is_not_computed_with_its_reason():
    result = _validate(_fake(fail_grip=200.0))
    row = _rows(result)[("shoulder_loads", "gh_shear_wide_vs_narrow")]
    assert row["verdict"] == NOT_COMPUTED and row["ours"] is None
    assert "flat-bench at 200 % grip failed: FAKE failure" in row["note"]
    assert any(p["status"] == "failed" for p in result["plans"])


ONE_STEP = ({"from_intervals": 40, "to_intervals": 80, "fine_status": "failed",
             "fine_max_resimulation_error": 0.03, "fine_warnings": ["FAKE fine failure"],
             "kept": "original mesh"},
            "FAKE failure; re-solved on 80 intervals: failed, re-simulation error 3.00e-02 "
            "(FAKE fine failure); the 40-interval plan is the one reported")
# Two steps (planner.solve.refine.MAX_REFINE_STEPS): the first one's outcome is named too.
TWO_STEPS = ({"from_intervals": 100, "to_intervals": 240, "fine_status": "failed",
              "fine_max_resimulation_error": 0.0011, "fine_warnings": [],
              "steps": [{"intervals": 200, "status": "failed", "max_resimulation_error": 0.00121},
                        {"intervals": 240, "status": "failed", "max_resimulation_error": 0.0011}],
              "kept": "original mesh"},
             "FAKE failure; re-solved on 200 intervals: failed, re-simulation error 1.21e-03; "
             "re-solved on 240 intervals: failed, re-simulation error 1.10e-03; the "
             "100-interval plan is the one reported")


@pytest.mark.parametrize("refinement, said", [ONE_STEP, TWO_STEPS], ids=["one step", "two steps"])
def test_a_failed_plans_reason_says_what_its_refinement_gave(refinement, said):
    """The refinement's outcome (planner.solve.refine's record, FAKE numbers here) is part
    of the measured reason: the coarse plan's warning alone says more intervals may help."""
    fake = _fake(fail_grip=200.0)
    solve = fake.solve

    def refined_and_failed(subject, settings):
        plan = solve(subject, settings)
        if plan.status != "solved":
            plan.solver["refinement"] = dict(refinement)
        return plan
    result = validate(_setup(), solve=refined_and_failed, find_max_load=fake.max_load)
    assert said in _rows(result)[("shoulder_loads", "gh_shear_wide_vs_narrow")]["note"]


def test_torque_plans_have_no_joint_reactions_or_activations():
    result = _validate(_fake(), "torque")
    rows = _rows(result)
    assert rows[("shoulder_loads", "gh_shear_wide_vs_narrow")]["verdict"] == NOT_COMPUTED
    assert rows[("shoulder_loads", "elbow_moment_narrow_vs_wide")]["verdict"] == AGREES
    assert "no muscle activations" in rows[("emg_trends", "triceps_narrow_vs_wide")]["note"]


def test_with_max_load_the_sub_maximal_bars_are_a_share_of_it():
    fake = _fake()
    result = _validate(fake)
    # Each max-load once: flat 100/140/150/170 (1RM, sticking, bar path, loads), incline 140.
    assert sorted(fake.max_loads) == sorted([("flat-bench", g) for g in (100.0, 140.0, 150.0,
                                                                         170.0)]
                                            + [("incline-45", 140.0)])
    asked = {(e, g): load for e, g, load in fake.asked}
    assert asked[("flat-bench", 200.0)] == pytest.approx(LOAD_SHARE * 55.0)   # 150 %'s
    assert asked[("flat-bench", 170.0)] == pytest.approx(LOAD_SHARE * 52.0)   # its own
    rows = _rows(result)
    assert rows[("one_rm_by_grip", "wide_over_narrow")]["ours"] == pytest.approx(52.0 / 50.0)
    assert rows[("one_rm_by_grip", "medium_over_narrow")]["verdict"] == AGREES
    assert rows[("sticking_region", "has_sticking_period")]["ours"] == 1.0


def test_only_computes_the_asked_quantities():
    fake = _fake()
    result = _validate(fake, only=("bar_path_shape",))
    assert fake.asked == [] and fake.max_loads == [("flat-bench", 140.0)]
    rows = _rows(result)
    assert rows[("bar_path_shape", "take_off_angle_deg")]["ours"] is not None
    assert rows[("emg_trends", "triceps_narrow_vs_wide")]["note"].startswith("not asked")


def test_torque_lateral_force_rows_come_from_two_arm_max_loads():
    """Torque actuation: the lateral rows from two-arm (C2) max-loads at the paper's grips,
    each over its own plan's sticking period; the other quantities keep Model C."""
    fake = _fake()
    result = _validate(fake, "torque")
    rows = _rows(result)
    for check, grip in (("narrow_lateral_pct", 100.0), ("medium_lateral_pct", 140.0),
                        ("wide_lateral_pct", 170.0)):
        row = rows[("lateral_bar_force", check)]
        assert row["ours"] == pytest.approx(FAKE_LATERAL_PCT[grip]) and row["verdict"] == AGREES
        assert "two-arm (C2) max-load" in row["note"] and "sticking period" in row["note"]
    assert sorted(m for m in fake.max_loads if len(m) == 3) == [
        ("flat-bench", g, "C2") for g in (100.0, 140.0, 170.0)]
    assert fake.models.count("C2") == 3 and set(fake.models) == {"C", "C2"}
    assert {q["quantity"]: q["verdict"] for q in result["quantities"]}[
        "lateral_bar_force"] == AGREES


def test_lateral_force_is_the_sticking_periods_ratio_of_means():
    """bar_forces on a FAKE two-arm plan: the ratio of each hand's mean push along the bar
    to its mean vertical push over the knots of the sticking period (not the mean of the
    per-knot ratios, not the whole lift); sides and signs kept apart."""
    plan = fake_plan(170.0, False, 100.0)
    plan.bar = fake_bar(10.0, 100.0)
    plan.bar["lateral_force_N"]["left"] = [-f for f in plan.bar["lateral_force_N"]["left"]]
    found = sticking_lateral_pct(plan)
    first, last = sticking_period(T, plan.hand_path_m[:, 2])["knots"]
    assert found["knots"] == (first, last) and last - first > 10
    assert found["hands"]["right"] == pytest.approx(10.0, rel=1e-12)
    assert found["hands"]["left"] == pytest.approx(-10.0, rel=1e-12)
    assert found["value"] == pytest.approx(0.0, abs=1e-12)
    # Outside the period the share is 3x: over the whole upward phase the number is larger.
    assert found["upward_phase_pct"]["right"] > 15.0
    assert found["upward_peak_pct"]["right"] == pytest.approx(30.0)


def test_without_a_sticking_period_the_lateral_force_is_not_computed():
    fake = _fake()
    max_load = fake.max_load

    def no_dip(subject, settings, grip=None):
        found = max_load(subject, settings, grip)
        found.plan.hand_path_m = np.column_stack(
            [np.zeros((len(T), 2)), _height(lambda t: np.sin(np.pi * t / 2.0))])
        return found
    result = validate(_setup("torque"), solve=fake.solve, find_max_load=no_dip,
                      only=("lateral_bar_force",))
    row = _rows(result)[("lateral_bar_force", "wide_lateral_pct")]
    assert row["verdict"] == NOT_COMPUTED and row["ours"] is None
    assert "no sticking period" in row["note"] and "upward phase" in row["note"]


def test_a_muscle_run_has_no_two_arm_max_load_and_says_why():
    """Not a failed plan (the exit code would say one failed): no two-arm max-load is
    asked for, and the rows say why."""
    fake = _fake()
    result = _validate(fake, "muscle", only=("lateral_bar_force",))
    assert fake.max_loads == [] and result["plans"] == []
    row = _rows(result)[("lateral_bar_force", "narrow_lateral_pct")]
    assert row["verdict"] == NOT_COMPUTED and "torque-driven only" in row["note"]
    # The two-arm max-load itself refuses muscles before any solve.
    from planner.inputs.settings import PlanningError
    with pytest.raises(PlanningError, match="torque-driven only"):
        run_module.solve_max_load(read_subject(SUBJECT), _setup().settings(
            "flat-bench", 100.0, "C2"))


# --- the command line ----------------------------------------------------------------

@pytest.fixture
def fake_cli(monkeypatch):
    def install(fake):
        monkeypatch.setattr(run_module, "validate", functools.partial(
            run_module.validate, solve=fake.solve, find_max_load=fake.max_load))
    return install


def test_cli_json_shape_and_exit_codes(fake_cli, capsys):
    fake_cli(_fake())
    assert main(["validate", "--json", "--quiet", "--intervals", "40"]) == EXIT_OK
    out = json.loads(capsys.readouterr().out)
    assert {"rows", "quantities", "agreeing_quantities", "plans", "setup"} <= set(out)
    row = out["rows"][0]
    assert {"quantity", "check", "paper", "papers", "published", "ours", "unit", "band",
            "verdict", "note"} <= set(row)
    assert {"authors", "year", "journal", "doi"} <= set(row["papers"][0])
    assert [q["quantity"] for q in out["quantities"]] == [
        "one_rm_by_grip", "sticking_region", "lateral_bar_force", "bar_path_shape",
        "shoulder_loads", "emg_trends"]
    fake_cli(_fake(fail_grip=200.0))
    assert main(["validate", "--quiet"]) == EXIT_SOLVER_FAILED
    text = capsys.readouterr()
    assert "quantity / check | paper | its number | ours | band | verdict" in text.out
    assert "flat-bench at 200 % grip failed" in text.out + text.err


@pytest.mark.parametrize("argv, message", [
    (["--actuation", "hydraulic"], "invalid choice"),
    (["--intervals", "0"], "must be positive"),
    (["--only", "bench_vibes"], "unknown quantity 'bench_vibes'"),
])
def test_cli_bad_arguments_exit_2(argv, message, capsys):
    assert main(["validate", *argv]) == EXIT_BAD_INPUT
    assert message in capsys.readouterr().err


def test_cli_bad_subject_names_file_and_field(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SUBJECT.read_text().replace("body_mass_kg: 82.0", "body_mass_kg: 8200"))
    assert main(["validate", "--subject", str(bad)]) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert "bad.yaml" in err and "body_mass_kg" in err and "Traceback" not in err


# --- one real quantity end to end ----------------------------------------------------

@pytest.mark.slow
def test_bar_path_shape_end_to_end_on_a_real_plan():
    """The bar path of a real torque-driven Model C max-load plan at 140 % grip (one
    max-load on validate's default 100 intervals: on 40 its status was 'failed', measured;
    83 s on the shared machine): a number in every assessable row, a verdict from the band, and the
    numbers are the plan's own path measured by bar_motion."""
    captured = {}

    def find_max_load(subject, settings, grip=None):
        captured["found"] = run_module.solve_max_load(subject, settings, grip=grip)
        return captured["found"]

    setup = ValidationSetup(read_subject(SUBJECT), actuation="torque")
    result = validate(setup, solve=None, find_max_load=find_max_load, only=("bar_path_shape",))
    captured["plan"] = captured["found"].plan
    p = captured["plan"]
    assert p.status == "solved" and result["plans"][0]["status"] == "solved"
    rows = _rows(result)
    shape = take_off(p.time_s, p.hand_path_m)
    for check in ("take_off_angle_deg", "horizontal_travel_toward_head_cm"):
        row = rows[("bar_path_shape", check)]
        assert row["ours"] == pytest.approx(shape[check]) and row["verdict"] in (AGREES, DISAGREES)
    # The bar ends over the shoulder (x = 0 of the plan frame), head-wards of its start.
    assert p.hand_path_m[-1, 0] < p.hand_path_m[0, 0]


@pytest.mark.slow
def test_lateral_force_on_a_real_two_arm_max_load():
    """bar_forces on a real C2 max-load plan (170 %, 20 intervals, no refinement: cheap,
    ~1 min; its re-simulation fails on so coarse a mesh, so validate would not use it, but
    its fields are real): the vertical push read from `hand_forces_N` is the plan's own
    `vertical_force_N`, the hands together carry the bar's weight plus its acceleration,
    and the per-hand numbers are the plan's `lateral_force_N` over that push."""
    from dataclasses import replace
    from planner.inputs.exercise import GRAVITY_M_S2
    from planner.validate.bar_forces import lateral_pct, vertical_pushes
    settings = replace(_setup("torque").settings("flat-bench", 170.0, "C2"), intervals=20,
                       refine=False)
    found = run_module.solve_max_load(read_subject(SUBJECT), settings, grip=170.0)
    p = found.plan
    assert p.solver["success"] and found.max_load_kg > 20.0
    vertical = vertical_pushes(p)
    for side in ("right", "left"):
        assert np.allclose(vertical[side], p.bar["vertical_force_N"][side], atol=1e-9)
    # The bar starts and ends at rest, so over the lift the hands carry its weight on
    # average (time mean by the trapezoid rule; its error on 20 intervals allowed).
    both = vertical["right"] + vertical["left"]
    t = np.asarray(p.time_s)
    mean = np.sum(0.5 * (both[1:] + both[:-1]) * np.diff(t)) / (t[-1] - t[0])
    assert mean == pytest.approx(found.max_load_kg * GRAVITY_M_S2, rel=2e-2)
    knots = slice(3, 12)
    expected = {s: 100 * np.mean(p.bar["lateral_force_N"][s][3:12]) / np.mean(vertical[s][3:12])
                for s in ("right", "left")}
    got = lateral_pct(p, knots)
    assert got["right"] == pytest.approx(expected["right"])
    assert got["mean"] == pytest.approx(0.5 * (expected["right"] + expected["left"]))
    found_row = sticking_lateral_pct(p)
    assert found_row["upward_phase_pct"]["mean"] is not None
