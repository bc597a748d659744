"""The source's scapulohumeral rhythm: clavicle and scapula turned with the arm's elevation.

MoBL-ARMS 4.1 couples its five girdle coordinates (sternoclavicular r2, r3 and
acromioclavicular r2, r3, r1) to the thoracohumeral elevation `shoulder_elv` by two-point
SimmSplines through (0, 0), so each is linear in the elevation (`Girdle.*_rhythm_rad_per_rad`,
data/mobl_arms.yaml). Here the girdle's placements are written as functions of the
elevation, in CasADi, so that the torso-side path points move with the humerus.

Elevation from q (smooth): the source's shoulder_elv turns its humerus about an axis
(almost exactly) perpendicular to the humerus's long axis a (its elv_angle and
shoulder_rot axis), so cos(elevation) = a_thorax . a_humerus for every elv_angle and
shoulder_rot (|a . elevation axis| = 4e-6). The elevation is atan2(sqrt(1 - c^2 + eps^2), c):
smooth for every q (the plain angle has a kink where the arm hangs, c = 1), within
eps^2 / (2 sin(elevation)) of the true angle: 0.57 deg at the hanging arm, under 0.01 deg
above 20 deg, where the press is. ELEVATION_SMOOTHING_RAD is that eps, a numerical
regularisation fixed before any comparison, not a model parameter.

The glenohumeral centre: the source's moves with the girdle (6.0 cm from 30 to 150 deg of
elevation, 7.0 cm from 0 to 150, measured with OpenSim 4.6); the planner's skeleton keeps
its fixed one at the torso frame's origin. Every torso-side point (thorax, clavicle,
scapula) is therefore placed relative to the source's moving glenohumeral centre: the
muscles' paths keep the source's geometry around the joint exactly (the humerus points are
relative to the same centre), and what is dropped is the joint centre's translation
against the thorax and the bench (planner/muscles/README.md, Simplifications).

The subject's numbers (the arm's origin and the torso scale) are appended to the `paths`
vector (`subject_parameters`), so that one build of the functions serves every subject, as
everywhere in the layer; the source's girdle (axes, rhythm, offsets) and the side's frame
maps are the same for every subject and are folded into the build as constants
(`girdle_constants`, carried by the path layout), which keeps the expressions small.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

ELEVATION_SMOOTHING_RAD = 1e-2
BODIES = ("thorax", "clavicle", "scapula")
# Layout of the girdle block: name -> size. The first two are the subject's (inputs), the
# rest constants of the build.
_BLOCK = (("origin", 3), ("scale", 1), ("torso_from_thorax", 9), ("reference", 1),
          ("axis_thorax", 3), ("axis_link", 3), ("sc_offset", 3), ("sc_axes", 6),
          ("sc_rates", 2), ("ac_offset", 3), ("ac_axes", 9), ("ac_rates", 3),
          ("gh_offset", 3))
N_PARAMETERS = 4


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def subject_parameters(origin, scale) -> np.ndarray:
    """The inputs for one arm: `origin` its shoulder centre (torso frame, m), `scale` the
    torso scale factor."""
    return np.concatenate([np.asarray(origin, dtype=float), [float(scale)]])


def girdle_constants(girdle, torso_from_thorax, humerus_to_link) -> tuple:
    """The build's constants for one side: `torso_from_thorax` the 3x3 map of thorax
    vectors to the torso frame (mirrored for a left arm), `humerus_to_link` the 3x3 map of
    humerus vectors to the upper-arm link's frame; the rest from the data file."""
    axis = _unit(girdle.humerus_long_axis)
    torso_from_thorax = np.asarray(torso_from_thorax, dtype=float)
    parts = {"torso_from_thorax": torso_from_thorax.flatten(),
             "reference": [girdle.reference_elevation_rad],
             "axis_thorax": torso_from_thorax @ axis,
             "axis_link": np.asarray(humerus_to_link) @ axis,
             "sc_offset": girdle.sternoclavicular_in_thorax_m,
             "sc_axes": np.concatenate([_unit(a) for a in girdle.sternoclavicular_axes[:2]]),
             "sc_rates": girdle.sternoclavicular_rhythm_rad_per_rad,
             "ac_offset": girdle.acromioclavicular_in_clavicle_m,
             "ac_axes": np.concatenate([_unit(a) for a in girdle.acromioclavicular_axes]),
             "ac_rates": girdle.acromioclavicular_rhythm_rad_per_rad,
             "gh_offset": girdle.glenohumeral_in_scapula_m}
    out = np.concatenate([np.asarray(parts[name], dtype=float).ravel()
                          for name, _ in _BLOCK[2:]])
    return tuple(float(x) for x in out)


