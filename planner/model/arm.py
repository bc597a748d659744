"""A subject's arm: URDF text -> Pinocchio model -> symbolic dynamics, plus joint order.

Pinocchio's q follows the kinematic chain; users read joints in the study's order.
`ArmModel.to_study` / `from_study` are the one place that maps between the two.
"""
from __future__ import annotations

import functools
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

import urdf
from ..inputs import chest, strength
from .dynamics import SymbolicDynamics, Topology, build_dynamics, model_parameters, topology_of


@functools.lru_cache(maxsize=None)
def dynamics_for(topology: Topology) -> SymbolicDynamics:
    """Symbolic functions are built once per topology and shared by all subjects."""
    return build_dynamics(topology)


def joint_efforts(subject, arm: urdf.ArmLayout) -> dict | None:
    """URDF effort limits (N·m) by joint: joint strength when the subject lifts a load or
    gives strengths, else None (the study's 40 N·m)."""
    if not strength.uses_strength_limits(subject):
        return None
    return {name: strength.capacity_Nm(subject.side(side_of(name, arm)), urdf.unsided(name))
            for name in arm.chain_order}


def side_of(joint: str, arm: urdf.ArmLayout) -> str:
    """'right' | 'left': the side a joint belongs to (one-arm models are the right arm)."""
    return joint.split("_", 1)[0] if arm.bimanual else "right"


