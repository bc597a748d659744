"""Numbers in and out of the collocation NLP: its constraint blocks; the parameter vector
and constraint bounds packed for IPOPT; a solution's trajectory, costs, constraint values,
solver statistics and violated constraints (for the plan's self-check)."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Callable

import casadi as ca
import numpy as np

VIOLATION_TOLERANCE = 1e-6     # IPOPT's tolerance; smaller excesses are not reported


@dataclass
class ConstraintBlock:
    name: str
    knots: list            # knot index of each row group
    rows: Callable = field(repr=False)   # () -> the stacked rows (SX), `width` per knot
    width: int
    equality: bool = False     # always = 0 (the dynamics); others get bounds at solve time
    unit: str = ""             # of the expression, for violation reports
    # The dynamics' blocks: ('knot' | 'interval', output), the output of the per-knot or
    # per-interval function (planner.ocp.defects) that the mapped structure maps.
    mapped: tuple | None = None

    @cached_property
    def expr(self) -> ca.SX:
        """The stacked rows on the problem's X, U, E (written when first asked: the
        mapped structure never writes the dynamics out knot by knot)."""
        return self.rows()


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
    time_split_s: dict = field(default_factory=dict)   # where IPOPT's time went
    extra: np.ndarray = None   # (N+1, n_extra): accelerations and wrenches (implicit form)
    decisions: dict = field(default_factory=dict)   # name -> values of global decisions
    # (N+1, nx) IPOPT's multipliers of the state bounds (CasADi's lam_x: > 0 pushes on an
    # upper bound, < 0 on a lower one), e.g. whether a held start value is an optimum.
    state_multipliers: np.ndarray = None


def time_split(stats: dict, solve_s: float) -> dict:
    """IPOPT's wall time by NLP function; the rest is IPOPT itself (mostly the sparse
    linear solver)."""
    parts = {"hessian_s": "t_wall_nlp_hess_l", "constraint_jacobian_s": "t_wall_nlp_jac_g",
             "gradient_s": "t_wall_nlp_grad_f", "functions_s": ("t_wall_nlp_f", "t_wall_nlp_g")}
    split = {}
    for name, keys in parts.items():
        keys = keys if isinstance(keys, tuple) else (keys,)
        split[name] = float(sum(stats.get(k, 0.0) for k in keys))
    split["ipopt_internal_s"] = max(solve_s - sum(split.values()), 0.0)
    return split


def constraint_report(blocks: list, g, lbg, ubg) -> dict:
    """name -> (values, lower, upper bounds (knots x width), knots) of each constraint block."""
    report, offset = {}, 0
    for block in blocks:
        size = len(block.knots) * block.width
        shape = (len(block.knots), block.width)
        report[block.name] = (g[offset:offset + size].reshape(shape),
                              lbg[offset:offset + size].reshape(shape),
                              ubg[offset:offset + size].reshape(shape), block.knots)
        offset += size
    return report


def violations(blocks: list, solution: OcpSolution, dt: float, limit: int = 5) -> list:
    """The most violated constraints, each at its worst knot: (name, time s, amount,
    unit), worst first."""
    found = []
    units = {b.name: b.unit for b in blocks}
    for name, (values, low, high, knots) in solution.constraints.items():
        excess = np.maximum(np.maximum(low - values, values - high), 0.0).max(axis=1)
        worst = int(np.argmax(excess))
        if excess[worst] > VIOLATION_TOLERANCE:
            found.append((name, knots[worst] * dt, float(excess[worst]), units[name]))
    return sorted(found, key=lambda v: -v[2])[:limit]


def pack_parameters(declared: dict, values: dict) -> np.ndarray:
    """The parameter vector from name -> value, in declaration order, sizes checked."""
    missing = set(declared) - set(values)
    if missing:
        raise ValueError(f"parameters not given: {', '.join(sorted(missing))}")
    parts = []
    for name, sym in declared.items():
        value = np.atleast_1d(np.asarray(values[name], dtype=float)).ravel()
        if value.size != sym.numel():
            raise ValueError(f"parameter {name!r} needs {sym.numel()} values, got {value.size}")
        parts.append(value)
    return np.concatenate(parts)


def pack_constraint_bounds(blocks: list, bounds: dict):
    """(lbg, ubg) from name -> (low, high); equalities are 0."""
    lbg, ubg = [], []
    for block in blocks:
        size = len(block.knots) * block.width
        low, high = (0.0, 0.0) if block.equality else bounds[block.name]
        lbg.append(np.broadcast_to(np.asarray(low, float), size))
        ubg.append(np.broadcast_to(np.asarray(high, float), size))
    return np.concatenate(lbg), np.concatenate(ubg)
