"""Generate the URDF of a subject's arm for Models A, A3 and B of the formulation.

Frames (formulation, "Frames and joints"): shoulder at the origin, z up, x along the
body towards the feet, y lateral. Every segment lies along its link frame's +x with
the centre of mass at mid-length. Joint axes are -y (pitch-like joints: a positive
angle turns +x towards +z) and -z (the shoulder yaw: a positive angle moves the hand
towards -y, so the modelled arm is the one on the -y side).

Model B's chain is pitch then yaw at the shoulder (R1 = Ry(-pitch) Rz(-yaw)), so
Pinocchio's q is (pitch, yaw, elbow) while the study reports (yaw, pitch, elbow);
`ArmLayout.study_order` records the mapping (see planner.model).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

MODELS = ("A", "A3", "B")
INERTIA_CHOICES = ("study", "anatomical")

PITCH_AXIS = (0.0, -1.0, 0.0)
YAW_AXIS = (0.0, 0.0, -1.0)
VELOCITY_LIMIT_RAD_S = 2.0
EFFORT_LIMIT_NM = 40.0
# Range of motion (formulation, "Constraints").
RANGE_OF_MOTION_RAD = {
    "shoulder_yaw": (0.0, math.pi / 2),
    "shoulder_pitch": (-math.pi / 8, math.pi / 2),
    "elbow": (0.0, math.pi),
    "wrist": (-math.pi / 2, math.pi / 2),
}
# The study's 3D code put these on the two axes across each link (kg m^2).
STUDY_3D_CROSS_INERTIA = {"upper_arm": 0.01, "forearm": 0.008}
# Anatomical mode treats segments as uniform solid cylinders. The radius as a fraction
# of segment length is an assumption (upper arm ~4.5 cm, forearm ~3.5 cm for the
# average subject), pending segment data from a documented source.
CYLINDER_RADIUS_PER_LENGTH = 0.15


@dataclass(frozen=True)
class Joint:
    name: str
    parent: str
    child: str
    axis: tuple
    offset_m: float           # along the parent link's +x


@dataclass(frozen=True)
class ArmLayout:
    """Topology of one model: joints in chain (Pinocchio) order and their study order."""
    model: str
    joints: tuple             # of Joint, in chain order
    study_order: tuple        # joint names in the order the study reports them
    segments: tuple           # link names that carry mass
    hand_parent: str          # link the 'hand' frame hangs off

    @property
    def chain_order(self) -> tuple:
        return tuple(j.name for j in self.joints)

    @property
    def planar(self) -> bool:
        return self.model in ("A", "A3")


def layout(model: str) -> ArmLayout:
    if model not in MODELS:
        raise ValueError(f"unknown model {model!r}; choose one of {', '.join(MODELS)}")
    if model == "B":
        joints = (Joint("shoulder_pitch", "torso", "shoulder_link", PITCH_AXIS, 0.0),
                  Joint("shoulder_yaw", "shoulder_link", "upper_arm", YAW_AXIS, 0.0),
                  Joint("elbow", "upper_arm", "forearm", PITCH_AXIS, None))
        return ArmLayout("B", joints, ("shoulder_yaw", "shoulder_pitch", "elbow"),
                         ("upper_arm", "forearm"), "forearm")
    joints = (Joint("shoulder_pitch", "torso", "upper_arm", PITCH_AXIS, 0.0),
              Joint("elbow", "upper_arm", "forearm", PITCH_AXIS, None))
    if model == "A":
        return ArmLayout("A", joints, ("shoulder_pitch", "elbow"), ("upper_arm", "forearm"),
                         "forearm")
    joints += (Joint("wrist", "forearm", "palm", PITCH_AXIS, None),)
    return ArmLayout("A3", joints, ("shoulder_pitch", "elbow", "wrist"),
                     ("upper_arm", "forearm", "palm"), "palm")


def segment_numbers(subject, model: str) -> dict:
    """link -> (length m, mass kg) for the segments of `model`."""
    numbers = {"upper_arm": (subject.upper_arm_m, subject.upper_arm_mass_kg),
               "forearm": (subject.forearm_m, subject.forearm_mass_kg)}
    if model == "A3":
        numbers["palm"] = (subject.hand_m, subject.hand_mass_kg)
    return numbers


def segment_inertia(link: str, length: float, mass: float, model: str, inertia: str):
    """(ixx, iyy, izz) about the centre of mass, x along the segment."""
    if inertia not in INERTIA_CHOICES:
        raise ValueError(f"unknown inertia {inertia!r}; choose one of {', '.join(INERTIA_CHOICES)}")
    rod = mass * length ** 2 / 12.0
    if inertia == "study":
        if model == "B":
            # The study's 3D values: the rod value on the long axis (physically wrong,
            # kept so results compare with the study's).
            cross = STUDY_3D_CROSS_INERTIA[link]
            return rod, cross, cross
        # The study's 2D slender rod; only the axis across the plane (y) matters.
        return 0.0, rod, rod
    radius = CYLINDER_RADIUS_PER_LENGTH * length
    across = mass * (3 * radius ** 2 + length ** 2) / 12.0
    return mass * radius ** 2 / 2.0, across, across


def generate_urdf(subject, model: str = "B", inertia: str = "study", limits=None) -> str:
    """URDF text of `subject`'s arm for `model` with the chosen inertia convention;
    `limits` (joint -> (low, high) rad) replaces the formulation's range of motion for
    exercises that need another (e.g. an overhead press)."""
    limits = {**RANGE_OF_MOTION_RAD, **(limits or {})}
    arm = layout(model)
    numbers = segment_numbers(subject, model)
    lines = ['<?xml version="1.0"?>',
             f'<robot name={quoteattr(f"{subject.name}-model-{model}-{inertia}")}>',
             '  <link name="torso"/>']
    if model == "B":
        lines.append('  <link name="shoulder_link"/>')
    for link in arm.segments:
        lines += _segment_link(link, *numbers[link], model, inertia)
    parent_length = {"torso": 0.0, "shoulder_link": 0.0, **{k: v[0] for k, v in numbers.items()}}
    for joint in arm.joints:
        offset = parent_length[joint.parent] if joint.offset_m is None else joint.offset_m
        lines += _revolute_joint(joint, offset, limits[joint.name])
    hand_offset = numbers[arm.hand_parent][0]
    lines += ['  <link name="hand"/>',
              '  <joint name="hand_fixed" type="fixed">',
              f'    <parent link="{arm.hand_parent}"/>',
              '    <child link="hand"/>',
              f'    <origin xyz="{hand_offset!r} 0 0" rpy="0 0 0"/>',
              '  </joint>',
              '</robot>']
    return "\n".join(lines) + "\n"


def _segment_link(link, length, mass, model, inertia):
    ixx, iyy, izz = segment_inertia(link, length, mass, model, inertia)
    radius = CYLINDER_RADIUS_PER_LENGTH * length
    return [f'  <link name="{link}">',
            '    <inertial>',
            f'      <origin xyz="{length / 2!r} 0 0" rpy="0 0 0"/>',
            f'      <mass value="{mass!r}"/>',
            f'      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>',
            '    </inertial>',
            '    <visual>',
            # A cylinder's axis is its local z: turn it onto the segment's +x.
            f'      <origin xyz="{length / 2!r} 0 0" rpy="0 {math.pi / 2!r} 0"/>',
            f'      <geometry><cylinder radius="{radius!r}" length="{length!r}"/></geometry>',
            '    </visual>',
            '  </link>']


def _revolute_joint(joint, offset, limits):
    low, high = limits
    axis = " ".join(f"{a:g}" for a in joint.axis)
    return [f'  <joint name="{joint.name}" type="revolute">',
            f'    <parent link="{joint.parent}"/>',
            f'    <child link="{joint.child}"/>',
            f'    <origin xyz="{offset!r} 0 0" rpy="0 0 0"/>',
            f'    <axis xyz="{axis}"/>',
            f'    <limit lower="{low!r}" upper="{high!r}" velocity="{VELOCITY_LIMIT_RAD_S!r}" '
            f'effort="{EFFORT_LIMIT_NM!r}"/>',
            '  </joint>']
