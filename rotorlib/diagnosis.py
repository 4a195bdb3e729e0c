"""Model-based fault detection, isolation and sizing (issue 12), and what the probes can see.

Given one steady record per speed condition, :func:`diagnose` says whether the machine is faulty
(a generalised likelihood-ratio test whose threshold follows from ``false_alarm``), which fault of
Table 2.3 explains the records (``rotorlib.FAULTS``, or ``"unknown"`` when no single fault does),
and its severity s (the s of :func:`rotorlib.apply_fault`) with a 95 % profile-likelihood interval.
:func:`fisher_information`, :func:`cramer_rao` and :func:`detectable_severity` say what the same
statistic can do with the same records.

Data model (per speed k, Omega_k = 2 pi f_k; probes = the rows ``dofs`` of q)
--------------------------------------------------------------------------
    q(t_n) = Re(mu_k e^{i Omega_k t_n}) + y_n + v_n,

* ``mu_k`` is the unbalance steady state of :func:`rotorlib.response.unbalance_response` at the
  probes (the phase convention of :func:`rotorlib.simulate`, t = 0 at the keyphasor);
* ``y_n`` is the stationary response to the scalar noise force of Eq 2.9 (S u), sampled: the output
  rows of x_{n+1} = Phi x_n + w_n (:mod:`rotorlib.discretise`), with Cov w_n = a Gamma_u Gamma_u^T
  for ``noise_model="zoh"`` (Simulink's band-limited white noise, held over each sample, variance
  a = W fs: the default of :func:`rotorlib.simulate`) or a Q_d / fs with Van Loan's Q_d for
  ``noise_model="continuous"`` (ideal white noise of intensity W = a / fs);
* ``v_n`` is independent white measurement noise of variance D_p per probe.
W (hence a) and D are unknown nuisance parameters, estimated under every hypothesis.

Statistics of one machine
-------------------------
Each record is multiplied by the periodic Hann window w and transformed (``numpy.fft.rfft``), the
bins scaled by 1/sqrt(sum w^2).  The 1x line must fall on a bin m_k (an integer number of turns in
the record; ValueError otherwise): there y_k = mu_k (sum w / 2) / sqrt(sum w^2) + noise.  Hann
leaks the line into bins m +- 1 only; bins m +- 2 share its noise; the *local bins* are the
``local_bins`` / K bins nearest to m_k beyond those (|j - m_k| >= 3), at every speed.

The noise covariance of every bin is computed *exactly* for the finite windowed record, not from
the spectral density at the bin's centre: with R(tau) = C Phi^tau P C^T (P the stationary state
covariance, ``scipy.linalg.solve_discrete_lyapunov``) and the window's lag weights
rho(tau) = sum_n w_n w_{n+tau},

    E[y_j y_j^H] = a M_j + D,   M_j = (A_j + A_j^H - rho(0) R(0)) / sum w^2,
    A_j = sum_{tau=0}^{N-1} rho(tau) R(tau) e^{-2 pi i j tau / N}     (one FFT over tau).

*Why exact*: one force drives every probe, so the spectral density a g g^H is rank one; without
probe noise the p - 1 other directions of a bin carry only the finite-record structure (the change
of g across the window's kernel), orders of magnitude below the main one.  The 1x lines' information
lies mostly in those directions, so a likelihood that models them approximately (a floor, a
rank-one model plus a nugget: this module's first version) is not calibrated; the exact M_j has them
right whatever the probe noise (tests/test_diagnosis.py checks it against 3000 simulated records).

*Which directions are trusted*: the lag sum cancels from the size of R(0) down to the bin's power,
so far above the resonances (200 Hz here) rounding leaves the weak directions unknown below ~1e-7
of the main one (``window_covariances(return_error=True)`` bounds it; P is refined in extended
precision).  The directions of a bin are the probes' *innovations*, the probes taken quietest
first (each probe's part not predicted by the quieter ones); one enters a likelihood only if its
variance is at least ``MODEL_RANGE`` (1e-6) of its own probe's variance and 100 times the rounding
bound; the others are left out (the projected data and covariance keep the shape p, padded).
Judged against the bin's strongest direction instead (the disk's motion), a bearing probe's weak
directions were lost when the disk probes were added: all four probes saw k1, k2, c1, c2 9-50 times
worse than y1, z1 alone.  Now a set trusts every direction its quieter probes trust (not every
subset's: y1, y2 alone sees k1 a little better than all four).  ``MODEL_RANGE`` is also
how far the model is trusted: a model error of that relative size is not noise.  The covariances
are interpolated in s through their Cholesky factors (cubic splines in u = -log(1 - s) of tables
built once by :class:`Diagnoser`), which keeps them positive definite.

Likelihood (complex Gaussian; per hypothesis theta = (fault, s))
---------------------------------------------------------------
* The 1x bins, y_k ~ CN(m_k(theta), a M_k(theta) + D) in the trusted directions of the healthy
  fit's covariance (the same projection for every hypothesis, so their likelihoods compare):
  l_1x(theta; a, D) = -sum_k [log det Sigma_k + e_k^H Sigma_k^{-1} e_k], e_k = y_k - m_k; each
  hypothesis' Sigma_k gets a nugget of 1e-2 ``MODEL_RANGE`` of its trace.  The matrices are affine
  in the faulted parameter (k, c and e enter linearly), so m_k(s) = C (Z0 + s dZ)^{-1} (h0 + s dh)
  exactly, evaluated as partial fractions in s (checked at build time; a spline of a table otherwise).
* The nuisance (a, D) under hypothesis theta comes from the local bins: in the eigenbasis of each
  bin's M_j(theta) the powers |v^H y_j|^2 have means a lambda + sum_q D_q |v_q|^2 exactly (lambda
  below the rounding bound counted as 0, so D fills those directions); the exponential
  quasi-likelihood of the powers is maximised by iteratively reweighted non-negative least squares,
  then Fisher scoring on (log a, log D) from there and from the given start, the better kept (it is
  not concave in D).  D >= ``D_FLOOR`` times the median local power of its probe, a numerical
  floor only.  The local bins are nearly independent of the 1x bins (Hann bins three apart are
  uncorrelated for white noise), so the nuisance is a plug-in estimate; the 1x bins carry the fault.

Detection, isolation, sizing, "unknown"
---------------------------------------
With the nuisance of the healthy machine (a0, D0), T_f = 2 (max_{0 <= s <= S_MAX} l_1x(f, s) -
l_1x(none)) per fault (a grid scan, then passes of evaluations that narrow the bracket, the first
spread geometrically from s = 0 when the best grid point is s = 0, and a parabola's vertex) and
T = max_f T_f.  With s >= 0 on the boundary, T is asymptotically max_f (Z_f^+)^2 with Z ~ N(0, R),
R the correlation of the efficient scores at s = 0 (Fisher information of l_1x with the nuisance
projected out), so P(T <= c) = Phi_R(sqrt(c), ..., sqrt(c)) (``scipy.stats.multivariate_normal.cdf``)
= 1 - false_alarm gives the threshold c.  R depends on the ratio D / a; it is built at the nominal
noise (``params.noise_intensity``, D = 0) and recomputed at the machine's (a0, D0) when T falls
between the bounds that hold for any R (z_{1-alpha}^2 and the Bonferroni z_{1-alpha/F}^2).

A fault is *unobservable* with these probes when even s = ``S_MAX`` would be detected with less
than 50 % probability (in the local approximation): it drops out of the max and is listed in
``Diagnosis.unobservable``.  Detected: the fault with the largest T_f.  Its severity is then refined
at the nuisance re-estimated under that fault (the faulted machine's own noise covariance: the
local bins' M_j at s_hat) and in the directions of the 1x bins that its own covariance trusts (the
healthy fit's D0 absorbs a faulted machine's misfit and can lift directions the faulted model does
not know: judged there, a true c1 fault failed its fit test), with the 95 % interval
{s : 2 (l_1x(s_hat) - l_1x(s)) <= chi2_1(0.95)} and a goodness-of-fit test at level
``false_alarm``: 2 sum_k e_k^H Sigma_k^{-1} e_k against chi2 with 2 r - 1 degrees of freedom (r the
trusted directions of all the 1x bins; 2 p K with probe noise).  If it fails (a response that no
single fault explains -- two faults at once, a wrong baseline -- leaves residuals at the 1x lines),
``fault = "unknown"``, severity and interval NaN, and ``evidence`` says why.  Not detected: ``"none"`` with severity 0.

Limits (measured; see the tests and notebook 05)
------------------------------------------------
* The calibration assumes the records are stationary Gaussian samples of the baseline model
  (any exact simulator of it).  A model error is not noise: without probe noise the 1x lines are
  known to a small fraction of the main noise direction in p - 1 directions, so a 5 % error in a
  parameter that did not fault is detected (mostly as "unknown"); notebook 05 measures how the rates
  degrade with it.
* The noise force's spectrum near each 1x line is used for the nuisance only: resonance shifts far
  from the speeds carry information this statistic does not use.
* Measured false-alarm rates on healthy machines: 5.2 % at nominal 5 % on 1000 of the test
  simulator without probe noise (20 and 200 Hz, 2 s at 1 kHz), 4-7 % on 300-400 per layout with
  probe noise 0 to 1e-12 m^2, the noise intensity within ~1 %; 0.96 % at nominal 1 % on the 1670
  healthy machines of the benchmark's 10 000-machine campaign in the paper's setting.
* The trusted directions depend on the order of the probes' noise: a set keeps what its quieter
  probes keep, not what every subset keeps (under the reading en all four probes see k1 2.5 times
  less well than y1, z1 alone).
* One machine of the paper's setting (10 speeds x 10 s at 1 kHz x 4 probes) takes ~25 ms
  (intervals="best": ~22 ms) on one core; building its Diagnoser ~12 s.

References: P. Whittle (1953), Ark. Mat. 2; the boundary GLRT: S. G. Self & K.-Y. Liang (1987),
JASA 82; windowed periodograms: P. D. Welch (1967), IEEE Trans. Audio 15.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.interpolate
import scipy.linalg
import scipy.optimize
import scipy.signal
import scipy.stats

from .checks import check_budget, check_choice, check_instance, check_int, check_real, is_finite_real
from .discretise import discretise_stack, van_loan_stack
from .faults import FAULTS, apply_fault
from .matrices import MODELS, assemble
from .parameters import Parameters, as_parameters
from .response import unbalance_amplitudes_stack
from .statespace import state_space

__all__ = [
    "Candidate",
    "Diagnosis",
    "Diagnoser",
    "diagnose",
    "fisher_information",
    "cramer_rao",
    "detectable_severity",
    "window_covariances",
    "KAPPA_HANN",
    "S_MAX",
    "D_FLOOR",
    "LOCAL_BINS",
    "MODEL_RANGE",
    "NOISE_MODELS",
    "INTERVALS",
]

#: Overcount of sums over consecutive Hann-windowed bins: sum w^4 N / (sum w^2)^2 = 35/18.
KAPPA_HANN = 35.0 / 18.0
#: Largest severity searched (apply_fault allows s < 1; a bearing at 2 % of its stiffness is gone).
S_MAX = 0.98
#: Numerical floor of the measurement-noise variance D_p, relative to the median local power of probe p.
D_FLOOR = 1e-12
#: Local bins (all speeds together) that estimate the noise intensity and the probes' noise.
LOCAL_BINS = 480
#: The model is trusted to this fraction of each probe's own noise variance (60 dB): innovations
#: weaker than that (see the module docstring) are left out of every likelihood.
MODEL_RANGE = 1e-6
NOISE_MODELS = ("zoh", "continuous")
INTERVALS = ("all", "best")
_CHI2_95 = float(scipy.stats.chi2.ppf(0.95, 1))
_EPS_DIFF = 1e-4  # step of the finite-difference derivatives of the model in s
_NUGGET = 1e-2 * MODEL_RANGE  # every hypothesis' 1x covariance is at least this much of its trace
_NUMERIC_RANGE = 1e-9  # exact covariances are computed to ~1e-12 of their largest eigenvalue at best
_ROUNDING_MARGIN = 100.0  # an eigenvalue is trusted when it is this many times the rounding bound
_GAP = 3  # first local bin: |j - m| >= 3 (m +- 1 hold the line's leakage, m +- 2 share its noise)


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class Candidate:
    """The best fit of one single-fault hypothesis.

    Attributes
    ----------
    fault : str
    estimate : float
        s_hat, the maximiser of the 1x log-likelihood on [0, S_MAX].
    interval : (float, float)
        95 % profile-likelihood interval of s (NaN when not computed: ``intervals="best"``).
    fit : float
        The 1x log-likelihood at s_hat (up to a constant), at the healthy fit's nuisance and trusted
        directions -- for the isolated fault of a detected machine at its own.
    statistic : float
        T_f = 2 (l_f(s_hat) - l_0) >= 0, at the healthy machine's nuisance.
    observable : bool
        False when the probes cannot see this fault (it takes no part in the detection).
    """

    fault: str
    estimate: float
    interval: tuple[float, float]
    fit: float
    statistic: float
    observable: bool


@dataclass(frozen=True)
class Diagnosis:
    """The answer of :func:`diagnose`.

    Attributes
    ----------
    detected : bool
        T > threshold.
    fault : str
        ``"none"``, one of ``rotorlib.FAULTS``, or ``"unknown"`` (detected, but the best single fault
        fails the goodness-of-fit test: see ``evidence``).
    severity : float
        s_hat of ``fault`` (0.0 for "none", NaN for "unknown").
    interval : (float, float)
        95 % interval of the severity ((0, 0) for "none", NaN for "unknown").
    candidates : dict
        fault -> :class:`Candidate`, for every fault of ``rotorlib.FAULTS``.
    statistic, threshold : float
        The GLRT statistic T = max over observable faults of T_f, and its threshold (recomputed at this
        machine's fitted noise when T lies where the decision depends on it; see the module docstring).
    fit_none : float
        1x log-likelihood of the healthy machine.
    gof : dict
        Goodness of fit of the reported hypothesis (the best fault when detected, the healthy
        machine otherwise): ``statistic``, ``dof``, ``p_value``.
    noise_intensity : float
        Estimate of W [N^2 s] under the reported hypothesis (under the best fault for "unknown").
    measurement_noise : (p,) array
        Estimates of the per-probe measurement-noise variances D_p [m^2].
    unobservable : tuple of str
        Faults that these probes cannot see (see the module docstring).
    evidence : str
        One line saying why the answer is what it is.
    """

    detected: bool
    fault: str
    severity: float
    interval: tuple[float, float]
    candidates: dict[str, Candidate]
    statistic: float
    threshold: float
    fit_none: float
    gof: dict[str, float]
    noise_intensity: float
    measurement_noise: np.ndarray
    unobservable: tuple[str, ...]
    evidence: str = ""


# --------------------------------------------------------------------------- the model of the records
def _machine(params: Parameters, severities: dict[str, float]) -> Parameters:
    """params with every fault of ``severities`` applied (the faults change distinct fields)."""
    p = params
    for f, s in severities.items():
        if s:
            p = apply_fault(p, f, s)
    return p


@dataclass(frozen=True)
class _Layout:
    """Everything that depends on the record layout only."""

    speeds_hz: np.ndarray  # (K,)
    fs: float
    n_samples: int
    dofs: tuple[str, ...]
    one_x_bin: np.ndarray  # (K,) int
    local: np.ndarray  # (K, L) int: the local bins of each speed
    mean_gain: float  # y_m = mu * mean_gain

    @property
    def bins(self) -> np.ndarray:
        """(K, 1 + L): the 1x bin, then the local bins, per speed."""
        return np.concatenate([self.one_x_bin[:, None], self.local], axis=1)


@functools.lru_cache(maxsize=8)
def _lag_weights(N: int) -> np.ndarray:
    """rho(tau) / sum w^2 for tau = 0 .. N-1, rho(tau) = sum_n w_n w_{n+tau} of the periodic Hann window."""
    w = _hann(N)
    W = np.fft.rfft(w, 2 * N)
    rho = np.fft.irfft(np.abs(W) ** 2, 2 * N)[:N] / float(np.sum(w**2))
    rho.flags.writeable = False
    return rho


def window_covariances(
    Phi: np.ndarray, Q: np.ndarray, rows: Sequence[int], bins: np.ndarray, N: int, return_error: bool = False
):
    """Exact covariances of Hann-windowed DFT bins of the stationary output of x_{n+1} = Phi x_n + w_n.

    Parameters
    ----------
    Phi : (S, m, m) array
        Stable transition matrices.
    Q : (S, m, m) array
        Covariance of w_n.
    rows : sequence of int
        The state rows observed (the probes).
    bins : (S, J) int array
        DFT bins j (frequency j / N of the sample rate) per system.
    N : int
        Record length.

    Returns
    -------
    (S, J, p, p) complex array
        E[y_j y_j^H] with y_j = sum_n w_n x_n[rows] e^{-2 pi i j n / N} / sqrt(sum w^2): the module
        docstring's M_j (per unit a when Q is per unit a).  Exact for the finite record (leakage,
        window, lag structure), computed from R(tau) = C Phi^tau P C^T by one FFT over the lags.
    (S,) array, with ``return_error``
        A bound on the rounding of each system's matrices (4 eps sum_tau rho(tau) |R(tau)|): the
        lag sum cancels from the size of R(0) down to the bin's power, so far above the system's
        resonances the weak directions of a bin are known only to this level.
    """
    Phi, Q = np.asarray(Phi, float), np.asarray(Q, float)
    S, m, _ = Phi.shape
    rows = list(rows)
    p = len(rows)
    bins = np.asarray(bins)
    rho = _lag_weights(int(N))
    out = np.empty((S, bins.shape[1], p, p), complex)
    err = np.empty(S)
    per_system = 24.0 * N * p * p  # R (float) + its rfft (complex) per system
    chunk = int(max(1, min(S, (256 * 2**20) // per_system)))
    check_budget("the exact bin covariances", 2 * chunk * per_system, {"n_samples": int(N), "probes": p})
    for c0 in range(0, S, chunk):
        sl = slice(c0, min(S, c0 + chunk))
        Ph = Phi[sl]
        P = np.stack([_stationary_covariance(A, B) for A, B in zip(Ph, Q[sl])])
        Y = P[:, :, rows]  # Phi^tau P C^T
        R = np.empty((N, Ph.shape[0], p, p))
        for t in range(N):
            R[t] = Y[:, rows, :]
            Y = Ph @ Y
        A = np.fft.rfft(rho[:, None, None, None] * R, axis=0)  # (N/2 + 1, c, p, p)
        sel = A[bins[sl], np.arange(Ph.shape[0])[:, None]]  # (c, J, p, p)
        out[sl] = sel + np.conj(np.swapaxes(sel, -1, -2)) - rho[0] * R[0][:, None]
        # rounding of the lag sum: it cancels down to the bin's power from terms of the size of R(tau)
        err[sl] = 4.0 * np.finfo(float).eps * np.einsum("t,tc->c", rho, np.linalg.norm(R, axis=(2, 3)))
    if return_error:
        return out, err
    return out


def _stationary_covariance(Phi: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """P = Phi P Phi^T + Q, refined twice with the residual in extended precision: a lightly damped
    Phi makes the equation ill-conditioned (1 / (1 - |lambda|^2) ~ 1e4 here) and the bin covariances
    of the higher speeds cancel down from P to ~1e-8 of it."""
    P = scipy.linalg.solve_discrete_lyapunov(Phi, Q)
    P = 0.5 * (P + P.T)
    F, Ql = Phi.astype(np.longdouble), Q.astype(np.longdouble)
    for _ in range(2):
        Pl = P.astype(np.longdouble)
        res = (F @ Pl @ F.T + Ql - Pl).astype(float)
        dP = scipy.linalg.solve_discrete_lyapunov(Phi, 0.5 * (res + res.T))
        P = P + 0.5 * (dP + dP.T)
    return P


def _noise_systems(plist: Sequence[Parameters], model: str, lay: _Layout, noise_model: str):
    """Phi, Q per unit a (H K, m, m) and the probe rows, for every parameter set at every speed."""
    Om = 2.0 * np.pi * lay.speeds_hz
    systems = [assemble(p, w, model=model) for p in plist for w in Om]
    rows = [systems[0].dof_index(d) for d in lay.dofs]
    ss = state_space(systems)
    dt = 1.0 / lay.fs
    d = discretise_stack(ss.A, ss.B, ss.E, np.tile(Om, len(plist)), dt)
    if noise_model == "zoh":
        G = d.Gamma_u  # (HK, m, 1): u held at variance a = W fs
        Q = G @ np.swapaxes(G, 1, 2)
    else:
        Q = van_loan_stack(ss.A, ss.B, dt) / lay.fs  # W Q_d = a Q_d / fs
    return d.Phi, Q, rows, systems


def _bin_models(plist, model, lay, noise_model) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """M (H, K, 1 + L, p, p): the exact covariance per unit a of the 1x and local bins of each set,
    its rounding bound (H, K) (:func:`window_covariances`), and the 1x means (H, K, p) of
    :func:`_means` (from the same assembled systems)."""
    Phi, Q, rows, systems = _noise_systems(plist, model, lay, noise_model)
    K = lay.speeds_hz.size
    bins = np.tile(lay.bins, (len(plist), 1))
    M, err = window_covariances(Phi, Q, rows, bins, lay.n_samples, return_error=True)
    return M.reshape((len(plist), K) + M.shape[1:]), err.reshape(len(plist), K), _means(systems, lay)


def _dynamic_stiffness(plist: Sequence[Parameters], model: str, lay: _Layout) -> tuple[np.ndarray, np.ndarray]:
    """Z = -Omega^2 M + i Omega P + Q (H, K, n, n) and the unbalance force h = H [1, -i] (H, K, n)."""
    Om = 2.0 * np.pi * lay.speeds_hz
    systems = [assemble(p, w, model=model) for p in plist for w in Om]
    Z = np.stack([-(w**2) * s.M + 1j * w * s.P + s.Q for s, w in zip(systems, np.tile(Om, len(plist)))])
    h = np.stack([s.H @ np.array([1.0, -1.0j]) for s in systems])
    n = Z.shape[-1]
    return Z.reshape(len(plist), Om.size, n, n), h.reshape(len(plist), Om.size, n)


def _means(systems: Sequence[Any], lay: _Layout) -> np.ndarray:
    """The 1x bins' means (H, K, p) of the systems (H K: each parameter set at every speed, as
    :func:`_noise_systems` assembles them): unbalance steady state at the probes times the Hann gain."""
    Om = 2.0 * np.pi * lay.speeds_hz
    H = len(systems) // Om.size
    rows = [systems[0].dof_index(d) for d in lay.dofs]
    stack = {k: np.stack([getattr(s, k) for s in systems]) for k in ("M", "P", "Q", "H")}
    qh = unbalance_amplitudes_stack(stack["M"], stack["P"], stack["Q"], stack["H"], np.tile(Om, H))
    return (qh[:, rows] * lay.mean_gain).reshape(H, Om.size, len(rows))


def _cholesky(M: np.ndarray, floor: float = 1e-13) -> np.ndarray:
    """Lower Cholesky factors of Hermitian PSD stacks, eigenvalues raised to ``floor`` of the largest (rounding)."""
    lam, V = np.linalg.eigh(0.5 * (M + np.conj(np.swapaxes(M, -1, -2))))
    lam = np.maximum(lam, floor * lam[..., -1:])
    M = (V * lam[..., None, :]) @ np.conj(np.swapaxes(V, -1, -2))
    return np.linalg.cholesky(0.5 * (M + np.conj(np.swapaxes(M, -1, -2))))


def _diag(x: np.ndarray) -> np.ndarray:
    """Stack of diagonal matrices from the last axis of x."""
    out = np.zeros(x.shape + (x.shape[-1],), dtype=x.dtype)
    i = np.arange(x.shape[-1])
    out[..., i, i] = x
    return out


# --------------------------------------------------------------------------- likelihoods
def _basis(S: np.ndarray, model_range: float, floor: Any = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Basis (..., p, p) of the directions of S where the model is trusted, and the pad.

    The probes are taken in the order of their variance, quietest first, and each contributes its
    *innovation*: its part not predicted by the quieter ones (the Cholesky factor L of the reordered
    S; innovation k has variance L_kk^2).  An innovation is kept when L_kk^2 >= ``model_range``
    times its probe's own variance -- that fraction of what the probe sees, not of the bin's
    strongest direction, so a bearing probe is not judged against the disk's motion, and a set of
    probes keeps every innovation that its quieter subsets keep -- and when its unit-variance
    direction v (a row of L^-1) has 1 >= ``floor`` |v|^2 (broadcast over the stack: what rounding
    leaves unknown, in S's units).  Kept columns v, dropped ones zeroed; ``pad`` (..., p) is 1 for a
    dropped direction (its place in the projected covariance holds 1 and in the projected data 0,
    so every stack keeps the shape p).  The basis is not orthonormal: likelihood ratios,
    chi-squares and the Fisher information do not depend on the basis of the kept subspace.
    """
    S = 0.5 * (S + np.conj(np.swapaxes(S, -1, -2)))
    d = np.real(np.einsum("...pp->...p", S))
    order = np.argsort(d, axis=-1, kind="stable")  # quietest probe first
    P = np.zeros(S.shape, dtype=float)  # permutation: (P x)_k = x_order[k]
    np.put_along_axis(P, order[..., :, None], 1.0, axis=-1)
    Sp = P @ S @ np.swapaxes(P, -1, -2)
    dp = np.real(np.einsum("...pp->...p", Sp))
    # rounding can leave the exact covariances a little indefinite: eigenvalues raised to 1e-14 of
    # the largest, below every rounding floor (_ROUNDING_MARGIN x 4 eps |R(0)| at least)
    L = _cholesky(Sp, 1e-14)
    lkk2 = np.abs(np.einsum("...pp->...p", L)) ** 2
    # rows of L^-1 P: the unit-variance innovations in the original probe coordinates
    Linv = np.linalg.inv(L)
    V = np.conj(np.swapaxes(Linv @ P, -1, -2))  # columns v_k with v_k^H S v_k = 1
    length2 = np.sum(np.abs(V) ** 2, axis=-2)
    keep = (lkk2 >= model_range * dp) & (1.0 >= np.asarray(floor)[..., None] * length2)
    return V * keep[..., None, :], (~keep).astype(float)


