"""The two NLP structures (planner.ocp.assembly): the mapped one gives the inline one's
plan, and its assembled derivatives (planner.ocp.derivatives) are CasADi's own and match
finite differences (the muscle pieces' Hessians, through their intermediates, too)."""
import casadi as ca
import numpy as np
import pytest

from planner.inputs.settings import PlanSettings
from planner.inputs.subject import study_subject
from planner.model.arm import ArmModel
from planner.ocp import assembly, intermediates
from planner.ocp.derivatives import piece_hessian, structured_derivatives
from planner.ocp.problem import OptimalControlProblem
from planner.ocp.term import integral
from planner.problems import bench_terms
from planner.problems.kind import nlp_numbers
from planner.problems.one_arm import ONE_ARM

INTERVALS = 8


def _knot_terms(stride):
    """An `integral` cost on every `stride`-th knot: nonlinear in the knot's q, v, a."""
    def running(ocp, knot, p):
        return ca.sumsqr(knot.v * ca.sin(knot.q)) + 1e-3 * ca.sumsqr(knot.a) * ca.cos(knot.q[0])
    def weights(ocp):
        out = np.zeros(ocp.N + 1)
        out[::stride] = stride
        return out
    return [integral(f"knot cost {stride}", running, weights)]


def _problem(arm, structure, scheme="hermite-simpson", decision=False, knot_costs=()):
    ocp = OptimalControlProblem(arm.dynamics, INTERVALS, scheme, structure=structure)
    for term in bench_terms.one_arm_terms(ocp, arm.layout.planar) + list(knot_costs):
        ocp.add_term(term)
    if decision:         # a global decision variable coupled to every knot (ocp.decision)
        d = ocp.decision("d")
        ocp.add_cost("decision", (d - 1.0) ** 2 * ca.sumsqr(ocp.U[:, 1:]))
    return ocp.build()


def _solve(ocp, subject, arm, settings):
    ctx = ONE_ARM.context(subject, arm, settings)
    x, u, w = ONE_ARM.guess(ctx, None)
    values, bounds = nlp_numbers(ocp, ctx)
    return ocp.solve(values, *ONE_ARM.bounds(ctx), x, u, bounds, guess_wrench=w)


@pytest.fixture(scope="module")
def loaded_b():
    subject = study_subject(bar_load_kg=20.0)
    settings = PlanSettings(model="B", intervals=INTERVALS, refine=False)
    return subject, ArmModel.build(subject, "B", settings.inertia, settings.exercise), settings


@pytest.mark.parametrize("scheme, stride", [("hermite-simpson", 1), ("trapezoidal", 3)])
def test_mapped_nlp_gives_the_inline_plan(loaded_b, scheme, stride):
    subject, arm, settings = loaded_b
    settings = PlanSettings(model="B", intervals=INTERVALS, refine=False, scheme=scheme)
    extra = _knot_terms(stride)
    inline = _solve(_problem(arm, "inline", scheme, knot_costs=extra), subject, arm, settings)
    mapped = _solve(_problem(arm, "mapped", scheme, knot_costs=extra), subject, arm, settings)
    assert inline.success and mapped.success
    assert mapped.objective == pytest.approx(inline.objective, rel=1e-9)
    assert np.abs(mapped.x - inline.x).max() < 1e-6
    assert mapped.cost_terms.keys() == inline.cost_terms.keys()


def _random_args(f, rng):
    return [ca.DM(f.sparsity_in(i), rng.uniform(-1, 1, f.nnz_in(i))) for i in range(f.n_in())]


@pytest.mark.parametrize("stride", [1, 2])
def test_assembled_derivatives_are_casadis_own(loaded_b, stride):
    """jac_g and hess_lag of the mapped NLP against CasADi's own derivatives of the same
    MX graph, at random points: same sparsity, same numbers (a global decision and an
    `integral` cost on every knot, merged into the knot's function, or on every other
    knot, its own piece, included)."""
    _, arm, _ = loaded_b
    ocp = _problem(arm, "mapped", decision=True, knot_costs=_knot_terms(stride))
    w, p, g, costs = assembly.assemble(ocp, "mapped")
    own = ca.nlpsol("own", "ipopt", {"x": w, "p": p, "f": sum(costs), "g": g},
                    ocp.ipopt_options)
    mine = structured_derivatives(ocp, w, p, g, sum(costs))
    rng = np.random.default_rng(0)
    for name, key in (("nlp_hess_l", "hess_lag"), ("nlp_jac_g", "jac_g"), ("nlp_grad_f", "grad_f")):
        theirs, ours = own.get_function(name), mine[key]
        out = theirs.n_out() - 1
        assert theirs.sparsity_out(out) == ours.sparsity_out(out), name
        for _ in range(3):
            args = _random_args(theirs, rng)
            a, b = np.array(theirs(*args)[out] if out else theirs(*args)), \
                np.array(ours(*args)[out] if out else ours(*args))
            assert np.abs(a - b).max() <= 1e-9 * max(1.0, np.abs(a).max()), name


def test_per_knot_functions_match_finite_differences(loaded_b):
    """Each mapped piece's Jacobian (as the assembled jac_g uses it) against central
    differences of the piece itself."""
    subject, arm, settings = loaded_b
    ocp = _problem(arm, "mapped", knot_costs=_knot_terms(2))
    values, _ = nlp_numbers(ocp, ONE_ARM.context(subject, arm, settings))
    rng = np.random.default_rng(1)
    for piece, f, jac, value, params in _fd_check(ocp, values):
        _compare(f, jac, value, params, rng.uniform(-0.5, 0.5, piece.width))


