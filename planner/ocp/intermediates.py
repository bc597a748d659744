"""Second derivatives through declared intermediates (issue 14 part 9): the chain rule

    d2/dz2 phi(z, Y(z)) = Phi_zz + Phi_zy J + J^T Phi_yz + J^T Phi_yy J
                          + d2/dz2 (c . Y(z)),   J = dY/dz,  c = dphi/dy held fixed,

for a piece whose expression depends on its variables z through a few heavy quantities
y = Y(z) (the muscles' path lengths and moment arms, the pull directions of the
segments that cross a joint, and the joint-reaction components the load terms use). CasADi's own SX Hessian of the flat expression pushes every Hessian direction
through the whole graph; here the outer part phi (few operations, many directions) and
the inner part (many operations, but one scalar c . Y) are differentiated apart, which
measured 2-3x fewer instructions on the muscle-driven knot (README, Speed).

A piece's writer marks such a quantity with `through(function, args)`: ordinarily the
function's outputs on the arguments, exactly as `function.call(args)`; inside
`collecting()` (planner.ocp.derivatives, when it writes a Hessian) a fresh symbol per
output, with its definition recorded, so that the expression the piece writes is phi(z, y).
"""
from __future__ import annotations

import contextlib

import casadi as ca

_collectors: list = []


class Collected:
    """The intermediates declared while collecting: their symbols and definitions (SX
    columns of the outputs' structural nonzeros), in declaration order; one entry per
    distinct call. A definition written by a Python writer may itself go through
    intermediates: those are collected in `inner` (the next level of the chain rule)."""

    def __init__(self):
        self.symbols, self.definitions, self._seen, self.inner = [], [], {}, None

    def __bool__(self) -> bool:
        return bool(self.symbols)

    def stand_in(self, function, args: list, name: str) -> list:
        # The same function on the same argument expressions is the same intermediate (the
        # load terms of one knot each ask for its reactions).
        key = (name, tuple(str(a) for a in args))
        if key not in self._seen:
            # An intermediate of an intermediate of the same level would leave J = dY/dz
            # without the dependence through its sibling (resolved() substitutes only the
            # inner level): a wrong Hessian, silently. Such a definition belongs one level
            # down (a Python writer's own `through` calls), so refuse it here.
            if self.symbols and ca.depends_on(ca.vertcat(*[ca.SX(a) for a in args]),
                                              ca.vertcat(*self.symbols)):
                raise ValueError(f"intermediate {name!r} is declared on another "
                                 "intermediate of the same level; declare it inside a "
                                 "Python writer (one level down) instead")
            if isinstance(function, ca.Function):
                outputs = function.call(args)
            else:
                self.inner = self.inner or Collected()
                _collectors.append(self.inner)
                try:
                    outputs = list(function(*args))
                finally:
                    _collectors.pop()
            # one symbol per structural nonzero (a moment arm of a joint the muscle does
            # not cross stays a structural zero, and so do the Hessian entries it spares)
            symbols = [ca.SX.sym(f"{name}_{i}", o.sparsity()) for i, o in enumerate(outputs)]
            self.symbols += [s.nz[:] for s in symbols]
            self.definitions += [o.nz[:] for o in outputs]
            self._seen[key] = symbols
        return list(self._seen[key])

    def vectors(self) -> tuple:
        """(y, Y): every symbol and every definition stacked (Y on z and the inner
        level's symbols)."""
        return ca.vertcat(*self.symbols), ca.vertcat(*self.definitions)

    def resolved(self):
        """Y on z alone (the inner levels substituted)."""
        _, Y = self.vectors()
        if self.inner:
            Y = ca.substitute(Y, self.inner.vectors()[0], self.inner.resolved())
        return Y


def through(function, args: list, name: str | None = None) -> list:
    """function.call(args) (a CasADi Function) or function(*args) (a Python writer of SX
    outputs, which may go through intermediates of its own; `name` it), or, while
    collecting, stand-in symbols for its outputs."""
    name = name or function.name()
    if _collectors:
        return _collectors[-1].stand_in(function, args, name)
    return function.call(args) if isinstance(function, ca.Function) else list(function(*args))


@contextlib.contextmanager
def collecting():
    """Within: `through` returns stand-in symbols, recorded in the Collected yielded."""
    found = Collected()
    _collectors.append(found)
    try:
        yield found
    finally:
        _collectors.pop()


def chain_hessian(phi, z, found: Collected, upper: bool = True):
    """Hessian in z (symbols) of phi(z, y) at y = Y(z), by the chain rule of the module
    (its upper triangle if `upper`); the plain SX Hessian when nothing was collected."""
    if not found:
        H = ca.hessian(phi, z)[0]
        return ca.triu(H) if upper else H
    y, Y = found.vectors()
    Y_z = found.resolved()
    n = z.numel()
    H = ca.hessian(phi, ca.vertcat(z, y))[0]
    H_zz, H_zy, H_yy = H[:n, :n], H[:n, n:], H[n:, n:]
    J = ca.jacobian(Y_z, z)
    # only the intermediates phi uses (the elbow's reaction when only the shoulder's load
    # is costed is not): the others' second derivatives are structurally absent
    c = ca.sparsify(ca.gradient(phi, y))
    used = sorted(set(c.sparsity().get_triplet()[0]))
    weights = ca.SX.sym("c", len(used))
    # c . Y: by the chain rule again through the definitions' own intermediates
    inner = ca.substitute(chain_hessian(ca.dot(weights, Y[used]), z, found.inner or Collected(),
                                        upper=False), weights, ca.densify(c)[used])
    cross = ca.mtimes(H_zy, J)
    total = H_zz + cross + cross.T + ca.mtimes(J.T, ca.mtimes(H_yy, J)) + inner
    total = ca.substitute(total, y, Y_z)
    return ca.triu(total) if upper else total
