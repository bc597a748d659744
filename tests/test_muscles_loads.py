"""Joint reaction forces with muscles: by hand on a static pose, and against Pinocchio's
RNEA joint forces (with the muscle tensions as external forces) at random states."""
import numpy as np
import pinocchio as pin
import pytest

import urdf
from planner.muscles import frames
from planner.validation import constant
from tests.muscle_fixtures import model_c, muscle_fext, random_poses


@pytest.fixture(scope="module")
def setup():
    return model_c()


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def test_static_pose_by_hand(setup):
    # The arm hangs by the side (zero pose: every link along the torso's +x), still. The
    # hand carries a load pulling it 50 N towards the floor (-z for the supine lifter);
    # the middle deltoid pulls with 300 N and brachialis with 200 N, no other muscle.
    subject, layout, pin_model, arm = setup
    segments = urdf.generator.segment_numbers(subject, "C", "anatomical")
    m_upper, m_fore = segments["upper_arm"].mass_kg, segments["forearm"].mass_kg
    g = np.asarray(pin_model.gravity.linear)
    hand = np.array([0.0, 0.0, -50.0])
    F = np.zeros(len(arm.names))
    F[arm.names.index("DELT2")] = 300.0
    F[arm.names.index("BRA")] = 200.0
    # The girdle at the zero pose's elevation (the rhythm, planner/muscles/rhythm.py).
    zero = np.zeros(4)
    elevation = float(arm.functions.geometry.elevation(zero, arm.model, arm.paths))
    paths = frames.muscle_paths(arm.muscles, arm.scaling, elevation_rad=elevation)
    offset = {"torso": np.zeros(3), "upper_arm": np.zeros(3),
              "forearm": np.array([subject.upper_arm_m, 0, 0])}
    delt2 = [offset[link] + p for link, p in paths[arm.names.index("DELT2")]]
    bra = [offset[link] + p for link, p in paths[arm.names.index("BRA")]]
    # DELT2: insertion on the humerus first, then its two scapular points: it crosses the
    # shoulder between its first and second point. BRA: humerus then ulna.
    delt2_pull = 300.0 * _unit(delt2[1] - delt2[0])
    bra_pull_on_forearm = 200.0 * _unit(bra[0] - bra[1])
    # Shoulder: the scapula holds the whole arm against its weight, the hand load and the
    # deltoid's pull (brachialis acts inside the arm: no net force on it).
    shoulder_by_hand = -(m_upper + m_fore) * g - hand - delt2_pull
    # Elbow: the humerus holds the forearm against its weight, the load and brachialis.
    elbow_by_hand = -m_fore * g - hand - bra_pull_on_forearm
    shoulder, elbow = arm.reactions_N(F, zero, zero, zero, hand)
    assert np.allclose(shoulder, shoulder_by_hand, atol=1e-10)
    assert np.allclose(elbow, elbow_by_hand, atol=1e-10)
    # At the zero pose the forearm's frame is the torso's: compression is the x component.
    at_elbow = arm.elbow_loads(elbow, zero)
    assert at_elbow["force_N"] == pytest.approx(np.linalg.norm(elbow_by_hand), rel=1e-12)
    assert at_elbow["compression_N"] == pytest.approx(elbow_by_hand[0], abs=1e-10)
    assert at_elbow["shear_N"] == pytest.approx(np.hypot(*elbow_by_hand[1:]), abs=1e-10)
    # In the glenoid frame: compression along its normal, shear across it.
    # The glenoid with the scapula at the zero pose's elevation, by the numeric girdle.
    G = frames.glenoid_frame(arm.muscles, elevation_rad=elevation)
    local = G.T @ shoulder_by_hand
    loads = arm.glenoid_loads(shoulder, zero)
    assert loads["compression_N"] == pytest.approx(local[2], abs=1e-10)
    assert loads["shear_N"] == pytest.approx(np.hypot(local[0], local[1]), abs=1e-10)
    assert loads["shear_over_compression"] == pytest.approx(
        np.hypot(local[0], local[1]) / local[2], rel=1e-12)
    # The project's cited limit (Lippitt et al. 1993 via the validation constants), the
    # same in every direction: the ratio is shear / compression over it.
    limit = constant("glenoid_stability", "max_shear_over_compression_ratio")
    assert limit == 0.60
    limit_shear = np.hypot(local[0], local[1]) / limit
    assert loads["limit_shear_N"] == pytest.approx(limit_shear, rel=1e-12)
    assert loads["instability_ratio"] == pytest.approx(limit_shear / local[2], rel=1e-12)