def _compare(f, jac, value, params, z, h=1e-6):
    analytic = np.array(jac(z, *params))
    numeric = np.zeros_like(analytic)
    for i in range(len(z)):
        step = np.zeros(len(z))
        step[i] = h
        numeric[:, i] = (np.array(value(z + step, *params))
                         - np.array(value(z - step, *params))).ravel() / (2 * h)
    scale = max(1.0, np.abs(analytic).max())
    assert np.abs(analytic - numeric).max() < 1e-5 * scale, f.name()


def _fd_check(ocp, values):
    params = [np.atleast_1d(np.asarray(values[name], float)).ravel()
              for name in ocp.parameter_symbols]
    for piece in assembly.pieces(ocp):
        f = piece.function
        zeta = ca.SX.sym("zeta", piece.width)
        syms = [ca.SX.sym("p", f.sparsity_in(i)) for i in range(1, f.n_in())]
        out = ca.vertcat(*f.call([zeta, *syms]))
        jac = ca.Function("j", [zeta, *syms], [ca.jacobian(out, zeta)])
        value = ca.Function("v", [zeta, *syms], [out])
        yield piece, f, jac, value, params


def _small_muscle_problem():
    """The muscle-driven problem on 2 intervals (muscle torques in the residuals, the
    protected joint's loads in the integral costs) and its numbers."""
    from cli.files import read_subject
    from tests.conftest import EXAMPLES
    from planner.problems.muscle_arm import MUSCLE_ARM, actuation_of, present_load_terms
    from planner.problems import muscle_terms
    subject = read_subject(EXAMPLES / "loaded-shoulder-pain.yaml")
    settings = PlanSettings(model="C", actuation="muscle", intervals=2, refine=False)
    arm = ArmModel.build(subject, "C", settings.inertia, settings.exercise)
    ocp = OptimalControlProblem(arm.dynamics, 2, actuation=actuation_of(arm))
    weights = muscle_terms.plan_weights(subject, settings)
    for term in muscle_terms.load_terms(ocp.actuation, present_load_terms(weights)):
        ocp.add_term(term)
    values, _ = nlp_numbers(ocp, MUSCLE_ARM.context(subject, arm, settings))
    return arm, ocp, values


def _muscle_window(rng, arm, ocp, width):
    """A piece's window: a state inside the joint limits, activations in (0, 1)."""
    q_low, q_high, _, _ = arm.limits()
    knot = np.concatenate([rng.uniform(q_low + 0.2, q_high - 0.2), rng.uniform(-1, 1, ocp.nq),
                           rng.uniform(0.1, 0.9, ocp.nu), rng.uniform(-1, 1, ocp.n_extra)])
    return np.tile(knot, width // ocp.block)


def test_muscle_pieces_match_finite_differences():
    """The muscle-driven problem's per-knot functions: Jacobians against central
    differences."""
    arm, ocp, values = _small_muscle_problem()
    rng = np.random.default_rng(2)
    for piece, f, jac, value, params in _fd_check(ocp, values):
        _compare(f, jac, value, params, _muscle_window(rng, arm, ocp, piece.width))


def test_muscle_piece_hessians_match_finite_differences(monkeypatch):
    """The knot (residual with muscle torques, joint-load costs through the reactions) and
    the interval (midpoint residual through the torques), whose Hessians go through
    their intermediates (planner.ocp.intermediates): the derivatives' Hessian of each
    piece's Lagrangian against central differences of CasADi's own gradient of it."""
    # The chain rule must really be taken: with no intermediates collected the plain
    # Hessian is used, which would pass the comparison without testing the chain rule.
    chained = []
    chain_hessian = intermediates.chain_hessian

    def spy(phi, z, found, upper=True):
        chained.append(len(found.symbols))
        return chain_hessian(phi, z, found, upper)

    monkeypatch.setattr(intermediates, "chain_hessian", spy)
    arm, ocp, values = _small_muscle_problem()
    rng = np.random.default_rng(4)
    checked = set()
    for piece, f, _, _, params in _fd_check(ocp, values):
        zeta, syms = ca.SX.sym("zeta", piece.width), list(ocp.parameter_symbols.values())
        outs = f.call([zeta, *syms])
        lam = [ca.SX.sym(f"lam{i}", o.numel()) for i, o in enumerate(outs)]
        lagrangian = sum(ca.dot(m, o) for m, o in zip(lam, outs))
        H = piece_hessian(ocp, piece, zeta, lam, lagrangian)
        hess = ca.Function("h", [zeta, *lam, *syms], [ca.densify(H)])
        grad = ca.Function("g", [zeta, *lam, *syms], [ca.gradient(lagrangian, zeta)])
        multipliers = [rng.normal(size=m.numel()) for m in lam]
        z = _muscle_window(rng, arm, ocp, piece.width) + rng.uniform(-0.05, 0.05, piece.width)
        analytic = np.triu(np.array(hess(z, *multipliers, *params)))
        numeric = np.zeros_like(analytic)
        for i in range(piece.width):
            step = np.zeros(piece.width)
            step[i] = 1e-6
            numeric[:, i] = (np.array(grad(z + step, *multipliers, *params))
                             - np.array(grad(z - step, *multipliers, *params))).ravel() / 2e-6
        numeric = np.triu(0.5 * (numeric + numeric.T))
        scale = max(1.0, np.abs(analytic).max())
        assert 0 < np.abs(analytic).max() and np.abs(analytic - numeric).max() < 1e-5 * scale
        checked.add(f.name())
        assert chained and chained[0] > 0       # this piece's Hessian went through them
        chained.clear()
    assert checked == {"knot", "interval_dynamics"}
