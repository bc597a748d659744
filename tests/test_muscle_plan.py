"""The muscle-driven planner (issue 14, parts 3-5): its inputs refused early, its
actuation against the muscle layer, its guess, its joint loads; a solved loaded plan
(slow tier)."""
import numpy as np
import pytest
import yaml

from cli.main import EXIT_BAD_INPUT, main
from planner.inputs.settings import PlanSettings
from planner.inputs.subject import Subject
from planner.model.arm import ArmModel
from planner.problems import muscle_terms
from planner.problems.kind import nlp_numbers
from planner.problems.muscle_arm import MUSCLE_ARM, muscle_arm, static_guess
from planner.report.joint_loads import joint_loads
from tests.conftest import EXAMPLES


def subject(name="case-shoulder", **changes):
    data = yaml.safe_load((EXAMPLES / f"{name}.yaml").read_text())
    data.update(changes)
    return Subject.from_mapping(data)


@pytest.mark.parametrize("model", ["A", "A3", "B", "B2"])
def test_muscle_actuation_without_shoulder_rotation_exits_2(model, tmp_path, capsys):
    code = main([str(EXAMPLES / "case-shoulder.yaml"), "--actuation", "muscle", "--model",
                 model, "--out", str(tmp_path / "out")])
    assert code == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert "--actuation muscle needs Model C" in err and f"Model {model}" in err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("args, message", [
    (["--weights", "effort=1,shoulder_load=5"], "are for --actuation muscle"),
    (["--actuation", "muscle", "--weights", "5,5,1,1"], "give named weights"),
    (["--actuation", "muscle", "--weights", "effort=1,knee=2"], "unknown weight 'knee'"),
    (["--actuation", "muscle", "--weights", "effort=-1"], "must be 0 or more"),
])
def test_bad_weights_exit_2(args, message, tmp_path, capsys):
    code = main([str(EXAMPLES / "case-shoulder.yaml"), *args, "--out", str(tmp_path / "o")])
    assert code == EXIT_BAD_INPUT
    assert message in capsys.readouterr().err


def test_default_weights_protect_the_painful_joint_by_its_load():
    shoulder = muscle_terms.default_weights(subject("case-shoulder"))
    elbow = muscle_terms.default_weights(subject("case-elbow"))
    assert shoulder["shoulder_load"] == shoulder["shoulder_instability"] > 0
    assert shoulder["elbow_load"] == 0 and elbow["shoulder_load"] == 0
    assert elbow["elbow_load"] > 0 and elbow["effort"] == shoulder["effort"] == 1.0
    named = muscle_terms.plan_weights(subject("case-elbow"), PlanSettings(
        load_weights=(("shoulder_load", 2.0),)))
    assert named["shoulder_load"] == 2.0 and named["elbow_load"] > 0


@pytest.fixture(scope="module")
def small():
    """A 4-interval muscle problem of the loaded shoulder-pain subject (fast to build)."""
    s = subject(bar_load_kg=40.0, sex="male")
    settings = PlanSettings(model="C", inertia="anatomical", actuation="muscle", intervals=4)
    arm = ArmModel.build(s, "C", "anatomical", settings.exercise)
    ctx = MUSCLE_ARM.context(s, arm, settings)
    return arm, settings, ctx, MUSCLE_ARM.problem(arm, settings).ocp


def test_the_ocp_joint_torques_are_the_muscle_layers(small):
    arm, settings, ctx, ocp = small
    muscles = muscle_arm(arm)
    rng = np.random.default_rng(3)
    low, high = arm.limits()[:2]
    x = np.hstack([rng.uniform(low, high, (5, arm.nq)), rng.normal(0, 1, (5, arm.nq))])
    n = len(muscles.names)
    # activations, reserves, and activation steps (which make no torque)
    u = np.hstack([rng.uniform(0, 1, (5, n)), rng.normal(0, 2, (5, arm.nq)),
                   rng.uniform(0, 1, (5, n))])
    values, _ = nlp_numbers(ocp, ctx)
    got = ocp.numeric_joint_torques(x, u, values)
    u = u[:, :n + arm.nq]
    for k in range(5):
        q, v = x[k, :arm.nq], x[k, arm.nq:]
        want = muscles.torques_Nm(u[k, :n], q, v, u[k, n:])
        assert np.allclose(got[k], want, rtol=1e-10, atol=1e-9)
        # R^T F + reserve, from the moment arms and forces themselves
        by_hand = muscles.moment_arms_m(q).T @ muscles.forces_N(u[k, :n], q, v) + u[k, n:]
        assert np.allclose(want, by_hand, rtol=1e-9, atol=1e-9)


