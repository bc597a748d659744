"""Muscle paths on the symbolic skeleton: placements against Pinocchio, moment arms
against finite differences and Pinocchio's RNEA, elbow moment arms against the literature."""
import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from planner.model.dynamics import link_placements_expr, topology_of
from planner.muscles import frames
from planner.muscles.arm import zero_pose_lengths
from tests.muscle_fixtures import model_c, muscle_fext, random_poses


@pytest.fixture(scope="module")
def setup():
    return model_c()


def test_link_placements_match_pinocchio(setup):
    _, _, pin_model, arm = setup
    topo = topology_of(pin_model, ("hand",))
    q = ca.SX.sym("q", topo.nq)
    params = ca.SX.sym("model", topo.n_parameters)
    placements = link_placements_expr(topo, params, q)
    f = ca.Function("f", [q, params], [c for R, p in placements for c in (R, p)])
    data = pin_model.createData()
    for qv in random_poses(5, seed=1):
        pin.forwardKinematics(pin_model, data, qv)
        out = f(qv, arm.model)
        for i in range(topo.nq):
            assert np.allclose(np.asarray(out[2 * i]), data.oMi[i + 1].rotation, atol=1e-12)
            assert np.allclose(np.asarray(out[2 * i + 1]).ravel(), data.oMi[i + 1].translation,
                               atol=1e-12)


def test_zero_pose_lengths_match_the_symbolic_kinematics(setup):
    # The reference paths hold the girdle at the source's reference elevation (30 deg).
    subject, _, _, arm = setup
    paths = frames.muscle_paths(arm.muscles, arm.scaling)
    reference = arm.muscles.girdle.reference_elevation_rad
    at_zero = arm.functions.geometry.lengths_at(np.zeros(4), reference, arm.model, arm.paths)
    assert np.allclose(zero_pose_lengths(paths, subject.upper_arm_m),
                       np.asarray(at_zero).ravel(), atol=1e-12)


def test_local_frame_lengths_are_the_world_point_lengths(setup):
    # geometry.lengths measures each segment in its proximal link's frame (the torso-side
    # points placed by the rhythm at the arm's elevation, which moves with q): the same
    # lengths as the polyline through the world points, and through the girdle held at
    # that same elevation.
    arm = setup[3]
    geometry = arm.functions.geometry
    for q in random_poses(20, seed=4):
        world = np.asarray(geometry.points(q, arm.model, arm.paths))
        lengths, k = [], 0
        for links in geometry.layout.links:
            segments = np.diff(world[:, k:k + len(links)], axis=1)
            lengths.append(np.linalg.norm(segments, axis=0).sum())
            k += len(links)
        elevation = float(geometry.elevation(q, arm.model, arm.paths))
        at = np.asarray(geometry.lengths_at(q, elevation, arm.model, arm.paths)).ravel()
        assert np.allclose(arm.lengths_m(q), lengths, atol=1e-14, rtol=0)
        assert np.allclose(arm.lengths_m(q), at, atol=1e-14, rtol=0)


def test_moment_arms_are_minus_the_finite_difference_of_length(setup):
    arm = setup[3]
    h = 1e-6
    for q in random_poses(4, seed=2):
        R = arm.moment_arms_m(q)
        for j in range(4):
            dq = np.zeros(4)
            dq[j] = h
            fd = -(arm.lengths_m(q + dq) - arm.lengths_m(q - dq)) / (2 * h)
            assert np.allclose(R[:, j], fd, atol=1e-8)


def test_lengthening_speed_is_the_time_derivative_of_length(setup):
    arm = setup[3]
    rng = np.random.default_rng(3)
    for q in random_poses(3, seed=3):
        v = rng.uniform(-2, 2, 4)
        h = 1e-6
        fd = (arm.lengths_m(q + h * v) - arm.lengths_m(q - h * v)) / (2 * h)
        speed = np.asarray(arm.functions.geometry.velocities(q, v, arm.model, arm.paths)).ravel()
        assert np.allclose(speed, fd, atol=1e-8)


