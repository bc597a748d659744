"""The collocation NLP over one decision vector w and one parameter vector p, in one of two
structures (the same expressions, so the same optimum; tests/test_assembly.py checks it):

* inline: every knot's expressions written out and inlined into one SX graph (the study's
  way). Cheapest per operation, but the NLP's derivative functions grow with the knot
  count, and so does a C compile of them.
* mapped: the per-knot pieces are CasADi Functions built once (the inverse-dynamics
  residual at a knot with its actuation; per interval, the Hermite-Simpson midpoint's
  residual and the collocation defect; the quadrature costs of `integral` terms) and
  `map`ped over the knots inside an MX graph. Their derivatives are generated once per
  piece, not once per knot (planner.ocp.derivatives assembles them), so a muscle-driven
  NLP (the muscles' torques are ~11k operations per call) no longer takes minutes and
  gigabytes to build, and a compile is small. The other terms stay one SX function of
  the whole trajectory, called once.

Both give g in the problem's block order (knot-major inside a block) and the costs in the
order they were added.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import casadi as ca
import numpy as np

from . import defects
from .term import Knot

STRUCTURES = ("inline", "mapped")


def knot_symbols(ocp, tag: str = ""):
    """(x, u, e): fresh SX symbols of one knot's state, controls and extra variables."""
    return (ca.SX.sym("x" + tag, ocp.nx), ca.SX.sym("u" + tag, ocp.nu),
            ca.SX.sym("e" + tag, ocp.n_extra))


def knot_of(ocp, x, u, e) -> Knot:
    """One knot's symbols as a term's `running` sees them."""
    a = e[ocp.extra_rows("a")] if ocp.n_extra else None
    return Knot(x[:ocp.nq], x[ocp.nq:], u, a)


def knot_cost_function(ocp) -> ca.Function | None:
    """(x, u, e, *parameters) -> the `integral` terms' running values at one knot, in term
    order (one function, common subexpressions shared: the load terms of one knot share
    its muscle forces and reactions)."""
    if not ocp.knot_costs:
        return None
    x, u, e = knot_symbols(ocp)
    return ca.Function("knot_costs", [x, u, e, *ocp.parameter_symbols.values()],
                       [knot_cost_values(ocp, x, u, e)], {"cse": True})


def knot_cost_values(ocp, x, u, e):
    """The `integral` terms' running values at one knot's symbols, stacked in term order."""
    knot = knot_of(ocp, x, u, e)
    return ca.vertcat(*[term.knot_cost.running(ocp, knot, symbols)
                        for term, symbols in ocp.knot_costs])


def cost_weights(ocp) -> np.ndarray:
    """(terms, N+1) quadrature weights of the `integral` terms (times dt)."""
    return np.array([np.asarray(term.knot_cost.weights(ocp), float).ravel()
                     for term, _ in ocp.knot_costs]).reshape(len(ocp.knot_costs), ocp.N + 1)


def inline_knot_costs(ocp) -> list:
    """The `integral` terms as SX expressions on the problem's X, U, E (the inline form):
    the knot function called (and inlined) at every knot a weight uses."""
    f, weights = knot_cost_function(ocp), cost_weights(ocp)
    if f is None:
        return []
    params = list(ocp.parameter_symbols.values())
    totals = [0] * len(weights)
    for k in range(ocp.N + 1):
        if not weights[:, k].any():
            continue
        values = f(ocp.X[:, k], ocp.U[:, k], ocp.E[:, k], *params)
        for i, wk in enumerate(weights[:, k]):
            if wk:
                totals[i] += float(wk) * values[i]
    return [ocp.dt * t for t in totals]


def assemble_inline(ocp):
    """(w, p, g, costs) in one SX graph: the problem's expressions, inlined."""
    params = ocp.parameter_symbols
    knot_costs = dict(zip([t.name for t, _ in ocp.knot_costs], inline_knot_costs(ocp)))
    costs = [knot_costs[name] if expr is None else expr for name, expr in ocp.costs.items()]
    terms = ca.Function("terms", [ocp.X, ocp.U, ocp.E, *ocp.decision_syms.values(),
                                  *params.values()],
                        [ca.vertcat(*[b.expr for b in ocp.constraint_blocks]), *costs])
    w, p, X, U, E, split = _decision_and_parameters(ocp, ca.SX)
    g, *costs = terms.call([X, U, E, *ocp.decision_symbols(w), *split])
    return w, p, g, costs


