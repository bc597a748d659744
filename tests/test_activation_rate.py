"""Muscle plans' activations change no faster than the cited activation dynamics allow
(planner/problems/activation_rate.py): the exact rise and fall of first-order dynamics
are its extreme steps, a jump from full to no activation in one interval is refused."""
from types import SimpleNamespace

import numpy as np
import pytest

from planner.inputs.settings import PlanSettings
from planner.problems.activation_rate import (ENTRY, activation_rate, reachable, step_bounds,
                                              step_guess)
from planner.validation import constant

TAU_A = constant(ENTRY, "activation_time_constant_s")
TAU_D = constant(ENTRY, "deactivation_time_constant_s")
DT = 0.02


def rows(activations, steps):
    """The equality's rows (interval, muscle) of activations and their steps."""
    a, s = np.asarray(activations, float), np.asarray(steps, float)
    u = np.hstack([a, s])
    ocp = SimpleNamespace(N=len(a) - 1, dt=DT, u=lambda k: u[k])
    term = activation_rate(a.shape[1], a.shape[1])
    built = term.build(ocp, {"activation_time_constant_s": TAU_A,
                             "deactivation_time_constant_s": TAU_D})
    return np.array([np.asarray(built[k]).ravel() for k in range(ocp.N)])


def test_the_fastest_rise_and_fall_of_the_dynamics_are_steps_1_and_0():
    t = DT * np.arange(6)
    rise = 1 - np.exp(-t / TAU_A)            # excitation 1 from rest
    fall = 0.9 * np.exp(-t / TAU_D)          # excitation 0 from 0.9
    a = np.column_stack([rise, fall])
    steps = np.column_stack([np.ones(6), np.zeros(6)])
    assert np.allclose(rows(a, steps), 0.0, atol=1e-12)
    assert np.allclose(step_guess(a, DT)[:-1], steps[:-1], atol=1e-12)


def test_every_reachable_history_has_its_steps_and_only_those():
    """Activations built from random steps in [0, 1] give those steps back (step_guess),
    and the equality holds with them; another step breaks it."""
    rng = np.random.default_rng(5)
    s = rng.uniform(0, 1, (30, 4))
    a = [rng.uniform(0, 1, 4)]
    for k in range(29):
        low, high = reachable(a[-1], DT, TAU_A, TAU_D)
        a.append(low + s[k] * (high - low))
    a = np.array(a)
    got = step_guess(a, DT)
    assert np.allclose(got[:-1], s[:-1], atol=1e-9) and np.all(got[-1] == 0)
    assert np.abs(rows(a, got)).max() < 1e-12
    assert np.abs(rows(a, np.clip(got + 0.1, 0, 1))).max() > 1e-3


@pytest.mark.parametrize("jump", [(1.0, 0.0), (0.0, 1.0)])
def test_a_jump_no_muscle_can_make_has_no_step(jump):
    """From full to no activation (or back) in one 20 ms interval: the row is affine in
    the step and has one sign at both ends of [0, 1], so no step in the bounds makes it."""
    a = np.array(jump)[:, None]
    ends = [rows(a, [[s], [0.0]])[0, 0] for s in (0.0, 1.0)]
    assert ends[0] * ends[1] > 0 and min(map(abs, ends)) > 0.2


def test_the_steps_are_in_0_1_and_the_last_knots_unused():
    low, high = step_bounds(5, 3)
    assert np.all(low == 0) and np.all(high[:-1] == 1) and np.all(high[-1] == 0)


# --- on solved muscle plans ---------------------------------------------------------------

def bound_margins(plan) -> np.ndarray:
    """Each interval's smallest margin (fall row, rise row; >= 0 where the bound holds) of
    a solved plan's own activations, on its own mesh: the bound as the dynamics give it,
    recomputed here, not read from the NLP."""
    a = np.asarray(plan.muscles["activation"])
    dt = plan.time_s[1] - plan.time_s[0]
    fall = a[1:] - a[:-1] * np.exp(-dt / TAU_D)
    rise = 1 - (1 - a[:-1]) * np.exp(-dt / TAU_A) - a[1:]
    return np.minimum(fall, rise).min(axis=1)


def elbow_subject():
    import yaml

    from planner.inputs.subject import Subject
    from tests.conftest import EXAMPLES
    return Subject.from_mapping(yaml.safe_load((EXAMPLES / "loaded-elbow-pain.yaml").read_text()))


def test_a_solved_small_muscle_plan_keeps_its_activation_rates():
    """10 intervals of the loaded elbow-pain plan (0.2 s apart, where a full activation
    may fall no lower than 0.036 in one interval): IPOPT converges and every interval
    keeps the bound, and somewhere the plan needs it (an activation falls at the fastest
    rate). The mesh is too coarse for the re-simulation check (the slow test below)."""
    from planner.solve.multistart import plan
    result = plan(elbow_subject(), PlanSettings(model="C", inertia="anatomical",
                                                actuation="muscle", intervals=10, starts=1,
                                                refine=False))
    assert result.solver["success"], result.solver["status"]
    margins = bound_margins(result)
    assert margins.min() > -1e-7
    assert margins.min() < 1e-4          # the bound is active somewhere


@pytest.mark.slow      # 112 s (measured 2026-12-20, load 4): 100 intervals, then 140
def test_the_loaded_elbow_pain_muscle_plan_passes_its_self_checks():
    """The shipped loaded elbow-pain example with muscles (one start, the product's mesh
    refinement): collocation, re-simulation at its own tolerance, constraints and
    reserves pass, and the activations keep the rate bound, which binds (an activation
    falls as fast as deactivation allows, factor 0.72 per 20 ms interval). Since the
    chest start's cited pitch floor (172.5 % grip) the 100-interval plan fails
    re-simulation in its last two intervals (2.19e-3, lockout) and is refined to 140
    (3.1e-4, objective 4.597606 -> 4.597838); before it, 100 intervals passed."""
    from planner.solve.multistart import plan
    result = plan(elbow_subject(), PlanSettings(model="C", inertia="anatomical",
                                                actuation="muscle", starts=1))
    assert result.status == "solved", result.warnings
    assert result.max_resimulation_error <= result.resimulation_tolerance
    assert max(result.muscles["max_reserve_Nm"].values()) <= 1.0
    margins = bound_margins(result)
    assert margins.min() > -1e-7 and margins.min() < 1e-4
