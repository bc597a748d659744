"""A muscle-driven lift (max-load's, or MuscleOneArm(still_start=True)) starts in static
equilibrium: every joint's acceleration is zero at the first knot, as well as its velocity.

Why (issue 14 part 6): a muscle's force cannot jump. Its activation follows first-order
dynamics (planner.problems.activation_rate), so its force is continuous in time along a
continuous state, and so are the joint accelerations it causes. Before a paused press the
arm holds the bar still on the chest; the press begins when the chest's force has fallen
to zero, so at that instant the arm holds the whole bar with nothing moving yet: a = 0.
After lockout the bar is held still at arm's length, so the lift's last instant has a = 0
too, but the NLP poses only the start: with the model's muscles a still lockout is
infeasible (at the 200 % lockout pose of loaded-elbow-pain no activation holds the bar, best
residual >= 1.3 N·m; the elbow flexors' levers vanish at full extension, the omitted
wrapping of planner/muscles/README.md), so the end stays at rest with a free acceleration
(a still lockout term was written and, unused but by its own test, removed, 2026-12-20).
A torque-driven plan (the study's formulation) has no such continuity (torques are controls
that may jump) and does not get this term.

Without it a max-load plan on 100 intervals (loaded-elbow-pain, 2026-12-19) started with
joint accelerations of -89, +94 and -55 rad/s^2 in the shoulder's pitch, yaw and rotation
at knot 0 (a swing of the elbow about the shoulder-hand line, the hand almost still):
motion the muscles cannot start with and the mesh does not resolve (re-simulation gaps
3.1e-3 and 1.7e-3 in intervals 0 and 1, tolerance 1e-3). With it: 1.3e-5 and 3.4e-6.
"""
from __future__ import annotations

from ..ocp.term import equality


def still_at_start() -> object:
    """The equality: the first knot's joint accelerations (implicit form) are zero."""
    return equality("still at start", lambda ocp, p: {0: ocp.acceleration(0)}, "rad/s^2")
