"""The mapped NLP's constraint Jacobian and Lagrangian Hessian, assembled from per-knot
derivative functions (planner.ocp.assembly's mapped structure).

CasADi's own derivatives of an MX graph seed a called function direction by direction:
for the whole-trajectory terms function that cost 10x the inline SX Hessian (measured on
the default problem: 202 ms against 16 ms an evaluation). Here each piece's derivative is
generated once, symbolically, on its own window of w (one knot, or two for an interval),
mapped over the knots, and its nonzeros are summed into the NLP's sparsity by one constant
sparse matrix; the terms that are not mapped get the SX derivatives the inline structure
would give them. IPOPT takes them as nlpsol's `grad_f`, `jac_g` and `hess_lag`
(tests/test_assembly.py checks them against CasADi's own). The objective's gradient is
assembled the same way: CasADi's reverse mode through the mapped graph cost 3x the inline
graph's (CPU per default-problem solve, issue 15: 12 ms against 4).
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from . import defects, intermediates
from .assembly import block_starts, cost_weights, map_of, pieces, plain_terms, views, windows


def _nonzeros(M) -> ca.SX:
    return M.nz[:] if M.nnz() else ca.SX(0, 1)


class _Assembler:
    """Triplets (row, column, value) of a sparse matrix, summed where they meet."""

    def __init__(self, shape):
        self.shape, self.rows, self.cols, self.values = shape, [], [], []

    def add(self, rows, cols, values):
        self.rows.append(np.asarray(rows, int).ravel())
        self.cols.append(np.asarray(cols, int).ravel())
        self.values.append(values)

    def matrix(self) -> ca.MX:
        rows, cols = np.concatenate(self.rows), np.concatenate(self.cols)
        nrow, ncol = self.shape
        key = cols.astype(np.int64) * nrow + rows        # CasADi's column-major order
        unique, where = np.unique(key, return_inverse=True)
        sparsity = ca.Sparsity.triplet(nrow, ncol, (unique % nrow).tolist(),
                                       (unique // nrow).tolist())
        total = len(rows)
        sum_up = ca.DM(ca.Sparsity.triplet(len(unique), total, where.tolist(),
                                           list(range(total))), 1.0)
        values = ca.vertcat(*[ca.vec(v) for v in self.values])
        return ca.MX(sparsity, ca.mtimes(sum_up, values))


def _window_columns(ocp, piece, local_cols):
    """Global columns of a piece's local columns, copy by copy: (count, len)."""
    return (np.asarray(piece.knots)[:, None] * ocp.block
            + np.asarray(local_cols, int)[None, :])


def structured_derivatives(ocp, w, p, g, f) -> dict:
    """nlpsol options {'grad_f': ..., 'jac_g': ..., 'hess_lag': ...} of the mapped NLP
    (w, p, f, g), with g = [the blocks in order] and f the sum of the costs as
    planner.ocp.assembly.assemble_mapped wrote them."""
    params = ocp.parameter_symbols
    _, _, X, U, E, split = views(ocp, w, p)
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", g.numel())
    n = w.numel()
    jac, hess, grad = _Assembler((g.numel(), n)), _Assembler((n, n)), _Assembler((n, 1))
    # The whole-trajectory terms: SX derivatives on one SX copy of w and p.
    ws, ps = ca.SX.sym("w", n), ca.SX.sym("p", p.numel())
    _, _, Xs, Us, Es, split_s = views(ocp, ws, ps)
    plain_blocks = [(b, s) for b, s in zip(ocp.constraint_blocks, block_starts(ocp))
                    if b.mapped is None]
    out = plain_terms(ocp).call([Xs, Us, Es, *ocp.decision_symbols(ws), *split_s])
    g_plain = ca.vertcat(*[ca.vec(o) for o in out[:len(plain_blocks)]])
    f_plain = sum(out[len(plain_blocks):]) if len(out) > len(plain_blocks) else ca.SX(0)
    plain_rows = np.concatenate([np.arange(s, s + len(b.knots) * b.width)
                                 for b, s in plain_blocks]) if plain_blocks else np.zeros(0, int)
    lam_s, sigma_s = ca.SX.sym("lam", len(plain_rows)), ca.SX.sym("sigma")
    J = ca.jacobian(g_plain, ws)
    H = ca.triu(ca.hessian(sigma_s * f_plain + ca.dot(lam_s, g_plain), ws)[0])
    j_nz = ca.Function("terms_jac", [ws, ps], [_nonzeros(J)])(w, p)
    h_nz = ca.Function("terms_hess", [ws, ps, lam_s, sigma_s], [_nonzeros(H)])(
        w, p, lam_g[plain_rows.tolist()], lam_f)
    jr, jc = J.sparsity().get_triplet()
    jac.add(plain_rows[np.asarray(jr, int)], jc, j_nz)
    hr, hc = H.sparsity().get_triplet()
    hess.add(hr, hc, h_nz)
    G = ca.sparsify(ca.gradient(f_plain, ws))
    if G.nnz():
        gr, _ = G.sparsity().get_triplet()
        grad.add(gr, np.zeros(len(gr), int),
                 ca.Function("terms_grad", [ws, ps], [_nonzeros(G)])(w, p))
    for piece in pieces(ocp):
        _add_piece(ocp, piece, w, split, lam_f, lam_g, jac, hess, grad)
    # dense, as IPOPT takes it (and CasADi's own is)
    return {"grad_f": ca.Function("nlp_grad_f", [w, p], [f, ca.densify(grad.matrix())],
                                  ["x", "p"], ["f", "grad_f_x"]),
            "jac_g": ca.Function("nlp_jac_g", [w, p], [g, jac.matrix()],
                                 ["x", "p"], ["g", "jac_g_x"]),
            "hess_lag": ca.Function("nlp_hess_l", [w, p, lam_f, lam_g], [hess.matrix()],
                                    ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])}


