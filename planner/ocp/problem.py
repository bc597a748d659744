"""A generic optimal-control problem on a Pinocchio model, transcribed by collocation.

Decision variables: the state x_k = (q_k, v_k) and torque u_k at the N+1 knots, and,
in the implicit form, the joint accelerations at the knots and interval midpoints.

Two forms of the same discretisation (so the same optimum):
* explicit: the rates come from forward dynamics (ABA) of (q, v, u) at knots and
  midpoints, as the study's scripts did;
* implicit (default): accelerations are variables, the collocation defects become
  linear, and inverse dynamics (RNEA) ties them to the torques. RNEA is much cheaper to
  differentiate than ABA, so the exact Hessian IPOPT needs is far cheaper to build and
  evaluate.

Everything that changes between runs is an NLP parameter (the model's numbers,
weights, time step, references) or a bound (boundary states, limits, constraint
ranges), so one built solver serves every subject and setting of a problem shape.

Problems add named cost terms and named path constraints (see planner.problems);
nothing here knows about arms or bars.
"""
from __future__ import annotations

import time

import casadi as ca
import numpy as np

from ..model.dynamics import SymbolicDynamics
from . import defects, numeric
from .assembly import assemble, knot_symbols
from .decisions import GlobalDecisions
from .derivatives import structured_derivatives
from .term import Term, TermError
from .solution import (ConstraintBlock, OcpSolution, constraint_report, pack_constraint_bounds, pack_parameters,
                       time_split, violations)
from .transcription import transcription

IPOPT_OPTIONS = {"ipopt.tol": 1e-6, "ipopt.max_iter": 3000, "ipopt.print_level": 0,
                 "ipopt.sb": "yes", "print_time": False,
                 "ipopt.hessian_approximation": "exact"}


DYNAMICS_FORMS = ("implicit", "explicit")


