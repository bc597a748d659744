"""Hessians through declared intermediates (planner.ocp.intermediates): the chain rule,
over two levels, gives CasADi's own Hessian of the flat expression (the muscle pieces'
Hessians are checked against finite differences in tests/test_assembly.py)."""
import casadi as ca
import numpy as np

from planner.ocp import intermediates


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


def test_an_intermediate_on_a_sibling_intermediate_is_refused():
    # J = dY/dz would miss the dependence through the sibling's symbol: a wrong Hessian
    # without an error, so through() must refuse it
    z, k = ca.SX.sym("z", 3), ca.SX.sym("k")
    with intermediates.collecting():
        y, s = intermediates.through(_inner(), [z, k])
        try:
            intermediates.through(_inner(), [ca.vertcat(y[0], z[1], z[2]), k], "again")
        except ValueError as error:
            assert "same level" in str(error)
        else:
            raise AssertionError("an intermediate on a sibling intermediate was accepted")
