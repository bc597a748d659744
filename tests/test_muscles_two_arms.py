"""Both arms of Model C2: the left is the mirror image of the right, and each arm's muscles
in C2 are those of the one-arm Model C."""
import numpy as np
import pinocchio as pin
import pytest

import urdf
from planner.muscles import frames
from planner.muscles.arm import MuscleArm
from planner.inputs.subject import study_subject
from tests.muscle_fixtures import model_c, random_poses


@pytest.fixture(scope="module")
def arms():
    subject = study_subject()
    layout = urdf.layout("C2")
    model = pin.buildModelFromXML(urdf.generate_urdf(subject, "C2", "anatomical"))
    assert [model.names[i] for i in (1, 5)] == ["left_shoulder_pitch", "right_shoulder_pitch"]
    return (model_c(subject)[3], MuscleArm.build(subject, model, layout, "right"),
            MuscleArm.build(subject, model, layout, "left"))


def test_each_arm_of_c2_is_model_c_and_the_left_mirrors_the_right(arms):
    one, right, left = arms
    rng = np.random.default_rng(21)
    for q in random_poses(3, seed=22):
        # Pinocchio's q of C2 holds the left arm's four joints, then the right's (mirrored
        # axes: equal angles are mirror-image poses).
        both = np.concatenate([q, q])
        assert np.allclose(right.lengths_m(both), one.lengths_m(q), atol=1e-12)
        assert np.allclose(left.lengths_m(both), one.lengths_m(q), atol=1e-12)
        R1, Rr, Rl = one.moment_arms_m(q), right.moment_arms_m(both), left.moment_arms_m(both)
        assert np.allclose(Rr[:, 4:], R1, atol=1e-12) and np.allclose(Rr[:, :4], 0, atol=1e-12)
        assert np.allclose(Rl[:, :4], R1, atol=1e-12) and np.allclose(Rl[:, 4:], 0, atol=1e-12)
        # Reactions: the same in the right arm, mirrored in the left.
        F = rng.uniform(0, 300, len(one.names))
        v, a = rng.uniform(-1, 1, 4), rng.uniform(-3, 3, 4)
        hand = rng.uniform(-50, 50, 3)
        s1, e1 = one.reactions_N(F, q, v, a, hand)
        sr, er = right.reactions_N(F, both, np.concatenate([v, v]), np.concatenate([a, a]), hand)
        sl, el = left.reactions_N(F, both, np.concatenate([v, v]), np.concatenate([a, a]),
                                  frames.MIRROR @ hand)
        assert np.allclose(sr, s1, atol=1e-9) and np.allclose(er, e1, atol=1e-9)
        assert np.allclose(sl, frames.MIRROR @ s1, atol=1e-9)
        assert np.allclose(el, frames.MIRROR @ e1, atol=1e-9)
        # The glenoid reads the same loads on both sides.
        g1, gl = one.glenoid_loads(s1, q), left.glenoid_loads(sl, both)
        assert gl == pytest.approx(g1, rel=1e-9, abs=1e-9)


def test_one_arm_models_are_the_right_arm():
    subject, layout, model, _ = model_c()
    with pytest.raises(ValueError, match="right arm"):
        MuscleArm.build(subject, model, layout, "left")
