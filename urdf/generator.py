"""The table of arm models (`MODEL_TABLE`: what each model is) and the URDF of a subject's
arm for each: Models A, A3 and B of the formulation, and ours (C, B2, C2).

Frames (formulation, "Frames and joints"): shoulder at the origin, z up, x along the
body towards the feet, y lateral. Every segment lies along its link frame's +x with
the centre of mass at mid-length. Joint axes are -y (pitch-like joints: a positive
angle turns +x towards +z) and -z (the shoulder yaw: a positive angle moves the hand
towards -y, so the modelled arm is the one on the -y side).

Model B's chain is pitch then yaw at the shoulder (R1 = Ry(-pitch) Rz(-yaw)), so
Pinocchio's q is (pitch, yaw, elbow) while the study reports (yaw, pitch, elbow);
`ArmLayout.study_order` records the mapping (see planner.model.arm).
"""
from __future__ import annotations

import math
from dataclasses import dataclass



@dataclass(frozen=True)
class ModelKind:
    """What a model is, as data: `layout` builds its joints from these, and the planner
    asks them (never the model's name). A new model is one row of MODEL_TABLE."""
    planar: bool                   # sagittal plane only (no shoulder yaw), else spatial
    shoulder_rotation: bool = False   # rotation about the upper arm: elbow flare is a decision
    wrist: bool = False            # a wrist joint and a hand (palm) segment
    arms: int = 1                  # 2: both arms on one rigid bar
    one_arm: str | None = None     # two-arm models: the one-arm model each arm is
    description: str = ""
    # (joint, low, high) rad: a range this model's chart cannot use, applied on top of
    # the range of motion and any exercise's limits (generate_urdf).
    range_caps_rad: tuple = ()


# With a shoulder rotation the chart pitch -> yaw -> rotation is singular at +-90 deg yaw
# (the rotation axis lines up with the pitch axis). Measured on Model C, case-shoulder
# (issue 17 item 10): mass-matrix condition number 10.6 at 0 deg yaw, 22.6 at 70, 71 at
# 80, 269 at 85, 1.7e3 at 88, 1e17 at 90; at 90 IPOPT found null motions the implicit
# dynamics allow (collocation error 0.77). 80 deg keeps the condition number below ~100
# (tests/test_urdf.py checks it over the allowed range).
ROTATION_CHART_YAW_CAP = (("shoulder_yaw", -math.radians(80.0), math.radians(80.0)),)

# The formulation's models (A, A3, B) and ours (C, and the two-arm B2 / C2).
MODEL_TABLE = {
    "A": ModelKind(planar=True, description="2D: shoulder pitch and elbow"),
    "A3": ModelKind(planar=True, wrist=True, description="2D with a wrist and hand"),
    "B": ModelKind(planar=False, description="3D: shoulder yaw, shoulder pitch, elbow"),
    "C": ModelKind(planar=False, shoulder_rotation=True,
                   description="B plus shoulder rotation (elbow flare is a decision)",
                   range_caps_rad=ROTATION_CHART_YAW_CAP),
    # Two-arm models: both arms of the named one-arm model, on one bar
    # (planner.problems.two_arm).
    "B2": ModelKind(planar=False, arms=2, one_arm="B", description="both arms of B on one bar"),
    "C2": ModelKind(planar=False, shoulder_rotation=True, arms=2, one_arm="C",
                    description="both arms of C on one bar",
                    range_caps_rad=ROTATION_CHART_YAW_CAP),
}
MODELS = tuple(MODEL_TABLE)            # the shipped models
BIMANUAL = {name: kind.one_arm for name, kind in MODEL_TABLE.items() if kind.arms == 2}


def register_model(name: str, kind: ModelKind) -> None:
    """Add a model row (from outside the package: examples/custom_term.py)."""
    if name in MODEL_TABLE:
        raise ValueError(f"model {name!r} exists already")
    if kind.arms == 2 and kind.one_arm not in MODEL_TABLE:
        raise ValueError(f"two-arm model {name!r}: its one-arm model {kind.one_arm!r} is unknown")
    MODEL_TABLE[name] = kind
INERTIA_CHOICES = ("study", "anatomical")
# The defaults of the whole tool (library, CLI, plan.json): Model B; the anatomical segments
# (de Leva 1996) for the subject's sex. inertia="study" reproduces the study's numbers.
DEFAULT_MODEL = "B"
DEFAULT_INERTIA = "anatomical"
SIDES = ("right", "left")

