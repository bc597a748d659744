"""The dynamics of one knot and one interval of a collocation problem (implicit form), written
once and used two ways (planner.ocp.assembly): evaluated on the columns of the problem's
X, U, E (inline) or wrapped in a CasADi Function of one knot's or one interval's symbols
and mapped over the knots (mapped).

* at a knot: the inverse-dynamics residual RNEA(q, v, a) - tau(u) [- wrench torques];
* on an interval: the Hermite-Simpson midpoint's residual (if the scheme has a midpoint)
  and the collocation defect, which is linear in the variables.
"""
from __future__ import annotations

import casadi as ca


def residual(ocp, q, v, acc, u, w):
    """RNEA(q, v, acc) - the controls' joint torques [- the contact wrenches' torques]."""
    tau = ocp.dynamics.inverse_dynamics(q, v, acc, ocp.model) - ocp.joint_torques(q, v, u)
    return tau - ocp.wrench_torques(q, w) if ocp.nw else tau


def knot_residual(ocp, x, u, e):
    """Inverse-dynamics residual at a knot of state x, controls u, extra variables e."""
    n = ocp.nq
    return residual(ocp, x[:n], x[n:], e[ocp.extra_rows("a")], u, e[ocp.extra_rows("w")])


def interval_rows(ocp, x0, u0, e0, x1, u1, e1) -> tuple:
    """(midpoint residual or None, collocation defect) of the interval from knot 0 to 1."""
    tr, n, dt = ocp.transcription, ocp.nq, ocp.dt
    f0 = ca.vertcat(x0[n:], e0[ocp.extra_rows("a")])
    f1 = ca.vertcat(x1[n:], e1[ocp.extra_rows("a")])
    fm = middle = None
    if tr.uses_midpoint:
        xm = tr.midpoint_state(x0, x1, f0, f1, dt)
        am = e0[ocp.extra_rows("a", midpoint=True)]
        fm = ca.vertcat(xm[n:], am)
        middle = residual(ocp, xm[:n], xm[n:], am, tr.midpoint_control(u0, u1),
                          e0[ocp.extra_rows("w", midpoint=True)])
    return middle, tr.defect_from_rates(x0, x1, f0, fm, f1, dt)


def block_rows(ocp, knots, source) -> ca.SX:
    """A dynamics block written out on the problem's X, U, E: `source` ('knot' |
    'interval', output) as in planner.ocp.solution.ConstraintBlock.mapped."""
    kind, output = source
    X, U, E = ocp.X, ocp.U, ocp.E
    if kind == "knot":
        return ca.vertcat(*[knot_residual(ocp, X[:, k], U[:, k], E[:, k]) for k in knots])
    return ca.vertcat(*[ca.vec(_outputs(interval_rows(ocp, X[:, k], U[:, k], E[:, k],
                                                      X[:, k + 1], U[:, k + 1],
                                                      E[:, k + 1]))[output])
                        for k in knots])


def _outputs(rows) -> list:
    """An interval's outputs, as its function gives them: [midpoint residual,] defect."""
    middle, defect = rows
    return [defect] if middle is None else [middle, defect]


def explicit_defects(ocp) -> dict:
    """The explicit form's defects, interval -> expression: the rates from forward
    dynamics of (q, v, u) at knots and midpoints."""
    X, U = ocp.X, ocp.U
    f = [ocp.state_derivative(X[:, k], U[:, k]) for k in range(ocp.N + 1)]
    return {k: ocp.transcription.defect(ocp.state_derivative, X[:, k], X[:, k + 1], U[:, k],
                                        U[:, k + 1], ocp.dt, f[k], f[k + 1])
            for k in range(ocp.N)}


def midpoint_state(ocp, x0, e0, x1, e1):
    """Hermite-Simpson midpoint state of the interval (for terms at midpoints)."""
    n = ocp.nq
    f0 = ca.vertcat(x0[n:], e0[ocp.extra_rows("a")])
    f1 = ca.vertcat(x1[n:], e1[ocp.extra_rows("a")])
    return ocp.transcription.midpoint_state(x0, x1, f0, f1, ocp.dt)


def interval_function(ocp, knot_symbols) -> ca.Function:
    """The interval function over two knots' (x, u, e) symbols and every parameter:
    (x0, u0, e0, x1, u1, e1, *p) -> [midpoint residual,] defect. (A knot's own residual
    is written by the mapped knot piece, planner.ocp.assembly, with its costs.)"""
    params = list(ocp.parameter_symbols.values())
    x, u, e = knot_symbols(ocp)
    x1, u1, e1 = knot_symbols(ocp, "1")
    outputs = _outputs(interval_rows(ocp, x, u, e, x1, u1, e1))
    return ca.Function("interval_dynamics", [x, u, e, x1, u1, e1, *params], outputs)
