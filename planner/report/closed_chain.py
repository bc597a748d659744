"""Both arms and the bar as one closed chain (two-arm models B2 and C2): the joint
accelerations and the hands' forces that the bar's equations give at a state and
torques, by Pinocchio. The re-simulation of a two-arm plan integrates these (planner.
report.checks.resimulation_errors with `forward_dynamics`), so the hands' forces follow
the arms as they move instead of being replayed in time: replayed, the bar's mass is
missing from the arms (a straight arm under a force given in time is an inverted
pendulum). On the C2 max-loads of benchmarks/results/2026-12-20-validate-torque.md the
chain's gaps are 3.5-6x smaller than the replayed ones; its fastest linearised modes
still grow at 88-122 /s: the bar's yaw and roll (massless here, as in the planner: the
hands move opposite ways) and the straight arms at lockout.

The bar is exactly the planner's (planner.problems.two_arm.two_arm_terms): each hand a
point contact with a force F_i of three components (the bar's on the hand, torso axes)
and no couple; the bar a point mass m at the hands' midpoint; its rotation left out (no
rotational inertia: bar_inertia.py reports what that omits). Unknowns: the joint
accelerations a (nq) and the six force components. Equations:

    arms:     M(q) a + h(q, v) = tau + J_R^T F_R + J_L^T F_L       (nq, J: linear rows)
    forces:   -(F_R + F_L) = m (a_bar - g),  a_bar = (a_R + a_L) / 2
    moments:  sum_i (p_i - c) x (-F_i) = 0   about the fore-aft (x) and vertical (z) axes
    rigid:    a_L,y - a_R,y = 0              (along the bar)

with each hand's acceleration a_i = J_i a + (dJ_i/dt) v (Pinocchio's classical
acceleration of the hand frame at zero joint acceleration). One square linear system
(nq + 6). The friction cone (grip_friction) is an inequality on the forces in the plan,
not part of the dynamics: it does not enter here. The level band is not a dynamic
equation either: the hands' relative height and fore-aft position are free here as in
the planner (with a bar that does not turn, the moment rows hold the forces, not the
motion). No Baumgarte stabilisation: the rigidity is kept at the acceleration level and
each interval is integrated from its own knot, where the plan meets it.
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

FORCES = 6                       # x, y (along the bar), z per hand, right then left
ALONG_BAR = 1                    # torso y


def _moment_rows(r: np.ndarray) -> tuple:
    """Rows x and z of -skew(r): the moment about the bar's centre of -F at lever r is
    r x (-F) = -skew(r) F."""
    return (0.0, r[2], -r[1]), (r[1], -r[0], 0.0)


class ClosedChain:
    """The two arms of `arm` (a bimanual ArmModel: hands right, left) holding a bar of
    `load_kg`, the bar's gravity that of the arm's model (torso frame)."""

    def __init__(self, arm, load_kg: float):
        self.arm, self.model = arm, arm.pin_model
        self.data = self.model.createData()
        self.mass = float(load_kg)
        self.gravity = np.asarray(self.model.gravity.linear, float).copy()
        self.frames = [self.model.getFrameId(h) for h in arm.layout.hands]
        self.lower = np.tril_indices(arm.nq, -1)      # crba fills the upper triangle only
        if len(self.frames) != 2:
            raise ValueError(f"a closed chain needs two hands, model {arm.model_name} "
                             f"has {len(self.frames)}")

    def solve(self, q, v, tau) -> tuple[np.ndarray, np.ndarray]:
        """(joint accelerations (nq), hand forces (6: the bar's force on the right hand,
        then the left, torso axes)) at state (q, v) under joint torques tau (chain order)."""
        model, data, nq, m = self.model, self.data, self.arm.nq, self.mass
        q, v = np.asarray(q, float), np.asarray(v, float)
        M = np.array(pin.crba(model, data, q))
        M[self.lower] = M.T[self.lower]
        h = pin.rnea(model, data, q, v, np.zeros(nq))
        # Jacobians, placements and the drift (dJ/dt v) at the same (q, v); the
        # Jacobians first, so that the kinematics' velocities and accelerations are the
        # last written.
        pin.computeJointJacobians(model, data, q)
        pin.forwardKinematics(model, data, q, v, np.zeros(nq))
        pin.updateFramePlacements(model, data)
        frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        J = [pin.getFrameJacobian(model, data, f, frame)[:3] for f in self.frames]
        drift = [np.array(pin.getFrameClassicalAcceleration(model, data, f, frame).linear)
                 for f in self.frames]
        p = [np.array(data.oMf[f].translation) for f in self.frames]
        c = 0.5 * (p[0] + p[1])

        A = np.zeros((nq + FORCES, nq + FORCES))
        b = np.zeros(nq + FORCES)
        A[:nq, :nq], b[:nq] = M, np.asarray(tau, float) - h
        A[:nq, nq:nq + 3], A[:nq, nq + 3:] = -J[0].T, -J[1].T
        r = nq                                       # the bar's force rows
        A[r:r + 3, :nq] = -0.5 * m * (J[0] + J[1])
        A[r:r + 3, nq:nq + 3] = A[r:r + 3, nq + 3:] = -np.eye(3)
        b[r:r + 3] = 0.5 * m * (drift[0] + drift[1]) - m * self.gravity
        # sum_i (p_i - c) x (-F_i), its x and z rows
        for i in range(2):
            A[r + 3:r + 5, nq + 3 * i:nq + 3 * i + 3] = _moment_rows(p[i] - c)
        A[r + 5, :nq] = J[1][ALONG_BAR] - J[0][ALONG_BAR]
        b[r + 5] = drift[0][ALONG_BAR] - drift[1][ALONG_BAR]
        z = np.linalg.solve(A, b)
        return z[:nq], z[nq:]

    def accelerations(self, q, v, tau) -> np.ndarray:
        """The joint accelerations alone: the re-simulation's dynamics."""
        return self.solve(q, v, tau)[0]

    def hand_forces(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """(knots, 6) the hand forces the chain gives at each knot's state and torques,
        to set against the plan's own."""
        nq = self.arm.nq
        return np.array([self.solve(s[:nq], s[nq:], tau)[1] for s, tau in zip(x, u)])
