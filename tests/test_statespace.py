"""State space of Eq 2.16-2.19 and the modes computed from it."""

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
from hypothesis import given, settings
from hypothesis import strategies as st

from rotorlib import Parameters, assemble, modes, state_space


def quadratic_eigenvalues(M, P, Q):
    """Eigenvalues of det(lambda^2 M + lambda P + Q) = 0 by the generalised eigenproblem of a
    different (symmetric-pencil) linearisation than Eq 2.18, without inverting M."""
    n = M.shape[0]
    Z, I = np.zeros((n, n)), np.eye(n)
    left = np.block([[Z, I], [-Q, -P]])
    right = np.block([[I, Z], [Z, M]])
    return scipy.linalg.eigvals(left, right)


def assert_same_spectrum(a, b, rtol):
    """Pair the two sets of eigenvalues by an optimal assignment, then compare."""
    rows, cols = scipy.optimize.linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    np.testing.assert_allclose(a[rows], b[cols], rtol=rtol)


def test_blocks_are_eq_2_18_and_2_19():
    s = assemble(Parameters(), 60.0)
    A, B, E = state_space(s)
    Minv = np.linalg.inv(s.M)
    np.testing.assert_allclose(A[:6, :6], 0)
    np.testing.assert_allclose(A[:6, 6:], np.eye(6))
    np.testing.assert_allclose(A[6:, :6], -Minv @ s.Q, rtol=1e-13)
    np.testing.assert_allclose(A[6:, 6:], -Minv @ s.P, rtol=1e-13)
    np.testing.assert_allclose(B, np.vstack([np.zeros((6, 1)), Minv @ s.S]), rtol=1e-13)
    np.testing.assert_allclose(E, np.vstack([np.zeros((6, 2)), Minv @ s.H]), rtol=1e-13)
    assert (A.shape, B.shape, E.shape) == ((12, 12), (12, 1), (12, 2))


@pytest.mark.parametrize("reading", ["pt-BR", "en"])
@pytest.mark.parametrize("speed", [0.0, 60.0, 600.0])
def test_eigenvalues_of_a_match_the_quadratic_eigenproblem(reading, speed):
    s = assemble(Parameters.for_reading(reading), speed)
    lam_a = np.linalg.eigvals(state_space(s).A)
    lam_q = quadratic_eigenvalues(s.M, s.P, s.Q)
    assert len(lam_a) == len(lam_q) == 12
    assert_same_spectrum(lam_a, lam_q, rtol=1e-9)


@settings(max_examples=40, deadline=None)
@given(k=st.floats(1.0, 1e6), c=st.floats(0.0, 1e3), m=st.floats(0.1, 100.0))
def test_uncoupled_bearing_pole_matches_the_single_dof_oscillator(k, c, m):
    # With a shaft of negligible stiffness the y1 row decouples: m1 y'' + c1 y' + k1 y = 0.
    p = Parameters(k1=k, c1=c, m1=m, d=1e-9)
    lam = np.linalg.eigvals(state_space(assemble(p, 0.0)).A)
    expected = np.roots([m, c, k])
    for root in expected:
        assert np.min(np.abs(lam - root)) <= 1e-7 * max(abs(root), 1.0)


def test_modes_damping_ratio_and_frequency_of_the_bearing_oscillator():
    p = Parameters(k1=1e4, c1=20.0, m1=2.0, d=1e-9)
    m = modes(assemble(p, 0.0))
    wn = np.sqrt(1e4 / 2.0)
    i = np.argmin(np.abs(m.natural_hz - wn / (2 * np.pi)))
    assert m.natural_hz[i] == pytest.approx(wn / (2 * np.pi), rel=1e-9)
    assert m.damping_ratio[i] == pytest.approx(20.0 / (2 * np.sqrt(1e4 * 2.0)), rel=1e-9)


def test_both_readings_at_60_rad_s_pt_br_has_overdamped_bearing_poles_en_is_lightly_damped():
    pt = modes(assemble(Parameters.for_reading("pt-BR"), 60.0))
    en = modes(assemble(Parameters.for_reading("en"), 60.0))
    assert np.sum(pt.damped_hz == 0) == 4  # two real pole pairs: the y1 and z1 journals
    oscillatory = pt.damping_ratio[pt.damped_hz > 0]
    assert len(oscillatory) == 4 and oscillatory.max() < 0.05
    assert len(en.eigenvalues) == 6 and en.damping_ratio.max() < 0.01


def test_state_space_refuses_something_else():
    with pytest.raises(ValueError, match="rotorlib.System"):
        state_space(np.eye(6))  # type: ignore[arg-type]
