"""One subject's muscles on one arm model: the numbers and the built functions.

`MuscleArm.build(subject, pin_model, layout)` scales the data file's muscles to the
subject and returns the vectors the CasADi functions take (`paths`, `props`, `bodies`,
`gravity`, and the skeleton's `model`), with the functions themselves, built once per
(skeleton topology, muscle layout) and shared by every subject.

Scaling (fixed before any validation): path points with the segment lengths
(planner.muscles.frames.scaling_for); maximum forces with body mass to the 2/3;
optimal fibre and tendon slack lengths in proportion to the muscle-tendon length at the
zero pose, as OpenSim's Scale tool does (Delp et al. 2007, IEEE TBME 54:1940), so each
muscle keeps the source's operating range on its force-length curve.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from planner.model.dynamics import Topology, model_parameters, topology_of
from . import frames, rhythm
from .catalogue import MuscleSet, load_muscles
from .force import PROPERTIES, MuscleForces, build_forces
from .geometry import MuscleGeometry, PathLayout, build_geometry, link_joints, path_layout, \
    path_parameters
from .loads import JointLoads, body_parameters, build_loads, glenoid_limits

SHOULDER_JOINT = "shoulder_pitch"     # the first joint at the glenohumeral centre
ELBOW_JOINT = "elbow"


def zero_pose_lengths(paths, upper_arm_m: float) -> np.ndarray:
    """Path lengths (m) at the zero pose of a one-arm layout B or C: every link frame has
    the torso's orientation, the upper arm's origin at the shoulder, the forearm's at
    (upper_arm_m, 0, 0). (tests/test_muscles_geometry.py checks it against the symbolic
    kinematics.)"""
    offset = {"torso": np.zeros(3), "upper_arm": np.zeros(3),
              "forearm": np.array([upper_arm_m, 0.0, 0.0])}
    out = []
    for path in paths:
        pts = [offset[link] + np.asarray(p) for link, p in path]
        out.append(sum(np.linalg.norm(b - a) for a, b in zip(pts, pts[1:])))
    return np.asarray(out)


def muscle_properties(muscles: MuscleSet, scaling: frames.Scaling, subject_paths,
                      upper_arm_m: float) -> np.ndarray:
    """PROPERTIES x muscles for the subject (see the module's scaling rule)."""
    source_paths = frames.muscle_paths(muscles, frames.Scaling.identity())
    ratio = (zero_pose_lengths(subject_paths, upper_arm_m)
             / zero_pose_lengths(source_paths, frames.source_size(muscles).upper_arm_m))
    out = np.empty((len(PROPERTIES), len(muscles.muscles)))
    for i, (m, r) in enumerate(zip(muscles.muscles, ratio)):
        out[:, i] = (m.max_isometric_force_N * scaling.force, m.optimal_fiber_length_m * r,
                     m.tendon_slack_length_m * r, m.pennation_angle_rad,
                     m.max_contraction_velocity_lopt_per_s)
    return out


@dataclass(frozen=True)
class MuscleFunctions:
    geometry: MuscleGeometry
    forces: MuscleForces
    loads: JointLoads


@functools.lru_cache(maxsize=None)
def functions_for(topology: Topology, joints: tuple, layout: PathLayout,
                  shoulder: int, elbow: int) -> MuscleFunctions:
    """The CasADi functions, built once per skeleton topology and muscle layout."""
    joint_of = dict(joints)
    geometry = build_geometry(topology, joint_of, layout)
    return MuscleFunctions(geometry, build_forces(geometry, topology.nq, topology.n_parameters),
                           build_loads(geometry, topology, joint_of, shoulder, elbow))


@dataclass(frozen=True, eq=False)
class MuscleArm:
    muscles: MuscleSet
    scaling: frames.Scaling
    paths: np.ndarray         # 3 per path point (m, link frames)
    props: np.ndarray         # PROPERTIES x muscles, flattened muscle by muscle
    model: np.ndarray         # the skeleton's `model` vector (planner.model.dynamics)
    bodies: np.ndarray        # mass and centre of mass per joint (loads.body_parameters)
    gravity: np.ndarray       # m/s^2, torso frame
    glenoid: np.ndarray       # 3 x 3, columns anterior / superior / normal (torso frame,
                              # the girdle's reference pose; loads turn it with the scapula)
    glenoid_limits: np.ndarray    # shear / compression: superior-inferior, anterior-posterior
    functions: MuscleFunctions

    @property
    def names(self) -> tuple:
        return self.muscles.names

    @classmethod
    def build(cls, subject, pin_model: pin.Model, layout, side: str = "right",
              muscles: MuscleSet | None = None) -> "MuscleArm":
        """The muscles of one arm of `pin_model`, built from the urdf.ArmLayout `layout`;
        every function takes Pinocchio's q (its joint order, `topology.joint_names`).
        (useful with a shoulder rotation: Model C, or one side of C2). `subject` needs
        upper_arm_m, forearm_m, biacromial_m (m) and body_mass_kg; a two-arm model takes
        the `side` ('right' | 'left') subject's numbers and that arm's joints."""
        muscles = muscles or load_muscles()
        prefix = f"{side}_" if layout.bimanual else ""
        if not layout.bimanual and side != "right":
            raise ValueError("one-arm models are the right arm")
        one_side = subject.side(side) if layout.bimanual else subject
        topology = topology_of(pin_model, layout.hands)
        scaling = frames.scaling_for(one_side, muscles)
        local = frames.muscle_paths(muscles, scaling, side)
        # Props from the arm's own paths: reflection and the shoulder's offset keep lengths.
        props = muscle_properties(muscles, scaling, local, one_side.upper_arm_m)
        shoulder = prefix + SHOULDER_JOINT
        origin = np.asarray(pin_model.jointPlacements[pin_model.getJointId(shoulder)].translation)
        # Torso points as their source body's scaled points, placed by the rhythm
        # (planner/muscles/rhythm.py) relative to the shoulder centre `origin`.
        bodies, body_points, torso_from_thorax, humerus_to_link = frames.girdle_inputs(
            muscles, scaling, side)
        paths = tuple(tuple((prefix + link, p) if link != "torso" else (link, body_point)
                            for (link, p), body_point in zip(path, points))
                      for path, points in zip(local, body_points))
        girdle = rhythm.subject_parameters(origin, scaling.torso)
        joints = link_joints(layout, topology)
        order = topology.joint_names
        fns = functions_for(topology, tuple(sorted(joints.items(), key=lambda kv: kv[0])),
                            path_layout(paths, bodies, prefix + "upper_arm",
                                        rhythm.girdle_constants(muscles.girdle,
                                                                torso_from_thorax,
                                                                humerus_to_link)),
                            order.index(shoulder), order.index(prefix + ELBOW_JOINT))
        return cls(muscles, scaling, path_parameters(paths, girdle), props.flatten(order="F"),
                   model_parameters(pin_model, topology), body_parameters(pin_model),
                   np.asarray(pin_model.gravity.linear, dtype=float),
                   frames.glenoid_frame(muscles, side), glenoid_limits(), fns)

    # --- numeric conveniences (the integration calls the CasADi functions directly) --------
    def lengths_m(self, q) -> np.ndarray:
        return np.asarray(self.functions.geometry.lengths(q, self.model, self.paths)).ravel()

    def moment_arms_m(self, q) -> np.ndarray:
        return np.asarray(self.functions.geometry.moment_arms(q, self.model, self.paths))

    def forces_N(self, activation, q, v) -> np.ndarray:
        return np.asarray(self.functions.forces.forces(activation, q, v, self.model,
                                                       self.paths, self.props)).ravel()

    def torques_Nm(self, activation, q, v, reserve_Nm=None) -> np.ndarray:
        reserve = np.zeros(len(q)) if reserve_Nm is None else reserve_Nm
        return np.asarray(self.functions.forces.torques(activation, q, v, reserve, self.model,
                                                        self.paths, self.props)).ravel()

    def reactions_N(self, forces_N, q, v, a, hand_force_N) -> tuple:
        """(shoulder, elbow) reaction forces (N, torso frame) on the distal side."""
        s, e = self.functions.loads.reactions(forces_N, q, v, a, hand_force_N, self.model,
                                              self.paths, self.bodies, self.gravity)
        return np.asarray(s).ravel(), np.asarray(e).ravel()

    def elbow_loads(self, elbow_reaction_N, q) -> dict:
        out = self.functions.loads.elbow(elbow_reaction_N, q, self.model)
        return {k: float(v) for k, v in zip(("force_N", "compression_N", "shear_N"), out)}

    def glenoid_loads(self, shoulder_reaction_N, q) -> dict:
        """In the glenoid's frame at pose q (it turns with the scapula)."""
        out = self.functions.loads.glenoid(shoulder_reaction_N, q, self.model, self.paths,
                                           self.glenoid, self.glenoid_limits)
        return {k: float(v) for k, v in zip(("compression_N", "shear_N",
                                             "shear_over_compression", "instability_ratio",
                                             "limit_shear_N"), out)}
