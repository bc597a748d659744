"""Muscle-tendon lengths, lengthening speeds and moment arms from the symbolic skeleton.

A path is a polyline through points fixed in the torso or in an arm link; its length is
the sum of its straight segments. Points move with `planner.model.dynamics.link_placements_expr`
(the same forward kinematics the planner's dynamics use), so the functions are built over
the model's topology and the muscles' layout, and take the numbers (the skeleton's `model`
vector, the subject's scaled path points) as inputs: one build serves every subject.

Torso-side points (thorax, clavicle, scapula) move with the arm's elevation by the source's
scapulohumeral rhythm (planner/muscles/rhythm.py) when the layout names their bodies; the
rhythm's numbers are a block at the end of the `paths` vector.

Moment arm r = -dl/dq (m): a positive moment arm means tension turns the joint positively.
With the rhythm it includes the girdle's share (dl/d elevation . d elevation/dq), as the
source's moment arms about its coupled shoulder_elv do.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from planner.model.dynamics import Topology, joint_placements_expr, link_placements_expr
from . import rhythm


@dataclass(frozen=True)
class PathLayout:
    """Which link each path point is fixed in, per muscle: the structure, not the numbers."""
    links: tuple              # per muscle, a tuple of link names ('torso' = the base)
    # Per muscle and point, the source body ('thorax', 'clavicle', 'scapula') of torso
    # points, None on the arm; None altogether: torso points fixed in the torso frame.
    bodies: tuple | None = None
    elevation_link: str | None = None     # the link whose orientation sets the elevation
    girdle: tuple | None = None           # the rhythm's constants (rhythm.girdle_constants)

    @property
    def n_muscles(self) -> int:
        return len(self.links)

    @property
    def n_points(self) -> int:
        return sum(len(p) for p in self.links)

    @property
    def n_parameters(self) -> int:
        """Length of the `paths` vector: 3 per point, then the rhythm's subject inputs."""
        return 3 * self.n_points + (rhythm.N_PARAMETERS if self.bodies is not None else 0)


def path_layout(paths, bodies=None, elevation_link=None, girdle=None) -> PathLayout:
    """`paths` as from planner.muscles.frames.muscle_paths; `bodies` (as from
    frames.girdle_inputs), `elevation_link` and the `girdle` constants
    (rhythm.girdle_constants) to move the torso points with the rhythm."""
    return PathLayout(tuple(tuple(link for link, _ in path) for path in paths), bodies,
                      elevation_link, girdle)


def _block(layout: PathLayout, points):
    return rhythm.block_expr(points[3 * layout.n_points:], layout.girdle)


def path_parameters(paths, girdle=None) -> np.ndarray:
    """The points of `paths` (m, link frames; with the rhythm, torso points in their source
    body's frame) as one vector, 3 per point in path order, then the `girdle` block."""
    points = [np.asarray(p, dtype=float) for path in paths for _, p in path]
    return np.concatenate(points + ([] if girdle is None else [np.asarray(girdle, float)]))


def link_joints(layout, topology: Topology) -> dict:
    """link name -> index in Pinocchio's q (topology.joint_names, which for two-arm models
    is not the layout's chain order) of the joint that moves it (layout: an
    urdf.ArmLayout); the torso is the base (None)."""
    out = {"torso": None}
    for joint in layout.joints:
        out[joint.child] = topology.joint_names.index(joint.name)
    return out


def elevation_expr(topology: Topology, joints: dict, layout: PathLayout, model, points, q):
    """The thoracohumeral elevation (rad) the rhythm is driven by."""
    R = link_placements_expr(topology, model, q)[joints[layout.elevation_link]][0]
    return rhythm.elevation_expr(_block(layout, points), R)


def _girdle(topology: Topology, joints: dict, layout: PathLayout, model, points, q,
            elevation=None):
    """body -> (A, c) of the torso-side bodies at `elevation` (rad; default the arm's own,
    elevation_expr), rhythm.torso_placements_expr; None without the rhythm."""
    if layout.bodies is None:
        return None
    block = _block(layout, points)
    if elevation is None:
        elevation = elevation_expr(topology, joints, layout, model, points, q)
    return rhythm.torso_placements_expr(block, rhythm.girdle_placements_expr(block, elevation))


def _torso_point(layout: PathLayout, girdle, m: int, i: int, local):
    """Point i of muscle m, fixed on the torso side, in the torso frame (m)."""
    if girdle is None:
        return local
    A, c = girdle[layout.bodies[m][i]]
    return c + ca.mtimes(A, local)