@dataclass(frozen=True, eq=False)
class ArmModel:
    subject: object
    model_name: str            # 'A' | 'A3' | 'B' | 'C' | 'B2' | 'C2'
    inertia: str               # 'study' | 'anatomical'
    urdf_text: str
    pin_model: pin.Model
    layout: urdf.ArmLayout
    dynamics: SymbolicDynamics
    parameters: np.ndarray     # the `model` input of the symbolic functions
    # Seconds this arm took to build: plans in one process share it (planner.problems.kind.
    # arm_model), so a later solve's own build time is ~0 and the summary shows this one.
    build_s: float = 0.0

    @classmethod
    def build(cls, subject, model_name: str = urdf.DEFAULT_MODEL,
              inertia: str = urdf.DEFAULT_INERTIA, exercise=None) -> "ArmModel":
        """The subject's arm; an exercise may change joint ranges and, through the torso's
        angle, the gravity the arm feels (in the torso frame). A one-arm model holds half
        the bar load at its hand; two-arm models carry the bar through hand forces
        (planner.problems.two_arm)."""
        start = time.perf_counter()
        limits = chest.joint_limits(exercise, inertia)
        arm = urdf.layout(model_name)
        # Half the bar (or one of two dumbbells) per hand.
        hand_load = 0.0 if arm.bimanual else subject.bar_load_kg / 2.0
        text = urdf.generate_urdf(subject, model_name, inertia, limits,
                                  joint_efforts(subject, arm), hand_load)
        model = pin.buildModelFromXML(text)
        if exercise is not None:
            model.gravity.linear = np.array(exercise.gravity_in_torso_frame())
        topology = topology_of(model, arm.hands)
        dynamics = dynamics_for(topology)
        parameters = model_parameters(model, topology)
        return cls(subject, model_name, inertia, text, model, arm, dynamics, parameters,
                   time.perf_counter() - start)

    # --- strength ----------------------------------------------------------------------
    def capacity_Nm(self) -> np.ndarray:
        """Each joint's peak torque (study order) from planner.inputs.strength, whether or not it
        bounds the plan (it does with a bar load)."""
        return np.array([strength.capacity_Nm(self.side_subject(name), urdf.unsided(name))
                         for name in self.joint_names])

    def side_subject(self, joint: str):
        """The one-sided subject a joint belongs to (the right side for one-arm models)."""
        return self.subject.side(side_of(joint, self.layout))

    # --- joint order -------------------------------------------------------------------
    @property
    def joint_names(self) -> tuple:
        """Joint names in the order users see them (the study's order)."""
        return self.layout.study_order

    @functools.cached_property
    def chain_names(self) -> tuple:
        # Cached: the chest start's kinematic scans ask for it per forward kinematics call
        # (685k times in one two-arm context; 56 of its 191 s were spent rebuilding it).
        return tuple(self.pin_model.names[1:])

    @functools.cached_property
    def _study_index(self) -> np.ndarray:
        chain = self.chain_names
        return np.array([chain.index(name) for name in self.joint_names])

    def to_study(self, values) -> np.ndarray:
        """Reorder the last axis from chain (Pinocchio) order to study order."""
        return np.asarray(values)[..., self._study_index]

    def from_study(self, values) -> np.ndarray:
        """Reorder the last axis from study order to chain (Pinocchio) order."""
        values = np.asarray(values)
        out = np.empty_like(values, dtype=float)
        out[..., self._study_index] = values
        return out

    def chain_index(self, joint: str) -> int:
        return self.chain_names.index(joint)

    # --- numeric truth (Pinocchio) -----------------------------------------------------
    @property
    def nq(self) -> int:
        return self.pin_model.nq

    def limits(self):
        """(q_low, q_high, v_max, tau_max) in chain order, from the URDF via Pinocchio."""
        m = self.pin_model
        return (np.array(m.lowerPositionLimit), np.array(m.upperPositionLimit),
                np.array(m.velocityLimit), np.array(m.effortLimit))

    @functools.cached_property
    def _data(self) -> pin.Data:
        return self.pin_model.createData()

    def gravity_torques(self, q_chain: np.ndarray) -> np.ndarray:
        """Joint torques (chain order) that hold the arm still at pose q, by Pinocchio."""
        return np.array(pin.computeGeneralizedGravity(self.pin_model, self._data, q_chain))

    def hand_jacobians(self, q_chain: np.ndarray) -> list:
        """Each hand frame's 6 x nq Jacobian at pose q (world-aligned, at the hand), by
        Pinocchio: the joint torques of a wrench W on hand i are J_i^T W."""
        model, data = self.pin_model, self._data
        pin.computeJointJacobians(model, data, q_chain)
        pin.updateFramePlacements(model, data)
        return [pin.getFrameJacobian(model, data, model.getFrameId(h), pin.LOCAL_WORLD_ALIGNED)
                for h in self.layout.hands]

    def frame_placements(self, q_chain: np.ndarray, frame: str) -> np.ndarray:
        """(knots, 4, 4) world placement of a frame at each row of q (chain order)."""
        data = self._data
        frame_id = self.pin_model.getFrameId(frame)
        out = []
        for q in np.atleast_2d(q_chain):
            pin.framesForwardKinematics(self.pin_model, data, q)
            out.append(np.array(data.oMf[frame_id].homogeneous))
        return np.array(out)

    def hand_positions(self, q_chain: np.ndarray, frame: str | None = None) -> np.ndarray:
        """Hand position (m) at each row of q (chain order), by Pinocchio."""
        return self.frame_placements(q_chain, frame or self.layout.hands[0])[:, :3, 3]

    def frame_height(self, q: np.ndarray, frame: str) -> float:
        """World z (m) of one frame at one pose q (chain order), by Pinocchio: the same
        float as hand_positions(q, frame)[0, 2] (the same joint placements times the same
        frame placement), for the chest start's kinematic scans, which ask ~115k times a
        case-elbow plan: 5 us a call against hand_positions' 18 (no batch arrays, and only
        this frame placed, not all of them)."""
        model, data = self.pin_model, self._data
        frame_id = self._frame_ids.get(frame)
        if frame_id is None:
            frame_id = self._frame_ids[frame] = model.getFrameId(frame)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, frame_id)
        return float(data.oMf[frame_id].translation[2])

    @functools.cached_property
    def _frame_ids(self) -> dict:
        return {}

    def skeleton(self, q_chain: np.ndarray) -> np.ndarray:
        """(knots, points, 3) positions of shoulder, elbow, [wrist,] hand, by Pinocchio.

        Joints placed at their parent's origin (Model B's yaw sits on the pitch joint)
        add no point.
        """
        model, data = self.pin_model, self._data
        joints = [j for j in range(1, model.njoints)
                  if j == 1 or np.linalg.norm(model.jointPlacements[j].translation) > 0]
        frames = [model.getFrameId(hand) for hand in self.layout.hands]
        out = []
        for q in np.atleast_2d(q_chain):
            pin.framesForwardKinematics(model, data, q)
            out.append([np.array(data.oMi[j].translation) for j in joints]
                       + [np.array(data.oMf[f].translation) for f in frames])
        return np.array(out)

    def joint_origins(self, q_chain: np.ndarray, joint: str) -> np.ndarray:
        """(knots, 3) world position of a joint's origin, by Pinocchio."""
        model, data, j = self.pin_model, self._data, self.pin_model.getJointId(joint)
        out = []
        for q in np.atleast_2d(q_chain):
            pin.forwardKinematics(model, data, q)
            out.append(np.array(data.oMi[j].translation))
        return np.array(out)

    def forward_dynamics(self, q, v, tau) -> np.ndarray:
        return np.array(pin.aba(self.pin_model, self._data, q, v, tau))
