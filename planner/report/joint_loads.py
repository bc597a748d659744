"""Joint loads of a muscle-driven plan (issue 14, part 4), per knot, recomputed from the
solution: accelerations by Pinocchio's forward dynamics under the muscles' and reserves'
torques, then the muscle layer's joint reactions (muscle forces included, as Moco's
JointReaction) in the glenoid's and the forearm's frames."""
from __future__ import annotations

import numpy as np


def joint_loads(arm, muscles, x: np.ndarray, u: np.ndarray, time_s: np.ndarray) -> dict:
    """plan.json's `joint_loads`: shoulder {compression_N, shear_N, instability_ratio} and
    elbow {force_N, compression_N, shear_N}, each a list over the knots, with each one's
    peak and its time. `u` = (activations, reserves) per knot, chain order."""
    nq, n = arm.nq, len(muscles.names)
    rows = {"shoulder": [], "elbow": []}
    for state, control in zip(x, u):
        q, v = state[:nq], state[nq:]
        tau = muscles.torques_Nm(control[:n], q, v, control[n:])
        acc = arm.forward_dynamics(q, v, tau)
        forces = muscles.forces_N(control[:n], q, v)
        shoulder, elbow = muscles.reactions_N(forces, q, v, acc, np.zeros(3))
        rows["shoulder"].append(muscles.glenoid_loads(shoulder, q))
        rows["elbow"].append(muscles.elbow_loads(elbow, q))
    keys = {"shoulder": ("compression_N", "shear_N", "instability_ratio"),
            "elbow": ("force_N", "compression_N", "shear_N")}
    out = {}
    for joint, names in keys.items():
        series = {k: np.array([r[k] for r in rows[joint]]) for k in names}
        out[joint] = {k: values.tolist() for k, values in series.items()}
        out[joint]["peak"] = {k: {"value": float(values.max()),
                                  "time_s": float(time_s[int(values.argmax())])}
                              for k, values in series.items()}
    shoulder = np.array(out["shoulder"]["compression_N"]) ** 2 + \
        np.array(out["shoulder"]["shear_N"]) ** 2
    out["shoulder"]["force_N"] = np.sqrt(shoulder).tolist()
    out["body_weight_N"] = float(arm.subject.body_mass_kg * 9.81)
    return out
