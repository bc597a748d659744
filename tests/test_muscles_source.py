"""Our simplified paths against the source model's own moment arms (OpenSim 4.6 on
MOBL_ARMS_41.osim, with its wrapping, conditional and moving points and rhythm:
planner/muscles/data/mobl_arms_moment_arms.yaml), on an arm of the source's own size so
that only the simplifications differ: elbow flexion, coronal abduction and sagittal flexion
(the press's plane).

Agreement band: 1.0 cm. The entries outside it are this model's known disagreements,
listed here with what we measured; the test fails if the list changes either way (a fix,
e.g. wrapping surfaces, must update it)."""
import numpy as np
import pytest
import yaml

from planner.muscles import frames
from planner.muscles.catalogue import DATA_DIR, load_muscles
from planner.inputs.subject import study_subject
from tests.muscle_fixtures import model_c

BAND_M = 0.010
# (coordinate, muscle, angle in deg): ours minus the source's, cm, measured.
KNOWN_DISAGREEMENTS = {
    # Full extension: the source's conditional via points and elbow wrap hold these
    # paths off the joint; without them the moment arms fall to ~0.
    ("elbow_flexion", "BRA", 0): -1.35, ("elbow_flexion", "BRD", 0): -1.19,
    # Coronal abduction (with the rhythm: 12 of 95 outside, 25 with the girdle held).
    # Middle deltoid: its moving via point and wraps are gone (low at low elevation).
    ("shoulder_elv", "DELT2", 15): -1.52, ("shoulder_elv", "DELT2", 30): -1.13,
    # Latissimus: without its wraps on the humerus it pulls across the joint from below
    # and depresses the arm 1-3 cm too strongly at low elevation.
    ("shoulder_elv", "LAT1", 15): -1.82, ("shoulder_elv", "LAT1", 30): -1.35,
    ("shoulder_elv", "LAT2", 15): -3.04, ("shoulder_elv", "LAT2", 30): -2.68,
    ("shoulder_elv", "LAT2", 60): -1.64, ("shoulder_elv", "LAT3", 15): -1.08,
    # Pectoralis major's costal part: its thorax wrap and moving points gave a longer
    # lever in the source.
    ("shoulder_elv", "PECM3", 15): 1.32, ("shoulder_elv", "PECM3", 30): 1.19,
    # Sagittal flexion (the press's plane; 18 of 90 outside). Pectoralis major: no thorax
    # wrap and no moving points, so its parts adduct too little at 30-120 deg and too
    # much at 150.
    ("shoulder_elv_flexion", "PECM1", 60): 1.87, ("shoulder_elv_flexion", "PECM1", 90): 2.23,
    ("shoulder_elv_flexion", "PECM1", 120): 1.06,
    ("shoulder_elv_flexion", "PECM2", 30): 1.38, ("shoulder_elv_flexion", "PECM2", 60): 1.75,
    ("shoulder_elv_flexion", "PECM2", 150): -1.30,
    ("shoulder_elv_flexion", "PECM3", 30): 1.81, ("shoulder_elv_flexion", "PECM3", 60): 1.55,
    ("shoulder_elv_flexion", "PECM3", 150): -1.50,
    # Latissimus, teres major and the triceps' long head: their humeral and glenoid wraps
    # keep their extension levers with the arm overhead in the source; straight lines
    # cross the joint and lose 1.4-3.4 cm there.
    ("shoulder_elv_flexion", "LAT1", 30): 1.00, ("shoulder_elv_flexion", "LAT1", 60): 1.10,
    ("shoulder_elv_flexion", "LAT1", 90): 1.00, ("shoulder_elv_flexion", "LAT1", 120): 2.22,
    ("shoulder_elv_flexion", "LAT1", 150): 3.36, ("shoulder_elv_flexion", "LAT2", 150): 2.63,
    ("shoulder_elv_flexion", "LAT3", 150): 2.68, ("shoulder_elv_flexion", "TMAJ", 150): 1.37,
    ("shoulder_elv_flexion", "TRIlong", 150): 1.36,
}
# Model C's joint matching each source coordinate, and the rest of the pose (chain order:
# pitch, yaw, rotation, elbow). Coronal-plane abduction (elv_angle 0) is Model C's yaw,
# sagittal flexion (elv_angle 90 deg) its pitch.
POSES = {"elbow_flexion": (3, lambda a: [0.0, 0.0, 0.0, a]),
         "shoulder_elv": (1, lambda a: [0.0, a, 0.0, np.radians(17.0)]),
         "shoulder_elv_flexion": (0, lambda a: [a, 0.0, 0.0, np.radians(17.0)])}


@pytest.fixture(scope="module")
def source_sized_arm():
    size = frames.source_size(load_muscles())
    subject = study_subject(upper_arm_m=size.upper_arm_m, forearm_m=size.forearm_m,
                            biacromial_m=size.biacromial_m, body_mass_kg=size.body_mass_kg)
    return model_c(subject)[3]


def _comparison(arm):
    reference = yaml.safe_load((DATA_DIR / "mobl_arms_moment_arms.yaml").read_text())
    out = {}
    for coordinate, (column, pose) in POSES.items():
        table = reference[coordinate]
        for muscle, values in table["moment_arm_m"].items():
            i = arm.names.index(muscle)
            for angle, value in zip(table["angles_deg"], values):
                ours = arm.moment_arms_m(np.array(pose(np.radians(angle))))[i, column]
                out[(coordinate, muscle, angle)] = ours - value
    return out


def test_source_sized_arm_is_the_source(source_sized_arm):
    s = source_sized_arm.scaling
    assert (s.torso, s.upper_arm, s.forearm, s.force) == pytest.approx((1, 1, 1, 1))


def test_moment_arms_against_the_source_model(source_sized_arm):
    diff = _comparison(source_sized_arm)
    outside = {key: round(d * 100, 2) for key, d in diff.items() if abs(d) > BAND_M}
    assert set(outside) == set(KNOWN_DISAGREEMENTS), outside
    for key, measured in KNOWN_DISAGREEMENTS.items():
        assert outside[key] == pytest.approx(measured, abs=0.01), key
    # 7 elbow muscles at 5 angles, 15 shoulder muscles at 4 in abduction (95 entries, 12
    # outside), 18 muscles at 5 angles in flexion (90 entries, 18 outside).
    assert len(diff) == 185 and len(outside) == 30


def test_press_muscles_flex_the_shoulder_as_the_source_does(source_sized_arm):
    # The press's prime movers in its plane: anterior deltoid, coracobrachialis and the
    # biceps within the band at every angle (DELT1 with the source's own sign change
    # above ~115 deg: the rhythm's doing, the fixed girdle turned it negative at 100).
    diff = _comparison(source_sized_arm)
    for muscle in ("DELT1", "DELT2", "CORB", "BIClong", "BICshort"):
        for angle in (30, 60, 90, 120, 150):
            assert abs(diff[("shoulder_elv_flexion", muscle, angle)]) <= BAND_M, (muscle, angle)
