"""From the source model's frames to the planner's, and from the source's size to the subject's.

The one place the two conventions meet. OpenSim's thorax frame is x anterior, y superior,
z to the right; the planner's torso frame (urdf.generator) is x along the body towards the
feet, y lateral with the modelled right arm on -y, z up out of the chest of the supine
lifter. So a vector's planner coordinates are (-y, -z, x) of its OpenSim ones:
`OPENSIM_TO_TORSO` (a proper rotation, det +1; tests/test_muscles_frames.py checks it).

At the planner's zero pose each arm link lies along its +x, the arm hanging by the side:
the source's humerus frame has the thorax's orientation at its zero pose (its `unrothum`
joint undoes the scapula's rotation), so its long axis (+y, proximal) is the upper-arm
link's -x. Each source segment is turned by the smallest rotation that puts its joint
centre line (glenohumeral -> elbow, elbow -> wrist) on the link's +x (2.7 deg for the
humerus, 11 deg for the forearm: the source's carrying angle, which the planner's arm does
not have), then scaled by the subject's segment length over the source's.

The clavicle and scapula move with the arm's elevation (planner/muscles/rhythm.py, the
source's rhythm); `girdle_pose` and the reference paths of `muscle_paths` are that rhythm
at the source's default 30 deg elevation, the pose that sets the source's sizes, the
glenoid frame and the muscles' length scaling. Held still (planner/muscles/README.md
says why): the forearm's pronation at its default.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import urdf
from .catalogue import Girdle, MuscleSet

OPENSIM_TO_TORSO = np.array([[0.0, -1.0, 0.0],
                             [0.0, 0.0, -1.0],
                             [1.0, 0.0, 0.0]])
LINKS = ("torso", "upper_arm", "forearm")
# The left arm is the right one reflected across the torso's x-z plane, as
# urdf.generator mirrors its joint axes (its link frames keep the right's orientation).
MIRROR = np.diag([1.0, -1.0, 1.0])
SIDES = ("right", "left")
TORSO_BODIES = ("thorax", "clavicle", "scapula")
# ASSUMED: the source's body mass is estimated from its humerus mass with de Leva's (1996)
# male upper-arm mass fraction (the source is an adult male model, Holzbaur et al. 2005).
SOURCE_SEX = "male"
# ASSUMED: maximum isometric forces scale with body mass to the power 2/3: geometric
# similarity (A.V. Hill 1950, "The dimensions of animals and their muscular dynamics",
# Sci. Prog. 38:209: force ~ cross-sectional area ~ length^2, mass ~ length^3). Fixed
# before any validation; a volume-based rule (Holzbaur et al. 2007, J Biomech 40:742) would need
# muscle volumes we do not have for the subject.
FORCE_MASS_EXPONENT = 2.0 / 3.0


def rotation(axis, angle: float) -> np.ndarray:
    """Rotation by `angle` (rad) about the unit vector along `axis` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


def body_fixed_rotation(axes, angles) -> np.ndarray:
    """An OpenSim CustomJoint's rotation: rotation1, 2, 3 about their axes, body-fixed
    (each about the axis carried by the rotations before it)."""
    out = np.eye(3)
    for axis, angle in zip(axes, angles):
        out = out @ rotation(axis, angle)
    return out


def aligning_rotation(direction) -> np.ndarray:
    """The smallest rotation taking `direction` onto +x."""
    d = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    x = np.array([1.0, 0.0, 0.0])
    axis = np.cross(d, x)
    s = np.linalg.norm(axis)
    if s < 1e-12:
        return np.eye(3)
    return rotation(axis, np.arctan2(s, float(d @ x)))


@dataclass(frozen=True)
class GirdlePose:
    """Placements (R, p) in the source's thorax frame of the bodies held still, and the
    source's joint centres, all from the data file's `girdle`."""
    clavicle: tuple
    scapula: tuple
    glenohumeral_m: np.ndarray          # in the thorax frame
    pronation: np.ndarray               # radius-to-ulna rotation at the fixed pronation
    wrist_in_ulna_m: np.ndarray