@dataclass
class Piece:
    """A per-knot function mapped over the knots: `function` (zeta, *p) -> outputs, zeta
    the `width` decision variables from knot j on (w[j * block:j * block + width]),
    j = 0..count-1; output i fills the g rows `rows[i]` (its block's first row and
    width per knot), or, if i is `costs`, holds the `integral` terms' running values.
    `expressions(zeta)`, where given, writes the same outputs afresh on zeta's symbols
    (for planner.ocp.derivatives' Hessian through intermediates)."""
    function: ca.Function
    width: int
    count: int
    rows: list = field(default_factory=list)      # (start, width) | None, per output
    costs: int | None = None
    starts: tuple | None = None     # the knots j it is mapped over; None: 0..count-1
    expressions: Callable | None = None

    @property
    def knots(self) -> list:
        return list(range(self.count)) if self.starts is None else list(self.starts)


def _split(ocp, zeta, knots: int) -> list:
    """[x, u, e] of each of a window's knots."""
    b, nx, nxu = ocp.block, ocp.nx, ocp.nx + ocp.nu
    parts = []
    for j in range(knots):
        z = zeta[j * b:(j + 1) * b]
        parts += [z[:nx], z[nx:nxu], z[nxu:]]
    return parts


def windowed(ocp, f, knots: int) -> ca.Function:
    """f(x, u, e, [x1, u1, e1,] *p) as a function of one window zeta of w (1 or 2 knots)."""
    zeta = ca.SX.sym("zeta", ocp.block * knots)
    params = list(ocp.parameter_symbols.values())
    return ca.Function(f.name(), [zeta, *params], f.call([*_split(ocp, zeta, knots), *params]),
                       {"cse": True})


def block_starts(ocp) -> list:
    """The first g row of each constraint block."""
    return [int(r) for r in np.cumsum([0] + [len(b.knots) * b.width
                                             for b in ocp.constraint_blocks])[:-1]]


def _knot_piece(ocp, name, dynamics: bool, with_costs: bool, **fields) -> Piece:
    """One knot's piece: [its inverse-dynamics residual,] [its `integral` terms' running
    values]: written once by `outputs`, as the function and as the expressions."""
    def outputs(zeta):
        x, u, e = _split(ocp, zeta, 1)
        out = [defects.knot_residual(ocp, x, u, e)] if dynamics else []
        if with_costs:
            out.append(knot_cost_values(ocp, x, u, e))
        return out
    zeta = ca.SX.sym("zeta", ocp.block)
    function = ca.Function(name, [zeta, *ocp.parameter_symbols.values()], outputs(zeta),
                           {"cse": True})
    return Piece(function, ocp.block, expressions=outputs, **fields)


def pieces(ocp) -> list:
    """The mapped structure's per-knot functions (see Piece)."""
    where = {b.mapped: (start, b.width)
             for b, start in zip(ocp.constraint_blocks, block_starts(ocp))
             if b.mapped is not None}
    interval_f = ocp.interval_dynamics_function()
    has_costs = bool(ocp.knot_costs)
    out = []
    if interval_f is not None:
        out.append(Piece(windowed(ocp, interval_f, 2), 2 * ocp.block, ocp.N,
                         [where["interval", i] for i in range(interval_f.n_out())]))
    # One function per knot for its dynamics and its costs, so that they share what they
    # both compute (the muscle forces), when the costs are on every knot; else the costs
    # are mapped over their own knots only.
    used = np.flatnonzero(cost_weights(ocp).any(axis=0)) if has_costs else []
    if has_costs and len(used) < ocp.N + 1:
        out.append(_knot_piece(ocp, "knot_costs", False, True, count=len(used), rows=[None],
                               costs=0, starts=tuple(int(k) for k in used)))
        has_costs = False
    if interval_f is not None or has_costs:
        rows = [where["knot", 0]] if interval_f is not None else []
        out.insert(0, _knot_piece(ocp, "knot", interval_f is not None, has_costs,
                                  count=ocp.N + 1, rows=rows + ([None] if has_costs else []),
                                  costs=len(rows) if has_costs else None))
    return out


