"""Symbolic rigid-body dynamics of a Pinocchio model, as CasADi functions.

The PyPI `pin` wheel has no `pinocchio.casadi`, so when that module is absent we
run Pinocchio's own algorithms (RNEA, ABA, forward kinematics; Featherstone's
formulation with Pinocchio's conventions) on CasADi SX here. Pinocchio remains the
source of the model and the numerical truth: tests compare these functions with
`pin.rnea`, `pin.aba` and `pin.updateFramePlacements` at random states.

The functions are built over the model's *topology* (parents, joint axes); its
numbers (joint placements, inertias, the hand frame, gravity) are one input vector
`model`, filled by `model_parameters(pin_model)`. One build therefore serves every
subject with the same arm layout.

Spatial vectors are 6-vectors with the linear part first, as in Pinocchio.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import casadi as ca
import numpy as np
import pinocchio as pin

# Per joint: placement rotation (9, column-major) and translation (3), mass (1),
# centre of mass (3), rotational inertia about the centre of mass (6: xx xy yy xz yz zz).
_PER_JOINT = 9 + 3 + 1 + 3 + 6
_FRAME = 9 + 3
_GRAVITY = 3


class UnsupportedModel(ValueError):
    pass


@dataclass(frozen=True)
class Topology:
    """What the symbolic functions are built on: the tree and the joint axes."""
    parents: tuple        # parent joint index of joints 1..n (0 = universe)
    axes: tuple           # unit rotation axis of each joint, in its own frame
    joint_names: tuple    # chain order (Pinocchio's q order)
    frame_names: tuple    # end-effector frames (one per arm); the first is 'the hand'
    frame_parents: tuple  # parent joint index of each frame
    # (index, value) of `model` entries that are structurally fixed (zeros, identity
    # rotations). They are folded into the expressions as constants, which makes the
    # functions ~6x smaller; a model with another pattern gets its own build.
    fixed: tuple = ()

    @property
    def nq(self) -> int:
        return len(self.axes)

    @property
    def n_parameters(self) -> int:
        return _PER_JOINT * self.nq + _FRAME * len(self.frame_names) + _GRAVITY


def topology_of(model: pin.Model, frame_names="hand") -> Topology:
    """Read the tree of `model`; only 1-DoF revolute joints are supported. `frame_names`
    is one end-effector frame or a tuple of them."""
    frame_names = (frame_names,) if isinstance(frame_names, str) else tuple(frame_names)
    for name in frame_names:
        if not model.existFrame(name):
            raise UnsupportedModel(f"model has no frame named {name!r}")
    axes = []
    for i in range(1, model.njoints):
        joint = model.joints[i]
        if joint.nq != 1 or joint.nv != 1 or joint.idx_q != i - 1:
            raise UnsupportedModel(f"joint {model.names[i]} ({joint.shortname()}): only "
                                   "1-DoF joints numbered in q order are supported")
        data = joint.createData()
        joint.calc(data, np.zeros(1))
        motion = np.asarray(data.S).reshape(6)
        if np.any(motion[:3] != 0.0) or not np.isclose(np.linalg.norm(motion[3:]), 1.0):
            raise UnsupportedModel(f"joint {model.names[i]} ({joint.shortname()}): only "
                                   "revolute joints are supported")
        axes.append(tuple(float(a) for a in motion[3:]))
    parents = tuple(int(model.frames[model.getFrameId(n)].parentJoint) for n in frame_names)
    tree = Topology(tuple(int(model.parents[i]) for i in range(1, model.njoints)),
                    tuple(axes), tuple(model.names[1:]), frame_names, parents)
    values = _raw_parameters(model, tree)
    rotations = _rotation_entries(tree)
    fixed = tuple((i, float(x)) for i, x in enumerate(values)
                  if x == 0.0 or (x == 1.0 and i in rotations))
    return replace(tree, fixed=fixed)


def _rotation_entries(topology: Topology) -> set:
    joints = {i * _PER_JOINT + r for i in range(topology.nq) for r in range(9)}
    start = topology.nq * _PER_JOINT
    return joints | {start + f * _FRAME + r for f in range(len(topology.frame_names))
                     for r in range(9)}


def model_parameters(model: pin.Model, topology: Topology) -> np.ndarray:
    """The numbers of `model` as the `model` input of the symbolic functions."""
    if topology_of(model, topology.frame_names) != topology:
        raise UnsupportedModel("this model's tree, joint axes or pattern of fixed numbers "
                               "differ from the topology the symbolic functions were built for")
    return _raw_parameters(model, topology)


def _raw_parameters(model: pin.Model, topology: Topology) -> np.ndarray:
    values = []
    for i in range(1, model.njoints):
        placement, inertia = model.jointPlacements[i], model.inertias[i]
        rot_inertia = np.asarray(inertia.inertia)
        values += [np.asarray(placement.rotation).flatten(order="F"),
                   np.asarray(placement.translation), [inertia.mass], np.asarray(inertia.lever),
                   rot_inertia[[0, 0, 1, 0, 1, 2], [0, 1, 1, 2, 2, 2]]]
    for name in topology.frame_names:
        frame = model.frames[model.getFrameId(name)]
        values += [np.asarray(frame.placement.rotation).flatten(order="F"),
                   np.asarray(frame.placement.translation)]
    values.append(np.asarray(model.gravity.linear))
    return np.concatenate([np.asarray(v, dtype=float).ravel() for v in values])


# --- spatial algebra on SX -------------------------------------------------------------

def _skew(w):
    return ca.vertcat(ca.horzcat(0, -w[2], w[1]),
                      ca.horzcat(w[2], 0, -w[0]),
                      ca.horzcat(-w[1], w[0], 0))


def _rotation_about(axis, angle):
    """Rodrigues' formula for a constant unit axis."""
    k = ca.DM(axis)
    K = _skew(k)
    return ca.DM.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * ca.mtimes(K, K)