PITCH_AXIS = (0.0, -1.0, 0.0)
YAW_AXIS = (0.0, 0.0, -1.0)
# Long-axis rotation of the upper arm; a positive angle is external rotation for the
# modelled (right, -y) arm: it turns a bent forearm's hand outwards, towards -y.
ROTATION_AXIS = (1.0, 0.0, 0.0)
VELOCITY_LIMIT_RAD_S = 2.0
EFFORT_LIMIT_NM = 40.0
# Range of motion (formulation, "Constraints"). Shoulder rotation: AAOS normal values,
# internal 70 deg / external 90 deg (Norkin & White, Measurement of Joint Motion, Table
# A.1); the study never had this joint.
RANGE_OF_MOTION_RAD = {
    "shoulder_yaw": (0.0, math.pi / 2),
    "shoulder_pitch": (-math.pi / 8, math.pi / 2),
    "shoulder_rotation": (-math.radians(70.0), math.radians(90.0)),
    "elbow": (0.0, math.pi),
    "wrist": (-math.pi / 2, math.pi / 2),
}
# The study's 3D code put these on the two axes across each link (kg m^2).
STUDY_3D_CROSS_INERTIA = {"upper_arm": 0.01, "forearm": 0.008}
# Drawn radius of a segment (a fraction of its length); only the picture uses it.
VISUAL_RADIUS_PER_LENGTH = 0.15


@dataclass(frozen=True)
class Joint:
    name: str
    parent: str
    child: str
    axis: tuple
    offset_m: float | None    # along the parent link's +x; None = at the parent's end
    side: str = ""            # 'right' | 'left' in two-arm models: placed at that shoulder


@dataclass(frozen=True)
class ArmLayout:
    """Topology of one model: joints in chain (Pinocchio) order and their study order."""
    model: str
    joints: tuple             # of Joint, in chain order
    study_order: tuple        # joint names in the order the study reports them
    segments: tuple           # link names that carry mass
    hand_parent: str          # link the 'hand' frame hangs off (one-arm models)
    hands: tuple = ("hand",)  # end-effector frames: one per arm
    kind: ModelKind | None = None     # the model's row of MODEL_TABLE (always given)

    def __post_init__(self):
        if self.kind is None:
            raise ValueError(f"layout of {self.model!r} without its ModelKind")

    @property
    def chain_order(self) -> tuple:
        return tuple(j.name for j in self.joints)

    @property
    def planar(self) -> bool:
        return self.kind.planar

    @property
    def bimanual(self) -> bool:
        return self.kind.arms == 2

    @property
    def shoulder_rotation(self) -> bool:
        return self.kind.shoulder_rotation

    @property
    def arm_model(self) -> str:
        """The one-arm model each arm is (itself for one-arm models)."""
        return self.kind.one_arm or self.model


def model_kind(model: str) -> ModelKind:
    if model not in MODEL_TABLE:
        raise ValueError(f"unknown model {model!r}; choose one of {', '.join(MODEL_TABLE)}")
    return MODEL_TABLE[model]


def layout(model: str) -> ArmLayout:
    """The model's joints (chain order), study order and segments, from its row."""
    kind = model_kind(model)
    if kind.arms == 2:
        return _two_arms(model, layout(kind.one_arm), kind)
    if kind.planar:
        joints = (Joint("shoulder_pitch", "torso", "upper_arm", PITCH_AXIS, 0.0),)
        order = ("shoulder_pitch",)
    else:
        # The shoulder: pitch, then yaw (the study's chain), then the optional rotation
        # about the upper arm.
        upper = "rotation_link" if kind.shoulder_rotation else "upper_arm"
        joints = (Joint("shoulder_pitch", "torso", "shoulder_link", PITCH_AXIS, 0.0),
                  Joint("shoulder_yaw", "shoulder_link", upper, YAW_AXIS, 0.0))
        order = ("shoulder_yaw", "shoulder_pitch")
        if kind.shoulder_rotation:
            joints += (Joint("shoulder_rotation", upper, "upper_arm", ROTATION_AXIS, 0.0),)
            order += ("shoulder_rotation",)
    joints += (Joint("elbow", "upper_arm", "forearm", PITCH_AXIS, None),)
    order += ("elbow",)
    segments, hand_parent = ("upper_arm", "forearm"), "forearm"
    if kind.wrist:
        joints += (Joint("wrist", "forearm", "palm", PITCH_AXIS, None),)
        order += ("wrist",)
        segments, hand_parent = segments + ("palm",), "palm"
    return ArmLayout(model, joints, order, segments, hand_parent, kind=kind)


def _mirrored(axis: tuple) -> tuple:
    """A rotation axis reflected across the x-z plane (an axial vector: -M a, M = diag(1,-1,1)),
    so the left arm's positive angles mean what the right arm's do."""
    return (-axis[0], axis[1], -axis[2])


