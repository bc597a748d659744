
import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

import urdf
from planner.subject import study_subject

CASES = [(m, i) for m in urdf.MODELS for i in urdf.INERTIA_CHOICES]


@pytest.mark.parametrize("model, inertia", CASES)
def test_urdf_parses_with_yourdfpy_and_pinocchio(model, inertia, tmp_path):
    text = urdf.generate_urdf(study_subject(), model, inertia)
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    robot = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
    arm = urdf.layout(model)
    assert set(robot.actuated_joint_names) == set(arm.chain_order)
    assert "hand" in robot.link_map
    pin_model = pin.buildModelFromXML(text)
    assert tuple(pin_model.names[1:]) == arm.chain_order
    assert pin_model.existFrame("hand")
    for j, name in enumerate(arm.chain_order):
        low, high = urdf.generator.RANGE_OF_MOTION_RAD[name]
        assert pin_model.lowerPositionLimit[j] == pytest.approx(low)
        assert pin_model.upperPositionLimit[j] == pytest.approx(high)
        assert pin_model.velocityLimit[j] == 2.0 and pin_model.effortLimit[j] == 40.0


def test_model_b_chain_is_pitch_yaw_elbow_with_study_order_yaw_pitch_elbow():
    arm = urdf.layout("B")
    assert arm.chain_order == ("shoulder_pitch", "shoulder_yaw", "elbow")
    assert arm.study_order == ("shoulder_yaw", "shoulder_pitch", "elbow")


@pytest.mark.parametrize("model, inertia", CASES)
def test_masses_and_inertias(model, inertia):
    s = study_subject()
    pin_model = pin.buildModelFromXML(urdf.generate_urdf(s, model, inertia))
    bodies = {pin_model.names[j]: pin_model.inertias[j] for j in range(1, pin_model.njoints)}
    upper = bodies["shoulder_yaw" if model == "B" else "shoulder_pitch"]
    fore = bodies["elbow"]
    assert upper.mass == pytest.approx(0.030695 * 67.8)
    assert fore.mass == pytest.approx(0.017035 * 67.8)
    assert np.allclose(upper.lever, [s.upper_arm_m / 2, 0, 0])
    rod = upper.mass * s.upper_arm_m ** 2 / 12
    I = np.diag(upper.inertia)
    if inertia == "study" and model == "B":
        assert np.allclose(I, [rod, 0.01, 0.01])
        assert np.allclose(np.diag(fore.inertia), [fore.mass * s.forearm_m ** 2 / 12, 0.008, 0.008])
    elif inertia == "study":
        assert I[1] == pytest.approx(rod)
    else:
        assert np.all(I > 0) and I[1] > rod          # a solid cylinder: no axis without inertia
    if model == "A3":
        assert bodies["wrist"].mass == pytest.approx(0.008065 * 67.8)
    total = sum(b.mass for b in bodies.values())
    hand = 0.008065 * 67.8 if model == "A3" else 0.0        # Models A and B carry no hand mass
    assert total == pytest.approx((0.030695 + 0.017035) * 67.8 + hand)


def test_hand_frame_at_end_of_chain():
    s = study_subject()
    for model, reach in (("A", s.upper_arm_m + s.forearm_m),
                         ("B", s.upper_arm_m + s.forearm_m),
                         ("A3", s.upper_arm_m + s.forearm_m + s.hand_m)):
        m = pin.buildModelFromXML(urdf.generate_urdf(s, model))
        d = m.createData()
        pin.framesForwardKinematics(m, d, np.zeros(m.nq))
        assert np.allclose(d.oMf[m.getFrameId("hand")].translation, [reach, 0, 0])


def test_unknown_model_and_inertia():
    with pytest.raises(ValueError, match="unknown model"):
        urdf.generate_urdf(study_subject(), "Z")
    with pytest.raises(ValueError, match="unknown inertia"):
        urdf.generate_urdf(study_subject(), "B", "magic")
