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

from planner.model.dynamics import Topology, link_placements_expr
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


def world_points_expr(topology: Topology, joints: dict, layout: PathLayout, model, points, q,
                      elevation=None):
    """3 x n_points: every path point in the torso (world) frame; the girdle at
    `elevation` (rad) if given, else at the arm's own (elevation_expr)."""
    placements = link_placements_expr(topology, model, q)
    girdle = None
    if layout.bodies is not None:
        block = _block(layout, points)
        if elevation is None:
            elevation = rhythm.elevation_expr(block, placements[joints[layout.elevation_link]][0])
        girdle = rhythm.torso_placements_expr(block,
                                              rhythm.girdle_placements_expr(block, elevation))
    columns, k = [], 0
    for m, links in enumerate(layout.links):
        for i, link in enumerate(links):
            local = points[3 * k:3 * k + 3]
            j = joints[link]
            if j is None and girdle is not None:
                A, c = girdle[layout.bodies[m][i]]
                columns.append(c + ca.mtimes(A, local))
            elif j is None:
                columns.append(local)
            else:
                R, p = placements[j]
                columns.append(p + ca.mtimes(R, local))
            k += 1
    return ca.horzcat(*columns)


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
    length = lengths_expr(layout, world)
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
        ca.Function("moment_arms", [q, model, paths], [-jac], names, ["r_m"]), **extra)