def _two_arms(model: str, arm: ArmLayout, kind: ModelKind) -> ArmLayout:
    """Right arm (-y, the one-arm models' arm) then left arm (+y, mirrored); every link and
    joint name is prefixed with its side."""
    joints, order, segments, hands = [], [], [], []
    for side in SIDES:
        prefix = f"{side}_"
        for j in arm.joints:
            axis = j.axis if side == "right" else _mirrored(j.axis)
            parent = j.parent if j.parent == "torso" else prefix + j.parent
            joints.append(Joint(prefix + j.name, parent,
                                prefix + j.child, axis, j.offset_m,
                                side if j.parent == "torso" else ""))
        order += [prefix + name for name in arm.study_order]
        segments += [prefix + link for link in arm.segments]
        hands.append(f"{side}_hand")
    return ArmLayout(model, tuple(joints), tuple(order), tuple(segments), "", tuple(hands), kind)


def unsided(name: str) -> str:
    """A link or joint name without its side prefix ('right_elbow' -> 'elbow')."""
    for side in SIDES:
        if name.startswith(side + "_"):
            return name[len(side) + 1:]
    return name


# de Leva (1996), "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
# J. Biomech. 29(9):1223-1230, Table 4 (joint-centre endpoints), as tabulated in
# BMClab/BMC data/BSP_ZdeLeva.txt and the HAS-Motion Visual3D wiki: mass (fraction of
# body mass), centre of mass (fraction of length from the proximal joint), radii of
# gyration (fraction of length) about the sagittal, transverse and long axes.
# 'palm' is de Leva's hand from the wrist joint centre to the 3rd metacarpale.
DE_LEVA_1996 = {
    "female": {"upper_arm": (0.0255, 0.5754, (0.278, 0.260, 0.148)),
               "forearm": (0.0138, 0.4559, (0.261, 0.257, 0.094)),
               "palm": (0.0056, 0.7474, (0.531, 0.454, 0.335))},
    "male": {"upper_arm": (0.0271, 0.5772, (0.285, 0.269, 0.158)),
             "forearm": (0.0162, 0.4574, (0.276, 0.265, 0.121)),
             "palm": (0.0061, 0.7900, (0.628, 0.513, 0.401))},
}


@dataclass(frozen=True)
class Segment:
    length_m: float
    mass_kg: float
    com_m: float              # along the link's +x from its joint
    inertia: tuple            # (ixx, iyy, izz) about the centre of mass, kg m^2


def segment_numbers(subject, model: str, inertia: str = DEFAULT_INERTIA) -> dict:
    """link -> Segment for the segments of `model` (both arms for two-arm models)."""
    arm = layout(model)
    if arm.bimanual:
        out = {}
        for side in SIDES:
            one = segment_numbers(subject.side(side), arm.arm_model, inertia)
            out.update({f"{side}_{link}": seg for link, seg in one.items()})
        return out
    lengths = {"upper_arm": subject.upper_arm_m, "forearm": subject.forearm_m,
               "palm": subject.hand_m}
    study_masses = {"upper_arm": subject.upper_arm_mass_kg, "forearm": subject.forearm_mass_kg,
                    "palm": subject.hand_mass_kg}
    return {link: segment(link, lengths[link], study_masses[link], subject, model, inertia)
            for link in arm.segments}


def segment(link, length, study_mass, subject, model, inertia) -> Segment:
    """One segment's numbers: the study's (mass fractions of the formulation, centre of
    mass at mid-length) or anatomical (de Leva 1996 for the subject's sex)."""
    if inertia not in INERTIA_CHOICES:
        raise ValueError(f"unknown inertia {inertia!r}; choose one of {', '.join(INERTIA_CHOICES)}")
    if inertia == "anatomical":
        fraction, com, (r_sag, r_trans, r_long) = DE_LEVA_1996[subject.sex][link]
        mass = fraction * subject.body_mass_kg
        # x is the long axis; pitch-like joints turn about y (the transverse axis of a
        # segment in the anatomical position), so z is the sagittal one.
        moments = tuple(mass * (r * length) ** 2 for r in (r_long, r_trans, r_sag))
        return Segment(length, mass, com * length, moments)
    rod = study_mass * length ** 2 / 12.0
    if not model_kind(model).planar:
        # The study's 3D values: the rod value on the long axis (physically wrong, kept
        # so results compare with the study's).
        cross = STUDY_3D_CROSS_INERTIA[link]
        return Segment(length, study_mass, length / 2, (rod, cross, cross))
    # The study's 2D slender rod; only the axis across the plane (y) matters.
    return Segment(length, study_mass, length / 2, (0.0, rod, rod))


