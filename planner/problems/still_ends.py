"""A muscle-driven lift starts and ends in static equilibrium: every joint's acceleration is
zero at the first and the last knot, as well as its velocity.

Why (issue 14 part 6): a muscle's force cannot jump. Its activation follows first-order
dynamics (planner.problems.activation_rate), so its force is continuous in time along a
continuous state, and so are the joint accelerations it causes. Before a paused press the
arm holds the bar still on the chest; the press begins when the chest's force has fallen
to zero, so at that instant the arm holds the whole bar with nothing moving yet: a = 0.
After lockout the bar is held still at arm's length, so the lift's last instant has a = 0
too, but the max-load NLP poses only the start: with the model's muscles a still lockout is
infeasible (at the 200 % lockout pose of loaded-elbow-pain no activation holds the bar, best
residual >= 1.3 N·m; the elbow flexors' levers vanish at full extension, the omitted
wrapping of planner/muscles/README.md), so the end stays at rest with a free acceleration.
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


def still_ends(start: bool = True, end: bool = True) -> object:
    """The equality: the knots' joint accelerations (implicit form) are zero at the first
    knot (`start`) and at the last (`end`)."""
    knots = ([0] if start else []) + (["N"] if end else [])
    name = " and ".join(w for w, on in (("start", start), ("lockout", end)) if on)
    return equality(f"still at {name}",
                    lambda ocp, p: {ocp.N if k == "N" else k: ocp.acceleration(
                        ocp.N if k == "N" else k) for k in knots},
                    "rad/s^2")