class OptimalControlProblem(GlobalDecisions):
    def __init__(self, dynamics: SymbolicDynamics, intervals: int, scheme: str = "hermite-simpson",
                 form: str = "implicit", max_iterations: int = 3000, wrench_size: int = 0,
                 wrench_torques=None, actuation=None, structure: str | None = None):
        """`wrench_size` > 0 adds contact-wrench variables at knots and midpoints (implicit
        form only); `wrench_torques(q, w, model)` gives the joint torques they exert, which
        enter inverse dynamics: RNEA(q, v, a) - wrench_torques = u.

        `actuation` (implicit form only; None: the controls are the joint torques) says
        what the controls are: its `size`, its `parameters` (planner.ocp.term.Parameter,
        filled like a term's) and `torques(q, v, u, p)`, the joint torques the controls
        make (p: its parameters' symbols and the 'model' vector), which replace u in
        inverse dynamics: a muscle-driven arm's R^T F(a, q, v) + reserve.

        `structure` (planner.ocp.assembly): 'inline' writes every knot out into one SX
        graph, 'mapped' maps per-knot functions; None: `default_structure`."""
        self.ipopt_options = dict(IPOPT_OPTIONS, **{"ipopt.max_iter": int(max_iterations)})
        self.structure = default_structure(actuation) if structure is None else structure
        self._sym = ca.SX.sym
        if intervals < 2:
            raise ValueError(f"need at least 2 intervals, got {intervals}")
        if form not in DYNAMICS_FORMS:
            raise ValueError(f"unknown dynamics form {form!r}; choose one of "
                             f"{', '.join(DYNAMICS_FORMS)}")
        if wrench_size and form != "implicit":
            raise ValueError("contact wrenches need the implicit dynamics form")
        if actuation is not None and form != "implicit":
            raise ValueError("an actuation other than joint torques needs the implicit form")
        self.actuation = actuation
        self._actuation_numeric = None
        self.form = form
        self.dynamics = dynamics
        self.nw, self._wrench_torques = wrench_size, wrench_torques
        self._wrench_torque_numeric = None
        self.transcription = transcription(scheme)
        self.N = intervals
        self.nq = dynamics.topology.nq
        self.nx = 2 * self.nq
        self.nu = self.nq if actuation is None else int(actuation.size)
        self._parameters: dict[str, ca.SX] = {}
        self._decisions: dict[str, ca.SX] = {}
        self._costs: dict[str, ca.SX] = {}     # None: an `integral` term (knot_costs)
        self.knot_costs: list = []            # (Term, its parameter symbols), in order
        self._constraints: list[ConstraintBlock] = []
        self.terms: list[Term] = []           # added with add_term, in order
        # The same dicts and list under public names, for planner.ocp.assembly.
        self.parameter_symbols, self.decision_syms = self._parameters, self._decisions
        self.costs, self.constraint_blocks = self._costs, self._constraints
        self.X = self._sym("x", self.nx, self.N + 1)
        self.U = self._sym("u", self.nu, self.N + 1)
        # Implicit form: accelerations at the knots, then at the midpoints of intervals
        # 0..N-1 (the last column of the midpoint block is unused and fixed at 0).
        self.n_extra = 0
        self._mid = 2 if self.transcription.uses_midpoint else 1
        if form == "implicit":
            self.n_extra = (self.nq + self.nw) * self._mid
        self.E = self._sym("a", self.n_extra, self.N + 1)
        self.model = self.parameter("model", dynamics.topology.n_parameters)
        self.dt = self.parameter("dt", 1)
        self._actuation_symbols = {} if actuation is None else {
            par.name: self.parameter(par.name, par.size_on(self)) for par in actuation.parameters}
        self._hand_cache: dict[int, ca.SX] = {}
        self._mid_states: dict[int, ca.SX] = {}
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

    def extra_rows(self, kind: str, midpoint: bool = False) -> slice:
        """Where the accelerations (kind 'a') or contact wrenches ('w') at a knot or its
        interval's midpoint sit in a column of E (implicit form): the column holds
        [a_knot, a_mid, w_knot, w_mid], or [a, w] without midpoints."""
        size, start = (self.nq, 0) if kind == "a" else (self.nw, self.nq * self._mid)
        start += size if midpoint else 0
        return slice(start, start + size)

    def acceleration(self, k, midpoint: bool = False):
        return self.E[self.extra_rows("a", midpoint), k]

    def wrench(self, k, midpoint: bool = False):
        return self.E[self.extra_rows("w", midpoint), k]

    def midpoint_state(self, k):
        """Hermite-Simpson midpoint state of interval k (implicit form)."""
        if k not in self._mid_states:
            self._mid_states[k] = defects.midpoint_state(self, self.X[:, k], self.E[:, k],
                                                         self.X[:, k + 1], self.E[:, k + 1])
        return self._mid_states[k]

    # --- what planner.ocp.assembly reads -------------------------------------------------
    @property
    def dt_index(self) -> int:
        return list(self._parameters).index("dt")

    def interval_dynamics_function(self):
        """The implicit form's interval function, or None in the explicit form (its
        defects stay expressions)."""
        if self.form != "implicit":
            return None
        return defects.interval_function(self, knot_symbols)

    def wrench_torques(self, q, w):
        return self._wrench_torques(q, w, self.model)

    def hand(self, k) -> ca.SX:
        if k not in self._hand_cache:
            self._hand_cache[k] = self.dynamics.hand_position(self.q(k), self.model)
        return self._hand_cache[k]

    def joint_position(self, k, joint: int) -> ca.SX:
        """World position of a joint's origin (chain index) at knot k."""
        return self.dynamics.joint_positions(self.q(k), self.model)[:, joint]

    def hand_at(self, q) -> ca.SX:
        return self.dynamics.hand_position(q, self.model)

    def joint_torques(self, q, v, u):
        """The joint torques of controls u at state (q, v): u itself, or the actuation's."""
        if self.actuation is None:
            return u
        return self.actuation.torques(q, v, u, {**self._actuation_symbols, "model": self.model})

    def state_derivative(self, x, u):
        q, v = x[:self.nq], x[self.nq:]
        return ca.vertcat(v, self.dynamics.forward_dynamics(q, v, u, self.model))

    # --- terms -------------------------------------------------------------------------
    def add_term(self, term: Term) -> None:
        """Declare a term's parameters, write its expression and keep it, so that the
        same list fills the numbers at solve time (term_numbers)."""
        if term.name in {t.name for t in self.terms}:
            raise TermError(f"term {term.name!r} added twice")
        symbols = {p.name: self._shared_parameter(p.name, p.size_on(self))
                   for p in term.parameters}
        if term.knot_cost is not None:
            self._costs[term.name] = None         # written at build (planner.ocp.assembly)
            self.knot_costs.append((term, symbols))
            self.terms.append(term)
            return
        expr = term.build(self, symbols)
        if term.kind == "cost":
            self.add_cost(term.name, expr)
        else:
            self.add_constraint(term.name, expr, equality=term.kind == "equality",
                                unit=term.unit)
        self.terms.append(term)

    def _shared_parameter(self, name: str, size: int) -> ca.SX:
        """A term's parameter: declared by the first term that names it, shared with the
        later ones (the bar's mass at knots and at midpoints)."""
        if name not in self._parameters:
            return self.parameter(name, size)
        if self._parameters[name].numel() != size:
            raise TermError(f"parameter {name!r} declared with {self._parameters[name].numel()} "
                            f"values, a term asks for {size}")
        return self._parameters[name]

    def term_numbers(self, context) -> tuple[dict, dict]:
        """(parameter values, constraint bounds) of this problem's terms, filled from the
        solve's `context`."""
        values = {p.name: p.fill(context) for t in self.terms for p in t.parameters}
        if self.actuation is not None:
            values.update({p.name: p.fill(context) for p in self.actuation.parameters})
        bounds = {t.name: t.bounds(context) for t in self.terms if t.kind == "constraint"}
        return values, bounds

    def add_cost(self, name: str, expr) -> None:
        self._costs[name] = expr

    def add_constraint(self, name: str, per_knot: dict, equality: bool = False,
                       unit: str = "") -> None:
        """A path constraint: knot index -> expression; unless it is an equality, its
        bounds are given at solve time."""
        knots = sorted(per_knot)
        exprs = [ca.vec(per_knot[k]) for k in knots]
        stacked = ca.vertcat(*exprs)
        self._constraints.append(ConstraintBlock(name, knots, lambda: stacked,
                                                 int(exprs[0].numel()), equality, unit))

    def _add_mapped_block(self, name, knots, width, source, unit):
        """A dynamics block (always = 0) made of a per-knot function's output."""
        self._constraints.append(ConstraintBlock(
            name, list(knots), lambda: defects.block_rows(self, knots, source), width, True,
            unit, mapped=source))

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
        if self.form == "explicit":
            self._add_explicit_defects()
        else:
            self._add_implicit_defects()

    def _add_explicit_defects(self):
        self.add_constraint("dynamics", defects.explicit_defects(self), equality=True,
                            unit="rad, rad/s")

    def _add_implicit_defects(self):
        """The dynamics' blocks: residuals at knots [and midpoints], then the defects
        (planner.ocp.defects writes one knot's and one interval's)."""
        n, N, knots, intervals = self.nq, self.N, range(self.N + 1), range(self.N)
        self._add_mapped_block("inverse dynamics at knots", knots, n, ("knot", 0), "N·m")
        mid = self.transcription.uses_midpoint
        if mid:
            self._add_mapped_block("inverse dynamics at midpoints", intervals, n,
                                   ("interval", 0), "N·m")
        self._add_mapped_block("dynamics", intervals, self.nx, ("interval", int(mid)),
                               "rad, rad/s")

    # --- build and solve ---------------------------------------------------------------
    def build(self):
        """Create the IPOPT solver over one decision vector w (knot-major, so the KKT
        matrix is banded) and one parameter vector p, in this problem's `structure`
        (planner.ocp.assembly)."""
        start = time.perf_counter()
        w, p, g, costs = assemble(self, self.structure)
        options = self.ipopt_options
        if self.structure == "mapped":
            options = dict(options, **structured_derivatives(self, w, p, g, sum(costs)))
        self._solver = ca.nlpsol("plan", "ipopt", {"x": w, "p": p, "f": sum(costs), "g": g},
                                 options)
        self._cost_function = ca.Function("cost_terms", [w, p], costs)
        self.build_s, self.compiled = time.perf_counter() - start, False
        return self

    def use_compiled(self, solver, cost_function, load_s: float) -> "OptimalControlProblem":
        """Use a solver compiled earlier for this exact problem (planner.ocp.solver_cache)
        instead of building one."""
        self._solver, self._cost_function = solver, cost_function
        self.build_s, self.compiled = load_s, True
        return self

    def built_functions(self) -> tuple:
        """(solver, cost-term function) of the in-process build, for compiling them
        (planner.ocp.solver_cache)."""
        if self._solver is None or self.compiled:
            raise RuntimeError("the NLP was not built in this process")
        return self._solver, self._cost_function

    @property
    def block(self) -> int:
        """Decision variables per knot: state, controls, extra variables."""
        return self.nx + self.nu + self.n_extra

    _block = block                 # the name planner.ocp.decisions uses

    def solve(self, parameters: dict, state_bounds, control_bounds, guess_x, guess_u,
              constraint_bounds: dict, guess_wrench=None, decisions=None) -> OcpSolution:
        """Bounds are (low, high) arrays shaped like the variables: (N+1, nx), (N+1, nu).

        constraint_bounds: name -> (low, high), scalars or arrays broadcast to the block.
        The dynamics are always equalities. In the implicit form the accelerations are
        guessed from the state and torque guess by forward dynamics, so both forms start
        from the same trajectory. `guess_wrench` ((N+1, nw) at the knots; 0 if not given)
        guesses the contact wrenches, whose torques then enter that forward dynamics.
        """
        if self._solver is None:
            self.build()
        p = pack_parameters(self._parameters, parameters)
        extra_low, extra_high = self._extra_bounds()
        lbx = self._pack_knots(state_bounds[0], control_bounds[0], extra_low)
        ubx = self._pack_knots(state_bounds[1], control_bounds[1], extra_high)
        guess_e = numeric.extra_guess(self, np.asarray(guess_x, float),
                                      np.asarray(guess_u, float), parameters, guess_wrench)
        x0 = np.clip(self._pack_knots(guess_x, guess_u, guess_e), lbx, ubx)
        lbx, ubx, x0 = map(np.concatenate, zip((lbx, ubx, x0), self.pack_decisions(decisions)))
        lbg, ubg = pack_constraint_bounds(self._constraints, constraint_bounds)
        start = time.perf_counter()
        result = self._solver(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        solve_s = time.perf_counter() - start
        stats = self._solver.stats()
        w = np.array(result["x"]).ravel()
        x, u = self._unpack_knots(w)
        costs = [float(c) for c in self._cost_function.call([w, p])]
        return OcpSolution(x, u, float(result["f"]), dict(zip(self._costs, costs)),
                           constraint_report(self._constraints, np.array(result["g"]).ravel(), lbg, ubg),
                           stats["return_status"], bool(stats["success"]),
                           int(stats["iter_count"]), solve_s, time_split(stats, solve_s),
                           self.knot_rows(w)[:, self.nx + self.nu:].copy(), self.decision_values(w),
                           self.knot_rows(np.array(result["lam_x"]).ravel())[:, :self.nx].copy())

    def wrench_values(self, solution: OcpSolution, midpoint: bool = False) -> np.ndarray:
        """(N+1, nw) contact-wrench variables of a solution at knots (or midpoints)."""
        return solution.extra[:, self.extra_rows("w", midpoint)]

    def _extra_bounds(self):
        return numeric.extra_bounds(self)

    def numeric_joint_torques(self, x, u, parameters) -> np.ndarray:
        """(knots, nq) joint torques of controls u (knots, nu) at states x, for numbers
        (`parameters` as given to solve)."""
        x, u = np.atleast_2d(x), np.atleast_2d(u)
        if self.actuation is None:
            return u
        if self._actuation_numeric is None:
            self._actuation_numeric = numeric.actuation_function(
                self.actuation, self.nq, self.nu, self.dynamics.topology.n_parameters,
                {name: sym.numel() for name, sym in self._actuation_symbols.items()})
        values = [np.asarray(parameters[name], float).ravel() for name in self._actuation_symbols]
        return np.array(self._actuation_numeric.map(len(x))(
            x[:, :self.nq].T, x[:, self.nq:].T, u.T, np.asarray(parameters["model"], float),
            *values)).T

    def wrench_torque_function(self) -> ca.Function:
        """(q, w, model) -> the joint torques of the contact wrenches, for numbers."""
        if self._wrench_torque_numeric is None:
            self._wrench_torque_numeric = numeric.wrench_function(
                self._wrench_torques, self.nq, self.nw, self.dynamics.topology.n_parameters)
        return self._wrench_torque_numeric

    def _pack_knots(self, x, u, e) -> np.ndarray:
        return np.hstack([np.asarray(x, float), np.asarray(u, float),
                          np.asarray(e, float)]).ravel()

    def _unpack_knots(self, w):
        rows = self.knot_rows(w)
        return rows[:, :self.nx].copy(), rows[:, self.nx:self.nx + self.nu].copy()

    def violations(self, solution: OcpSolution, dt: float, limit: int = 5) -> list:
        """The most violated constraints, each at its worst knot: (name, time s, amount,
        unit), worst first."""
        return violations(self._constraints, solution, dt, limit)


def default_structure(actuation) -> str:
    """'mapped' (planner.ocp.assembly): measured on the default problem it builds in
    0.7 s instead of 6 s and solves in the same time to the same plan; on a muscle-driven
    problem the inline graph needs minutes and ~8 GB to build (README, Speed)."""
    return "mapped"

