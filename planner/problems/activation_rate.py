"""How fast a muscle-driven plan's activations may change: no faster than first-order
activation dynamics with the cited time constants allow (De Groote et al. 2016, through
planner/validation/constants.yaml, entry activation_dynamics).

Activations are the controls of the muscle-driven arm (planner.problems.muscle_terms).
Without a bound on their rate, a plan could switch an activation between 0 and 1 from one
knot to the next: measured on a loaded Model C plan (40 intervals), activations changed
by the full range between consecutive knots in each of the last 8 intervals (median 0.65
over the lift) and the muscles' joint torques flipped sign from knot to knot; the
collocation equations, enforced at knots and midpoints only, accepted this, but the
dynamics re-simulated between the knots under those controls left the plan by up to 0.55
rad/s. A muscle cannot do it: with excitation 1 the activation rises as
1 - (1 - a) exp(-t / tau_a), with excitation 0 it falls as a exp(-t / tau_d). Each
interval's change is held between those two exact solutions (constant time constants),
so every plan's activations are ones some excitation could produce:

    low_k = a_k exp(-dt / tau_d) <= a_k+1 <= 1 - (1 - a_k) exp(-dt / tau_a) = high_k.

(De Groote's time constants vary smoothly with activation; the constant ones bound the
same dynamics' fastest rise and fall at its published values.)

How it is written: each muscle has one more control per interval, its step s_k in [0, 1]
(a simple bound), and one equality row a_k+1 = low_k + s_k (high_k - low_k). For a_k in
[0, 1] the range high_k - low_k is positive, so this is the same set of activations as
the two inequality rows it replaces (s_k is (a_k+1 - low_k) / (high_k - low_k)), hence
the same optimum. Why: the inequality rows were 4400 of the 4805 inequalities of a
100-interval plan, each with its own slack in IPOPT's KKT system; the steps' bounds add
no rows (benchmarks/results/2026-12-20-muscle-speed.md has the measured effect).
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from ..ocp.term import Parameter, equality
from ..validation import constant

ENTRY = "activation_dynamics"


def time_constants() -> tuple:
    """(activation, deactivation) time constants, s (the cited ones)."""
    return (constant(ENTRY, "activation_time_constant_s"),
            constant(ENTRY, "deactivation_time_constant_s"))


def reachable(a0, dt, tau_a, tau_d) -> tuple:
    """(lowest, highest) activation one interval dt after activation a0: no excitation,
    full excitation (works on numbers and on CasADi symbols)."""
    exp = ca.exp if isinstance(a0, (ca.SX, ca.MX)) or isinstance(dt, (ca.SX, ca.MX)) else np.exp
    return a0 * exp(-dt / tau_d), 1 - (1 - a0) * exp(-dt / tau_a)


def activation_rate(n_muscles: int, steps_from: int) -> object:
    """The equality (one row per muscle and interval) on the first `n_muscles` controls
    (the activations) and their steps, the `n_muscles` controls from column
    `steps_from` (interval k's steps sit in knot k's controls; the last knot's are unused
    and fixed at 0 by `step_bounds`)."""
    def build(ocp, p):
        rows = {}
        for k in range(ocp.N):
            u0 = ocp.u(k)
            a0, a1 = u0[:n_muscles], ocp.u(k + 1)[:n_muscles]
            s = u0[steps_from:steps_from + n_muscles]
            low, high = reachable(a0, ocp.dt, p["activation_time_constant_s"],
                                  p["deactivation_time_constant_s"])
            rows[k] = a1 - low - s * (high - low)
        return rows

    return equality(
        "activation rate", build, "1",
        [Parameter("activation_time_constant_s", 1, lambda ctx: time_constants()[0]),
         Parameter("deactivation_time_constant_s", 1, lambda ctx: time_constants()[1])])


def step_bounds(knots: int, n_muscles: int) -> tuple:
    """(low, high), (knots, n_muscles): every step in [0, 1], the last knot's at 0."""
    high = np.ones((knots, n_muscles))
    high[-1] = 0.0
    return np.zeros((knots, n_muscles)), high


def step_guess(activations: np.ndarray, dt: float) -> np.ndarray:
    """The steps (knots, n_muscles) that reproduce a guess's activations where the bound
    allows them, clipped to [0, 1] where it does not (the solver then restores the
    equality); the last knot's 0."""
    a = np.asarray(activations, float)
    low, high = reachable(a[:-1], dt, *time_constants())
    steps = np.clip((a[1:] - low) / (high - low), 0.0, 1.0)
    return np.vstack([steps, np.zeros((1, a.shape[1]))])
