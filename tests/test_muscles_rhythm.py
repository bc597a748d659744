"""The source's scapulohumeral rhythm in the muscle paths (planner/muscles/rhythm.py):
the girdle against the source model's own (OpenSim 4.6 on MOBL_ARMS_41.osim), the
elevation it is driven by, and the girdle's share of the moment arms against finite
differences."""
import numpy as np
import pytest
import yaml

from planner.muscles import frames
from planner.muscles.catalogue import DATA_DIR
from tests.muscle_fixtures import model_c, random_poses
from tests.test_muscles_geometry import arm_share_of_moment_arms


@pytest.fixture(scope="module")
def arm():
    return model_c()[3]


def test_girdle_moves_the_glenohumeral_centre_as_the_source_does(arm):
    # The source's humerus origin over 0-150 deg (OpenSim, elv_angle 90): our girdle pose
    # from the data file's couplers lands within 0.1 mm (the couplers' 6-digit numbers).
    table = yaml.safe_load((DATA_DIR / "mobl_arms_moment_arms.yaml").read_text())
    table = table["glenohumeral_in_thorax_m"]
    g = arm.muscles.girdle
    for angle, expected in zip(table["angles_deg"], table["position_m"]):
        gh = frames.girdle_pose(g, np.radians(angle)).glenohumeral_m
        assert np.allclose(gh, expected, atol=1e-4), angle
    # The simplification the planner makes (its glenohumeral centre is fixed): 6 to 7 cm.
    travel = np.linalg.norm(np.subtract(table["position_m"][-1], table["position_m"][0]))
    assert 0.06 < travel < 0.08


def test_reference_pose_is_the_source_default(arm):
    # The rhythm at the source's default elevation gives the <default_value>s of its
    # girdle coordinates (MOBL_ARMS_41.osim), to the couplers' 6 digits.
    g = arm.muscles.girdle
    e = g.reference_elevation_rad
    assert np.allclose(g.sternoclavicular_angles_rad(e), [-0.126711190176656,
                                                          0.0536688797165195, 0.0], atol=1e-6)
    assert np.allclose(g.acromioclavicular_angles_rad(e), [-0.0256564385069043,
                                                           0.207346311199255,
                                                           0.0932007398819235], atol=1e-6)


def test_elevation_is_the_angle_of_the_humerus_from_the_hanging_arm(arm):
    geometry = arm.functions.geometry
    elevation = lambda q: float(geometry.elevation(q, arm.model, arm.paths))
    # Pure pitch (flexion) moves the elevation one for one, offset by the humerus's 2.7 deg
    # alignment on the link (frames.segment_alignments) and within the smoothing.
    e = [elevation(np.array([p, 0.0, 0.0, 0.3])) for p in np.radians([60, 90, 120])]
    assert np.allclose(np.diff(e), np.radians(30), atol=np.radians(0.5))
    # Axial rotation nearly leaves it: Model C turns the arm about the link's x (the
    # glenohumeral-elbow line), 2.7 deg off the source's long axis, so 46 deg of rotation
    # moves the elevation by 0.14 deg here (measured).
    q = np.array([1.0, 0.4, 0.0, 0.3])
    assert elevation(q + [0, 0, 0.8, 0]) == pytest.approx(elevation(q), abs=np.radians(0.3))
    # Smooth where the arm hangs (the plain angle has a kink there): a finite gradient.
    h = 1e-6
    for j in range(3):
        dq = np.zeros(4)
        dq[j] = h
        q0 = np.array([-0.0484, 0.0, 0.0, 0.3])     # near the hanging humerus
        slope = (elevation(q0 + dq) - elevation(q0 - dq)) / (2 * h)
        assert np.isfinite(slope) and abs(slope) < 1.5


def test_girdle_share_of_the_moment_arms_is_the_finite_difference_over_elevation(arm):
    # R = arm's share (Pinocchio-checked in test_muscles_geometry) + the girdle's:
    # -dl/d(elevation) * d(elevation)/dq, both by central differences.
    geometry = arm.functions.geometry
    h = 1e-6
    for q in random_poses(3, seed=11):
        e = float(geometry.elevation(q, arm.model, arm.paths))
        at = lambda x: np.asarray(geometry.lengths_at(q, x, arm.model, arm.paths)).ravel()
        dl_de = (at(e + h) - at(e - h)) / (2 * h)
        de_dq = np.array([(float(geometry.elevation(q + h * np.eye(4)[j], arm.model, arm.paths))
                           - float(geometry.elevation(q - h * np.eye(4)[j], arm.model,
                                                      arm.paths))) / (2 * h)
                          for j in range(4)])
        girdle = -np.outer(dl_de, de_dq)
        assert np.allclose(arm.moment_arms_m(q), arm_share_of_moment_arms(arm, q) + girdle,
                           atol=1e-7)
        # and the share is not nothing: the girdle's muscles feel it
        assert np.abs(girdle).max() > 1e-3


def test_glenoid_turns_with_the_scapula(arm):
    # The symbolic turn of the reference glenoid frame against the numeric girdle at the
    # arm's elevation (numpy rotations, frames.girdle_pose), at rest and overhead.
    geometry = arm.functions.geometry
    for q in (np.zeros(4), np.array([2.3, 0.2, 0.4, 0.5])):
        e = float(geometry.elevation(q, arm.model, arm.paths))
        turn = np.asarray(geometry.scapula_turn(q, arm.model, arm.paths))
        assert np.allclose(turn @ arm.glenoid,
                           frames.glenoid_frame(arm.muscles, elevation_rad=e), atol=1e-12)
    # Overhead the glenoid faces up (towards the head, -x): upward rotation of the scapula.
    overhead = frames.glenoid_frame(arm.muscles, elevation_rad=np.radians(150))
    assert overhead[0, 2] < arm.glenoid[0, 2] - 0.3