def generate_urdf(subject, model: str = DEFAULT_MODEL, inertia: str = DEFAULT_INERTIA, limits=None,
                  efforts=None, hand_load_kg: float = 0.0) -> str:
    """URDF text of `subject`'s arm(s) for `model` with the chosen inertia convention.

    `limits` (joint -> (low, high) rad) replaces the formulation's range of motion for
    exercises that need another (e.g. an overhead press); `efforts` (joint -> N·m)
    replaces the study's 40 N·m torque bound (joint strength); `hand_load_kg` is a point
    mass held at each hand of a one-arm model (half the bar)."""
    arm = layout(model)
    limits = joint_ranges(arm.kind, limits)
    segments = segment_numbers(subject, model, inertia)
    from xml.sax.saxutils import quoteattr      # here: it imports urllib.request (~70 ms)
    lines = ['<?xml version="1.0"?>',
             f'<robot name={quoteattr(f"{subject.name}-model-{model}-{inertia}")}>',
             '  <link name="torso"/>']
    massless = {j.child for j in arm.joints} - set(segments)
    lines += [f'  <link name="{link}"/>' for link in sorted(massless)]
    for link, seg in segments.items():
        lines += _segment_link(link, seg)
    for joint in arm.joints:
        lines += _revolute_joint(joint, _joint_origin(joint, segments, subject),
                                 limits[unsided(joint.name)],
                                 (efforts or {}).get(joint.name, EFFORT_LIMIT_NM))
    for hand in arm.hands:
        side = hand[:-len("_hand")] if arm.bimanual else ""
        parent = f"{side}_forearm" if side else arm.hand_parent
        lines += _fixed_link(hand, parent, segments[parent].length_m)
        if hand_load_kg > 0:
            lines += _point_mass(f"{hand}_load", hand, hand_load_kg)
    lines.append('</robot>')
    return "\n".join(lines) + "\n"


def joint_ranges(kind: ModelKind, limits=None) -> dict:
    """joint -> (low, high) rad: the range of motion, an exercise's `limits` over it, then
    the model's own caps (`ModelKind.range_caps_rad`) within both."""
    ranges = {**RANGE_OF_MOTION_RAD, **(limits or {})}
    for joint, low, high in kind.range_caps_rad:
        ranges[joint] = (max(ranges[joint][0], low), min(ranges[joint][1], high))
    return ranges


def _joint_origin(joint, segments, subject) -> tuple:
    if joint.side:       # a shoulder of a two-arm model: at +-half the biacromial width
        return (0.0, (-0.5 if joint.side == "right" else 0.5) * subject.biacromial_m, 0.0)
    if joint.offset_m is None:
        return (segments[joint.parent].length_m, 0.0, 0.0)
    return (joint.offset_m, 0.0, 0.0)


def _segment_link(link, seg: Segment):
    ixx, iyy, izz = seg.inertia
    radius = VISUAL_RADIUS_PER_LENGTH * seg.length_m
    return [f'  <link name="{link}">',
            '    <inertial>',
            f'      <origin xyz="{seg.com_m!r} 0 0" rpy="0 0 0"/>',
            f'      <mass value="{seg.mass_kg!r}"/>',
            f'      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>',
            '    </inertial>',
            '    <visual>',
            # A cylinder's axis is its local z: turn it onto the segment's +x.
            f'      <origin xyz="{seg.length_m / 2!r} 0 0" rpy="0 {math.pi / 2!r} 0"/>',
            f'      <geometry><cylinder radius="{radius!r}" length="{seg.length_m!r}"/></geometry>',
            '    </visual>',
            '  </link>']


def _fixed_link(name, parent, offset):
    return [f'  <link name="{name}"/>',
            f'  <joint name="{name}_fixed" type="fixed">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{name}"/>',
            f'    <origin xyz="{offset!r} 0 0" rpy="0 0 0"/>',
            '  </joint>']


def _point_mass(name, parent, mass):
    """A load held at `parent`'s origin; Pinocchio merges it into the forearm's body."""
    return [f'  <link name="{name}">',
            '    <inertial>',
            '      <origin xyz="0 0 0" rpy="0 0 0"/>',
            f'      <mass value="{mass!r}"/>',
            '      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>',
            '    </inertial>',
            '  </link>',
            f'  <joint name="{name}_fixed" type="fixed">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{name}"/>',
            '    <origin xyz="0 0 0" rpy="0 0 0"/>',
            '  </joint>']


def _revolute_joint(joint, origin, limits, effort):
    low, high = limits
    axis = " ".join(f"{a:g}" for a in joint.axis)
    xyz = " ".join(repr(float(c)) for c in origin)
    return [f'  <joint name="{joint.name}" type="revolute">',
            f'    <parent link="{joint.parent}"/>',
            f'    <child link="{joint.child}"/>',
            f'    <origin xyz="{xyz}" rpy="0 0 0"/>',
            f'    <axis xyz="{axis}"/>',
            f'    <limit lower="{low!r}" upper="{high!r}" velocity="{VELOCITY_LIMIT_RAD_S!r}" '
            f'effort="{float(effort)!r}"/>',
            '  </joint>']
