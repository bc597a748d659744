"""Hessians through declared intermediates (planner.ocp.intermediates): the chain rule
gives CasADi's own Hessian of the flat expression, and on the muscle-driven problem's
pieces (muscle torques and joint reactions as intermediates) it matches central
differences of the pieces' own gradients at a random point."""
import casadi as ca
import numpy as np

from planner.inputs.settings import PlanSettings
from planner.model.arm import ArmModel
from planner.ocp import assembly, intermediates
from planner.ocp.derivatives import piece_hessian
from planner.ocp.problem import OptimalControlProblem
from planner.problems.kind import nlp_numbers


def _inner():
    x, k = ca.SX.sym("x", 3), ca.SX.sym("k")
    return ca.Function("inner", [x, k], [ca.vertcat(ca.sin(x[0] * x[1]) * k, ca.exp(x[2]) * x[0]),
                                         ca.cos(x[1] + x[2])])


def _writer(x, k):
    # an intermediate written in Python on intermediates of its own (the next level)
    y, s = intermediates.through(_inner(), [x, k])
    return [y * s, ca.sin(y[0]) + x[2] ** 2]


def _outer(z, k):
    # phi(z, Y(z)): z enters both directly and through the intermediates; the same call
    # twice is one intermediate
    y, s = intermediates.through(_inner(), [z[:3], k])
    y2, _ = intermediates.through(_inner(), [z[:3], k])
    w1, w2 = intermediates.through(_writer, [z[:3], k], "writer")
    return (y[0] ** 2 * z[3] + ca.sin(y[1] * s) + z[0] * z[3] ** 3 + y2[0] * y[1]
            + w1[0] * w2 * z[3] + ca.cos(w1[1]) * z[1])


def test_chain_rule_is_casadis_own_hessian():
    z, k = ca.SX.sym("z", 4), ca.SX.sym("k")
    flat = ca.hessian(_outer(z, k), z)[0]
    with intermediates.collecting() as found:
        phi = _outer(z, k)
    assert len(found.symbols) == 4          # y and s once, the writer's two
    assert len(found.inner.symbols) == 2    # the writer's own y and s
    chained = intermediates.chain_hessian(phi, z, found, upper=False)
    f = ca.Function("h", [z, k], [ca.densify(flat), ca.densify(chained)])
    rng = np.random.default_rng(3)
    for _ in range(3):
        a, b = f(rng.uniform(-1, 1, 4), rng.uniform(0.5, 2))
        assert np.abs(np.array(a) - np.array(b)).max() < 1e-12 * max(1, np.abs(a).max())
    # outside collecting, through is the plain call: no stand-in symbols
    plain = _outer(z, k)
    assert set(map(str, ca.symvar(plain))) == {"z_0", "z_1", "z_2", "z_3", "k"}


def test_muscle_piece_hessians_match_finite_differences():
    """The knot (residual with muscle torques, joint-load costs through the reactions) and
    the interval (midpoint residual through the torques): the derivatives' Hessian of
    each piece's Lagrangian against central differences of CasADi's own gradient of it."""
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
    params = [np.atleast_1d(np.asarray(values[name], float)).ravel()
              for name in ocp.parameter_symbols]
    q_low, q_high, _, _ = arm.limits()
    rng = np.random.default_rng(4)
    checked = set()
    for piece in assembly.pieces(ocp):
        f = piece.function
        zeta = ca.SX.sym("zeta", piece.width)
        outs = f.call([zeta, *ocp.parameter_symbols.values()])
        lam = [ca.SX.sym(f"lam{i}", o.numel()) for i, o in enumerate(outs)]
        lagrangian = sum(ca.dot(m, o) for m, o in zip(lam, outs))
        H = piece_hessian(ocp, piece, zeta, lam, lagrangian)
        hess = ca.Function("h", [zeta, *lam, *ocp.parameter_symbols.values()], [ca.densify(H)])
        grad = ca.Function("g", [zeta, *lam, *ocp.parameter_symbols.values()],
                           [ca.gradient(lagrangian, zeta)])
        knot = np.concatenate([rng.uniform(q_low + 0.2, q_high - 0.2), rng.uniform(-1, 1, ocp.nq),
                               rng.uniform(0.1, 0.9, ocp.nu), rng.uniform(-1, 1, ocp.n_extra)])
        z = np.tile(knot, piece.width // ocp.block) + rng.uniform(-0.05, 0.05, piece.width)
        m = [rng.normal(size=s.numel()) for s in lam]
        analytic = np.triu(np.array(hess(z, *m, *params)))
        numeric, h = np.zeros_like(analytic), 1e-6
        for i in range(piece.width):
            step = np.zeros(piece.width)
            step[i] = h
            numeric[:, i] = (np.array(grad(z + step, *m, *params))
                             - np.array(grad(z - step, *m, *params))).ravel() / (2 * h)
        numeric = np.triu(0.5 * (numeric + numeric.T))
        scale = max(1.0, np.abs(analytic).max())
        assert np.abs(analytic - numeric).max() < 1e-5 * scale, f.name()
        assert np.abs(analytic).max() > 0, f.name()
        checked.add(f.name())
    assert checked == {"knot", "interval_dynamics"}