def arm_share_of_moment_arms(arm, q):
    """-dl/dq with the girdle held at the arm's elevation in q: the moment arms of the
    forces the paths put on the arm's own bodies (the rhythm's share left out)."""
    geometry = arm.functions.geometry
    qs = ca.MX.sym("q", len(q))
    elevation = float(geometry.elevation(q, arm.model, arm.paths))
    lengths = geometry.lengths_at(qs, elevation, arm.model, arm.paths)
    return -np.asarray(ca.Function("j", [qs], [ca.jacobian(lengths, qs)])(q))


def test_muscle_torques_match_pinocchio_rnea_of_the_path_forces(setup):
    # R^T F against Pinocchio: the path tensions as external forces on the arm's bodies,
    # without gravity and at rest, need -tau from the joints (tau = rnea = -sum J^T f).
    # With the rhythm, R also carries the girdle's share (its path points move with the
    # elevation, tests/test_muscles_rhythm.py): Pinocchio sees the arm's share.
    _, _, pin_model, arm = setup
    model = pin_model.copy()
    model.gravity.linear = np.zeros(3)
    data = model.createData()
    rng = np.random.default_rng(4)
    n = len(arm.names)
    for q in random_poses(4, seed=4):
        forces = rng.uniform(0, 500, n)
        fext = muscle_fext(arm, model, data, q, forces)
        tau_pin = pin.rnea(model, data, q, np.zeros(4), np.zeros(4), fext)
        tau = arm_share_of_moment_arms(arm, q).T @ forces
        assert np.allclose(tau, -tau_pin, atol=1e-9)


# Murray, Buchanan & Delp 2000, J Biomech 33:943-952 (abstract): peak elbow-flexion moment
# arms of the long head of biceps 4.7 cm, long head of triceps 2.3 cm (extension), and
# brachioradialis (average peak) 7.7 cm, measured in 10 specimens. Agreement band written
# down before comparing: 35 %, the model's specimen is one body and the paths have no
# wrapping. The source model reproduces Murray's data; our simplifications (no wrap, no
# conditional points, pronation fixed at 0) are what this measures.
MURRAY_2000_PEAK_CM = {"BIClong": 4.7, "TRIlong": -2.3, "BRD": 7.7}
BAND = 0.35


@pytest.mark.parametrize("muscle", sorted(MURRAY_2000_PEAK_CM))
def test_peak_elbow_moment_arms_against_murray_2000(setup, muscle):
    subject, _, _, arm = setup
    i = arm.names.index(muscle)
    elbow = np.radians(np.arange(0, 131, 2.0))
    r = np.array([arm.moment_arms_m(np.array([0.0, 0.2, 0.0, e]))[i, 3] for e in elbow]) * 100
    peak = r[np.argmax(np.abs(r))]
    expected = MURRAY_2000_PEAK_CM[muscle]
    assert np.sign(peak) == np.sign(expected)
    assert abs(peak - expected) <= BAND * abs(expected), f"{muscle}: {peak:.2f} cm"


def test_actions_have_the_anatomical_signs(setup):
    # At a press-like pose (arm raised forward and out, elbow bent) the prime movers turn
    # the joints the way anatomy says: pectoralis major and anterior deltoid raise the arm
    # forward (+pitch), latissimus and posterior deltoid pull it back, infraspinatus rotates
    # externally (+rotation), subscapularis internally, biceps flexes the elbow.
    arm = setup[3]
    R = arm.moment_arms_m(np.array([0.9, 0.8, 0.0, 1.2]))
    r = {n: R[i] for i, n in enumerate(arm.names)}
    assert r["DELT1"][0] > 0 and r["DELT3"][0] < 0 and r["LAT1"][0] < 0
    assert r["INFSP"][2] > 0 and r["SUBSC"][2] < 0
    assert r["BIClong"][3] > 0 and r["TRIlat"][3] < 0 and r["BRA"][3] > 0
    # Muscles that do not cross the elbow have no elbow moment arm; those that do not
    # cross the shoulder have none there.
    assert abs(r["DELT2"][3]) < 1e-12 and np.all(np.abs(r["BRA"][:3]) < 1e-12)


# Hik & Ackland 2019, "The moment arms of the muscles spanning the glenohumeral joint: a
# systematic review", J Anat 234:1-15 (abstract): the anterior and middle deltoid are the
# largest elevators in coronal-plane abduction and in flexion; pectoralis major,
# latissimus dorsi and teres major depress the arm in abduction, latissimus and teres major
# also extend it; the rotator cuff has the largest axial-rotation moment arms; supraspinatus
# is the most prominent elevator in early abduction. In Model C, coronal-plane abduction is
# the yaw (pitch 0) and flexion the pitch.
def _arms(arm, q):
    R = arm.moment_arms_m(np.asarray(q, dtype=float))
    return {n: R[i] for i, n in enumerate(arm.names)}


