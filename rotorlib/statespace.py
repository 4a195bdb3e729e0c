"""First-order form of Eq 2.9: x' = A x + B u(t) + E n(t), Eq 2.16-2.19."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg

from .matrices import System

__all__ = ["StateSpace", "state_space", "state_space_stack"]


class StateSpace(NamedTuple):
    """The matrices of Eq 2.16 with the state x = (q, q') of Eq 2.17.

    ``A`` is (2n, 2n) (Eq 2.18), ``B`` is (2n, 1) for the white noise u(t) and ``E`` is (2n, 2)
    for the unbalance input n(t) (Eq 2.19).
    """

    A: np.ndarray
    B: np.ndarray
    E: np.ndarray


def state_space(system: System) -> StateSpace:
    """A, B, E of Eq 2.18-2.19 for a :class:`~rotorlib.matrices.System`.

    A = [[0, I], [-M^-1 Q, -M^-1 P]],  B = [[0], [M^-1 S]],  E = [[0], [M^-1 H]].

    M^-1 is applied by a Cholesky solve (M is symmetric positive definite), not by an explicit
    inverse.
    """
    if not isinstance(system, System):
        raise ValueError(f"system={system!r} is not allowed; need a rotorlib.System from assemble()")
    n = system.n
    factor = scipy.linalg.cho_factor(system.M)
    rhs = np.hstack([system.Q, system.P, system.S, system.H])
    sol = scipy.linalg.cho_solve(factor, rhs)
    MiQ, MiP = sol[:, :n], sol[:, n : 2 * n]
    MiS, MiH = sol[:, 2 * n : 2 * n + system.S.shape[1]], sol[:, 2 * n + system.S.shape[1] :]
    zeros = np.zeros((n, n))
    A = np.block([[zeros, np.eye(n)], [-MiQ, -MiP]])
    B = np.vstack([np.zeros_like(MiS), MiS])
    E = np.vstack([np.zeros_like(MiH), MiH])
    return StateSpace(A=A, B=B, E=E)


def state_space_stack(M, P, Q, S, H) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A, B, E of Eq 2.18-2.19 for a stack of systems (one batched solve with M).

    The batched counterpart of :func:`state_space`, for many systems of one size at once (the
    tests check that the two agree): A = [[0, I], [-M^-1 Q, -M^-1 P]], B = [[0], [M^-1 S]], E = [[0], [M^-1 H]].
    """
    M = np.asarray(M, float)
    C, n, _ = M.shape
    p = np.asarray(S).shape[2]
    sol = np.linalg.solve(M, np.concatenate([Q, P, S, H], axis=2))
    A = np.zeros((C, 2 * n, 2 * n))
    A[:, :n, n:] = np.eye(n)
    A[:, n:, :n] = -sol[:, :, :n]
    A[:, n:, n:] = -sol[:, :, n : 2 * n]
    B = np.concatenate([np.zeros((C, n, p)), sol[:, :, 2 * n : 2 * n + p]], axis=1)
    E = np.concatenate([np.zeros((C, n, sol.shape[2] - 2 * n - p)), sol[:, :, 2 * n + p :]], axis=1)
    return A, B, E