def windows(ocp, w, piece: Piece):
    """(width, count): column j is the piece's window of w from knot j."""
    K = ca.reshape(w[:ocp.block * (ocp.N + 1)], ocp.block, ocp.N + 1)
    if piece.starts is not None:
        return K[:, piece.knots]
    if piece.width == ocp.block:
        return K[:, :piece.count]
    return ca.vertcat(K[:, :piece.count], K[:, 1:piece.count + 1])


def map_of(f: ca.Function, count: int, n_mapped: int = 1) -> ca.Function:
    """f mapped over `count` columns of its first `n_mapped` inputs, the rest (the
    parameters) shared."""
    return f.map(f.name() + "_map", "serial", count, list(range(n_mapped, f.n_in())), [])


def plain_terms(ocp) -> ca.Function:
    """(X, U, E, *decisions, *p) -> the constraint blocks that are not mapped, then the
    costs that are not `integral` terms: one SX function of the whole trajectory (global
    decision variables enter here only)."""
    plain = [b for b in ocp.constraint_blocks if b.mapped is None]
    costs = [expr for expr in ocp.costs.values() if expr is not None]
    return ca.Function("terms", [ocp.X, ocp.U, ocp.E, *ocp.decision_syms.values(),
                                 *ocp.parameter_symbols.values()],
                       [*[b.expr for b in plain], *costs])


def assemble_mapped(ocp):
    """(w, p, g, costs) in an MX graph of mapped per-knot functions (see the module)."""
    w, p, X, U, E, split = _decision_and_parameters(ocp, ca.MX)
    plain = [b.name for b in ocp.constraint_blocks if b.mapped is None]
    out = plain_terms(ocp).call([X, U, E, *ocp.decision_symbols(w), *split])
    rows = dict(zip(plain, out[:len(plain)]))
    costs = dict(zip([n for n, e in ocp.costs.items() if e is not None], out[len(plain):]))
    by_start = {}
    for piece in pieces(ocp):
        values = map_of(piece.function, piece.count)(windows(ocp, w, piece), *split)
        values = values if isinstance(values, (list, tuple)) else [values]
        if piece.costs is not None:
            totals = ca.sum2(values[piece.costs] * ca.DM(cost_weights(ocp)[:, piece.knots])) \
                * split[ocp.dt_index]
            for i, (term, _) in enumerate(ocp.knot_costs):
                costs[term.name] = totals[i]
        for where, value in zip(piece.rows, values):
            if where is not None:
                by_start[where[0]] = value
    g = ca.vertcat(*[ca.vec(rows[b.name] if b.mapped is None else by_start[start])
                     for b, start in zip(ocp.constraint_blocks, block_starts(ocp))])
    return w, p, g, [costs[name] for name in ocp.costs]


def _decision_and_parameters(ocp, kind):
    """w and p (symbols of `kind`, SX or MX), and their views (see views)."""
    w = kind.sym("w", ocp.block * (ocp.N + 1) + ocp.n_decisions)
    p = kind.sym("p", sum(s.numel() for s in ocp.parameter_symbols.values()))
    return views(ocp, w, p)


def views(ocp, w, p):
    """w, p, and their views: X, U, E (columns = knots) and one piece of p per parameter."""
    sizes = [s.numel() for s in ocp.parameter_symbols.values()]
    knots = ca.reshape(w[:ocp.block * (ocp.N + 1)], ocp.block, ocp.N + 1)
    nxu = ocp.nx + ocp.nu
    split = ca.vertsplit(p, list(np.cumsum([0] + sizes)))
    return w, p, knots[:ocp.nx, :], knots[ocp.nx:nxu, :], knots[nxu:, :], split


def assemble(ocp, structure: str):
    if structure not in STRUCTURES:
        raise ValueError(f"unknown NLP structure {structure!r}; choose one of "
                         f"{', '.join(STRUCTURES)}")
    return assemble_inline(ocp) if structure == "inline" else assemble_mapped(ocp)