def test_reactions_match_pinocchio_joint_forces(setup):
    # Pinocchio's RNEA gives the spatial force each joint passes from parent to child;
    # with the muscles' tensions and the hand force as external forces its linear part at
    # the shoulder (first joint) and the elbow is the reaction, in any state.
    subject, _, pin_model, arm = setup
    data = pin_model.createData()
    hand_id = pin_model.getFrameId("hand")
    elbow_id = pin_model.getJointId("elbow")
    rng = np.random.default_rng(7)
    for q in random_poses(4, seed=8):
        v, a = rng.uniform(-2, 2, 4), rng.uniform(-5, 5, 4)
        F = rng.uniform(0, 400, len(arm.names))
        hand = rng.uniform(-100, 100, 3)
        fext = muscle_fext(arm, pin_model, data, q, F)
        pin.framesForwardKinematics(pin_model, data, q)
        placement = data.oMi[elbow_id]
        hand_local = placement.rotation.T @ (data.oMf[hand_id].translation - placement.translation)
        force_local = placement.rotation.T @ hand
        fext[elbow_id] += pin.Force(force_local, np.cross(hand_local, force_local))
        pin.rnea(pin_model, data, q, v, a, fext)
        shoulder_pin = data.oMi[1].rotation @ data.f[1].linear
        elbow_pin = placement.rotation @ data.f[elbow_id].linear
        shoulder, elbow = arm.reactions_N(F, q, v, a, hand)
        assert np.allclose(shoulder, shoulder_pin, atol=1e-9)
        assert np.allclose(elbow, elbow_pin, atol=1e-9)
        # Pinocchio's joint force is in the forearm's own frame: x along the forearm.
        local = data.f[elbow_id].linear
        at_elbow = arm.elbow_loads(elbow, q)
        assert at_elbow["compression_N"] == pytest.approx(local[0], abs=1e-9)
        assert at_elbow["shear_N"] == pytest.approx(np.hypot(local[1], local[2]), abs=1e-9)


@pytest.mark.parametrize("q", [[0.0, 0.0, 0.0, 0.0], [0.0, 1.2, 0.0, 0.0], [1.2, 1.0, 0.0, 1.2]])
def test_rotator_cuff_compresses_and_the_deltoid_alone_shears(setup, q):
    # The textbook picture of the glenoid frame: the four rotator-cuff muscles pulling
    # together press the humeral head into the glenoid, inside the stability limit; the
    # middle deltoid alone, arm by the side, drives the head up across the glenoid, beyond
    # it. Only the muscles' share of the reaction (the arm's weight taken out).
    _, _, _, arm = setup
    q, zero, n = np.asarray(q), np.zeros(4), len(arm.names)
    weight_only, _ = arm.reactions_N(np.zeros(n), q, zero, zero, np.zeros(3))
    cuff = np.zeros(n)
    for name in ("SUPSP", "INFSP", "SUBSC", "TMIN"):
        cuff[arm.names.index(name)] = 300.0
    loads = arm.glenoid_loads(arm.reactions_N(cuff, q, zero, zero, np.zeros(3))[0] - weight_only,
                              q)
    assert loads["compression_N"] > 0 and loads["instability_ratio"] < 1.0
    if not q.any():
        deltoid = np.zeros(n)
        deltoid[arm.names.index("DELT2")] = 300.0
        shoulder = arm.reactions_N(deltoid, q, zero, zero, np.zeros(3))[0] - weight_only
        loads = arm.glenoid_loads(shoulder, q)
        assert loads["shear_N"] > abs(loads["compression_N"])
