"""The plain `qp` solver's shortcuts give the QP's own solution: the box-first backend's step on the
last active bounds (a KKT-checked Cholesky solve instead of daqp) and the fused update."""

from pathlib import Path

import numpy as np
import pytest

from qpgait.ik import load_task_stack, make_solver
from qpgait.ik.fastpath import inside as _inside
from qpgait.ik.qp import BoxFirstBackend, DaqpBackend
from tests.conftest import robot_by_name
from tests.test_ik import march_with_daqp, shifted_targets


def _box_qp(rng, n=12, m=9):
    A = rng.standard_normal((m, n))
    H = A.T @ A + 1e-3 * np.eye(n)
    g = rng.standard_normal(n)
    lb, ub = -0.1 * rng.uniform(0.5, 1.5, n), 0.1 * rng.uniform(0.5, 1.5, n)
    return H, g, lb, ub


class _Problem:
    """The fields of an IKProblem that BoxFirstBackend reads."""

    def __init__(self, H, g, lb, ub):
        self.H, self.g, self.lb, self.ub = H, g, lb, ub
        self.J_eq = np.zeros((0, H.shape[0]))
        self.e_eq = np.zeros(0)
        self.slices, self.hard = {}, ()

    def hessian(self):
        return self.H.copy(), self.g.copy()


def _daqp(H, g, lb, ub):
    return DaqpBackend().solve(_Problem(H, g, lb, ub), H.copy(), g.copy())


@pytest.mark.parametrize("seed", range(20))
def test_active_set_step_is_the_qp_solution_or_declines(seed):
    """On the last solution's active bounds, the step equals daqp's solution of the new QP (to
    round-off), or returns None when those bounds are not the new QP's active set (KKT fails)."""
    rng = np.random.default_rng(seed)
    H, g, lb, ub = _box_qp(rng)
    box = BoxFirstBackend(DaqpBackend())
    x0 = box.solve_from(_Problem(H, g, lb, ub), H.copy(), g.copy())
    assert box._active is not None  # these QPs have active bounds
    # the same QP, then nearby and far-away ones: the active set stays or changes
    for scale in (0.0, 1e-3, 1e-2, 0.3, 3.0):
        g2 = g + scale * rng.standard_normal(g.size)
        x = box.solve_on_active_set(H, -g2, lb, ub)
        ref = _daqp(H, g2, lb, ub)
        if scale == 0.0:
            assert x is not None
            np.testing.assert_allclose(x, x0, atol=1e-12)
        if x is not None:
            np.testing.assert_allclose(x, ref, atol=1e-9)
            assert np.all(x >= lb) and np.all(x <= ub)
        else:  # declined: the active set changed
            lo, hi = ref == lb, ref == ub
            assert not (np.array_equal(lo, box._active[0]) and np.array_equal(np.flatnonzero(lo | hi),
                                                                              box._active[1]))  # fmt: skip


def test_active_set_step_with_one_bound_and_with_pinned_variables():
    """One active bound (the scalar path) and lb = ub (either multiplier sign is optimal)."""
    rng = np.random.default_rng(7)
    n = 10
    A = rng.standard_normal((8, n))
    H = 0.01 * A.T @ A + np.eye(n)  # weakly coupled: only the variable pushed out gets fixed
    x_u = rng.uniform(-0.05, 0.05, n)
    x_u[3] = 0.5  # only variable 3 leaves the box
    g = -H @ x_u
    lb, ub = -np.ones(n) * 0.2, np.ones(n) * 0.2
    box = BoxFirstBackend(DaqpBackend())
    x = box.solve_from(_Problem(H, g, lb, ub), H.copy(), g.copy())
    assert box._active is not None and box._active[1].tolist() == [3]
    x1 = box.solve_on_active_set(H, -g, lb, ub)
    np.testing.assert_allclose(x1, x, atol=1e-12)
    assert x1[3] == ub[3]
    # pin two variables (lb = ub): they are fixed whatever the sign of their multipliers
    lb2, ub2 = lb.copy(), ub.copy()
    lb2[[1, 5]] = ub2[[1, 5]] = [0.01, -0.02]
    x2 = box.solve_from(_Problem(H, g, lb2, ub2), H.copy(), g.copy())
    assert set(box._active[1].tolist()) >= {1, 5}
    x3 = box.solve_on_active_set(H, -g, lb2, ub2)
    np.testing.assert_allclose(x3, x2, atol=1e-10)
    assert x3[1] == 0.01 and x3[5] == -0.02


def test_active_set_step_declines_non_finite_input():
    rng = np.random.default_rng(3)
    H, g, lb, ub = _box_qp(rng)
    box = BoxFirstBackend(DaqpBackend())
    box.solve_from(_Problem(H, g, lb, ub), H.copy(), g.copy())
    assert box.solve_on_active_set(H, np.full_like(g, np.nan), lb, ub) is None


def test_inside_matches_the_elementwise_test():
    rng = np.random.default_rng(0)
    lo, hi = -np.ones(7), np.ones(7)
    ones = np.ones(7, dtype=bool).tobytes()
    for q in (rng.uniform(-1, 1, 7), np.r_[rng.uniform(-1, 1, 6), 1.0], np.r_[1.5, np.zeros(6)],
              np.r_[np.zeros(6), -1.0 - 1e-16], np.r_[np.nan, np.zeros(6)]):  # fmt: skip
        assert _inside(q, lo, hi, ones) == bool(np.all(q >= lo) and np.all(q <= hi))


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_plain_qp_with_bounds_active_for_many_updates_equals_daqp(name):
    """Far targets keep bounds active update after update: plain `qp` takes the active-set step
    (no daqp call) and still gives daqp's solution."""
    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    s = robot.leg_length / 0.281
    tg = shifted_targets(robot, dx=0.3 * s, dcom=0.1 * s)
    step = march_with_daqp(robot, stack, tg, 12).step
    # (with equality rows, as Talos's stack has here, the QP goes to daqp; else the active-set step)
    assert step.active_set_solves + step.fallback_solves > 0
    if name == "paper24":
        assert step.active_set_solves > 0


def test_a_bound_that_becomes_active_is_solved_without_daqp():
    """Talos's head pitch meets its limit in the chapter's walk: where the free step crosses a
    bound, plain `qp` fixes the bounds it crosses and corrects the active set (each candidate
    checked against the KKT conditions) instead of calling daqp — same walk as daqp's."""
    from qpgait.report.cli import load_setup
    from qpgait.walk import walk

    scenario = Path(__file__).resolve().parents[1] / "scenarios" / "talos_walk.yaml"
    setup = load_setup(scenario, max_steps=3, chapter=True)
    results = {}
    for name in ("qp", "qp:daqp"):
        ik = make_solver(name, setup.robot, setup.stack, {})
        results[name] = (walk(setup.plan, ik, setup.robot, stack=setup.stack, settings=setup.settings), ik)
    (res, ik), (ref, _) = results["qp"], results["qp:daqp"]
    assert res.summary()["iterations_total"] == ref.summary()["iterations_total"]
    step = ik.step
    assert step.active_set_solves > 0 and step.fallback_solves == 0
    worst = max(float(np.abs(a.q - b.q).max()) for a, b in zip(res.knots, ref.knots))
    assert worst < 1e-6