def _sandwich(B: np.ndarray, X: np.ndarray) -> np.ndarray:
    """B^H X B for stacks."""
    return np.conj(np.swapaxes(B, -1, -2)) @ X @ B


def _parts(B: np.ndarray, M: np.ndarray, p: int) -> np.ndarray:
    """(..., 1 + p, p, p): B^H M B and B^H E_qq B (the directions of a and of D_q in a projected Sigma)."""
    Bq = np.conj(np.swapaxes(B, -1, -2))[..., :, :, None] * B[..., None, :, :]  # (..., r, q, c) = conj(B_qr) B_qc
    E = np.moveaxis(Bq, -2, -3)  # (..., q, r, c)
    S = _sandwich(B, M)
    E = np.broadcast_to(E, S.shape[:-2] + E.shape[-3:])
    return np.concatenate([S[..., None, :, :], E], axis=-3)


def _sigma(parts: np.ndarray, a: np.ndarray, D: np.ndarray, pad: np.ndarray) -> np.ndarray:
    """a B^H M B + sum_q D_q B^H E_qq B + diag(pad); parts (H, ..., 1 + p, p, p), a (H,), D (H, p)."""
    coef = np.concatenate([a[:, None], D], axis=1)
    coef = coef.reshape((coef.shape[0],) + (1,) * (parts.ndim - 4) + (coef.shape[1], 1, 1))
    return np.sum(coef * parts, axis=-3) + _diag(pad)