def _motion_inverse_action(R, p):
    """6x6 map of a motion vector from the parent frame into the child frame."""
    Rt = R.T
    return ca.vertcat(ca.horzcat(Rt, -ca.mtimes(Rt, _skew(p))),
                      ca.horzcat(ca.SX.zeros(3, 3), Rt))


def _cross_motion(v):
    return ca.vertcat(ca.horzcat(_skew(v[3:]), _skew(v[:3])),
                      ca.horzcat(ca.SX.zeros(3, 3), _skew(v[3:])))


def _cross_force(v):
    return -_cross_motion(v).T


def _spatial_inertia(mass, com, inertia_com):
    c = _skew(com)
    return ca.vertcat(ca.horzcat(mass * ca.SX.eye(3), -mass * c),
                      ca.horzcat(mass * c, inertia_com - mass * ca.mtimes(c, c)))


def _with_fixed(params, topology: Topology):
    entries = ca.vertsplit(params)
    for i, value in topology.fixed:
        entries[i] = ca.SX(value)
    return ca.vertcat(*entries)


def _unpack(params, topology: Topology):
    """Split the flat `model` vector into per-joint placements and inertias."""
    params = _with_fixed(params, topology)
    joints = []
    for i in range(topology.nq):
        chunk = params[i * _PER_JOINT:(i + 1) * _PER_JOINT]
        R = ca.reshape(chunk[0:9], 3, 3)
        p, mass, com, I6 = chunk[9:12], chunk[12], chunk[13:16], chunk[16:22]
        inertia_com = ca.vertcat(ca.horzcat(I6[0], I6[1], I6[3]),
                                 ca.horzcat(I6[1], I6[2], I6[4]),
                                 ca.horzcat(I6[3], I6[4], I6[5]))
        joints.append((R, p, _spatial_inertia(mass, com, inertia_com)))
    rest = params[topology.nq * _PER_JOINT:]
    frames = [(ca.reshape(rest[f * _FRAME:f * _FRAME + 9], 3, 3),
               rest[f * _FRAME + 9:(f + 1) * _FRAME]) for f in range(len(topology.frame_names))]
    return joints, frames, rest[-_GRAVITY:]


class _Pass:
    """Per-joint kinematic quantities shared by RNEA and ABA for one (q, v)."""

    def __init__(self, topology, joints, q, v):
        self.S, self.X, self.vel = [], [], []
        for i, (R_placement, p, _) in enumerate(joints):
            R = ca.mtimes(R_placement, _rotation_about(topology.axes[i], q[i]))
            S = ca.vertcat(ca.SX.zeros(3), ca.SX(ca.DM(topology.axes[i])))
            X = _motion_inverse_action(R, p)
            parent = topology.parents[i] - 1
            v_parent = self.vel[parent] if parent >= 0 else ca.SX.zeros(6)
            self.S.append(S)
            self.X.append(X)
            self.vel.append(ca.mtimes(X, v_parent) + S * v[i])


