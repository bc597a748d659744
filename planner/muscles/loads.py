"""Joint reaction forces at the shoulder (glenohumeral) and the elbow, muscles included.

The reaction at a joint is the force the proximal side exerts on everything distal to it,
from Newton's law for that distal subtree:

    R = sum over its bodies of m (a_com - g)  -  F_hand  -  sum of the muscle forces on it

where a muscle acts on the subtree where its path crosses the joint: tension F pulls the
distal point of the crossing segment towards the proximal one. (As OpenSim Moco's
JointReaction: the skeleton's joint force from RNEA alone has no muscle compression.)
Only force is reported: the joints' moments are carried by the muscles and reserves.

Glenoid stability: the reaction in the glenoid frame (planner.muscles.frames.glenoid_frame)
splits into compression along the normal and shear across it. The limit on shear over
compression is an ellipse on the glenoid face with one semi-axis superior-inferior and
one anterior-posterior (the form of Kian et al. 2019, J Biomech 97:109348, eq. 1);
`instability_ratio` <= 1 is inside it. Its two limits are an input; `glenoid_limits()`
gives the project's cited value (planner/validation/constants.yaml, glenoid_stability:
Lippitt et al. 1993, 0.60 in every direction, ASSUMED there), with which the ratio is
shear / compression / 0.60.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from planner.model.dynamics import Topology, link_placements_expr
from planner.validation import constant
from .geometry import MuscleGeometry



def glenoid_limits() -> np.ndarray:
    """(superior-inferior, anterior-posterior) limits on shear / compression, from the
    project's cited constants (the validation data's glenoid_stability entry)."""
    ratio = constant("glenoid_stability", "max_shear_over_compression_ratio")
    return np.array([ratio, ratio])


def body_parameters(pin_model) -> np.ndarray:
    """Per joint (chain order) the mass (kg) and centre of mass (3, m, joint frame) of the
    body it moves, from the Pinocchio model: 4 numbers a joint."""
    out = []
    for i in range(1, pin_model.njoints):
        inertia = pin_model.inertias[i]
        out += [inertia.mass, *np.asarray(inertia.lever)]
    return np.asarray(out, dtype=float)


def _subtree(topology: Topology, root: int) -> set:
    """Chain indices of joint `root` and every joint below it."""
    out = {root}
    for i in range(topology.nq):
        j = i
        while j >= 0:
            if j in out:
                out.add(i)
                break
            j = topology.parents[j] - 1
    return out


def _pulls(layout, joints, subtree, world) -> tuple:
    """(muscle of each, 3 x k directions): every path segment crossing into `subtree`,
    with the unit vector along which its tension pulls the distal side (torso frame)."""
    muscles, columns, k = [], [], 0
    for m, links in enumerate(layout.links):
        inside = [joints[link] is not None and joints[link] in subtree for link in links]
        for i in range(len(links) - 1):
            if inside[i] == inside[i + 1]:
                continue
            distal, proximal = (k + i, k + i + 1) if inside[i] else (k + i + 1, k + i)
            d = world[:, proximal] - world[:, distal]
            muscles.append(m)
            columns.append(d / ca.sqrt(ca.dot(d, d)))
        k += len(links)
    return tuple(muscles), ca.horzcat(*columns) if columns else ca.SX(3, 0)


def reaction_exprs(pulled, pulls, inertial, forces, hand) -> list:
    """Per joint (shoulder, elbow): sum m (a_com - g) of its distal bodies, minus the hand
    force and the pulls of the muscle forces on them (the module's Newton's law)."""
    return [inertial[i] - hand - ca.mtimes(pulls[i], forces[list(pulled[i])])
            for i in range(len(pulled))]


def _inertial_force(topology, subtree, model, bodies, gravity, q, v, a):
    """sum of m (a_com - g) over the bodies of `subtree` (N, torso frame)."""
    placements = link_placements_expr(topology, model, q)
    total = ca.SX.zeros(3)
    for j in sorted(subtree):
        mass, com = bodies[4 * j], bodies[4 * j + 1:4 * j + 4]
        R, p = placements[j]
        position = p + ca.mtimes(R, com)
        jac = ca.jacobian(position, q)
        accel = ca.mtimes(jac, a) + ca.mtimes(ca.jacobian(ca.mtimes(jac, v), q), v)
        total = total + mass * (accel - gravity)
    return total


@dataclass(frozen=True)
class JointLoads:
    # (F, q, v, a, hand_force, model, paths, bodies, gravity) -> force on the distal side
    # (3, N, torso frame): `shoulder` on the upper arm from the scapula, `elbow` on the
    # forearm from the upper arm. F: muscle forces (N); hand_force: external force on the
    # hand (N, torso frame); bodies: body_parameters(pin_model); gravity (m/s^2).
    reactions: ca.Function
    # (reaction, q, model) -> force_N, compression_N (along the forearm's long axis, the
    # humerus pushing the forearm away), shear_N: the elbow reaction in the forearm's frame
    elbow: ca.Function
    # (reaction, q, model, paths, glenoid 3x3 at the girdle's reference pose: columns
    # anterior, superior, normal, turned here with the scapula by the rhythm; limits:
    # superior-inferior and anterior-posterior shear / compression, glenoid_limits())
    # -> compression_N, shear_N,
    # shear_over_compression, instability_ratio (<= 1 inside the glenoid's limit),
    # limit_shear_N (the shear scaled by the limit's ellipse; instability_ratio is it over
    # compression). The magnitudes have a kink at zero shear and the ratios blow up at
    # zero compression: an OCP constraint is better written smooth, limit_shear_N^2 <=
    # compression_N^2 with compression_N >= 0.
    glenoid: ca.Function
    # (q, model, paths) -> per joint, 3 x k unit vectors: the crossing segments' pulls on
    # the distal side (torso frame); `pulled`: per joint, the muscle of each column
    pulls: ca.Function = None
    pulled: tuple = ()
    # (q, v, a, model, bodies, gravity) -> per joint, sum m (a_com - g) of its distal bodies
    inertial: ca.Function = None


def build_loads(geometry: MuscleGeometry, topology: Topology, joints: dict,
                shoulder_joint: int, elbow_joint: int) -> JointLoads:
    nq, layout = topology.nq, geometry.layout
    F = ca.SX.sym("F", layout.n_muscles)
    q, v, a = (ca.SX.sym(n, nq) for n in ("q", "v", "a"))
    hand = ca.SX.sym("hand_force", 3)
    model = ca.SX.sym("model", topology.n_parameters)
    paths = ca.SX.sym("paths", layout.n_parameters)
    bodies, gravity = ca.SX.sym("bodies", 4 * nq), ca.SX.sym("gravity", 3)
    world = geometry.points(q, model, paths)
    subtrees = [_subtree(topology, root) for root in (shoulder_joint, elbow_joint)]
    pulled, pulls = zip(*[_pulls(layout, joints, subtree, world) for subtree in subtrees])
    inertial = [_inertial_force(topology, subtree, model, bodies, gravity, q, v, a)
                for subtree in subtrees]
    out = reaction_exprs(pulled, pulls, inertial, F, hand)
    reactions = ca.Function("joint_reactions", [F, q, v, a, hand, model, paths, bodies, gravity],
                            out, ["F_N", "q", "v", "a", "hand_force_N", "model", "paths",
                                  "bodies", "gravity"], ["shoulder_N", "elbow_N"])
    pull_function = ca.Function("muscle_pulls", [q, model, paths], list(pulls),
                                ["q", "model", "paths"], ["shoulder", "elbow"])
    inertial_function = ca.Function("inertial_forces", [q, v, a, model, bodies, gravity],
                                    inertial, ["q", "v", "a", "model", "bodies", "gravity"],
                                    ["shoulder_N", "elbow_N"])
    force, reference = ca.SX.sym("reaction", 3), ca.SX.sym("glenoid", 3, 3)
    limits = ca.SX.sym("limits", 2)
    # The glenoid turns with the scapula (the rhythm): its reference-pose frame, turned.
    frame = ca.mtimes(geometry.scapula_turn(q, model, paths), reference)
    local = ca.mtimes(frame.T, force)
    # frame columns: anterior, superior, normal (frames.glenoid_frame)
    anterior, superior, compression = local[0], local[1], local[2]
    shear = ca.sqrt(anterior ** 2 + superior ** 2)
    ellipse = ca.sqrt((superior / limits[0]) ** 2 + (anterior / limits[1]) ** 2)
    glenoid = ca.Function("glenoid_loads", [force, q, model, paths, reference, limits],
                          [compression, shear, shear / compression, ellipse / compression,
                           ellipse],
                          ["reaction_N", "q", "model", "paths", "glenoid", "limits"],
                          ["compression_N", "shear_N", "shear_over_compression",
                           "instability_ratio", "limit_shear_N"])
    R_forearm, _ = link_placements_expr(topology, model, q)[elbow_joint]
    at_elbow = ca.mtimes(R_forearm.T, force)
    elbow = ca.Function("elbow_loads", [force, q, model],
                        [ca.norm_2(force), at_elbow[0],
                         ca.sqrt(at_elbow[1] ** 2 + at_elbow[2] ** 2)],
                        ["reaction_N", "q", "model"], ["force_N", "compression_N", "shear_N"])
    return JointLoads(reactions, elbow, glenoid, pull_function, pulled, inertial_function)
