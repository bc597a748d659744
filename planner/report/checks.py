"""A plan checks itself: each interval's collocation defect re-evaluated with Pinocchio's
numeric ABA, and each interval re-simulated from its knot (RK4)."""
from __future__ import annotations

import numpy as np

# Largest interval defect (rad, rad/s), re-evaluated with Pinocchio, that a plan may
# have and still count as a solution of the dynamics.
COLLOCATION_TOLERANCE = 1e-6
# Largest gap (rad, rad/s) between a knot and the dynamics integrated from the previous
# knot under the interpolated torque (fine RK4) is the transcription's own local error:
# ~1e-6 for Hermite-Simpson at N = 100 (up to 2e-4 for Model A3's light, fast hand) and
# ~1e-3 for trapezoidal. Beyond the scheme's tolerance (`Transcription.resimulation_
# tolerance`) the plan does not represent the arm's dynamics and is marked failed.
RESIMULATION_SUBSTEPS = 10


def collocation_errors(arm, transcription, x: np.ndarray, u: np.ndarray, dt: float,
                       extra_torque=None, torque_of=None) -> np.ndarray:
    """Max |defect| of each interval, re-evaluated with Pinocchio's numeric ABA.
    `extra_torque(q, k, s)` adds the torques of external forces at fraction s of interval
    k (s = 0, 1/2, 1 are the knots and the midpoint). `torque_of(q, v, u)` gives the joint
    torques of controls u that are not torques (a muscle-driven arm's activations and
    reserves), evaluated at the state where the dynamics are."""
    nq = arm.nq
    errors = []
    for k in range(len(x) - 1):
        # The control carries its place in the interval (0 or 1; the transcription's
        # midpoint control averages it to 1/2), so external forces can be looked up.
        def f(state, control, k=k):
            q, v, tau = state[:nq], state[nq:], control[:-1]
            if torque_of is not None:
                tau = torque_of(q, v, tau)
            if extra_torque is not None:
                tau = tau + extra_torque(q, k, control[-1])
            return np.concatenate([v, arm.forward_dynamics(q, v, tau)])

        u0, u1 = np.append(u[k], 0.0), np.append(u[k + 1], 1.0)
        errors.append(np.max(np.abs(transcription.defect(f, x[k], x[k + 1], u0, u1, dt))))
    return np.array(errors)


def resimulation_errors(arm, x: np.ndarray, u: np.ndarray, dt: float,
                        substeps: int = RESIMULATION_SUBSTEPS, extra_torque=None,
                        torque_of=None, per_component: bool = False,
                        forward_dynamics=None) -> np.ndarray:
    """Restart at each knot, integrate the dynamics (Pinocchio ABA, RK4) to the next under
    the linearly interpolated torque the transcription assumes, and return each interval's
    largest gap. (The whole lift cannot be integrated open loop: the arm is an unstable
    pendulum.) `extra_torque(q, k, s)` adds joint torques of external forces (the hands'
    wrenches of two-arm models) at fraction s of interval k. With `torque_of` (as in
    collocation_errors) the controls (activations, reserves) are interpolated and their
    torques evaluated along the re-simulated state: the muscles' forces follow the
    arm as it really moves. `per_component`: each interval's gap in every state
    component (intervals x 2 nq) instead of its largest. `forward_dynamics(q, v, tau)`:
    the accelerations to integrate instead of the arm's ABA (two-arm plans: both arms
    and the bar as a closed chain, planner.report.closed_chain)."""
    if extra_torque is not None and forward_dynamics is not None:
        # a closed chain solves the hands' forces itself: replaying them too would count
        # them twice
        raise ValueError("resimulation_errors: give extra_torque or forward_dynamics, not both")
    nq, intervals = arm.nq, np.arange(len(x) - 1)
    accelerations = forward_dynamics or arm.forward_dynamics
    u0, du = u[:-1], u[1:] - u[:-1]

    # Every interval is integrated at once (rows of `states`): the same arithmetic, row
    # by row, as one interval at a time, without numpy's per-call cost on 4,000 rates
    # (about half of the check's time on the default problem, issue 15).
    def rate(states, s):
        tau = u0 + du * s
        q, v = states[:, :nq], states[:, nq:]
        if torque_of is not None:
            tau = np.array([torque_of(q[k], v[k], tau[k]) for k in intervals])
        if extra_torque is not None:
            tau = tau + np.array([extra_torque(q[k], k, s) for k in intervals])
        return np.hstack([v, np.array([accelerations(q[k], v[k], tau[k])
                                        for k in intervals])])

    h = 1.0 / substeps
    states = np.array(x[:-1], float)
    for i in range(substeps):
        s = i * h
        k1 = rate(states, s)
        k2 = rate(states + 0.5 * h * dt * k1, s + 0.5 * h)
        k3 = rate(states + 0.5 * h * dt * k2, s + 0.5 * h)
        k4 = rate(states + h * dt * k3, s + h)
        states = states + h * dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    if per_component:       # a diagnosis: which joint's angle or velocity departs
        return np.abs(states - x[1:])
    gaps = np.max(np.abs(states - x[1:]), axis=1)
    # A diverged integration (NaN) must fail the check: NaN compares as False against
    # every tolerance, which would read as passed.
    gaps = np.where(np.isfinite(gaps), gaps, np.inf)
    return gaps