def _add_piece(ocp, piece, w, split, lam_f, lam_g, jac, hess, grad):
    """A piece's Jacobian rows (its constraint outputs), its Hessian contribution
    (multipliers times its constraint outputs, plus lam_f dt weight times its costs) and
    its costs' gradient (dt weight times their Jacobian)."""
    f = piece.function
    zeta = ca.SX.sym("zeta", piece.width)
    params = list(ocp.parameter_symbols.values())     # the pieces' own inputs
    outputs = f.call([zeta, *params])
    Z = windows(ocp, w, piece)
    symbols, multipliers, lagrangian = [], [], 0
    for i, (where, o) in enumerate(zip(piece.rows, outputs)):
        weight = ca.SX.sym(f"lam{i}", o.numel())
        symbols.append(weight)
        lagrangian += ca.dot(weight, o)
        if i == piece.costs:
            weights = split[ocp.dt_index] * ca.DM(cost_weights(ocp)[:, piece.knots])
            multipliers.append(lam_f * weights)
            _add_cost_gradient(ocp, piece, zeta, params, weight, o, weights, Z, split, grad)
            continue
        start, width = where
        multipliers.append(ca.reshape(lam_g[start:start + width * piece.count], width,
                                      piece.count))
        Jl = ca.jacobian(o, zeta)
        jf = ca.Function(f.name() + f"_jac{i}", [zeta, *params], [_nonzeros(Jl)])
        values = map_of(jf, piece.count)(Z, *split)
        r, c = Jl.sparsity().get_triplet()
        rows = start + np.arange(piece.count)[:, None] * width + np.asarray(r)[None, :]
        jac.add(rows, _window_columns(ocp, piece, c), values)
    Hl = piece_hessian(ocp, piece, zeta, symbols, lagrangian)
    if not Hl.nnz():
        return
    hf = ca.Function(f.name() + "_hess", [zeta, *symbols, *params], [_nonzeros(Hl)],
                     {"cse": True})
    values = hf.map(hf.name() + "_map", "serial", piece.count,
                    list(range(1 + len(symbols), hf.n_in())), [])(Z, *multipliers, *split)
    r, c = Hl.sparsity().get_triplet()
    hess.add(_window_columns(ocp, piece, r), _window_columns(ocp, piece, c), values)


def piece_hessian(ocp, piece, zeta, symbols, lagrangian):
    """triu Hessian in zeta of a piece's Lagrangian (its outputs dotted with `symbols`):
    the midpoint's by its own chain rule, the others' through their outputs' declared
    intermediates (planner.ocp.intermediates; CasADi's plain SX Hessian if none)."""
    if piece.function.name() == "interval_dynamics" and ocp.transcription.uses_midpoint:
        return _midpoint_hessian(ocp, zeta, symbols[0])   # the defect is linear
    found = None
    if piece.expressions is not None:
        # the same outputs written afresh, through their declared intermediates
        with intermediates.collecting() as found:
            outer = sum(ca.dot(weight, o) for weight, o in zip(symbols, piece.expressions(zeta)))
    if not found:       # none declared: the plain Hessian, as before
        return ca.triu(ca.hessian(lagrangian, zeta)[0])
    return intermediates.chain_hessian(outer, zeta, found)


def _add_cost_gradient(ocp, piece, zeta, params, weight, o, weights, Z, split, grad):
    """weights . (a piece's cost outputs), differentiated in its window, mapped."""
    G = ca.sparsify(ca.gradient(ca.dot(weight, o), zeta))
    if not G.nnz():
        return
    gf = ca.Function(piece.function.name() + "_grad", [zeta, weight, *params], [_nonzeros(G)])
    values = map_of(gf, piece.count, 2)(Z, weights, *split)
    r, _ = G.sparsity().get_triplet()
    grad.add(_window_columns(ocp, piece, r), np.zeros((piece.count, len(r)), int), values)


def _midpoint_hessian(ocp, zeta, lam):
    """triu Hessian over an interval's window of lam . (midpoint residual), by the chain
    rule: the residual is differentiated twice in the midpoint's own variables y (state,
    acceleration, controls, wrench: as many as one knot's), which are linear in the
    window; J^T H_y J then costs far less than differentiating through y (measured on
    the muscle-driven problem: about half the instructions)."""
    b, nx, nxu, n = ocp.block, ocp.nx, ocp.nx + ocp.nu, ocp.nq
    x0, u0, e0 = zeta[:nx], zeta[nx:nxu], zeta[nxu:b]
    x1, u1, e1 = zeta[b:b + nx], zeta[b + nx:b + nxu], zeta[b + nxu:]
    y_of_zeta = ca.vertcat(defects.midpoint_state(ocp, x0, e0, x1, e1),
                           e0[ocp.extra_rows("a", midpoint=True)],
                           ocp.transcription.midpoint_control(u0, u1),
                           e0[ocp.extra_rows("w", midpoint=True)])
    y = ca.SX.sym("y", y_of_zeta.numel())
    with intermediates.collecting() as found:     # and through the muscles' geometry
        r = defects.residual(ocp, y[:n], y[n:2 * n], y[2 * n:3 * n],
                             y[3 * n:3 * n + ocp.nu], y[3 * n + ocp.nu:])
    H_y = intermediates.chain_hessian(ca.dot(lam, r), y, found, upper=False)
    J = ca.jacobian(y_of_zeta, zeta)
    return ca.triu(ca.substitute(ca.mtimes(J.T, ca.mtimes(H_y, J)), y, y_of_zeta))