def _loglik_1x(M1, m, y1, a, D, B, pad):
    """l_1x (H,) and the residual chi-square 2 sum e^H Sigma^-1 e (H,), in the trusted directions.

    M1 (H, K, p, p), m (H, K, p), y1 (K, p), a (H,), D (H, p); B (K, p, p) and pad (K, p) of
    :func:`_basis` (shared by every hypothesis: they see the same projected data).  Each hypothesis'
    projected covariance gets a nugget of ``_NUGGET`` times its trace in the trusted directions.
    """
    p = y1.shape[-1]
    ii = np.arange(p)
    S = a[:, None, None, None] * M1
    S[..., ii, ii] += D[:, None, :]
    Bh = np.conj(np.swapaxes(B, -1, -2))
    S = Bh[None] @ S @ B[None]
    keep = 1.0 - pad
    tr = np.real(np.einsum("hkii->hk", S))
    S[..., ii, ii] += pad[None] + (_NUGGET * tr)[..., None] * keep[None]
    e = (Bh[None] @ (y1[None] - m)[..., None])[..., 0]
    sol = np.linalg.solve(S, e[..., None])[..., 0]
    quad = np.real(np.sum(np.conj(e) * sol, axis=-1))
    _, logdet = np.linalg.slogdet(S)
    return -np.sum(logdet + quad, axis=1), 2.0 * np.sum(quad, axis=1)


def _fit_nuisance(X, P, a0, D0, floor, iters: int = 30, tol: float = 1e-2):
    """(a, D) of the local bins, per hypothesis: the quasi-likelihood of :func:`_fit_once`, maximised
    by iteratively reweighted non-negative least squares (:func:`_irls`: each step a convex problem,
    so no local maximum traps it -- Fisher scoring from a poor start does get trapped, a large D
    standing in for the weak directions), then polished by :func:`_fit_once` from there."""
    H = a0.shape[0]
    a_ls, D_ls = _irls(X, P, a0, D0, floor)
    # and Fisher scoring from the given start: the better of the two
    a, D, lik = _fit_once(
        np.concatenate([X, X]),
        np.concatenate([P, P]),
        np.concatenate([a_ls, a0]),
        np.concatenate([D_ls, D0]),
        floor,
        iters,
        tol,
    )
    best = np.where(lik[:H] >= lik[H:], np.arange(H), np.arange(H) + H)
    return a[best], D[best], lik[best]


def _irls(X, P, a0, D0, floor, iters: int = 12, rtol: float = 1e-6):
    """Iteratively reweighted least squares of P on X with theta >= 0 (``scipy.optimize.nnls``):
    the weights are the inverse squared fitted means (the exponential quasi-likelihood's); a starting
    (a, D) per hypothesis, D at least ``floor``."""
    H, R, n = X.shape
    out = np.empty((H, n))
    for h in range(H):
        mu = np.maximum(X[h] @ np.concatenate([a0[h : h + 1], D0[h]]), 1e-300)
        th_old = None
        for _ in range(iters):
            sw = 1.0 / np.maximum(mu, 1e-300)
            A = X[h] * sw[:, None]
            sc = np.maximum(np.max(np.abs(A), axis=0), 1e-300)
            th, _ = scipy.optimize.nnls(A / sc, P[h] * sw)
            th = th / sc
            th[1:] = np.maximum(th[1:], floor)
            mu = np.maximum(X[h] @ th, 1e-300)
            if th_old is not None and np.all(np.abs(th - th_old) <= rtol * np.abs(th) + 1e-300):
                break
            th_old = th
        out[h] = th
    a = np.where(out[:, 0] > 0, out[:, 0], a0)
    return a, np.maximum(out[:, 1:], floor)