@pytest.mark.parametrize("abduction_deg", [
    pytest.param(15, marks=pytest.mark.xfail(
        strict=True, reason="disagreement: with the source's rhythm the middle deltoid's "
        "abduction lever at 15 deg is 1.36 cm (the source model: 2.83 cm with its moving "
        "via point and wraps, which we omit; tests/test_muscles_source.py)")),
    30, 60, 90])
def test_middle_deltoid_elevates_in_abduction(setup, abduction_deg):
    assert _arms(setup[3], [0.0, np.radians(abduction_deg), 0.0, 0.3])["DELT2"][1] > 0.015


@pytest.mark.parametrize("abduction_deg", [15, 30, 60, 90])
def test_abduction_roles_against_hik_ackland_2019(setup, abduction_deg):
    r = _arms(setup[3], [0.0, np.radians(abduction_deg), 0.0, 0.3])
    for depressor in ("PECM2", "PECM3", "LAT1", "LAT2", "LAT3", "TMAJ"):
        assert r[depressor][1] < 0, depressor


@pytest.mark.xfail(strict=True, reason="disagreement of the source model itself: at 15 deg "
                   "of coronal abduction its largest elevator is the middle deltoid (2.83 "
                   "cm; supraspinatus 2.02, OpenSim); ours, with the rhythm, the posterior "
                   "deltoid (2.21 cm, the source's 1.84; supraspinatus 1.65)")
def test_supraspinatus_leads_early_abduction(setup):
    r = _arms(setup[3], [0.0, np.radians(15), 0.0, 0.3])
    elevators = {n: v[1] for n, v in r.items()}
    assert max(elevators, key=elevators.get) == "SUPSP"


@pytest.mark.xfail(strict=True, reason="disagreement of the source model itself: its "
                   "anterior deltoid does not elevate the arm below ~45 deg of coronal "
                   "abduction either (-1.0 cm at 15 deg with all its wrapping, OpenSim; "
                   "ours -0.3 cm)")
def test_anterior_deltoid_elevates_in_early_abduction(setup):
    assert _arms(setup[3], [0.0, np.radians(15), 0.0, 0.3])["DELT1"][1] > 0


@pytest.mark.parametrize("flexion_deg", [15, 30, 60])
def test_flexion_roles_against_hik_ackland_2019(setup, flexion_deg):
    r = _arms(setup[3], [np.radians(flexion_deg), 0.05, 0.0, 0.3])
    flexors = {n: v[0] for n, v in r.items()}
    assert max(flexors, key=flexors.get) in ("DELT1", "DELT2")
    for extensor in ("LAT1", "LAT2", "LAT3", "TMAJ"):
        assert r[extensor][0] < 0, extensor


@pytest.mark.parametrize("q", [[0.0, 0.05, 0.0, 1.5], [0.0, 1.2, 0.0, 1.5],
                               [0.0, 0.05, 0.5, 1.5], [0.0, 1.2, 0.5, 1.5],
                               [0.0, 1.2, -0.5, 1.5]])
def test_rotator_cuff_has_the_largest_rotation_moment_arm(setup, q):
    r = _arms(setup[3], q)
    rotation = {n: abs(v[2]) for n, v in r.items()}
    assert max(rotation, key=rotation.get) in ("SUPSP", "INFSP", "SUBSC", "TMIN")


@pytest.mark.xfail(strict=True, reason="disagreement: arm by the side and turned 29 deg "
                   "inwards, the sternal pectoralis (1.5 cm) out-levers infraspinatus "
                   "(1.3 cm) in rotation: no wrapping over the humeral head")
def test_rotator_cuff_leads_rotation_arm_at_side_internally_rotated(setup):
    r = _arms(setup[3], [0.0, 0.05, -0.5, 1.5])
    rotation = {n: abs(v[2]) for n, v in r.items()}
    assert max(rotation, key=rotation.get) in ("SUPSP", "INFSP", "SUBSC", "TMIN")