def test_static_guess_holds_each_pose_against_gravity(small):
    arm, settings, ctx, ocp = small
    x, u, _ = MUSCLE_ARM.guess(ctx, None)
    n = len(ctx.muscles.names)
    assert u.shape == (len(x), 2 * n + arm.nq)
    assert np.all((u[:, :n] >= 0) & (u[:, :n] <= 1))
    assert np.all((u[:, n + arm.nq:] >= 0) & (u[:, n + arm.nq:] <= 1))
    u = u[:, :n + arm.nq]           # the steps tie consecutive activations, no torque
    for state, control in zip(x, u):
        q = state[:arm.nq]
        tau = ctx.muscles.torques_Nm(control[:n], q, np.zeros(arm.nq), control[n:])
        assert np.allclose(tau, arm.gravity_torques(q), atol=1e-8)
    # The muscles, not the reserves, carry most of the hold.
    gravity = np.abs([arm.gravity_torques(s[:arm.nq]) for s in x]).max()
    assert np.abs(u[:, n:]).max() < 0.5 * gravity


def test_the_muscle_problem_bounds_how_fast_activations_change(small):
    arm, settings, ctx, ocp = small
    assert "activation rate" in [t.name for t in ocp.terms]


def test_bounds_activations_and_reserves(small):
    arm, settings, ctx, ocp = small
    (_, _), (low, high) = MUSCLE_ARM.bounds(ctx)
    n = len(ctx.muscles.names)
    assert low.shape == (5, 2 * n + arm.nq) and np.all(low[:, :n] == 0)
    assert np.all(high[:, :n] == 1)
    steps = slice(n + arm.nq, None)     # activation steps in [0, 1], the last knot's unused
    assert np.all(low[:, steps] == 0) and np.all(high[:-1, steps] == 1)
    assert np.all(high[-1, steps] == 0)
    capped = type(MUSCLE_ARM)(reserve_limit_Nm=1e-3)
    (_, _), (low, high) = capped.bounds(capped.context(ctx.subject, arm, settings))
    assert np.all(high[:, n:n + arm.nq] == 1e-3) and np.all(low[:, n:n + arm.nq] == -1e-3)


def test_joint_loads_at_a_static_hold(small):
    """Held still by its reserves (muscles off but for their passive force), the arm's
    accelerations are zero, so the shoulder reaction carries the arm's and the half bar's
    weight plus the passive muscle pulls; with the muscles' pull taken away (reaction
    function at zero force) it is exactly the weight, by hand."""
    arm, settings, ctx, ocp = small
    muscles = ctx.muscles
    n = len(muscles.names)
    q = arm.limits()[0] * 0.5 + arm.limits()[1] * 0.5
    zero = np.zeros(arm.nq)
    reserve = arm.gravity_torques(q) - muscles.torques_Nm(np.zeros(n), q, zero)
    u = np.concatenate([np.zeros(n), reserve])
    loads = joint_loads(arm, muscles, np.concatenate([q, zero])[None], u[None], np.zeros(1))
    assert np.allclose(arm.forward_dynamics(q, zero, muscles.torques_Nm(np.zeros(n), q, zero,
                                                                        reserve)), 0, atol=1e-9)
    shoulder, elbow = muscles.reactions_N(muscles.forces_N(np.zeros(n), q, zero), q, zero,
                                          zero, np.zeros(3))
    g = muscles.gravity
    assert loads["shoulder"]["compression_N"][0] == pytest.approx(
        muscles.glenoid_loads(shoulder, q)["compression_N"])
    assert loads["elbow"]["force_N"][0] == pytest.approx(muscles.elbow_loads(elbow, q)["force_N"])
    weight_only, _ = muscles.reactions_N(np.zeros(n), q, zero, zero, np.zeros(3))
    arm_mass = sum(arm.pin_model.inertias[i].mass for i in range(1, arm.pin_model.njoints))
    assert np.allclose(weight_only, -arm_mass * g, atol=1e-9)
    assert arm_mass > 20.0      # the upper arm, forearm, hand and half the 40 kg bar


