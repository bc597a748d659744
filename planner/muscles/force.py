"""Hill-type muscle force with a rigid tendon, and the joint torques muscles make.

Rigid tendon (as OpenSim Moco and bioptim allow): the tendon stays at its slack length, so
the fibre length follows from the path length and the pennation, with the fibre's
thickness l_opt sin(alpha_opt) held constant. Activations are the muscles' inputs (no
activation dynamics): see planner/muscles/README.md for why.

Per muscle the properties vector holds PROPERTIES, in that order (`props`, 5 x muscles,
flattened column by column: one muscle's five numbers after another).
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from . import curves
from .geometry import MuscleGeometry

PROPERTIES = ("max_isometric_force_N", "optimal_fiber_length_m", "tendon_slack_length_m",
              "pennation_angle_rad", "max_contraction_velocity_lopt_per_s")


def fibre_state_expr(l_mt, v_mt, lopt, lts, pennation):
    """(normalised fibre length, normalised fibre velocity, cos pennation) of a rigid-tendon
    muscle at path length l_mt (m) lengthening at v_mt (m/s)."""
    along = l_mt - lts
    width = lopt * ca.sin(pennation)
    fibre = ca.sqrt(along ** 2 + width ** 2)
    cos_alpha = along / fibre
    # d(fibre)/dt = (along / fibre) d(l_mt)/dt with the tendon rigid.
    return fibre / lopt, cos_alpha * v_mt, cos_alpha


def hill_force_expr(activation, l_mt, v_mt, fmax, lopt, lts, pennation, vmax, constants=None):
    """Force along the path (N): F_max (a f_L f_V + f_PE) cos(alpha)."""
    l_norm, v_fibre, cos_alpha = fibre_state_expr(l_mt, v_mt, lopt, lts, pennation)
    v_norm = v_fibre / (vmax * lopt)
    active = activation * curves.active_force_length(l_norm, constants) \
        * curves.force_velocity(v_norm, constants)
    return fmax * (active + curves.passive_force_length(l_norm, constants)) * cos_alpha


def joint_torques_expr(moment_arms, forces, reserve):
    """tau = R^T F + reserve (N·m): muscles' torques plus a reserve actuator per joint."""
    return ca.mtimes(moment_arms.T, forces) + reserve


@dataclass(frozen=True)
class MuscleForces:
    forces: ca.Function     # (a, q, v, model, paths, props) -> F (n_muscles, N)
    fibres: ca.Function     # (q, v, model, paths, props) -> (l_norm, v_norm), dimensionless
    torques: ca.Function    # (a, q, v, reserve, model, paths, props) -> tau (nq, N·m)
    # (a, l (m), dl/dt (m/s), props) -> F (n_muscles, N): `forces` after the path geometry
    of_lengths: ca.Function = None


def build_forces(geometry: MuscleGeometry, nq: int, n_model: int) -> MuscleForces:
    n = geometry.layout.n_muscles
    a = ca.SX.sym("a", n)
    q, v, reserve = ca.SX.sym("q", nq), ca.SX.sym("v", nq), ca.SX.sym("reserve", nq)
    model = ca.SX.sym("model", n_model)
    paths = ca.SX.sym("paths", geometry.layout.n_parameters)
    props = ca.SX.sym("props", len(PROPERTIES) * n)
    p = ca.reshape(props, len(PROPERTIES), n)
    fmax, lopt, lts, pen, vmax = (p[i, :].T for i in range(len(PROPERTIES)))
    l_mt = geometry.lengths(q, model, paths)
    v_mt = geometry.velocities(q, v, model, paths)
    force = hill_force_expr(a, l_mt, v_mt, fmax, lopt, lts, pen, vmax)
    l_s, v_s = ca.SX.sym("l", n), ca.SX.sym("ldot", n)
    of_lengths = ca.Function("muscle_forces_of_lengths", [a, l_s, v_s, props],
                             [hill_force_expr(a, l_s, v_s, fmax, lopt, lts, pen, vmax)],
                             ["a", "l_m", "ldot_m_s", "props"], ["F_N"])
    l_norm, v_fibre, _ = fibre_state_expr(l_mt, v_mt, lopt, lts, pen)
    tau = joint_torques_expr(geometry.moment_arms(q, model, paths), force, reserve)
    return MuscleForces(
        ca.Function("muscle_forces", [a, q, v, model, paths, props], [force],
                    ["a", "q", "v", "model", "paths", "props"], ["F_N"]),
        ca.Function("fibre_state", [q, v, model, paths, props],
                    [l_norm, v_fibre / (vmax * lopt)],
                    ["q", "v", "model", "paths", "props"], ["l_norm", "v_norm"]),
        ca.Function("muscle_torques", [a, q, v, reserve, model, paths, props], [tau],
                    ["a", "q", "v", "reserve_Nm", "model", "paths", "props"], ["tau_Nm"]),
        of_lengths)