def _base_acceleration(gravity):
    # Pinocchio's trick: accelerate the base by -g instead of applying gravity to each body.
    return ca.vertcat(-gravity, ca.SX.zeros(3))


def rnea_expr(topology, params, q, v, a):
    joints, _, gravity = _unpack(params, topology)
    kin = _Pass(topology, joints, q, v)
    n = topology.nq
    acc, forces = [], []
    for i in range(n):
        parent = topology.parents[i] - 1
        a_parent = acc[parent] if parent >= 0 else _base_acceleration(gravity)
        S, X, vel, inertia = kin.S[i], kin.X[i], kin.vel[i], joints[i][2]
        acc.append(ca.mtimes(X, a_parent) + S * a[i] + ca.mtimes(_cross_motion(vel), S * v[i]))
        forces.append(ca.mtimes(inertia, acc[i])
                      + ca.mtimes(_cross_force(vel), ca.mtimes(inertia, vel)))
    tau = [None] * n
    for i in reversed(range(n)):
        tau[i] = ca.dot(kin.S[i], forces[i])
        parent = topology.parents[i] - 1
        if parent >= 0:
            forces[parent] = forces[parent] + ca.mtimes(kin.X[i].T, forces[i])
    return ca.vertcat(*tau)


def aba_expr(topology, params, q, v, tau):
    joints, _, gravity = _unpack(params, topology)
    kin = _Pass(topology, joints, q, v)
    n = topology.nq
    bias = [ca.mtimes(_cross_motion(kin.vel[i]), kin.S[i] * v[i]) for i in range(n)]
    IA = [joints[i][2] for i in range(n)]
    pA = [ca.mtimes(_cross_force(kin.vel[i]), ca.mtimes(IA[i], kin.vel[i])) for i in range(n)]
    U, D, u = [None] * n, [None] * n, [None] * n
    for i in reversed(range(n)):
        S = kin.S[i]
        U[i] = ca.mtimes(IA[i], S)
        D[i] = ca.dot(S, U[i])
        u[i] = tau[i] - ca.dot(S, pA[i])
        parent = topology.parents[i] - 1
        if parent >= 0:
            Ia = IA[i] - ca.mtimes(U[i], U[i].T) / D[i]
            pa = pA[i] + ca.mtimes(Ia, bias[i]) + U[i] * u[i] / D[i]
            X = kin.X[i]
            IA[parent] = IA[parent] + ca.mtimes([X.T, Ia, X])
            pA[parent] = pA[parent] + ca.mtimes(X.T, pa)
    acc, qdd = [], [None] * n
    for i in range(n):
        parent = topology.parents[i] - 1
        a_parent = acc[parent] if parent >= 0 else _base_acceleration(gravity)
        a_prime = ca.mtimes(kin.X[i], a_parent) + bias[i]
        qdd[i] = (u[i] - ca.dot(U[i], a_prime)) / D[i]
        acc.append(a_prime + kin.S[i] * qdd[i])
    return ca.vertcat(*qdd)


def _world_placements(topology, joints, q) -> list:
    """(R, p) of every joint frame in the world, by forward kinematics."""
    placements = []
    for i, (R_placement, p, _) in enumerate(joints):
        R = ca.mtimes(R_placement, _rotation_about(topology.axes[i], q[i]))
        parent = topology.parents[i] - 1
        if parent >= 0:
            R_parent, p_parent = placements[parent]
            placements.append((ca.mtimes(R_parent, R), p_parent + ca.mtimes(R_parent, p)))
        else:
            placements.append((R, p))
    return placements


def frame_positions_expr(topology, params, q):
    """3 x frames: world position of each end-effector frame."""
    joints, frames, _ = _unpack(params, topology)
    return _frame_points(topology, frames, _world_placements(topology, joints, q))


def _frame_points(topology, frames, placements):
    columns = []
    for (R_frame, p_frame), parent in zip(frames, topology.frame_parents):
        R_joint, p_joint = placements[parent - 1]
        columns.append(p_joint + ca.mtimes(R_joint, p_frame))
    return ca.horzcat(*columns)


