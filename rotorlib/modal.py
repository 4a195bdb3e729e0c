"""Eigenvalues of the state matrix A (Eq 2.18): natural frequencies and damping ratios."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg

from .matrices import System
from .statespace import state_space

__all__ = ["Modes", "modes"]


class Modes(NamedTuple):
    """Modes of a system at one speed, sorted by natural frequency.

    For each eigenvalue lambda of A with Im(lambda) >= 0 (one of each complex-conjugate pair,
    and every real eigenvalue):

    ``eigenvalues``
        lambda [1/s].
    ``natural_hz``
        undamped natural frequency |lambda| / 2 pi [Hz].
    ``damped_hz``
        damped natural frequency Im(lambda) / 2 pi [Hz] (0 for a real, overdamped pole).
    ``damping_ratio``
        -Re(lambda) / |lambda| (1 for a real pole; the pair's true ratio > 1 is not defined
        pole by pole).
    ``shapes``
        (n, k) displacement part of the right eigenvectors, each scaled to unit largest entry.
    """

    eigenvalues: np.ndarray
    natural_hz: np.ndarray
    damped_hz: np.ndarray
    damping_ratio: np.ndarray
    shapes: np.ndarray


def modes(system: System) -> Modes:
    """Modes of ``system`` from the eigenvalues of A of Eq 2.18 (``scipy.linalg.eig``)."""
    A = state_space(system).A
    lam, vec = scipy.linalg.eig(A)
    keep = lam.imag >= -1e-9 * np.maximum(np.abs(lam), 1.0)
    lam, vec = lam[keep], vec[: system.n, keep]
    order = np.lexsort((lam.real, np.abs(lam)))
    lam, vec = lam[order], vec[:, order]
    big = vec[np.argmax(np.abs(vec), axis=0), np.arange(vec.shape[1])]
    shapes = vec / np.where(big == 0, 1.0, big)
    wn = np.abs(lam)
    return Modes(
        eigenvalues=lam,
        natural_hz=wn / (2 * np.pi),
        damped_hz=np.abs(lam.imag) / (2 * np.pi),
        damping_ratio=-lam.real / np.where(wn == 0, 1.0, wn),
        shapes=shapes,
    )