def _fit_once(X, P, a0, D0, floor, iters: int = 30, tol: float = 1e-2):
    """(a, D) from the local bins' powers in the trusted eigen-directions of their model, per hypothesis.

    In the eigenbasis v of a bin's M_j (eigenvalues lambda), the power P = |v^H y|^2 has mean
    a lambda + sum_q D_q |v_q|^2 exactly; with the directions treated as independent exponential
    variables (exact when D = 0) the quasi-likelihood sum -(log mu + P / mu) is maximised by Fisher
    scoring on (log a, log D) with step halving (D >= ``floor``; a parameter at its floor with the
    gradient pointing down stays there).  X (H, R, 1 + p) holds the rows [lambda, |v_q|^2], P (H, R)
    the powers (a direction below the rounding bound has lambda = 0); a0 (H,), D0 (H, p) start the
    iteration; stops when a step gains less than ``tol`` in log-likelihood.  Returns a (H,), D (H, p), l (H,).
    """
    H, p = D0.shape
    n = 1 + p
    lo = np.concatenate([[-np.inf], np.log(floor)])
    th = np.maximum(np.concatenate([np.log(a0)[:, None], np.log(np.maximum(D0, floor))], axis=1), lo)
    dg = np.arange(n)

    def lik_of(idx, th):
        mu = np.maximum((X[idx] @ np.exp(th)[:, :, None])[..., 0], 1e-300)
        return -np.sum(np.log(mu) + P[idx] / mu, axis=1), mu

    lik, mu = lik_of(np.arange(H), th)
    act = np.arange(H)  # the hypotheses still moving
    for _ in range(iters):
        t, m_ = th[act], mu[act]
        ex = np.exp(t)
        Xs = X[act] * ex[:, None, :]  # d mu / d log theta
        grad = (((P[act] - m_) / m_**2)[:, None, :] @ Xs)[:, 0]
        fis = np.swapaxes(Xs * (1.0 / m_**2)[..., None], 1, 2) @ Xs
        pinned = (t <= lo + 1e-9) & (grad < 0)
        f = np.where(pinned[:, :, None] | pinned[:, None, :], 0.0, fis)
        f[:, dg, dg] = np.where(pinned, 1.0, f[:, dg, dg] * (1.0 + 1e-10) + 1e-300)
        step = np.linalg.solve(f, np.where(pinned, 0.0, grad)[..., None])[..., 0]
        step = np.clip(step, -5.0, 5.0)  # per parameter: a floor-pinned D can ask for an absurd step
        new = np.maximum(t + step, lo)
        l_new, mu_new = lik_of(act, new)
        for _half in range(30):
            bad = np.flatnonzero(l_new < lik[act])
            if not bad.size:
                break
            step[bad] *= 0.5
            new[bad] = np.maximum(t[bad] + step[bad], lo)
            l_new[bad], mu_new[bad] = lik_of(act[bad], new[bad])
        gain = l_new - lik[act]
        ok = gain >= 0
        upd = act[ok]
        th[upd], lik[upd], mu[upd] = new[ok], l_new[ok], mu_new[ok]
        act = act[ok & (gain > tol)]
        if not act.size:
            break
    return np.exp(th[:, 0]), np.exp(th[:, 1:]), lik


def _local_rows(ML, model_range, err):
    """Eigen-directions of the local bins' models ML (H, B, p, p): V (H, B, p, p) and X (H, B p, 1 + p)."""
    lam, V = np.linalg.eigh(0.5 * (ML + np.conj(np.swapaxes(ML, -1, -2))))
    H, B, p = lam.shape
    # eigenvalues below _NUMERIC_RANGE of the bin's strongest are rounding, not model: there only the
    # probes' noise D is modelled (a D of that size is then what the fit finds: too small to matter,
    # the 1x likelihood leaves out every direction below model_range >> _NUMERIC_RANGE)
    trusted = (lam >= min(model_range, _NUMERIC_RANGE) * lam[..., -1:]) & (lam >= _ROUNDING_MARGIN * err[..., None])
    lam = np.where(trusted, lam, 0.0)
    X = np.concatenate([lam[..., None], np.swapaxes(np.abs(V) ** 2, -1, -2)], axis=-1)
    return V, X.reshape(H, B * p, 1 + p)


def _local_powers(V, Y):
    """|v^H y|^2 (H, B p) of the local bins Y (B, p) in the directions V (H, B, p, p)."""
    z = np.einsum("hbpr,bp->hbr", np.conj(V), Y)
    return (z.real**2 + z.imag**2).reshape(V.shape[0], -1)


def _info_local(X, a, D):
    """Fisher information (1 + p, 1 + p) of (log a, log D) in the local bins' quasi-likelihood."""
    ex = np.concatenate([[a], D])
    mu = np.maximum(X @ ex, 1e-300)
    Xs = X * ex[None, :]
    return np.einsum("r,rk,rl->kl", 1.0 / mu**2, Xs, Xs)


def _fisher_1x(M1, dM1, dm, a, D, B1, pad1, ML=None, model_range=None, errL=None, kappa=KAPPA_HANN):
    """Efficient information (T, T) of the fault directions in l_1x at one machine.

    M1 (K, p, p), dM1 (T, K, p, p), dm (T, K, p), a scalar, D (p,), B1/pad1 the 1x bins' trusted
    basis.  The nuisance (log a, log D_p) is projected out (pseudo-inverse: a D_p near 0 carries no
    information) with its information from the 1x bins plus, when ``ML`` (B, p, p) is given, the
    local bins' (divided by ``kappa``: consecutive Hann bins overlap).
    """
    T, p = dm.shape[0], M1.shape[-1]
    pr = _parts(B1, M1, p)  # (K, 1 + p, p, p)
    Sig = _sigma(pr[None], np.array([a]), D[None], pad1[None])[0]
    Si = np.linalg.inv(Sig)
    ex = np.concatenate([[a], D])
    dS = np.concatenate([a * _sandwich(B1[None], dM1), np.moveaxis(pr * ex[None, :, None, None], 1, 0)], axis=0)
    X = Si[None] @ dS  # (T + 1 + p, K, p, p)
    I = np.real(np.einsum("ikuv,jkvu->ij", X, X))
    dmp = np.einsum("kpr,tkp->tkr", np.conj(B1), dm)
    I[:T, :T] += 2.0 * np.real(np.einsum("ikp,kpq,jkq->ij", np.conj(dmp), Si, dmp))
    if ML is not None:
        _, X = _local_rows(ML[None], model_range, errL[None])
        I[T:, T:] += _info_local(X[0], a, D) / kappa
    A, Bm, Cn = I[:T, :T], I[:T, T:], I[T:, T:]
    return A - Bm @ np.linalg.pinv(Cn, rcond=1e-12, hermitian=True) @ Bm.T