def _ancestors(topology, joint: int) -> set:
    """Chain indices (0-based) of `joint` (1-based) and every joint above it."""
    out = set()
    while joint > 0:
        out.add(joint - 1)
        joint = topology.parents[joint - 1]
    return out


def contact_torques_expr(topology, params, q, wrenches):
    """Joint torques that external wrenches (6 x frames: force then moment, world axes,
    applied at each frame's origin) exert on the arm: sum of J_i^T w_i."""
    joints, frames, _ = _unpack(params, topology)
    placements = _world_placements(topology, joints, q)
    points = _frame_points(topology, frames, placements)
    # World axis of each joint (its own rotation leaves it unchanged).
    axes = [ca.mtimes(R, ca.DM(axis)) for (R, _), axis in zip(placements, topology.axes)]
    rows = [ca.SX(0)] * topology.nq
    for f, parent in enumerate(topology.frame_parents):
        force, moment = wrenches[:3, f], wrenches[3:, f]
        for j in _ancestors(topology, parent):
            lever = points[:, f] - placements[j][1]
            rows[j] = rows[j] + ca.dot(axes[j], moment) + ca.dot(ca.cross(axes[j], lever), force)
    return ca.vertcat(*rows)


def link_placements_expr(topology, params, q) -> list:
    """(R, p) of every joint's frame in the world (torso frame), in chain order: the
    placement of the link each joint moves, for points fixed in that link (muscle paths)."""
    joints, _, _ = _unpack(params, topology)
    return _world_placements(topology, joints, q)


def joint_placements_expr(topology, params, q) -> list:
    """(R, p) of every joint's frame in its parent joint's frame (the torso's for a root
    joint), in chain order: each depends on its own joint angle only."""
    joints, _, _ = _unpack(params, topology)
    return [(ca.mtimes(R_placement, _rotation_about(topology.axes[i], q[i])), p)
            for i, (R_placement, p, _) in enumerate(joints)]


def joint_positions_expr(topology, params, q):
    joints, _, _ = _unpack(params, topology)
    return ca.horzcat(*[p for _, p in _world_placements(topology, joints, q)])


@dataclass(frozen=True)
class SymbolicDynamics:
    """Named CasADi functions of one topology; `model` is `model_parameters(...)`."""
    topology: Topology
    forward_dynamics: ca.Function    # (q, v, tau, model) -> a
    inverse_dynamics: ca.Function    # (q, v, a, model) -> tau
    hand_position: ca.Function       # (q, model) -> p of the first frame (torso frame, m)
    joint_positions: ca.Function     # (q, model) -> 3 x nq joint origins (base frame, m)
    frame_positions: ca.Function = None   # (q, model) -> 3 x frames (m)
    contact_torques: ca.Function = None   # (q, wrenches 6 x frames, model) -> tau (N·m)


def build_dynamics(topology: Topology) -> SymbolicDynamics:
    n = topology.nq
    q, v, tau, a = (ca.SX.sym(name, n) for name in ("q", "v", "tau", "a"))
    params = ca.SX.sym("model", topology.n_parameters)
    fd = ca.Function("forward_dynamics", [q, v, tau, params],
                     [aba_expr(topology, params, q, v, tau)],
                     ["q", "v", "tau", "model"], ["a"])
    inv = ca.Function("inverse_dynamics", [q, v, a, params],
                      [rnea_expr(topology, params, q, v, a)],
                      ["q", "v", "a", "model"], ["tau"])
    frames = frame_positions_expr(topology, params, q)
    hand = ca.Function(f"{topology.frame_names[0]}_position", [q, params], [frames[:, 0]],
                       ["q", "model"], ["p"])
    origins = ca.Function("joint_positions", [q, params],
                          [joint_positions_expr(topology, params, q)], ["q", "model"], ["p"])
    all_frames = ca.Function("frame_positions", [q, params], [frames], ["q", "model"], ["p"])
    wrenches = ca.SX.sym("wrenches", 6, len(topology.frame_names))
    contact = ca.Function("contact_torques", [q, wrenches, params],
                          [contact_torques_expr(topology, params, q, wrenches)],
                          ["q", "wrenches", "model"], ["tau"])
    return SymbolicDynamics(topology, fd, inv, hand, origins, all_frames, contact)