@pytest.mark.slow      # ~50-100 s: a 10-interval muscle NLP's build and solve
def test_a_load_the_muscles_cannot_lift_fails_on_its_reserve():
    """A 300 kg bar: the reserves must carry what the muscles cannot, beyond 1 N·m, and
    the plan says so (10 intervals: the reserve check, not the mesh, is tested)."""
    from planner.solve.multistart import plan
    s = subject(bar_load_kg=300.0, sex="male")
    result = plan(s, PlanSettings(model="C", inertia="anatomical", actuation="muscle",
                                  intervals=10, starts=1))
    assert result.status == "failed"
    assert any("reserve torque" in w and "exceeds 1 N·m" in w for w in result.warnings)
    assert max(result.muscles["max_reserve_Nm"].values()) > 1.0
    assert set(result.joint_loads["shoulder"]) >= {"compression_N", "shear_N",
                                                   "instability_ratio"}
    assert len(result.joint_loads["elbow"]["force_N"]) == 11


def test_a_muscle_plan_reports_what_drove_it_and_its_loads(tmp_path):
    """A 4-interval loaded plan (the mesh is too coarse to pass its checks; the report's
    fields are what is tested): shares of the objective sum to 1, the summary names the
    terms and the loads, the figure draws, plan.json keeps the muscle fields."""
    import json
    from cli.muscle_summary import muscle_lines
    from planner.output.figures import plan_figures
    from planner.report.plan import Plan
    from planner.solve.multistart import plan
    result = plan(subject(bar_load_kg=40.0, sex="male"),
                  PlanSettings(model="C", inertia="anatomical", actuation="muscle",
                               intervals=4, starts=1, refine=False))
    shares = result.muscles["objective_share"]
    assert set(shares) == {"muscle_effort", "reserve", "joint_speed", "shoulder_load",
                           "shoulder_instability"}
    assert sum(shares.values()) == pytest.approx(1.0)
    text = "\n".join(muscle_lines(result))
    assert "drove it" in text and "shoulder load" in text and "elbow load" in text
    assert "joint_loads" in plan_figures(result)
    again = Plan.from_dict(json.loads(json.dumps(result.to_dict())))
    assert again.joint_loads["shoulder"]["compression_N"] == \
        result.joint_loads["shoulder"]["compression_N"]
    assert np.asarray(again.muscles["activation"]).shape == (5, 22)
    # The sticking point: where the muscle torque uses the most of the muscles' capacity.
    from planner.problems.muscle_arm import muscle_arm
    from planner.report.muscle_strength import joint_capacity
    sticking = result.strength["sticking"]
    arm = ArmModel.build(subject(bar_load_kg=40.0, sex="male"), "C", "anatomical")
    muscles = muscle_arm(arm)
    x = np.hstack([arm.from_study(result.q_rad), arm.from_study(result.v_rad_s)])
    act = np.asarray(result.muscles["activation"])
    used = [joint_capacity(muscles, a, s[:arm.nq], s[arm.nq:])[0] for s, a in zip(x, act)]
    assert sticking["pct_capacity"] == pytest.approx(100 * np.max(used))
    assert np.max(used) <= 1.0 + 1e-9        # activations <= 1 cannot exceed the capacity
    assert sticking["muscle"] in muscles.names and "time_s" in sticking
    assert "bar_height_cm" in sticking