def block_expr(inputs, constants):
    """The girdle block: the subject's inputs (symbols) and the build's constants."""
    return ca.vertcat(inputs, ca.DM(constants))


def _split(block) -> dict:
    out, k = {}, 0
    for name, n in _BLOCK:
        out[name] = block[k:k + n]
        k += n
    return out


def _rotation(axis, angle):
    """Rodrigues, for a unit axis (3-vector expression) and an angle expression."""
    K = ca.vertcat(ca.horzcat(0, -axis[2], axis[1]), ca.horzcat(axis[2], 0, -axis[0]),
                   ca.horzcat(-axis[1], axis[0], 0))
    return ca.SX.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * ca.mtimes(K, K)


def elevation_expr(block, R_upper_arm):
    """Thoracohumeral elevation (rad) from the upper arm link's rotation (torso frame)."""
    b = _split(block)
    c = ca.dot(b["axis_thorax"], ca.mtimes(R_upper_arm, b["axis_link"]))
    return ca.atan2(ca.sqrt(1 - c ** 2 + ELEVATION_SMOOTHING_RAD ** 2), c)


def girdle_placements_expr(block, elevation) -> dict:
    """body -> (R, t) of thorax, clavicle and scapula in the thorax frame, and 'glenohumeral'
    -> its centre, at `elevation` (the source's body-fixed rotation sequences)."""
    b = _split(block)
    R_clav = ca.SX.eye(3)
    for i in range(2):
        R_clav = ca.mtimes(R_clav, _rotation(b["sc_axes"][3 * i:3 * i + 3],
                                             b["sc_rates"][i] * elevation))
    R_scap = ca.SX.eye(3)
    for i in range(3):
        R_scap = ca.mtimes(R_scap, _rotation(b["ac_axes"][3 * i:3 * i + 3],
                                             b["ac_rates"][i] * elevation))
    # `unrotscap` undoes the clavicle's rotation: the scapula turns from the thorax's
    # orientation, about its joint carried by the clavicle.
    t_scap = b["sc_offset"] + ca.mtimes(R_clav, b["ac_offset"])
    return {"thorax": (ca.SX.eye(3), ca.SX.zeros(3)), "clavicle": (R_clav, b["sc_offset"]),
            "scapula": (R_scap, t_scap),
            "glenohumeral": t_scap + ca.mtimes(R_scap, b["gh_offset"])}


def torso_placements_expr(block, placements) -> dict:
    """body -> (A, c): a point p of `body` (its scaled source-frame coordinates, m) is at
    A p + c in the torso frame, relative to the source's moving glenohumeral centre placed
    at the arm's origin. Per body, once: each point then costs one affine map."""
    b = _split(block)
    F = ca.reshape(b["torso_from_thorax"], 3, 3).T      # stored row by row
    out = {}
    for body in BODIES:
        R, t = placements[body]
        out[body] = (ca.mtimes(F, R),
                     b["origin"] + ca.mtimes(F, b["scale"] * (t - placements["glenohumeral"])))
    return out


def scapula_turn_expr(block, placements):
    """3 x 3 rotation (torso frame) of the scapula from its reference pose to `placements`'
    (girdle_placements_expr): what turns the glenoid frame (frames.glenoid_frame, taken at
    the reference pose) with the rhythm."""
    b = _split(block)
    F = ca.reshape(b["torso_from_thorax"], 3, 3).T
    R_ref = girdle_placements_expr(block, b["reference"])["scapula"][0]
    return ca.mtimes([F, placements["scapula"][0], R_ref.T, F.T])