# --------------------------------------------------------------------------- checks
def check_records(records: Any, n_speeds: int | None = None, n_dofs: int | None = None) -> np.ndarray:
    """``records`` as a float array (n_speeds, N, n_dofs), finite; ValueError naming it otherwise."""
    try:
        x = np.asarray(records, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(
            f"records of type {type(records).__name__} is not allowed; need a real array (n_speeds, N, n_dofs)"
        ) from None
    if x.ndim != 3:
        raise ValueError(f"records of shape {x.shape} is not allowed; need a 3-D array (n_speeds, N, n_dofs) of metres")
    if n_speeds is not None and x.shape[0] != n_speeds:
        raise ValueError(
            f"records of shape {x.shape} is not allowed: it holds {x.shape[0]} speed conditions "
            f"but speeds_hz gives {n_speeds}"
        )
    if n_dofs is not None and x.shape[2] != n_dofs:
        raise ValueError(
            f"records of shape {x.shape} is not allowed: it holds {x.shape[2]} probes but dofs names {n_dofs}"
        )
    if not np.all(np.isfinite(x)):
        raise ValueError("records is not allowed; it holds NaN or inf samples")
    return x


def _check_false_alarm(false_alarm: Any) -> float:
    if not is_finite_real(false_alarm) or not 0.0 < false_alarm < 1.0:
        raise ValueError(f"false_alarm={false_alarm!r} is not allowed; need a probability in (0, 1), e.g. 0.01")
    return float(false_alarm)


def _check_dofs(dofs: Any, allowed: Sequence[str]) -> tuple[str, ...]:
    if isinstance(dofs, str):
        dofs = (dofs,)
    try:
        dofs = tuple(dofs)
    except TypeError:
        raise ValueError(f"dofs={dofs!r} is not allowed; need a sequence of DOF names from {tuple(allowed)}") from None
    if not dofs or len(set(dofs)) != len(dofs) or any(not isinstance(d, str) or d not in allowed for d in dofs):
        raise ValueError(f"dofs={dofs!r} is not allowed; need distinct DOF names from {tuple(allowed)}")
    return dofs


def _layout(speeds_hz: Any, fs: Any, n_samples: int, dofs: tuple[str, ...], local_bins: int = LOCAL_BINS) -> _Layout:
    fs = check_real("fs", fs, positive=True, unit="Hz")
    try:
        sp = np.atleast_1d(np.asarray(speeds_hz, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"speeds_hz={speeds_hz!r} is not allowed; need a non-empty 1-D sequence of Hz > 0") from None
    if sp.ndim != 1 or sp.size == 0 or not np.all(np.isfinite(sp)) or np.any(sp <= 0) or np.unique(sp).size != sp.size:
        raise ValueError(f"speeds_hz={speeds_hz!r} is not allowed; need distinct finite speeds > 0 [Hz]")
    N = check_int("n_samples", n_samples, minimum=2)
    cycles = sp * N / fs
    if np.any(cycles < 8):
        raise ValueError(
            f"records of N={N} samples at fs={fs:g} Hz are too short to resolve the 1x line of "
            f"speeds_hz={sp.tolist()}: "
            f"need >= 8 turns of the slowest speed, i.e. N >= {int(math.ceil(8 * fs / sp.min()))}"
        )
    m = np.rint(cycles).astype(int)
    if np.any(np.abs(cycles - m) > 1e-6 * np.maximum(1.0, cycles)):
        bad = sp[np.abs(cycles - m) > 1e-6 * np.maximum(1.0, cycles)].tolist()
        raise ValueError(
            f"speeds_hz={bad} with fs={fs:g} Hz and N={N} samples is not allowed: the 1x line must fall on a bin, "
            f"i.e. each speed must make an integer number of turns in the record (speed x N / fs integer; "
            f"allowed speeds are multiples of fs / N = {fs / N:g} Hz)"
        )
    if np.any(m > N // 2 - 3):
        raise ValueError(
            f"speeds_hz={sp.tolist()} is not allowed at fs={fs:g} Hz: every speed must be below Nyquist by 3 bins "
            f"(< {(N // 2 - 3) * fs / N:g} Hz)"
        )
    local_bins = check_int("local_bins", local_bins, minimum=8)
    L = 2 * int(math.ceil(local_bins / (2 * sp.size)))
    lo_bin, hi_bin = _GAP, N // 2 - _GAP
    local = []
    for mk in m:
        j = np.arange(lo_bin, hi_bin + 1)
        j = j[np.abs(j - mk) >= _GAP]
        if j.size < 8:
            raise ValueError(
                f"records of N={N} samples are too short: fewer than 8 noise bins beside the 1x line of "
                f"{mk * fs / N:g} Hz"
            )
        near = j[np.argsort(np.abs(j - mk), kind="stable")[: min(L, j.size)]]
        local.append(np.sort(near))
    Lm = min(x.size for x in local)
    local = np.stack([x[np.argsort(np.abs(x - mk), kind="stable")[:Lm]] for x, mk in zip(local, m)])
    w = _hann(N)
    gain = (w.sum() / 2.0) / math.sqrt(np.sum(w**2))
    return _Layout(
        speeds_hz=sp, fs=fs, n_samples=N, dofs=dofs, one_x_bin=m, local=np.sort(local, axis=1), mean_gain=gain
    )


# --------------------------------------------------------------------------- the Diagnoser
@dataclass(frozen=True)
class _Stats:
    """Hypothesis-free statistics of one machine."""

    y1: np.ndarray  # (K, p) the 1x bins
    Y: np.ndarray  # (K L, p) the local bins, speed by speed
    floor: np.ndarray  # (p,) lower bound of D
    B1: np.ndarray | None = None  # (K, p, p) trusted directions of the 1x bins (at the healthy fit)
    pad1: np.ndarray | None = None  # (K, p)


class Diagnoser:
    """Precomputed model-based diagnosis for one baseline and one record layout.

    Everything that depends on the baseline (``params``, ``model``), the probes (``dofs``), the speeds
    and the record layout (``fs``, ``n_samples``) only is built once: the exact covariances of the 1x
    and local bins and the 1x means over a severity grid per fault (with interpolants in s), the null
    correlation R of the efficient scores and the detection threshold.  :meth:`diagnose` then costs
    one FFT per record and a few small vectorised likelihood evaluations.

    Parameters
    ----------
    params : Parameters
        The healthy machine (the baseline).
    model : str
        A name in :data:`rotorlib.MODELS`.
    dofs : sequence of str
        The probes: DOF names of the model (columns of the records).
    speeds_hz : sequence of float
        The speed conditions [Hz] (rows of the records).
    fs : float
        Sample rate [Hz].
    n_samples : int
        Samples per record N.
    false_alarm : float
        Level of the detection test, in (0, 1).
    noise_model : {"zoh", "continuous"}
        How the noise force was generated (see the module docstring).
    grid : int
        Severity grid points per fault on [0, S_MAX] (uniform in u = -log(1 - s)).
    local_bins : int
        Local bins over all speeds for the nuisance (:data:`LOCAL_BINS`).
    model_range : float in (0, 1)
        How far the model is trusted (:data:`MODEL_RANGE`): an innovation of a bin (a probe's part not
        predicted by its quieter probes) enters the likelihood only with at least this fraction of
        its probe's own variance.
    """

    def __init__(
        self,
        params: Parameters | None = None,
        model: str = "paper",
        dofs: Sequence[str] = ("y1", "y2", "z1", "z2"),
        speeds_hz: Sequence[float] | None = None,
        fs: float = 1000.0,
        n_samples: int = 10000,
        false_alarm: float = 0.01,
        noise_model: str = "zoh",
        grid: int = 41,
        local_bins: int = LOCAL_BINS,
        model_range: float = MODEL_RANGE,
    ) -> None:
        params = as_parameters(params)
        check_choice("model", model, MODELS)
        check_choice("noise_model", noise_model, NOISE_MODELS)
        self.false_alarm = _check_false_alarm(false_alarm)
        probe = assemble(params, 1.0, model=model)
        dofs = _check_dofs(dofs, probe.dofs)
        speeds_hz = params.speeds_hz if speeds_hz is None else speeds_hz
        lay = _layout(speeds_hz, fs, n_samples, dofs, local_bins)
        self.params, self.model, self.noise_model, self.layout = params, model, noise_model, lay
        self.grid_n = check_int("grid", grid, minimum=5)
        self.model_range = check_real("model_range", model_range, positive=True)
        if not self.model_range < 1.0:
            raise ValueError(f"model_range={model_range!r} is not allowed; need a fraction in (0, 1), e.g. 1e-6")
        self._build_tables()
        self._build_threshold()

    # ------------------------------------------------------------------ build
    def _build_tables(self) -> None:
        lay = self.layout
        u = np.linspace(0.0, -math.log(1.0 - S_MAX), self.grid_n)
        s = 1.0 - np.exp(-u)
        s[0], s[-1] = 0.0, S_MAX
        self.severity_grid, self._u = s, u
        F, G = len(FAULTS), s.size
        plist = [self.params] + [apply_fault(self.params, f, float(x)) for f in FAULTS for x in s[1:]]
        plist += [apply_fault(self.params, f, h) for f in FAULTS for h in (_EPS_DIFF, 2 * _EPS_DIFF)]
        M, err, m = _bin_models(plist, self.model, lay, self.noise_model)  # (H, K, 1 + L, p, p), (H, K), (H, K, p)
        # rounding bound per speed (the largest over the tables) and per local bin
        self._err_k = err.max(axis=0)
        self._errL = np.repeat(self._err_k, lay.local.shape[1])
        nb = 1 + F * (G - 1)

        def table(X):
            body = X[1:nb].reshape((F, G - 1) + X.shape[1:])
            return np.concatenate([np.broadcast_to(X[0], (F, 1) + X.shape[1:]), body], axis=1)

        M1, ML = table(M[:, :, 0]), table(M[:, :, 1:])
        self._M1_tab, self._m_tab = M1, table(m)
        # the covariances are interpolated through their Cholesky factors (L L^H is never indefinite)
        self._coef = tuple(scipy.interpolate.CubicSpline(u, T, axis=1).c for T in (_cholesky(M1), table(m)))
        self._coefL = scipy.interpolate.CubicSpline(u, _cholesky(ML), axis=1).c
        # the 1x mean: the matrices are affine in the faulted parameter (k, c, e enter linearly), so
        # mu(s) = (Z0 + s dZ)^{-1} (h0 + s dh) exactly; checked at s = 0.25, else the spline is used
        probe = assemble(self.params, 1.0, model=self.model)
        self._rows = [probe.dof_index(dname) for dname in lay.dofs]
        pl = [self.params] + [apply_fault(self.params, f, x) for f in FAULTS for x in (0.5, 0.25)]
        Z, hv = _dynamic_stiffness(pl, self.model, lay)
        self._Z0, self._h0 = Z[0], hv[0]
        self._dZ = (Z[1::2] - Z[0]) / 0.5
        self._dh = (hv[1::2] - hv[0]) / 0.5
        errZ = np.abs(Z[2::2] - (Z[0] + 0.25 * self._dZ)).max(axis=(1, 2, 3)) / np.abs(Z[0]).max()
        errh = np.abs(hv[2::2] - (hv[0] + 0.25 * self._dh)).max(axis=(1, 2)) / max(np.abs(hv[0]).max(), 1e-300)
        self._affine = (errZ < 1e-12) & (errh < 1e-12)
        Z0i = np.linalg.inv(self._Z0)  # (K, n, n)
        lam, U = np.linalg.eig(Z0i[None] @ self._dZ)  # (F, K, n), (F, K, n, n)
        Ui = np.linalg.inv(U)
        self._lam = lam
        self._alpha = np.einsum("fkij,kjl,kl->fki", Ui, Z0i, self._h0)
        self._beta = np.einsum("fkij,kjl,fkl->fki", Ui, Z0i, self._dh)
        self._CU = U[:, :, self._rows, :] * lay.mean_gain
        # the partial fractions must reproduce the direct solve (else: the spline of the table)
        for x in (0.3, 0.9):
            direct = np.linalg.solve(self._Z0[None] + x * self._dZ, (self._h0[None] + x * self._dh)[..., None])
            direct = direct[..., 0][..., self._rows] * lay.mean_gain
            pf = np.einsum("fkpn,fkn->fkp", self._CU, (self._alpha + x * self._beta) / (1.0 + x * self._lam))
            rel = np.abs(pf - direct).max(axis=(1, 2)) / np.maximum(np.abs(direct).max(axis=(1, 2)), 1e-300)
            self._affine &= rel < 1e-9
        # the healthy machine and the derivatives at s = 0 (second-order forward differences)
        self._M1_0, self._ML_0, self._m_0 = M[0, :, 0], M[0, :, 1:], m[0]
        e1, e2 = M[nb::2, :, 0], M[nb + 1 :: 2, :, 0]
        self._dM1 = (-3.0 * self._M1_0[None] + 4.0 * e1 - e2) / (2 * _EPS_DIFF)
        self._dm = (-3.0 * m[0][None] + 4.0 * m[nb::2] - m[nb + 1 :: 2]) / (2 * _EPS_DIFF)
        # the healthy machine's local bins in their trusted directions (the same for every machine)
        MLf = self._ML_0.reshape((1, -1) + self._ML_0.shape[-2:])
        self._VL0, self._XL0 = _local_rows(MLf, self.model_range, self._errL[None])

    def _information(self, a: float, D: np.ndarray) -> np.ndarray:
        """Efficient information (F, F) of the fault directions at s = 0 for noise (a, D)."""
        ML = self._ML_0.reshape((-1,) + self._ML_0.shape[-2:])
        B1, pad1 = self._basis_1x(a, D)
        return _fisher_1x(self._M1_0, self._dM1, self._dm, a, D, B1, pad1, ML, self.model_range, self._errL)

    def _basis_1x(self, a: float, D: np.ndarray, M1: np.ndarray | None = None):
        """Trusted directions of the 1x bins M1 (K, p, p; the healthy machine's by default) at noise (a, D)."""
        floor = _ROUNDING_MARGIN * a * self._err_k
        return _basis(a * (self._M1_0 if M1 is None else M1) + np.diag(D)[None], self.model_range, floor)

    def _build_threshold(self) -> None:
        a = self.params.noise_intensity * self.layout.fs
        D = self._nominal_floor(a)
        Ieff = self._information(a, D)
        self.efficient_information = Ieff
        # the step that tells whether l rises from s = 0: a thousandth of the nominal CRB
        crb = 1.0 / np.sqrt(np.clip(np.diag(Ieff), 1e-300, None))
        self._eps_score = np.clip(1e-3 * crb, 1e-12, 1e-4)
        c1 = float(scipy.stats.norm.ppf(1 - self.false_alarm) ** 2)
        info = np.clip(np.diag(Ieff), 0.0, None)
        # observable: s = S_MAX would be detected with >= 50 % probability in the local approximation
        self.observable = tuple(f for f, i in zip(FAULTS, info) if S_MAX * math.sqrt(i) > math.sqrt(c1))
        self.unobservable = tuple(f for f in FAULTS if f not in self.observable)
        self._obs_idx = [FAULTS.index(f) for f in self.observable]
        self._c_single = c1  # any R: c >= this
        if not self._obs_idx:
            self.threshold, self.null_correlation = math.inf, np.zeros((0, 0))
            self._c_bonferroni = math.inf
            return
        self.null_correlation = _correlation(Ieff, self._obs_idx)
        self.threshold = _max_chi_bar_quantile(self.null_correlation, self.false_alarm)
        self._c_bonferroni = float(scipy.stats.norm.ppf(1 - self.false_alarm / len(self._obs_idx)) ** 2)

    def _nominal_floor(self, a: float) -> np.ndarray:
        power = np.real(np.einsum("klpp->p", self._ML_0)) * a / self._ML_0[..., 0, 0].size
        return D_FLOOR * power

    def _threshold_at(self, a: float, D: np.ndarray) -> float:
        """The GLRT threshold with R at the fitted noise (a, D) of one machine."""
        R = _correlation(self._information(a, D), self._obs_idx)
        return _max_chi_bar_quantile(R, self.false_alarm)

    # ------------------------------------------------------------------ model at any severity
    def _cell(self, u):
        i = np.clip(np.searchsorted(self._u, u, side="right") - 1, 0, self._u.size - 2)
        return i, u - self._u[i]

    def _model_1x(self, fidx, s):
        """M1 (H, K, p, p) and m (H, K, p) of faults ``fidx`` at severities ``s`` (splines; exact means)."""
        s = np.asarray(s, float)
        fidx = np.asarray(fidx)
        i, t = self._cell(-np.log1p(-s))
        parts = []
        for c in self._coef:
            cf = c[:, i, fidx]  # (4, H, ...)
            tt = t.reshape((-1,) + (1,) * (cf.ndim - 2))
            parts.append(((cf[0] * tt + cf[1]) * tt + cf[2]) * tt + cf[3])
        L, m_spline = parts
        return L @ np.conj(np.swapaxes(L, -1, -2)), self._mean(fidx, s, m_spline)

    def _model_local(self, fidx, s):
        """ML (H, K L, p, p) of faults ``fidx`` at severities ``s`` (linear in u between grid points)."""
        s = np.asarray(s, float)
        fidx = np.asarray(fidx)
        i, t = self._cell(-np.log1p(-s))
        cf = self._coefL[:, i, fidx]
        tt = t.reshape((-1,) + (1,) * (cf.ndim - 2))
        L = ((cf[0] * tt + cf[1]) * tt + cf[2]) * tt + cf[3]
        M = L @ np.conj(np.swapaxes(L, -1, -2))
        return M.reshape((M.shape[0], -1) + M.shape[-2:])

    def _mean(self, fidx, s, fallback):
        """The 1x means (len(fidx), K, p) of faults ``fidx`` at severities ``s`` (exact where affine).

        With Z0^{-1} dZ = U diag(lambda) U^{-1} (per fault and speed, built once), (Z0 + s dZ)^{-1}
        (h0 + s dh) = U diag(1 / (1 + s lambda)) U^{-1} Z0^{-1} (h0 + s dh): partial fractions in s.
        """
        sc = s[:, None, None]
        num = self._alpha[fidx] + sc * self._beta[fidx]  # (H, K, n)
        mu = np.einsum("hkpn,hkn->hkp", self._CU[fidx], num / (1.0 + sc * self._lam[fidx]))
        return np.where(self._affine[fidx][:, None, None], mu, fallback)

    def _l1x(self, st, fidx, s, a, D):
        M1, m = self._model_1x(fidx, s)
        return _loglik_1x(M1, m, st.y1, a, D, st.B1, st.pad1)

    # ------------------------------------------------------------------ per machine
    def statistics(self, records: Any) -> _Stats:
        """The hypothesis-free statistics of one machine: its 1x and local bins (see the module docstring)."""
        lay = self.layout
        x = check_records(records, lay.speeds_hz.size, len(lay.dofs))
        if x.shape[1] != lay.n_samples:
            raise ValueError(
                f"records of shape {x.shape} is not allowed: this Diagnoser was built for "
                f"N={lay.n_samples} samples per record"
            )
        return self._stats(x)

    def _stats(self, x: np.ndarray) -> _Stats:
        lay = self.layout
        w = _hann(lay.n_samples)
        X = np.fft.rfft(x * w[None, :, None], axis=1) / math.sqrt(float(np.sum(w**2)))  # (K, J, p)
        k = np.arange(lay.speeds_hz.size)
        y1 = X[k, lay.one_x_bin]
        Y = X[k[:, None], lay.local].reshape(-1, x.shape[2])
        power = np.median(Y.real**2 + Y.imag**2, axis=0)
        floor = np.maximum(D_FLOOR * power, 1e-300)
        return _Stats(y1=y1, Y=Y, floor=floor)

    def diagnose(self, records: Any, intervals: str = "all") -> Diagnosis:
        """Detect, isolate and size a fault from ``records`` (n_speeds, N, n_dofs) [m]; see :class:`Diagnosis`.

        ``intervals="all"`` computes every candidate's 95 % interval; ``"best"`` only that of the fault
        the test isolates (the other candidates' intervals are NaN).
        """
        check_choice("intervals", intervals, INTERVALS)
        st = self.statistics(records)
        return self._diagnose(st, intervals)

    def _null_nuisance(self, st: _Stats):
        ML0 = self._ML_0.reshape((1, -1) + self._ML_0.shape[-2:])
        pw = st.Y.real**2 + st.Y.imag**2
        a_init = float(np.median(np.sum(pw, axis=1) / np.real(np.einsum("bpp->b", ML0[0]))))
        D_init = np.maximum(1e-6 * np.median(pw, axis=0), st.floor)
        P = _local_powers(self._VL0, st.Y)
        a0, D0, _ = _fit_nuisance(
            self._XL0,
            P,
            np.array([max(a_init, 1e-300)]),
            D_init[None],
            st.floor,
        )
        return a0, D0

    def _search(self, st, fidx, lo, hi, a, D, rounds: int = 3, points: int = 8):
        """Maximum of l_1x in u on [lo, hi] per fault (vectorised): (u, l).

        ``rounds`` passes of ``points`` evaluations spread over the current bracket (all faults in one
        call), each narrowing the bracket to the cells beside the best point, then the vertex of the
        parabola through the best point and its neighbours (kept only if it does better).  A bracket
        that starts at the boundary u = 0 is first spread geometrically from it: a well-observed fault
        peaks at a severity far below the first grid cell.
        """
        n = fidx.size
        lo, hi = np.asarray(lo, float).copy(), np.asarray(hi, float).copy()
        lin = np.linspace(0.0, 1.0, points)
        geo = np.concatenate([[0.0], np.geomspace(1e-9, 1.0, 2 * points - 1)])
        at_zero = lo <= 0.0
        for k in range(rounds):
            if k == 0 and np.any(at_zero):
                tt = np.where(at_zero[:, None], geo[None, :], np.linspace(0.0, 1.0, geo.size)[None, :])
            else:
                tt = np.broadcast_to(lin, (n, points))
            npts = tt.shape[1]
            x = lo[:, None] + (hi - lo)[:, None] * tt  # (n, points)
            lv = self._l1x(
                st, np.repeat(fidx, npts), 1 - np.exp(-x.ravel()), np.repeat(a, npts), np.repeat(D, npts, axis=0)
            )[0].reshape(n, npts)
            j = np.argmax(lv, axis=1)
            r = np.arange(n)
            jl, jh = np.maximum(j - 1, 0), np.minimum(j + 1, npts - 1)
            best_x, best_l = x[r, j], lv[r, j]
            xl, xh, ll, lh = x[r, jl], x[r, jh], lv[r, jl], lv[r, jh]
            lo, hi = xl, xh
        # parabola through (xl, ll), (best, best_l), (xh, lh)
        with np.errstate(all="ignore"):
            d1, d2 = best_x - xl, xh - best_x
            num = d1**2 * (best_l - lh) - d2**2 * (best_l - ll)
            den = d1 * (best_l - lh) + d2 * (best_l - ll)
            vert = best_x - 0.5 * num / den
        ok = np.isfinite(vert) & (vert > xl) & (vert < xh) & (den != 0)
        if np.any(ok):
            lv = self._l1x(st, fidx[ok], 1 - np.exp(-vert[ok]), a[ok], D[ok])[0]
            better = lv > best_l[ok]
            idx = np.flatnonzero(ok)[better]
            best_x[idx], best_l[idx] = vert[ok][better], lv[better]
        return self._polish(st, fidx, best_x, best_l, a, D, 0.5 * (xh - xl))

    def _polish(self, st, fidx, x, l, a, D, h, iters: int = 8):
        """Newton steps on l(u) from central differences whose spacing follows the peak's width.

        The bracket passes place a maximum to a fraction of the last cell; a peak much narrower than
        that (10 s at ten speeds: a CRB of ~1e-6 against a cell of ~1e-3) is not quadratic over the
        cell and its vertex can miss by many widths.  Each step evaluates l at u +- h, moves to the
        vertex of that parabola (within the last cell, kept if it does better), and sets h to twice the
        width 1 / sqrt(-l'') it measured (at most an eighth of h), until a step is below 5 % of a
        width measured over at most four widths.  Interior maxima only.
        """
        umax = self._u[-1]
        x, l = x.copy(), l.copy()
        h = np.maximum(np.asarray(h, float) * np.ones_like(x), 1e-12)
        reach = h.copy()  # the maximum lies within the last cell: no step leaves it
        active = (x - h > 0.0) & (x + h < umax)
        for _ in range(iters):
            idx = np.flatnonzero(active)
            if idx.size == 0:
                break
            k, hh, xi = idx.size, h[idx], x[idx]
            f2, a2, D2 = np.concatenate([fidx[idx]] * 2), np.concatenate([a[idx]] * 2), np.concatenate([D[idx]] * 2)
            lv = self._l1x(st, f2, 1 - np.exp(-np.concatenate([xi - hh, xi + hh])), a2, D2)[0]
            lm, lp = lv[:k], lv[k:]
            c = (lp - 2.0 * l[idx] + lm) / hh**2
            g = (lp - lm) / (2.0 * hh)
            concave = c < 0
            step = np.clip(np.where(concave, -g / np.where(concave, c, -1.0), 0.0), -reach[idx], reach[idx])
            xn = xi + step
            ln = self._l1x(st, fidx[idx], 1 - np.exp(-xn), a[idx], D[idx])[0]
            # the best of the vertex and the two probes
            cand_x = np.stack([xn, xi - hh, xi + hh])
            cand_l = np.stack([ln, lm, lp])
            j = np.argmax(cand_l, axis=0)
            r = np.arange(k)
            better = cand_l[j, r] > l[idx]
            x[idx[better]], l[idx[better]] = cand_x[j, r][better], cand_l[j, r][better]
            width = np.where(concave, 1.0 / np.sqrt(np.where(concave, -c, 1.0)), hh)
            done = concave & (np.abs(step) < 0.05 * width) & (hh <= 4.0 * width)
            # shrink at least 8-fold: a width measured over a spacing far above it is not the peak's
            h[idx] = np.clip(np.minimum(2.0 * width, hh / 8.0), 1e-12, None)
            active[idx] = ~done & (x[idx] - h[idx] > 0.0) & (x[idx] + h[idx] < umax)
        return x, l

    def _bracket(self, centre_u):
        """The grid cells on either side of u (the search bracket)."""
        u = self._u
        j = np.clip(np.searchsorted(u, centre_u), 0, u.size - 1)
        return u[np.maximum(j - 1, 0)], u[np.minimum(j + 1, u.size - 1)]

    def _diagnose(self, st: _Stats, intervals: str = "all") -> Diagnosis:
        F, G = len(FAULTS), self._u.size
        a0, D0 = self._null_nuisance(st)
        B1, pad1 = self._basis_1x(float(a0[0]), D0[0])
        st = replace(st, B1=B1, pad1=pad1)
        l0, chi0 = (float(v[0]) for v in _loglik_1x(self._M1_0[None], self._m_0[None], st.y1, a0, D0, B1, pad1))
        # the grid at the null's nuisance, then each fault's best cell
        H = F * G
        lg = _loglik_1x(
            self._M1_tab.reshape((H,) + self._M1_tab.shape[2:]),
            self._m_tab.reshape((H,) + self._m_tab.shape[2:]),
            st.y1,
            np.repeat(a0, H),
            np.repeat(D0, H, axis=0),
            B1,
            pad1,
        )[0].reshape(F, G)
        rF = np.arange(F)
        A0, DD0 = np.repeat(a0, F), np.repeat(D0, F, axis=0)
        l_eps = self._l1x(st, rF, self._eps_score, A0, DD0)[0]
        at0 = (np.argmax(lg, axis=1) == 0) & (l_eps <= l0)  # maximum on the boundary s = 0
        j = np.argmax(lg, axis=1)
        lo, hi = self._u[np.maximum(j - 1, 0)], self._u[np.minimum(j + 1, G - 1)]
        u_hat, l_hat = self._search(st, rF, lo, hi, A0, DD0)
        u_hat, l_hat = np.where(at0, 0.0, u_hat), np.where(at0, l0, np.maximum(l_hat, l0))
        s_hat = 1.0 - np.exp(-u_hat)
        Tf = 2.0 * (l_hat - l0)
        obs_idx = self._obs_idx
        T = float(max((Tf[i] for i in obs_idx), default=0.0))
        threshold = self.threshold
        if obs_idx and self._c_single < T <= self._c_bonferroni:
            # between the bounds the decision depends on R: recompute it at this machine's fitted noise
            threshold = self._threshold_at(float(a0[0]), D0[0])
        detected = T > threshold
        # each hypothesis at its own noise (the faulted machine's covariance), then refined there
        ahat, Dhat, fit = A0.copy(), DD0.copy(), l_hat.copy()
        best = max(obs_idx, key=lambda i: Tf[i]) if obs_idx else 0
        st_best = st
        if detected and not at0[best]:
            # the isolated fault at its own noise and in the directions its own covariance trusts (the
            # healthy fit's D0 absorbs a faulted machine's misfit and can lift directions that the
            # faulted machine's model does not know); the other candidates stay at the healthy fit's
            moved = np.array([best])
            V, X = _local_rows(self._model_local(moved, s_hat[moved]), self.model_range, self._errL[None])
            P = _local_powers(V, st.Y)
            am, Dm, _ = _fit_nuisance(X, P, A0[moved], DD0[moved], st.floor)
            B_best, pad_best = self._basis_1x(float(am[0]), Dm[0], self._model_1x(moved, s_hat[moved])[0][0])
            st_best = replace(st, B1=B_best, pad1=pad_best)
            lo, hi = self._bracket(u_hat[moved])
            um, lm = self._search(st_best, moved, lo, hi, am, Dm)
            ahat[moved], Dhat[moved], u_hat[moved], fit[moved] = am, Dm, um, lm
            s_hat = 1.0 - np.exp(-u_hat)
        lo_end, hi_end = np.full(F, np.nan), np.full(F, np.nan)
        others = [i for i in range(F) if i != best] if intervals == "all" else []
        if others:
            w = np.array(others)
            lo_end[w], hi_end[w] = self._interval(st, w, u_hat[w], fit[w], ahat[w], Dhat[w])
        if intervals == "all" or detected:
            w = np.array([best])
            lo_end[w], hi_end[w] = self._interval(st_best, w, u_hat[w], fit[w], ahat[w], Dhat[w])
        obs = set(self.observable)
        cands = {
            f: Candidate(
                fault=f,
                estimate=float(s_hat[i]),
                interval=(float(lo_end[i]), float(hi_end[i])),
                fit=float(fit[i]),
                statistic=float(max(Tf[i], 0.0)),
                observable=f in obs,
            )
            for i, f in enumerate(FAULTS)
        }
        fs = self.layout.fs
        common = dict(candidates=cands, statistic=T, threshold=threshold, fit_none=l0, unobservable=self.unobservable)
        if not detected:
            return Diagnosis(
                detected=False,
                fault="none",
                severity=0.0,
                interval=(0.0, 0.0),
                gof=self._gof_dict(chi0, 0, pad1),
                noise_intensity=float(a0[0] / fs),
                measurement_noise=D0[0].copy(),
                evidence=f"T = {T:.4g} <= threshold {threshold:.4g} (false_alarm = {self.false_alarm:g})",
                **common,
            )
        fb = FAULTS[best]
        sl = slice(best, best + 1)
        chi = float(self._l1x(st_best, [best], s_hat[sl], ahat[sl], Dhat[sl])[1][0])
        gof = self._gof_dict(chi, 1, st_best.pad1)
        if gof["p_value"] < self.false_alarm:
            return Diagnosis(
                detected=True,
                fault="unknown",
                severity=math.nan,
                interval=(math.nan, math.nan),
                gof=gof,
                noise_intensity=float(ahat[best] / fs),
                measurement_noise=Dhat[best].copy(),
                evidence=(
                    f"detected (T = {T:.4g} > {threshold:.4g}) but no single fault explains the 1x lines: the best, "
                    f"{fb!r} at s = {s_hat[best]:.4g}, leaves residuals chi2 = {gof['statistic']:.4g} on "
                    f"{gof['dof']:g} degrees of freedom (p = {gof['p_value']:.3g} < {self.false_alarm:g})"
                ),
                **common,
            )
        c = cands[fb]
        return Diagnosis(
            detected=True,
            fault=fb,
            severity=c.estimate,
            interval=c.interval,
            gof=gof,
            noise_intensity=float(ahat[best] / fs),
            measurement_noise=Dhat[best].copy(),
            evidence=f"T_{fb} = {T:.4g} > threshold {threshold:.4g}; fit p = {gof['p_value']:.3g}",
            **common,
        )

    def _gof_dict(self, chi: float, fitted: int, pad1: np.ndarray) -> dict[str, float]:
        dof = 2.0 * float(np.sum(1.0 - pad1)) - fitted  # the trusted directions of the 1x bins
        return {"statistic": chi, "dof": dof, "p_value": float(scipy.stats.chi2.sf(chi, dof))}

    def _interval(self, st, fidx, u_hat, l_hat, a, D, rounds: int = 3, points: int = 8):
        """95 % profile-likelihood interval per fault: where 2 (l_hat - l) crosses chi2_1(0.95), each side.

        The crossing is bracketed between u_hat (inside) and the bound (outside, unless the bound is
        itself inside: the interval then reaches it), narrowed by ``rounds`` passes of ``points``
        evaluations in one call, and placed by linear interpolation in the last cell.
        """
        half = 0.5 * _CHI2_95
        umax = self._u[-1]
        n = fidx.size
        ff = np.concatenate([fidx, fidx])
        aa, DD = np.concatenate([a, a]), np.concatenate([D, D])
        target = np.concatenate([l_hat, l_hat]) - half
        inside = np.concatenate([u_hat, u_hat])
        bound = np.concatenate([np.zeros(n), np.full(n, umax)])
        l_end = self._l1x(st, ff, 1 - np.exp(-bound), aa, DD)[0]
        reaches = l_end >= target
        outside, l_out = bound.copy(), l_end.copy()
        l_in = np.concatenate([l_hat, l_hat])
        # the first pass spreads geometrically from u_hat: intervals are often tiny against the bracket
        t = np.concatenate([[0.0], np.geomspace(1e-7, 1.0, points - 1)])
        for k in range(rounds):
            tt = t if k == 0 else np.linspace(0.0, 1.0, points)
            x = inside[:, None] + (outside - inside)[:, None] * tt[None, :]
            lv = self._l1x(
                st, np.repeat(ff, points), 1 - np.exp(-x.ravel()), np.repeat(aa, points), np.repeat(DD, points, axis=0)
            )[0].reshape(2 * n, points)
            ins = lv >= target[:, None]
            # the last point inside before the first point outside
            first_out = np.argmax(~ins, axis=1)
            first_out = np.where(np.any(~ins, axis=1), first_out, points - 1)
            j = np.maximum(first_out - 1, 0)
            r = np.arange(2 * n)
            inside, l_in = x[r, j], lv[r, j]
            outside, l_out = x[r, first_out], lv[r, first_out]
        with np.errstate(all="ignore"):
            frac = np.clip((l_in - target) / (l_in - l_out), 0.0, 1.0)
        end = np.where(np.isfinite(frac), inside + frac * (outside - inside), inside)
        end = np.where(reaches, bound, end)
        s_end = 1.0 - np.exp(-end)
        return s_end[:n], np.minimum(s_end[n:], S_MAX)


def _correlation(Ieff: np.ndarray, idx: Sequence[int]) -> np.ndarray:
    """Correlation of the efficient scores of the faults ``idx``."""
    sub = Ieff[np.ix_(idx, idx)]
    sd = np.sqrt(np.clip(np.diag(sub), 1e-300, None))
    R = sub / np.outer(sd, sd)
    return 0.5 * (R + R.T) + 1e-9 * np.eye(len(idx))


def _hann(N: int) -> np.ndarray:
    return _hann_cached(int(N))


@functools.lru_cache(maxsize=8)
def _hann_cached(N: int) -> np.ndarray:
    w = scipy.signal.get_window("hann", N)
    w.flags.writeable = False
    return w


def _max_chi_bar_quantile(R: np.ndarray, alpha: float) -> float:
    """c with P(max_f (Z_f^+)^2 <= c) = 1 - alpha, Z ~ N(0, R): Phi_R(sqrt(c) 1) = 1 - alpha."""
    d = R.shape[0]
    if d == 1:
        return float(scipy.stats.norm.ppf(1 - alpha) ** 2)

    def miss(x):
        cdf = scipy.stats.multivariate_normal.cdf(
            np.full(d, x),
            np.zeros(d),
            R,
            allow_singular=True,
            maxpts=4000 * d,
            abseps=1e-5,
            releps=1e-4,
            rng=np.random.default_rng(12),
        )
        return float(cdf) - (1 - alpha)

    lo = float(scipy.stats.norm.ppf(1 - alpha))  # max over d >= the single one
    hi = float(scipy.stats.norm.ppf(1 - alpha / d))  # Bonferroni
    x = scipy.optimize.brentq(miss, lo - 1e-6, hi + 1e-6, xtol=1e-4)
    return float(x * x)


# --------------------------------------------------------------------------- top level
@functools.lru_cache(maxsize=8)
def _cached_diagnoser(params, model, dofs, speeds, fs, n_samples, false_alarm, noise_model) -> Diagnoser:
    return Diagnoser(params, model, dofs, speeds, fs, n_samples, false_alarm, noise_model)


def diagnose(
    records: Any,
    fs: float = 1000.0,
    speeds_hz: Sequence[float] | None = None,
    dofs: Sequence[str] = ("y1", "y2", "z1", "z2"),
    params: Parameters | None = None,
    model: str = "paper",
    false_alarm: float = 0.01,
    noise_model: str = "zoh",
    intervals: str = "all",
) -> Diagnosis:
    """Detect, isolate and size a single fault of Table 2.3 from steady records of the machine.

    Parameters
    ----------
    records : (n_speeds, N, n_dofs) array
        Displacements [m] (rotations [rad]), one steady record per speed condition, sampled at
        ``fs``, t = 0 at the keyphasor mark (n(t) = [cos Omega t, sin Omega t], as
        :func:`rotorlib.simulate`).  Each speed must make an integer number of turns in the record.
    fs : float
        Sample rate [Hz].
    speeds_hz : sequence of float, optional
        The speed conditions [Hz], one per record; ``params.speeds_hz`` when omitted.
    dofs : sequence of str
        The DOFs the probes measure (columns of the records).
    params : Parameters, optional
        The healthy machine (the baseline model); the paper's when omitted.
    model : str
        The baseline model, a name in :data:`rotorlib.MODELS`.
    false_alarm : float
        Probability of declaring a healthy machine faulty, in (0, 1).
    noise_model : {"zoh", "continuous"}
        How the noise force was generated (see the module docstring).
    intervals : {"all", "best"}
        Every candidate's 95 % interval, or only the isolated fault's (faster; others NaN).

    Returns
    -------
    Diagnosis
        ``detected``, ``fault`` ("none" | one of FAULTS | "unknown"), ``severity``, ``interval``
        (95 %), ``candidates`` (per fault: estimate, interval, fit) and the evidence.

    Builds (and caches, keyed by its arguments) one :class:`Diagnoser` and calls it.

    Examples
    --------
    >>> import numpy as np, rotorlib
    >>> p = rotorlib.Parameters()
    >>> faulty = rotorlib.apply_fault(p, "unbalance", 0.3)
    >>> sims = [rotorlib.simulate(rotorlib.assemble(faulty, 2 * np.pi * f), duration=2.0, seed=i)
    ...         for i, f in enumerate((20.0, 60.0))]
    >>> rec = np.stack([r.q[:, [0, 1, 3, 4]] for r in sims])
    >>> d = rotorlib.diagnose(rec, fs=1000.0, speeds_hz=[20.0, 60.0], params=p)
    >>> best = max(d.candidates.values(), key=lambda c: c.statistic)
    >>> d.detected, best.fault, round(best.estimate, 2)
    (True, 'unbalance', 0.3)
    """
    params = as_parameters(params)
    check_instance("params", params, Parameters, "a rotorlib.Parameters")
    x = check_records(records)
    speeds = params.speeds_hz if speeds_hz is None else speeds_hz
    try:
        speeds_t = tuple(float(v) for v in np.atleast_1d(np.asarray(speeds, dtype=float)))
    except (TypeError, ValueError):
        raise ValueError(f"speeds_hz={speeds_hz!r} is not allowed; need a non-empty 1-D sequence of Hz > 0") from None
    if len(speeds_t) != x.shape[0]:
        raise ValueError(
            f"speeds_hz={list(speeds_t)} is not allowed: it gives {len(speeds_t)} speeds but records holds "
            f"{x.shape[0]} "
            "(one record per speed condition)"
        )
    if isinstance(dofs, str):
        dofs = (dofs,)
    try:
        dofs_t = tuple(dofs)
    except TypeError:
        raise ValueError(f"dofs={dofs!r} is not allowed; need a sequence of DOF names") from None
    if len(dofs_t) != x.shape[2]:
        raise ValueError(
            f"dofs={dofs_t} is not allowed: it names {len(dofs_t)} probes but records holds {x.shape[2]} columns"
        )
    fs = check_real("fs", fs, positive=True, unit="Hz")
    fa = _check_false_alarm(false_alarm)
    check_choice("model", model, MODELS)
    check_choice("noise_model", noise_model, NOISE_MODELS)
    try:
        dg = _cached_diagnoser(params, model, dofs_t, speeds_t, fs, x.shape[1], fa, noise_model)
    except TypeError:  # unhashable pieces: build without the cache
        dg = Diagnoser(params, model, dofs_t, speeds_t, fs, x.shape[1], fa, noise_model)
    check_choice("intervals", intervals, INTERVALS)
    return dg._diagnose(dg._stats(x), intervals)


# --------------------------------------------------------------------------- identifiability
def _fisher_at(
    fault, severity, params, model, dofs, speeds_hz, duration, fs, noise_intensity, measurement_noise, noise_model
):
    """Efficient information (5, 5) of the statistic of :func:`diagnose` at one machine."""
    params = as_parameters(params)
    if fault not in FAULTS:
        raise ValueError(f"fault={fault!r} is not allowed; choose one of {FAULTS}")
    if not is_finite_real(severity) or not 0.0 <= severity < S_MAX:
        raise ValueError(f"severity={severity!r} is not allowed; need a number in [0, {S_MAX}]")
    fs = check_real("fs", fs, positive=True, unit="Hz")
    duration = check_real("duration", duration, positive=True, unit="s")
    N = int(round(duration * fs))
    W = (
        params.noise_intensity
        if noise_intensity is None
        else check_real("noise_intensity", noise_intensity, positive=True, unit="N^2 s")
    )
    Dm = check_real("measurement_noise", measurement_noise, non_negative=True, unit="m^2")
    check_choice("model", model, MODELS)
    check_choice("noise_model", noise_model, NOISE_MODELS)
    probe = assemble(params, 1.0, model=model)
    dofs = _check_dofs(dofs, probe.dofs)
    speeds_hz = params.speeds_hz if speeds_hz is None else speeds_hz
    lay = _layout(speeds_hz, fs, N, dofs)
    base_s = {fault: float(severity)}
    plist = [_machine(params, base_s)]
    central = []
    for f in FAULTS:
        s0 = base_s.get(f, 0.0)
        c = s0 >= 2 * _EPS_DIFF
        central.append(c)
        steps = (s0 - _EPS_DIFF, s0 + _EPS_DIFF) if c else (s0 + _EPS_DIFF, s0 + 2 * _EPS_DIFF)
        plist += [_machine(params, {**base_s, f: x}) for x in steps]
    M, err, m = _bin_models(plist, model, lay, noise_model)
    err_k = err.max(axis=0)
    errL = np.repeat(err_k, lay.local.shape[1])
    M1, m1 = M[:, :, 0], m
    A, B = slice(1, None, 2), slice(2, None, 2)
    cen = np.array(central)[:, None, None]
    dm = np.where(cen, (m1[B] - m1[A]) / (2 * _EPS_DIFF), (-3 * m1[0] + 4 * m1[A] - m1[B]) / (2 * _EPS_DIFF))
    cen = cen[..., None]
    dM1 = np.where(cen, (M1[B] - M1[A]) / (2 * _EPS_DIFF), (-3 * M1[0] + 4 * M1[A] - M1[B]) / (2 * _EPS_DIFF))
    a = W * fs
    ML = M[0, :, 1:].reshape((-1,) + M.shape[-2:])
    if Dm > 0:
        D = np.full(len(dofs), Dm)
    else:
        D = D_FLOOR * a * np.real(np.einsum("bpp->p", ML)) / ML.shape[0]
    B1, pad1 = _basis(a * M1[0] + np.diag(D)[None], MODEL_RANGE, _ROUNDING_MARGIN * a * err_k)
    return _fisher_1x(M1[0], dM1, dm, a, D, B1, pad1, ML, MODEL_RANGE, errL)


def fisher_information(
    fault: str = "k1",
    severity: float = 0.0,
    *,
    params: Parameters | None = None,
    model: str = "paper",
    dofs: Sequence[str] = ("y1", "y2", "z1", "z2"),
    speeds_hz: Sequence[float] | None = None,
    duration: float = 10.0,
    fs: float = 1000.0,
    noise_intensity: float | None = None,
    measurement_noise: float = 0.0,
    noise_model: str = "zoh",
) -> np.ndarray:
    """Efficient Fisher information (5, 5) over the five fault directions at one machine.

    The machine is ``params`` with ``fault`` at ``severity``; direction i is the severity of
    ``FAULTS[i]`` (the faults change distinct parameters, so they compose).  The information is that
    of the 1x likelihood :func:`diagnose` maximises (the module docstring: means and exact
    finite-record covariances of the 1x bins) for records of ``duration`` [s] at ``fs`` [Hz] from
    the probes ``dofs`` at ``speeds_hz``, with noise intensity W (``params.noise_intensity`` by
    default) and measurement-noise variance ``measurement_noise`` [m^2] per probe; the nuisance
    (log W, log D) is projected out (I_tt - I_tn I_nn^+ I_nt, I_nn with the local bins' share).
    Its inverse bounds the covariance of the severities estimated from the 1x lines; entry (i, i)
    alone, 1 / I_ii, bounds the variance of s_i when the fault is known to be FAULTS[i].
    """
    return _fisher_at(
        fault, severity, params, model, dofs, speeds_hz, duration, fs, noise_intensity, measurement_noise, noise_model
    )


def cramer_rao(
    fault: str,
    severity: float,
    *,
    params: Parameters | None = None,
    model: str = "paper",
    dofs: Sequence[str] = ("y1", "y2", "z1", "z2"),
    speeds_hz: Sequence[float] | None = None,
    duration: float = 10.0,
    fs: float = 1000.0,
    noise_intensity: float | None = None,
    measurement_noise: float = 0.0,
    noise_model: str = "zoh",
) -> float:
    """Cramér-Rao standard deviation of the severity estimate of a known single fault.

    sqrt(1 / I_ff) with I the efficient information of :func:`fisher_information` (nuisance -- noise
    intensity and measurement noise -- accounted for, the other faults held at zero).  ``inf`` when
    the probes carry no information about the fault.
    """
    I = fisher_information(
        fault,
        severity,
        params=params,
        model=model,
        dofs=dofs,
        speeds_hz=speeds_hz,
        duration=duration,
        fs=fs,
        noise_intensity=noise_intensity,
        measurement_noise=measurement_noise,
        noise_model=noise_model,
    )
    i = I[FAULTS.index(fault), FAULTS.index(fault)]
    return float(1.0 / math.sqrt(i)) if i > 0 else math.inf


def detectable_severity(
    fault: str,
    *,
    params: Parameters | None = None,
    model: str = "paper",
    dofs: Sequence[str] = ("y1", "y2", "z1", "z2"),
    speeds_hz: Sequence[float] | None = None,
    duration: float = 10.0,
    fs: float = 1000.0,
    noise_intensity: float | None = None,
    measurement_noise: float = 0.0,
    false_alarm: float = 0.01,
    noise_model: str = "zoh",
) -> float:
    """Minimal detectable severity: the s at which the single-fault GLRT reaches 50 % power.

    Local (Fisher) approximation: the signed root of T_f is ~ N(s sqrt(I_ff(0)), 1), so the test
    ``T_f > z_{1-false_alarm}^2`` has 50 % power at s = z_{1-false_alarm} / sqrt(I_ff(0)), with I the
    efficient information of :func:`fisher_information` at the healthy machine.  Returns ``inf``
    when that s exceeds :data:`S_MAX` (the fault is unobservable with these probes at this noise).
    """
    fa = _check_false_alarm(false_alarm)
    I = fisher_information(
        fault,
        0.0,
        params=params,
        model=model,
        dofs=dofs,
        speeds_hz=speeds_hz,
        duration=duration,
        fs=fs,
        noise_intensity=noise_intensity,
        measurement_noise=measurement_noise,
        noise_model=noise_model,
    )
    i = I[FAULTS.index(fault), FAULTS.index(fault)]
    if not i > 0:
        return math.inf
    s = float(scipy.stats.norm.ppf(1 - fa) / math.sqrt(i))
    return s if s <= S_MAX else math.inf
