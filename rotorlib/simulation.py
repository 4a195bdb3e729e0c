"""Exact time response of Eq 2.16 to the unbalance n(t) and the white noise u(t), batched over cases.

:func:`simulate` samples x = (q, q') at t_k = k / fs, k = 0..N-1, N = round(duration * fs), by the
exact recurrence of :mod:`rotorlib.discretise`

    x_{k+1} = Phi x_k + Gamma_n n(t_k) + Gamma_u u_k          ("zoh" noise)
    x_{k+1} = Phi x_k + Gamma_n n(t_k) + eta_k                 ("continuous" noise)

so the only errors are rounding errors: no time-step error, for the harmonic input too (it is the
solution of an exact rotation n' = [[0, -Omega], [Omega, 0]] n, built into the matrix exponential).
The sampled phase Omega t_k is reduced modulo 2 pi from the integer step count.

Noise, in physical units
------------------------
``noise_intensity`` W is the two-sided power spectral density of the scalar force u(t) of Eq 2.9
[N^2 s] (Simulink's "noise power").

``"zoh"`` (default)
    Simulink's band-limited white noise block: u is held constant over each sample interval at
    independent Gaussian values u_k of variance W * fs [N^2].  Its PSD is W sinc^2(f / fs), i.e. W
    at low frequency.  The recurrence integrates this held force exactly.
``"continuous"``
    Ideal white noise of PSD W; the exact discrete equivalent is a Gaussian state increment eta_k
    of covariance W * Q_d (Van Loan).  No force samples exist in this model.

Initial state
-------------
``initial="steady"`` (default) starts on the periodic unbalance steady state of
:func:`rotorlib.response.unbalance_response` plus a draw, from the same seeded generator, of the
*stationary* noise covariance of the chosen noise model (the discrete Lyapunov solution for
``"zoh"``, the continuous one for ``"continuous"``): the record is stationary from its first sample,
which matters for lightly damped readings whose transient outlasts a 10 s record.
``initial="zero"`` starts at rest, x_0 = 0, and shows the start-up transient.

Randomness
----------
All draws come from ``numpy.random.default_rng(seed)``, in this order: the N noise samples
(``"zoh"``: N standard normals; ``"continuous"``: N x 2n), then 2n standard normals for the initial
noise state.  The same seed gives the same arrays bit for bit.

Algorithm
---------
A case is diagonalised, A = V diag(lambda) V^-1, and its modal coordinates run as one-pole
recurrences z_{k+1} = e^{lambda dt} z_k + (noise input), batched over all cases and modes, in
blocks of time steps (only one of each complex-conjugate pair is run; the state is V z with the
pair's real part doubled).  The harmonic input is taken out exactly by the periodic solution of
the *discrete* modal recurrence (built from the matrix-exponential Gamma_n, not from the continuous
frequency response, so the tests comparing the two are not circular); the recurrence carries the
noise and the transient x_0 - x_p(0) only.  With "zoh" noise and no mode that the noise cannot
reach, each mode runs z_j / g_j (g_j its noise gain), whose input is the same real sample for all
modes of a case.  When V is ill conditioned (cond > 1e8, e.g. at critical damping) the case falls
back to the dense recurrence x_{k+1} = Phi x_k + Gamma_n n(t_k) + ...; ``method`` forces either
route.  The stationary covariance of the steady start is the closed form in modal coordinates
(its Lyapunov residual is ~1e-13; scipy's solvers, used on the dense route, reach ~1e-11).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from .discretise import discretise_stack, state_space_stack, van_loan_stack
from .matrices import System
from .response import noise_covariance, unbalance_amplitudes_stack

__all__ = ["Simulation", "simulate", "run_batch", "case_seed", "check_fs", "NOISE_MODELS", "INITIAL_STATES", "METHODS"]

NOISE_MODELS = ("zoh", "continuous")
INITIAL_STATES = ("steady", "zero")
METHODS = ("auto", "modal", "dense")
_COND_LIMIT = 1e8
_BLOCK = 64  # time steps per vectorised block: block x cases x modes complex stays in cache
_TWO_PI = 2.0 * np.pi


# --------------------------------------------------------------------------- validation helpers
def _real(name: str, value: Any, *, positive: bool = False, nonneg: bool = False) -> float:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    if not ok or not math.isfinite(value):
        raise ValueError(f"{name}={value!r} is not allowed; need a finite real number")
    if positive and not value > 0:
        raise ValueError(f"{name}={value!r} is not allowed; need a value > 0")
    if nonneg and not value >= 0:
        raise ValueError(f"{name}={value!r} is not allowed; need a value >= 0")
    return float(value)


def _choice(name: str, value: Any, allowed: Sequence[str]) -> str:
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not allowed; choose one of {tuple(allowed)}")
    return value


def _seed_sequence(seed: Any) -> np.random.SeedSequence:
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0:
        return np.random.SeedSequence(int(seed))
    raise ValueError(f"seed={seed!r} is not allowed; need an int >= 0 or a numpy.random.SeedSequence")


def case_seed(seed: int, speed: float) -> np.random.SeedSequence:
    """The seed of the noise record at rotation speed ``speed`` [rad/s] in :func:`rotorlib.faults.sweep`.

    It depends on (seed, speed) only -- not on the fault, the batching or the executor -- so every
    fault and severity at one speed sees the same noise record (common random numbers: spectra of
    a fault and of the normal machine differ by the fault alone).  ``simulate(system,
    seed=case_seed(seed, speed))`` reproduces a sweep case.
    """
    s = _seed_sequence(seed)
    bits = int(np.float64(_real("speed", speed, nonneg=True)).view(np.uint64))
    return np.random.SeedSequence([*np.atleast_1d(s.entropy).tolist(), bits & 0xFFFFFFFF, bits >> 32])


# --------------------------------------------------------------------------- result
@dataclass(frozen=True, eq=False)
class Simulation:
    """A simulated record.

    Attributes
    ----------
    t : (N,) array
        Sample instants k / fs [s].
    q : (N, n) array
        Displacements of Eq 2.1 (m, rotations in rad), columns in ``system.dofs`` order.
    v : (N, n) array
        Velocities q' (m/s, rad/s).
    fs : float
        Sample rate [Hz].
    system : System
    u : (N,) array or None
        The held noise force samples u_k [N] of the ``"zoh"`` model (None otherwise / noise off):
        feed them to another solver to reproduce the record.
    settings : dict
        duration, noise_intensity, seed, initial, unbalance, noise, noise_model, method.
    """

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    fs: float
    system: System
    u: np.ndarray | None
    settings: dict = field(default_factory=dict)

    def dof(self, name: str) -> np.ndarray:
        """The displacement column of DOF ``name`` (e.g. ``"y2"``)."""
        return self.q[:, self.system.dof_index(name)]

    def velocity(self, name: str) -> np.ndarray:
        """The velocity column of DOF ``name``."""
        return self.v[:, self.system.dof_index(name)]

    @property
    def x(self) -> np.ndarray:
        """The state (q, q') of Eq 2.17, shape (N, 2n)."""
        return np.hstack([self.q, self.v])


# --------------------------------------------------------------------------- batched engine
def _sqrt_psd(P: np.ndarray) -> np.ndarray:
    """Symmetric square roots of a stack of covariance matrices (negative rounding clipped)."""
    w, U = np.linalg.eigh(0.5 * (P + np.swapaxes(P, -1, -2)))
    return (U * np.sqrt(np.clip(w, 0.0, None))[..., None, :]) @ np.swapaxes(U, -1, -2)


def _stationary_modal(lam, Vinv, V, Bq, dt, noise_model, W, fs):
    """Stationary covariance of the sampled state in closed form in modal coordinates (stack).

    zoh: X_m[i, j] = W fs g_i g_j^* / (1 - mu_i mu_j^*), g = V^-1 Gamma_u;
    continuous: X_m[i, j] = -W b_i b_j^* / (lambda_i + lambda_j^*), b = V^-1 B.
    """
    g = (Vinv @ Bq)[..., 0]
    s = lam[:, :, None] + np.conj(lam[:, None, :])
    num = g[:, :, None] * np.conj(g[:, None, :])
    if noise_model == "zoh":
        Xm = W * fs * num / (-np.expm1(s * dt))
    else:
        Xm = -W * num / s
    X = np.real(V @ Xm @ np.conj(np.swapaxes(V, 1, 2)))
    return 0.5 * (X + np.swapaxes(X, 1, 2))


def run_batch(systems: Sequence[System], n_samples: int, fs: float, *, noise_intensity: float,
              seeds: Sequence[np.random.SeedSequence], source: Sequence[int], rows: Sequence[int] | None = None,
              initial: str = "steady", unbalance: bool = True, noise: bool = True, noise_model: str = "zoh",
              method: str = "auto", return_noise: bool = False, progress_cb=None):
    """Simulate C systems of equal size at once (the engine of :func:`simulate` and the sweep).

    ``seeds[source[c]]`` seeds case c (cases sharing a source share their random draws).  Returns
    ``(out, u)`` with ``out`` (C, N, R) the state rows ``rows`` (all 2n when None) and ``u`` the held
    noise samples (C, N) [N] (``"zoh"`` with noise and ``return_noise``) or None.  Inputs are assumed
    validated by the caller.  ``progress_cb(fraction)`` is called after each block of time steps
    with the fraction of the whole batch's work it completed.
    """
    C = len(systems)
    N = int(n_samples)
    dt = 1.0 / fs
    W = float(noise_intensity)
    noise = bool(noise) and W > 0
    M = np.stack([s.M for s in systems])
    P = np.stack([s.P for s in systems])
    Q = np.stack([s.Q for s in systems])
    H = np.stack([s.H for s in systems])
    A, B, E = state_space_stack(M, P, Q, np.stack([s.S for s in systems]), H)
    m = A.shape[1]
    rows = np.arange(m) if rows is None else np.asarray(rows, int)
    Omega = np.array([s.speed for s in systems], float)
    d = discretise_stack(A, B, E, Omega, dt)
    Phi, Gn, Gu = d.Phi, d.Gamma_n, d.Gamma_u
    theta = Omega * dt  # phase advance of n(t) per sample [rad]

    # ---- random draws: per source, noise record then initial-state normals
    src = np.asarray(source, int)
    w_src: dict[int, np.ndarray] = {}
    xi0_src: dict[int, np.ndarray] = {}
    if noise:
        for k in sorted(set(src.tolist())):
            rng = np.random.default_rng(seeds[k])
            w_src[k] = rng.standard_normal(N) if noise_model == "zoh" else rng.standard_normal((N, m))
            xi0_src[k] = rng.standard_normal(m)
    # noise input matrix in state coordinates: zoh (C, m, 1) per unit normal; continuous (C, m, m)
    if noise and noise_model == "zoh":
        Gw = Gu * math.sqrt(W * fs)
    elif noise:
        Gw = _sqrt_psd(W * van_loan_stack(A, B, dt))
    else:
        Gw = None

    # ---- modal decomposition and choice of route
    lam, V = np.linalg.eig(A)
    lam = lam.astype(complex)
    V = V.astype(complex)
    with np.errstate(all="ignore"):
        cond = np.linalg.cond(V)
    modal_ok = np.isfinite(cond) & (cond < _COND_LIMIT)
    if method == "modal":
        if not modal_ok.all():
            raise ValueError(f"method='modal' is not allowed here: eigenvector condition {cond.max():.3g} >= {_COND_LIMIT:g}")
        modal_ok[:] = True
    elif method == "dense":
        modal_ok[:] = False
    Vinv = np.empty_like(V)
    if modal_ok.any():
        Vinv[modal_ok] = np.linalg.inv(V[modal_ok])

    # ---- initial state
    x0 = np.zeros((C, m))
    if initial == "steady":
        if unbalance:
            qh = unbalance_amplitudes_stack(M, P, Q, H, Omega)
            x0 += np.concatenate([qh.real, np.real(1j * Omega[:, None] * qh)], axis=1)
        if noise:
            X = np.empty((C, m, m))
            if modal_ok.any():
                Bq = Gu if noise_model == "zoh" else B
                X[modal_ok] = _stationary_modal(lam[modal_ok], Vinv[modal_ok], V[modal_ok], Bq[modal_ok],
                                                dt, noise_model, W, fs)
            for c in np.flatnonzero(~modal_ok):
                X[c] = noise_covariance(systems[c], W, fs=fs, noise_model=noise_model)
            xi0 = np.stack([xi0_src[k] for k in src])
            x0 += (_sqrt_psd(X) @ xi0[:, :, None])[:, :, 0]

    out = np.empty((C, N, len(rows)))
    k_all = np.arange(N)

    def phases(cases, k0, k1):
        """Omega t_k mod 2 pi from the integer step count, shape (T, c)."""
        return np.mod(k_all[k0:k1, None] * theta[None, cases], _TWO_PI)

    def drive(cases, Gn_c, Gw_c, k0, k1):
        """Inputs u_k (T, c, K) for steps k0..k1-1 in the coordinates of Gn_c / Gw_c (None: off)."""
        T = k1 - k0
        dtype = complex if np.iscomplexobj(Gw_c) or np.iscomplexobj(Gn_c) else float
        U = np.zeros((T, len(cases), (Gw_c if Gn_c is None else Gn_c).shape[1]), dtype)
        if Gn_c is not None:
            ph = phases(cases, k0, k1)
            U += np.cos(ph)[:, :, None] * Gn_c[None, :, :, 0] + np.sin(ph)[:, :, None] * Gn_c[None, :, :, 1]
        if Gw_c is not None:
            if noise_model == "zoh":
                wk = np.stack([w_src[k][k0:k1] for k in src[cases]], axis=1)  # (T, c)
                U += wk[:, :, None] * Gw_c[None, :, :, 0]
            else:
                xi = np.stack([w_src[k][k0:k1] for k in src[cases]], axis=1)  # (T, c, m)
                U += np.einsum("ckj,tcj->tck", Gw_c, xi)
        return U

    # ---- modal route: one-pole recurrences, one per kept mode.  The harmonic input is taken out
    # by the exact periodic solution of the *discrete* modal recurrence,
    #   z_p[k] = alpha e^{j k theta} / (e^{j theta} - mu) + beta e^{-j k theta} / (e^{-j theta} - mu),
    # alpha, beta = (a -/+ j b) / 2 for the modal input a cos + b sin; the recurrence then runs the
    # noise and the transient z_0 - z_p[0] only.
    mc = np.flatnonzero(modal_ok)
    if mc.size:
        lm = lam[mc]
        keep = lm.imag >= 0.0
        order = np.argsort(~keep, axis=1, kind="stable")
        K = int(keep.sum(axis=1).max())
        sel = order[:, :K]
        kept = np.take_along_axis(keep, sel, axis=1)
        lsel = np.take_along_axis(lm, sel, axis=1)
        weight = np.where(kept, np.where(lsel.imag > 0, 2.0, 1.0), 0.0)
        mu = np.where(kept, np.exp(lsel * dt), 0.0)
        Vi_sel = np.take_along_axis(Vinv[mc], sel[:, :, None], axis=1)  # (c, K, m)
        Gw_m = (Vi_sel @ Gw[mc]) if noise else None
        z = (Vi_sel @ x0[mc][:, :, None])[:, :, 0]
        Vout = np.take_along_axis(V[mc][:, rows, :], sel[:, None, :], axis=2) * weight[:, None, :]
        Yc = None
        if unbalance:
            ab = Vi_sel @ Gn[mc]  # (c, K, 2)
            alpha = 0.5 * (ab[:, :, 0] - 1j * ab[:, :, 1])
            beta = 0.5 * (ab[:, :, 0] + 1j * ab[:, :, 1])
            ej = np.exp(1j * theta[mc])[:, None]
            zp_plus = np.where(kept, alpha / (ej - mu), 0.0)
            zp_minus = np.where(kept, beta / (np.conj(ej) - mu), 0.0)
            z = z - (zp_plus + zp_minus)
            # output rows: Re(Vout z_p[k]) = Re(Yc e^{j k theta})
            Yc = np.einsum("crk,ck->cr", Vout, zp_plus) + np.conj(np.einsum("crk,ck->cr", Vout, zp_minus))
        if Yc is not None:  # cos / sin of Omega t_k once per distinct speed
            th_u, th_inv = np.unique(theta[mc], return_inverse=True)
        # zoh noise enters mode j as g_j u_k.  When no kept g_j vanishes, run zeta_j = z_j / g_j instead,
        # whose input is the same real sample u_k for every mode of a case (no input array to build),
        # and fold g_j into the output weights.
        zeta = False
        if noise and noise_model == "zoh":
            g = Gw_m[:, :, 0]
            ga = np.where(kept, np.abs(g), np.inf)
            if np.all(ga > 1e-14 * np.max(np.where(kept, np.abs(g), 0.0), axis=1, keepdims=True)):
                zeta = True
                gdiv = np.where(kept, g, 1.0)
                z = z / gdiv
                Vout = Vout * gdiv[:, None, :]
        # Re(sum_k V z) = sum_k (V.re z.re - V.im z.im): interleave to match complex128 memory layout
        Vout_re = np.stack([Vout.real, -Vout.imag], axis=-1).reshape(mc.size, len(rows), 2 * K).transpose(0, 2, 1).copy()
        wblk = np.empty((_BLOCK, mc.size, K), complex)
        Gw_ri = Gw_m[:, :, 0].copy().view(float).reshape(mc.size, K, 2) if (noise and noise_model == "zoh") else None
        if noise:
            keys = sorted(w_src)
            w_all = np.stack([w_src[k] for k in keys])  # (sources, N[, m])
            src_mc = np.searchsorted(keys, src[mc])
        for k0 in range(0, N, _BLOCK):
            k1 = min(N, k0 + _BLOCK)
            T = k1 - k0
            Z = np.empty((T, mc.size, K), complex)
            Z[0] = z
            if zeta:
                wk = w_all[:, k0:k1][src_mc].T[:, :, None]  # (T, c, 1), real
                Zre = Z.view(float)[:, :, 0::2]  # real parts, (T, c, K)
                for t in range(1, T):
                    np.multiply(mu, Z[t - 1], out=Z[t])
                    Zre[t] += wk[t - 1]
                z = mu * Z[-1]
                z.real += wk[-1]
            elif noise:
                U = wblk[:T]
                if noise_model == "zoh":
                    wk = w_all[:, k0:k1][src_mc].T  # (T, c)
                    # real arithmetic on the (re, im) pairs: no casting of the real samples to complex
                    np.multiply(wk[:, :, None, None], Gw_ri[None], out=U.view(float).reshape(T, mc.size, K, 2))
                else:
                    xi = np.swapaxes(w_all[:, k0:k1][src_mc], 0, 1)  # (T, c, m)
                    np.einsum("ckj,tcj->tck", Gw_m, xi, out=U)
                for t in range(1, T):
                    np.multiply(mu, Z[t - 1], out=Z[t])
                    Z[t] += U[t - 1]
                z = mu * Z[-1] + U[-1]
            else:
                for t in range(1, T):
                    np.multiply(mu, Z[t - 1], out=Z[t])
                z = mu * Z[-1]
            y = np.matmul(Z.view(float).transpose(1, 0, 2), Vout_re)  # Re(Vout z) as a real product
            if Yc is not None:
                ph = np.mod(k_all[None, k0:k1] * th_u[:, None], _TWO_PI)  # (speeds, T)
                cs, sn = np.cos(ph)[th_inv][:, :, None], np.sin(ph)[th_inv][:, :, None]
                y += Yc.real[:, None, :] * cs - Yc.imag[:, None, :] * sn
            if k0 == 0:
                y[:, 0, :] = x0[mc][:, rows]  # the initial state itself, not its modal round trip
            out[mc, k0:k1, :] = y
            if progress_cb is not None:
                progress_cb(T / N * mc.size / C)

    # ---- dense route: x_{k+1} = Phi x_k + u_k, harmonic input sampled step by step
    dc = np.flatnonzero(~modal_ok)
    if dc.size:
        Ph = Phi[dc]
        x = x0[dc].copy()
        for k0 in range(0, N, _BLOCK):
            k1 = min(N, k0 + _BLOCK)
            U = np.zeros((k1 - k0, dc.size, m))
            if noise:
                U += drive(dc, None, Gw[dc], k0, k1)
            if unbalance:
                U += drive(dc, Gn[dc], None, k0, k1)
            X = np.empty_like(U)
            X[0] = x
            for t in range(1, k1 - k0):
                np.einsum("cij,cj->ci", Ph, X[t - 1], out=X[t])
                X[t] += U[t - 1]
            x = np.einsum("cij,cj->ci", Ph, X[-1]) + U[-1]
            out[dc, k0:k1, :] = np.swapaxes(X[:, :, rows], 0, 1)
            if progress_cb is not None:
                progress_cb((k1 - k0) / N * dc.size / C)

    u = None
    if return_noise and noise and noise_model == "zoh":
        u = np.stack([w_src[k] for k in src]) * math.sqrt(W * fs)
    return out, u


def check_fs(fs: float, highest_hz: float, what: str) -> None:
    """ValueError unless fs > 2 x the highest frequency asked for (Nyquist)."""
    if not fs > 2.0 * highest_hz:
        raise ValueError(
            f"fs={fs!r} is not allowed; need fs > 2 x the highest frequency asked for ({what}: "
            f"{highest_hz:.6g} Hz), i.e. fs > {2.0 * highest_hz:.6g} Hz"
        )


def simulate(system: System, duration: float | None = None, fs: float | None = None,
             noise_intensity: float | None = None, seed: int | np.random.SeedSequence = 0,
             initial: str = "steady", unbalance: bool = True, noise: bool = True,
             noise_model: str = "zoh", method: str = "auto") -> Simulation:
    """Exact sampled response of Eq 2.16 to the unbalance n(t) and the white noise u(t).

    Parameters
    ----------
    system : System
        From :func:`rotorlib.assemble` (any model, any number of DOFs).
    duration : float, optional
        Record length [s] (``system.params.duration`` when omitted); N = round(duration * fs) >= 2.
    fs : float, optional
        Sample rate [Hz] (``system.params.fs``); must exceed twice the rotation frequency.
    noise_intensity : float, optional
        Two-sided PSD of u(t) [N^2 s] (``system.params.noise_intensity``).
    seed : int >= 0 or numpy.random.SeedSequence
        Seed of ``numpy.random.default_rng``; same seed, same arrays bit for bit.
    initial : {"steady", "zero"}
        Start on the unbalance steady state plus a stationary noise draw, or at rest.
    unbalance, noise : bool
        Switch the harmonic input n(t) and the noise u(t) on or off.
    noise_model : {"zoh", "continuous"}
        Held band-limited samples (Simulink) or the exact equivalent of continuous white noise.
    method : {"auto", "modal", "dense"}
        Recurrence route (see the module docstring); "auto" picks modal unless ill conditioned.

    Returns
    -------
    Simulation
        ``t``, ``q``, ``v``, ``u`` (held noise samples), ``dof(name)``.

    Examples
    --------
    >>> import rotorlib
    >>> r = rotorlib.simulate(rotorlib.assemble(speed=60.0), duration=1.0, fs=1000.0)
    >>> r.q.shape, float(r.t[-1])
    ((1000, 6), 0.999)
    """
    if not isinstance(system, System):
        raise ValueError(f"system={system!r} is not allowed; need a rotorlib.System from assemble()")
    p = system.params
    duration = _real("duration", p.duration if duration is None else duration, positive=True)
    fs = _real("fs", p.fs if fs is None else fs, positive=True)
    W = _real("noise_intensity", p.noise_intensity if noise_intensity is None else noise_intensity, nonneg=True)
    _choice("initial", initial, INITIAL_STATES)
    _choice("noise_model", noise_model, NOISE_MODELS)
    _choice("method", method, METHODS)
    for name, flag in (("unbalance", unbalance), ("noise", noise)):
        if not isinstance(flag, (bool, np.bool_)):
            raise ValueError(f"{name}={flag!r} is not allowed; need True or False")
    ss = _seed_sequence(seed)
    N = int(round(duration * fs))
    if N < 2:
        raise ValueError(f"duration={duration!r} is not allowed at fs={fs!r}; need duration * fs >= 2 samples")
    if unbalance and system.speed > 0:
        check_fs(fs, system.speed / _TWO_PI, "rotation frequency")
    for name in ("M", "C", "G", "Q", "S", "H"):
        if not np.all(np.isfinite(getattr(system, name))):
            raise ValueError(f"system.{name} is not allowed; it holds non-finite values")
    out, u = run_batch([system], N, fs, noise_intensity=W, seeds=[ss], source=[0], initial=initial,
                       unbalance=bool(unbalance), noise=bool(noise), noise_model=noise_model, method=method,
                       return_noise=True)
    n = system.n
    x = out[0]
    settings = dict(duration=duration, noise_intensity=W, seed=seed if not isinstance(seed, np.random.SeedSequence) else repr(seed),
                    initial=initial, unbalance=bool(unbalance), noise=bool(noise), noise_model=noise_model, method=method)
    return Simulation(t=np.arange(N) / fs, q=x[:, :n].copy(), v=x[:, n:].copy(), fs=fs, system=system,
                      u=None if u is None else u[0], settings=settings)
