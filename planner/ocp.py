"""A generic optimal-control problem on a Pinocchio model, transcribed by collocation.

Decision variables: the state x_k = (q_k, v_k) and torque u_k at the N+1 knots.
Everything that changes between runs is an NLP parameter (the model's numbers,
weights, time step, references) or a bound (boundary states, limits, constraint
ranges), so one built solver serves every subject and setting of a problem shape.

Exercises add named cost terms and named path constraints (see planner.bench);
nothing here knows about arms or bars.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .dynamics import SymbolicDynamics
from .transcription import transcription

IPOPT_OPTIONS = {"ipopt.tol": 1e-6, "ipopt.max_iter": 3000, "ipopt.print_level": 0,
                 "ipopt.sb": "yes", "print_time": False,
                 "ipopt.hessian_approximation": "exact"}


@dataclass
class ConstraintBlock:
    name: str
    knots: list            # knot index of each row group
    expr: ca.SX            # stacked rows, `width` per knot
    width: int


@dataclass
class OcpSolution:
    x: np.ndarray              # (N+1, nx) states at the knots
    u: np.ndarray              # (N+1, nu) controls at the knots
    objective: float
    cost_terms: dict
    constraints: dict          # name -> (values (len(knots), width), lb, ub, knots)
    status: str
    success: bool
    iterations: int
    solve_s: float


class OptimalControlProblem:
    def __init__(self, dynamics: SymbolicDynamics, intervals: int, scheme: str = "hermite-simpson",
                 symbolic: str = "SX"):
        self._sym = {"SX": ca.SX.sym, "MX": ca.MX.sym}[symbolic]
        if intervals < 2:
            raise ValueError(f"need at least 2 intervals, got {intervals}")
        self.dynamics = dynamics
        self.transcription = transcription(scheme)
        self.N = intervals
        self.nq = dynamics.topology.nq
        self.nx = 2 * self.nq
        self._parameters: dict[str, ca.SX] = {}
        self._costs: dict[str, ca.SX] = {}
        self._constraints: list[ConstraintBlock] = []
        self.X = self._sym("x", self.nx, self.N + 1)
        self.U = self._sym("u", self.nq, self.N + 1)
        self.model = self.parameter("model", dynamics.topology.n_parameters)
        self.dt = self.parameter("dt", 1)
        self._hand_cache: dict[int, ca.SX] = {}
        self._solver = None
        self._add_dynamics_defects()

    # --- symbols -----------------------------------------------------------------------
    def parameter(self, name: str, size: int) -> ca.SX:
        if name in self._parameters:
            raise ValueError(f"parameter {name!r} declared twice")
        self._parameters[name] = self._sym(name, size)
        return self._parameters[name]

    def q(self, k):
        return self.X[:self.nq, k]

    def v(self, k):
        return self.X[self.nq:, k]

    def u(self, k):
        return self.U[:, k]

    def hand(self, k) -> ca.SX:
        if k not in self._hand_cache:
            self._hand_cache[k] = self.dynamics.hand_position(self.q(k), self.model)
        return self._hand_cache[k]

    def hand_at(self, q) -> ca.SX:
        return self.dynamics.hand_position(q, self.model)

    def state_derivative(self, x, u):
        q, v = x[:self.nq], x[self.nq:]
        return ca.vertcat(v, self.dynamics.forward_dynamics(q, v, u, self.model))

    # --- terms -------------------------------------------------------------------------
    def add_cost(self, name: str, expr) -> None:
        self._costs[name] = expr

    def add_constraint(self, name: str, per_knot: dict) -> None:
        """A path constraint: knot index -> expression; its bounds are given at solve time."""
        knots = sorted(per_knot)
        exprs = [ca.vec(per_knot[k]) for k in knots]
        self._constraints.append(ConstraintBlock(name, knots, ca.vertcat(*exprs),
                                                 int(exprs[0].numel())))

    def integrate_control_cost(self, running) -> ca.SX:
        """Quadrature over all intervals of running(u), with the transcription's own rule
        (Simpson for Hermite-Simpson, using the midpoint control)."""
        tr, total = self.transcription, 0
        for k in range(self.N):
            u0, u1 = self.u(k), self.u(k + 1)
            lm = running(tr.midpoint_control(u0, u1)) if tr.uses_midpoint else 0
            total += tr.integrate(running(u0), running(u1), lm, self.dt)
        return total

    def _add_dynamics_defects(self):
        f = [self.state_derivative(self.X[:, k], self.U[:, k]) for k in range(self.N + 1)]
        defects = {k: self.transcription.defect(self.state_derivative, self.X[:, k],
                                                self.X[:, k + 1], self.U[:, k], self.U[:, k + 1],
                                                self.dt, f[k], f[k + 1])
                   for k in range(self.N)}
        self.add_constraint("dynamics", defects)

    # --- build and solve ---------------------------------------------------------------
    def build(self):
        """Create the IPOPT solver over one decision vector w (knot-major, so the KKT
        matrix is banded) and one parameter vector p.

        Terms were written on separate symbols X, U and named parameters; wrapping them
        in a function and calling it on slices of w and p makes that valid for both SX
        (where the call is inlined) and MX.
        """
        start = time.perf_counter()
        names = list(self._parameters)
        sizes = [self._parameters[n].numel() for n in names]
        terms = ca.Function("terms", [self.X, self.U, *self._parameters.values()],
                            [ca.vertcat(*[b.expr for b in self._constraints]),
                             *self._costs.values()])
        w = self._sym("w", (self.nx + self.nq) * (self.N + 1))
        p = self._sym("p", sum(sizes))
        knots = ca.reshape(w, self.nx + self.nq, self.N + 1)
        split = ca.vertsplit(p, list(np.cumsum([0] + sizes)))
        g, *costs = terms(knots[:self.nx, :], knots[self.nx:, :], *split)
        self._solver = ca.nlpsol("plan", "ipopt", {"x": w, "p": p, "f": sum(costs), "g": g},
                                 IPOPT_OPTIONS)
        self._cost_function = ca.Function("cost_terms", [w, p], costs)
        self.build_s = time.perf_counter() - start
        return self

    def constraint_names(self):
        return [block.name for block in self._constraints]

    def solve(self, parameters: dict, state_bounds, control_bounds, guess_x, guess_u,
              constraint_bounds: dict) -> OcpSolution:
        """Bounds are (low, high) arrays shaped like the variables: (N+1, nx), (N+1, nu).

        constraint_bounds: name -> (low, high), scalars or arrays broadcast to the block.
        The dynamics defects are always equalities.
        """
        if self._solver is None:
            self.build()
        p = self._pack_parameters(parameters)
        lbx = self._pack_knots(state_bounds[0], control_bounds[0])
        ubx = self._pack_knots(state_bounds[1], control_bounds[1])
        x0 = np.clip(self._pack_knots(guess_x, guess_u), lbx, ubx)
        lbg, ubg = self._pack_constraint_bounds(constraint_bounds)
        start = time.perf_counter()
        result = self._solver(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        solve_s = time.perf_counter() - start
        stats = self._solver.stats()
        w = np.array(result["x"]).ravel()
        x, u = self._unpack_knots(w)
        costs = [float(c) for c in self._cost_function.call([w, p])]
        return OcpSolution(x, u, float(result["f"]), dict(zip(self._costs, costs)),
                           self._constraint_report(np.array(result["g"]).ravel(), lbg, ubg),
                           stats["return_status"], bool(stats["success"]),
                           int(stats["iter_count"]), solve_s)

    def _pack_parameters(self, values: dict) -> np.ndarray:
        missing = set(self._parameters) - set(values)
        if missing:
            raise ValueError(f"parameters not given: {', '.join(sorted(missing))}")
        parts = []
        for name, sym in self._parameters.items():
            value = np.atleast_1d(np.asarray(values[name], dtype=float)).ravel()
            if value.size != sym.numel():
                raise ValueError(f"parameter {name!r} needs {sym.numel()} values, got {value.size}")
            parts.append(value)
        return np.concatenate(parts)

    def _pack_knots(self, x, u) -> np.ndarray:
        return np.hstack([np.asarray(x, float), np.asarray(u, float)]).ravel()

    def _unpack_knots(self, w):
        rows = w.reshape(self.N + 1, self.nx + self.nq)
        return rows[:, :self.nx].copy(), rows[:, self.nx:].copy()

    def _pack_constraint_bounds(self, bounds: dict):
        lbg, ubg = [], []
        for block in self._constraints:
            size = len(block.knots) * block.width
            low, high = (0.0, 0.0) if block.name == "dynamics" else bounds[block.name]
            lbg.append(np.broadcast_to(np.asarray(low, float), size))
            ubg.append(np.broadcast_to(np.asarray(high, float), size))
        return np.concatenate(lbg), np.concatenate(ubg)

    def _constraint_report(self, g, lbg, ubg) -> dict:
        report, offset = {}, 0
        for block in self._constraints:
            size = len(block.knots) * block.width
            shape = (len(block.knots), block.width)
            report[block.name] = (g[offset:offset + size].reshape(shape),
                                  lbg[offset:offset + size].reshape(shape),
                                  ubg[offset:offset + size].reshape(shape), block.knots)
            offset += size
        return report