def girdle_pose(g: Girdle, elevation_rad: float | None = None) -> GirdlePose:
    """At `elevation_rad` of shoulder elevation (default: the source's reference pose)."""
    e = g.reference_elevation_rad if elevation_rad is None else elevation_rad
    R_clav = body_fixed_rotation(g.sternoclavicular_axes, g.sternoclavicular_angles_rad(e))
    p_clav = g.sternoclavicular_in_thorax_m
    # `unrotscap` undoes the clavicle's rotation, so the acromioclavicular joint turns the
    # scapula from the thorax's orientation.
    p_scap = p_clav + R_clav @ g.acromioclavicular_in_clavicle_m
    R_scap = body_fixed_rotation(g.acromioclavicular_axes, g.acromioclavicular_angles_rad(e))
    pronation = rotation(g.pronation_axis, g.pronation_rad)
    return GirdlePose((R_clav, p_clav), (R_scap, p_scap),
                      p_scap + R_scap @ g.glenohumeral_in_scapula_m, pronation,
                      g.radius_in_ulna_m + pronation @ g.wrist_in_radius_m)


@dataclass(frozen=True)
class SourceSize:
    upper_arm_m: float        # glenohumeral to elbow centre
    forearm_m: float          # elbow to wrist centre
    # Twice the glenohumeral centre's distance from the thorax's mid-sagittal plane (z = 0):
    # the planner puts the shoulders' joint centres biacromial_m apart (urdf.generator), so
    # this is the source's width in the planner's sense.
    biacromial_m: float
    body_mass_kg: float       # ASSUMED estimate (SOURCE_SEX)


def source_size(muscles: MuscleSet) -> SourceSize:
    g = muscles.girdle
    pose = girdle_pose(g)
    fraction = urdf.generator.DE_LEVA_1996[SOURCE_SEX]["upper_arm"][0]
    return SourceSize(float(np.linalg.norm(g.elbow_in_humerus_m)),
                      float(np.linalg.norm(pose.wrist_in_ulna_m)),
                      2.0 * float(pose.glenohumeral_m[2]), g.humerus_mass_kg / fraction)


@dataclass(frozen=True)
class Scaling:
    """Dimensionless factors from the source to one subject."""
    torso: float
    upper_arm: float
    forearm: float
    force: float

    @classmethod
    def identity(cls) -> "Scaling":
        return cls(1.0, 1.0, 1.0, 1.0)


def scaling_for(subject, muscles: MuscleSet) -> Scaling:
    """Segment lengths by the subject's upper_arm_m, forearm_m and biacromial_m over the
    source's; forces by FORCE_MASS_EXPONENT of body_mass_kg over the source's."""
    size = source_size(muscles)
    return Scaling(subject.biacromial_m / size.biacromial_m,
                   subject.upper_arm_m / size.upper_arm_m,
                   subject.forearm_m / size.forearm_m,
                   (subject.body_mass_kg / size.body_mass_kg) ** FORCE_MASS_EXPONENT)


def segment_alignments(muscles: MuscleSet) -> dict:
    """link -> rotation applied after OPENSIM_TO_TORSO to that link's source points."""
    g = muscles.girdle
    pose = girdle_pose(g)
    return {"torso": np.eye(3),
            "upper_arm": aligning_rotation(OPENSIM_TO_TORSO @ g.elbow_in_humerus_m),
            "forearm": aligning_rotation(OPENSIM_TO_TORSO @ pose.wrist_in_ulna_m)}