def world_points_expr(topology: Topology, joints: dict, layout: PathLayout, model, points, q,
                      elevation=None):
    """3 x n_points: every path point in the torso (world) frame; the girdle at
    `elevation` (rad) if given, else at the arm's own (elevation_expr)."""
    placements = link_placements_expr(topology, model, q)
    girdle = _girdle(topology, joints, layout, model, points, q, elevation)
    columns, k = [], 0
    for m, links in enumerate(layout.links):
        for i, link in enumerate(links):
            local = points[3 * k:3 * k + 3]
            j = joints[link]
            if j is None:
                columns.append(_torso_point(layout, girdle, m, i, local))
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
    within one link (or one girdle body) is then a constant, one across the elbow depends
    on the elbow angle only, so the derivatives (moment arms, the Hessians) carry no terms
    that cancel. With the rhythm the torso side is not one rigid link: a segment from a
    torso-side point is measured in the torso frame, that point placed by the girdle at
    the arm's elevation (a function of the shoulder angles), unless both ends are on the
    same girdle body."""
    local = joint_placements_expr(topology, model, q)
    girdle = _girdle(topology, joints, layout, model, points, q)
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
    for m, links in enumerate(layout.links):
        total = 0
        for i in range(len(links) - 1):
            a, b, ia, ib = joints[links[i]], joints[links[i + 1]], i, i + 1
            if b is not None and (a is None or a in _ancestry(topology, b)):
                a, b, ia, ib = b, a, ib, ia           # b: the proximal one
            if b is not None and b not in _ancestry(topology, a):
                raise ValueError(f"segment between links of two branches: {links}")
            pa, pb = (points[3 * (k + j):3 * (k + j) + 3] for j in (ia, ib))
            if b is not None or girdle is None:
                d = in_frame(pa, a, b) - pb
            elif a is None and layout.bodies[m][ia] == layout.bodies[m][ib]:
                d = pa - pb                           # one girdle body: rigid (A orthogonal)
            else:
                start = in_frame(pa, a, None) if a is not None else \
                    _torso_point(layout, girdle, m, ia, pa)
                d = start - _torso_point(layout, girdle, m, ib, pb)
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
    # With the rhythm: (q, model, paths) -> elevation (rad), and (q, elevation, model,
    # paths) -> lengths (m) with the girdle held at that elevation (tests split the
    # moment arms with it into the arm's share and the girdle's); else None.
    elevation: ca.Function | None = None
    lengths_at: ca.Function | None = None
    # (q, model, paths) -> 3 x 3 rotation of the scapula from its reference pose (torso
    # frame; the identity without the rhythm): turns the glenoid frame.
    scapula_turn: ca.Function | None = None


def build_geometry(topology: Topology, joints: dict, layout: PathLayout) -> MuscleGeometry:
    q, v = ca.SX.sym("q", topology.nq), ca.SX.sym("v", topology.nq)
    model = ca.SX.sym("model", topology.n_parameters)
    paths = ca.SX.sym("paths", layout.n_parameters)
    world = world_points_expr(topology, joints, layout, model, paths, q)
    length = local_lengths_expr(topology, joints, layout, model, paths, q)
    jac = ca.jacobian(length, q)
    names = ["q", "model", "paths"]
    turn = ca.SX.eye(3)
    if layout.bodies is not None:
        block = _block(layout, paths)
        girdle = rhythm.girdle_placements_expr(
            block, elevation_expr(topology, joints, layout, model, paths, q))
        turn = rhythm.scapula_turn_expr(block, girdle)
    extra = {"scapula_turn": ca.Function("scapula_turn", [q, model, paths], [turn], names,
                                         ["R"])}
    if layout.bodies is not None:
        e = ca.SX.sym("elevation")
        extra |= {"elevation": ca.Function(
                     "elevation", [q, model, paths],
                     [elevation_expr(topology, joints, layout, model, paths, q)],
                     names, ["elevation_rad"]),
                 "lengths_at": ca.Function(
                     "muscle_lengths_at", [q, e, model, paths],
                     [lengths_expr(layout, world_points_expr(topology, joints, layout, model,
                                                             paths, q, e))],
                     ["q", "elevation", "model", "paths"], ["l_m"])}
    return MuscleGeometry(
        layout,
        ca.Function("muscle_points", [q, model, paths], [world], names, ["p_m"]),
        ca.Function("muscle_lengths", [q, model, paths], [length], names, ["l_m"]),
        ca.Function("muscle_velocities", [q, v, model, paths], [ca.mtimes(jac, v)],
                    ["q", "v", "model", "paths"], ["ldot_m_s"]),
        ca.Function("moment_arms", [q, model, paths], [-jac], names, ["r_m"]),
        ca.Function("muscle_shape", [q, model, paths], [length, -jac], names, ["l_m", "r_m"]),
        **extra)
