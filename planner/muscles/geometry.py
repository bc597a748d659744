"""Muscle-tendon lengths, lengthening speeds and moment arms from the symbolic skeleton.

A path is a polyline through points fixed in the torso or in an arm link; its length is
the sum of its straight segments. Points move with `planner.model.dynamics.link_placements_expr`
(the same forward kinematics the planner's dynamics use), so the functions are built over
the model's topology and the muscles' layout, and take the numbers (the skeleton's `model`
vector, the subject's scaled path points) as inputs: one build serves every subject.

Moment arm r = -dl/dq (m): a positive moment arm means tension turns the joint positively.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from planner.model.dynamics import Topology, joint_placements_expr, link_placements_expr


@dataclass(frozen=True)
class PathLayout:
    """Which link each path point is fixed in, per muscle: the structure, not the numbers."""
    links: tuple              # per muscle, a tuple of link names ('torso' = the base)

    @property
    def n_muscles(self) -> int:
        return len(self.links)

    @property
    def n_points(self) -> int:
        return sum(len(p) for p in self.links)


def path_layout(paths) -> PathLayout:
    """`paths` as from planner.muscles.frames.muscle_paths."""
    return PathLayout(tuple(tuple(link for link, _ in path) for path in paths))


def path_parameters(paths) -> np.ndarray:
    """The points of `paths` (m, link frames) as one vector, 3 per point in path order."""
    return np.concatenate([np.asarray(p, dtype=float) for path in paths for _, p in path])


def link_joints(layout, topology: Topology) -> dict:
    """link name -> index in Pinocchio's q (topology.joint_names, which for two-arm models
    is not the layout's chain order) of the joint that moves it (layout: an
    urdf.ArmLayout); the torso is the base (None)."""
    out = {"torso": None}
    for joint in layout.joints:
        out[joint.child] = topology.joint_names.index(joint.name)
    return out


def world_points_expr(topology: Topology, joints: dict, layout: PathLayout, model, points, q):
    """3 x n_points: every path point in the torso (world) frame."""
    placements = link_placements_expr(topology, model, q)
    columns, k = [], 0
    for links in layout.links:
        for link in links:
            local = points[3 * k:3 * k + 3]
            j = joints[link]
            if j is None:
                columns.append(local)
            else:
                R, p = placements[j]
                columns.append(p + ca.mtimes(R, local))
            k += 1
    return ca.horzcat(*columns)


def _ancestry(topology: Topology, joint) -> list:
    """The joints from `joint` up to the root (chain indices; None: the torso)."""
    out = []
    while joint is not None:
        out.append(joint)
        parent = topology.parents[joint] - 1
        joint = parent if parent >= 0 else None
    return out


def local_lengths_expr(topology: Topology, joints: dict, layout: PathLayout, model, points, q):
    """Per muscle, the sum of its segments' lengths (m), each segment measured in the frame
    of its proximal link (the same lengths as lengths_expr of the world points): a segment
    within one link is then a constant, one across the elbow depends on the elbow angle
    only, so the derivatives (moment arms, the Hessians) carry no terms that cancel."""
    local = joint_placements_expr(topology, model, q)
    chains = {}

    def in_frame(point, joint, frame):
        # the point (in `joint`'s link) in the frame of its ancestor `frame`
        path = _ancestry(topology, joint)
        path = path[:path.index(frame)] if frame is not None else path
        key = (joint, frame)
        if key not in chains:
            R, p = ca.SX.eye(3), ca.SX.zeros(3)
            for j in reversed(path):                   # from `frame` down to `joint`
                R_j, p_j = local[j]
                R, p = ca.mtimes(R, R_j), p + ca.mtimes(R, p_j)
            chains[key] = (R, p)
        R, p = chains[key]
        return p + ca.mtimes(R, point) if path else point

    out, k = [], 0
    for links in layout.links:
        total = 0
        for i in range(len(links) - 1):
            a, b = joints[links[i]], joints[links[i + 1]]
            pa, pb = points[3 * (k + i):3 * (k + i) + 3], points[3 * (k + i + 1):3 * (k + i + 1) + 3]
            if b is not None and (a is None or a in _ancestry(topology, b)):
                a, b, pa, pb = b, a, pb, pa           # b: the proximal one
            if b is not None and b not in _ancestry(topology, a):
                raise ValueError(f"segment between links of two branches: {links}")
            d = in_frame(pa, a, b) - pb
            total = total + ca.sqrt(ca.dot(d, d))
        out.append(total)
        k += len(links)
    return ca.vertcat(*out)


def lengths_expr(layout: PathLayout, world_points):
    """Per muscle, the sum of its segments' lengths (m)."""
    out, k = [], 0
    for links in layout.links:
        total = 0
        for i in range(len(links) - 1):
            d = world_points[:, k + i + 1] - world_points[:, k + i]
            total = total + ca.sqrt(ca.dot(d, d))
        out.append(total)
        k += len(links)
    return ca.vertcat(*out)


@dataclass(frozen=True)
class MuscleGeometry:
    """CasADi functions of one skeleton topology and one path layout."""
    layout: PathLayout
    points: ca.Function        # (q, model, paths) -> 3 x n_points, torso frame (m)
    lengths: ca.Function       # (q, model, paths) -> l (n_muscles, m)
    velocities: ca.Function    # (q, v, model, paths) -> dl/dt (n_muscles, m/s)
    moment_arms: ca.Function   # (q, model, paths) -> R = -dl/dq (n_muscles x nq, m)
    shape: ca.Function = None  # (q, model, paths) -> (l, R): lengths and moment arms at once


def build_geometry(topology: Topology, joints: dict, layout: PathLayout) -> MuscleGeometry:
    q, v = ca.SX.sym("q", topology.nq), ca.SX.sym("v", topology.nq)
    model = ca.SX.sym("model", topology.n_parameters)
    paths = ca.SX.sym("paths", 3 * layout.n_points)
    world = world_points_expr(topology, joints, layout, model, paths, q)
    length = local_lengths_expr(topology, joints, layout, model, paths, q)
    jac = ca.jacobian(length, q)
    names = ["q", "model", "paths"]
    return MuscleGeometry(
        layout,
        ca.Function("muscle_points", [q, model, paths], [world], names, ["p_m"]),
        ca.Function("muscle_lengths", [q, model, paths], [length], names, ["l_m"]),
        ca.Function("muscle_velocities", [q, v, model, paths], [ca.mtimes(jac, v)],
                    ["q", "v", "model", "paths"], ["ldot_m_s"]),
        ca.Function("moment_arms", [q, model, paths], [-jac], names, ["r_m"]),
        ca.Function("muscle_shape", [q, model, paths], [length, -jac], names, ["l_m", "r_m"]))