def to_link(muscles: MuscleSet, body: str, point, scaling: Scaling,
            elevation_rad: float | None = None) -> tuple:
    """(link, point in that link's frame, m) of a point fixed in a source body; torso
    points with the girdle at `elevation_rad` (default the reference pose), relative to
    the glenohumeral centre (planner/muscles/rhythm.py)."""
    g = muscles.girdle
    pose = girdle_pose(g, elevation_rad)
    align = segment_alignments(muscles)
    p = np.asarray(point, dtype=float)
    if body in TORSO_BODIES:
        if body == "clavicle":
            p = pose.clavicle[0] @ p + pose.clavicle[1]
        elif body == "scapula":
            p = pose.scapula[0] @ p + pose.scapula[1]
        # The planner's torso frame has its origin at the glenohumeral centre.
        return "torso", scaling.torso * (OPENSIM_TO_TORSO @ (p - pose.glenohumeral_m))
    if body == "humerus":
        return "upper_arm", scaling.upper_arm * (align["upper_arm"] @ OPENSIM_TO_TORSO @ p)
    if body == "radius":
        p = g.radius_in_ulna_m + pose.pronation @ p
    elif body != "ulna":
        raise ValueError(f"unknown source body {body!r}")
    return "forearm", scaling.forearm * (align["forearm"] @ OPENSIM_TO_TORSO @ p)


def muscle_paths(muscles: MuscleSet, scaling: Scaling, side: str = "right",
                 elevation_rad: float | None = None) -> tuple:
    """Per muscle, its path as ((link, point_m), ...) in the planner's link frames of the
    `side` arm (torso points relative to that arm's shoulder centre, the girdle at
    `elevation_rad`, default the source's reference pose)."""
    if side not in SIDES:
        raise ValueError(f"side must be one of {', '.join(SIDES)}, got {side!r}")
    reflect = MIRROR if side == "left" else np.eye(3)
    return tuple(tuple((link, reflect @ p) for link, p in
                       (to_link(muscles, q.body, q.point_m, scaling, elevation_rad)
                                        for q in m.path))
                 for m in muscles.muscles)


def girdle_inputs(muscles: MuscleSet, scaling: Scaling, side: str = "right") -> tuple:
    """What the rhythm (planner/muscles/rhythm.py) needs of the `side` arm: per muscle and
    point, the source body of torso-side points (None on the arm) and those points in
    their body's own frame scaled by the torso factor (m); the map of thorax vectors to
    the torso frame and of humerus vectors to the upper-arm link's frame."""
    reflect = MIRROR if side == "left" else np.eye(3)
    align = segment_alignments(muscles)["upper_arm"]
    bodies = tuple(tuple(q.body if q.body in TORSO_BODIES else None for q in m.path)
                   for m in muscles.muscles)
    points = tuple(tuple(scaling.torso * np.asarray(q.point_m, dtype=float)
                         if q.body in TORSO_BODIES else None for q in m.path)
                   for m in muscles.muscles)
    return bodies, points, reflect @ OPENSIM_TO_TORSO, reflect @ align @ OPENSIM_TO_TORSO


def glenoid_frame(muscles: MuscleSet, side: str = "right",
                  elevation_rad: float | None = None) -> np.ndarray:
    """3 x 3, columns (anterior, superior, normal) of the `side` glenoid in the torso frame:
    for the right a right-handed set, ordered like the source's (and ISB's) x anterior,
    y superior, z lateral; the left's is its mirror image (left-handed, so that each
    column keeps its anatomical meaning).

    ASSUMED: the glenoid faces along the scapula's medio-lateral axis, its face turned
    neither up nor back (no inclination or version): the normal is the source's
    acromioclavicular rotation3 axis (the scapular spine's direction: the three
    acromioclavicular axes are orthonormal, the scapula's anatomical axes), superior its
    rotation1 axis, both carried by the scapula's fixed pose. The normal points out of
    the glenoid's face towards the humeral head. With the scapula at `elevation_rad`
    (default its reference pose; the loads turn it with the rhythm)."""
    g = muscles.girdle
    R_scap = girdle_pose(g, elevation_rad).scapula[0]
    normal = R_scap @ g.acromioclavicular_axes[2]
    normal /= np.linalg.norm(normal)
    superior = R_scap @ g.acromioclavicular_axes[0]
    superior = superior - (superior @ normal) * normal
    superior /= np.linalg.norm(superior)
    anterior = np.cross(superior, normal)
    frame = OPENSIM_TO_TORSO @ np.column_stack([anterior, superior, normal])
    return MIRROR @ frame if side == "left" else frame
