"""Tests of rotorlib.diagnosis: detection, isolation, sizing and identifiability (issue 12).

The records come from an INDEPENDENT simulator written here: the model's matrices (M, P, Q, S, H
of rotorlib.assemble) discretised exactly with scipy.linalg.expm (Van Loan's block with the
rotation of n(t) and the held noise force), its periodic steady state solved in closed form, a
stationary start drawn from scipy.linalg.solve_discrete_lyapunov, and a plain recurrence over time
vectorised over machines with its own seeded numpy Generator -- no rotorlib simulation code.
Short records (2 s at 500 Hz, three speeds) keep the file well under a minute; the campaign
(notebook 05) measures the full setting (10 speeds x 10 s at 1 kHz).
"""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.stats
from hypothesis import example, given, settings
from hypothesis import strategies as hst

import rotorlib
from rotorlib.diagnosis import Diagnoser, _basis, cramer_rao, detectable_severity, fisher_information

FS = 500.0
DURATION = 2.0
SPEEDS = (20.0, 60.0, 100.0)
DOFS = ("y1", "y2", "z1", "z2")
N = int(DURATION * FS)


# --------------------------------------------------------------------------- independent simulator
def _discrete(params, speed_hz, dofs, fs, model="paper"):
    """Phi, Gamma_u and the periodic steady state X (x_p[k] = Re(X e^{i theta k})) of one speed."""
    Om = 2 * np.pi * speed_hz
    s = rotorlib.assemble(params, Om, model=model)
    n = s.n
    Minv = np.linalg.inv(s.M)
    m = 2 * n
    aug = np.zeros((m + 3, m + 3))
    aug[:n, n:m] = np.eye(n)
    aug[n:m, :n] = -Minv @ s.Q
    aug[n:m, n:m] = -Minv @ s.P
    aug[n:m, m : m + 2] = Minv @ s.H
    aug[n:m, m + 2] = (Minv @ s.S)[:, 0]
    aug[m, m + 1] = -Om
    aug[m + 1, m] = Om
    F = scipy.linalg.expm(aug / fs)
    Phi, Gn, Gu = F[:m, :m], F[:m, m : m + 2], F[:m, m + 2]
    theta = Om / fs
    X = np.linalg.solve(np.exp(1j * theta) * np.eye(m) - Phi, Gn @ np.array([1.0, -1.0j]))
    rows = [s.dofs.index(d) for d in dofs]
    return Phi, Gu, X, rows, theta


def _continuous_noise_covariance(params, speed_hz, fs, model="paper"):
    """Covariance of the state increment over one sample of ideal white noise of intensity W (Van Loan)."""
    s = rotorlib.assemble(params, 2 * np.pi * speed_hz, model=model)
    n = s.n
    Minv = np.linalg.inv(s.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ s.Q, -Minv @ s.P]])
    b = np.concatenate([np.zeros(n), (Minv @ s.S)[:, 0]])
    m = 2 * n
    blk = np.zeros((2 * m, 2 * m))
    blk[:m, :m] = -A
    blk[:m, m:] = params.noise_intensity * np.outer(b, b)
    blk[m:, m:] = A.T
    F = scipy.linalg.expm(blk / fs)
    Qd = F[m:, m:].T @ F[:m, m:]
    return 0.5 * (Qd + Qd.T)


def independent_records(
    params,
    n_machines,
    seed,
    speeds=SPEEDS,
    dofs=DOFS,
    fs=FS,
    duration=DURATION,
    measurement_noise=0.0,
    model="paper",
    noise="zoh",
):
    """Records (n_machines, n_speeds, N, p) of the exact discrete model, stationary from the first sample.

    ``noise="zoh"``: the force held over each sample at variance W fs (Simulink's band-limited white
    noise); ``"continuous"``: ideal white noise of intensity W, whose exact increment is Gaussian with
    Van Loan's covariance."""
    rng = np.random.default_rng(seed)
    Nn = int(round(duration * fs))
    a = params.noise_intensity * fs  # variance of the held force samples
    out = np.empty((n_machines, len(speeds), Nn, len(dofs)))
    k = np.arange(Nn)
    for j, f in enumerate(speeds):
        Phi, Gu, X, rows, theta = _discrete(params, f, dofs, fs, model)
        Qn = a * np.outer(Gu, Gu) if noise == "zoh" else _continuous_noise_covariance(params, f, fs, model)
        P = scipy.linalg.solve_discrete_lyapunov(Phi, Qn)
        w, U = np.linalg.eigh(0.5 * (P + P.T))
        root = U * np.sqrt(np.clip(w, 0, None))
        x = rng.standard_normal((n_machines, Phi.shape[0])) @ root.T
        if noise == "zoh":  # one held force sample per step
            e = rng.standard_normal((Nn, n_machines))[:, :, None] * (math.sqrt(a) * Gu)[None, None, :]
        else:
            wq, Uq = np.linalg.eigh(Qn)
            e = rng.standard_normal((Nn, n_machines, Phi.shape[0])) @ (Uq * np.sqrt(np.clip(wq, 0, None))).T
        y = np.empty((Nn, n_machines, len(rows)))
        PhiT = Phi.T
        for t in range(Nn):
            y[t] = x[:, rows]
            x = x @ PhiT + e[t]
        harm = np.real(X[rows][None, :] * np.exp(1j * np.mod(k * theta, 2 * np.pi))[:, None])  # (N, p)
        out[:, j] = np.swapaxes(y, 0, 1) + harm[None]
        if measurement_noise:
            out[:, j] += rng.standard_normal(out[:, j].shape) * math.sqrt(measurement_noise)
    return out


@pytest.fixture(scope="module")
def dg():
    return Diagnoser(rotorlib.Parameters(), "paper", DOFS, SPEEDS, FS, N, false_alarm=0.01)


# --------------------------------------------------------------------------- statistics
def test_one_x_phasor_is_the_unbalance_response(dg):
    """The 1x bin / mean_gain of a noise-free record is q_hat of unbalance_response (same convention)."""
    p = rotorlib.apply_fault(rotorlib.Parameters(), "k1", 0.4)
    rec = independent_records(p.replace(noise_intensity=0.0), 1, 0)[0]
    st = dg.statistics(rec)
    for j, f in enumerate(SPEEDS):
        r = rotorlib.unbalance_response(rotorlib.assemble(p, 2 * np.pi * f))
        q = r.q_hat[[r.dofs.index(d) for d in DOFS]]
        np.testing.assert_allclose(st.y1[j] / dg.layout.mean_gain, q, rtol=1e-8)


def test_independent_simulator_agrees_with_simulate():
    """The test's simulator and rotorlib.simulate make the same 1x line (noise off): two routes, one model."""
    p = rotorlib.Parameters()
    rec = independent_records(p.replace(noise_intensity=0.0), 1, 0, speeds=(60.0,))[0, 0]
    sim = rotorlib.simulate(rotorlib.assemble(p, 2 * np.pi * 60.0), duration=DURATION, fs=FS, noise=False)
    ref = sim.q[:, [sim.system.dof_index(d) for d in DOFS]]
    np.testing.assert_allclose(rec, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


# --------------------------------------------------------------------------- isolation and sizing
@pytest.mark.parametrize("fault, severity", [("unbalance", 0.3), ("k2", 0.5), ("c1", 0.4), ("c2", 0.6), ("k1", 0.7)])
def test_clear_faults_are_isolated_and_sized(dg, fault, severity):
    p = rotorlib.apply_fault(rotorlib.Parameters(), fault, severity)
    rec = independent_records(p, 1, 7)[0]
    d = dg.diagnose(rec)
    assert d.detected and d.fault == fault, d.evidence
    lo, hi = d.interval
    assert lo <= severity <= hi or abs(d.severity - severity) < 3 * (hi - lo), (d.severity, d.interval)


@pytest.fixture(scope="module")
def dg_bearing():
    """The bearing probes y1, z1 at 20 and 200 Hz, 2 s at 1 kHz: above the modes only one direction of
    each 1x bin is trusted for the healthy machine."""
    return Diagnoser(rotorlib.Parameters(), "paper", ("y1", "z1"), (20.0, 200.0), 1000.0, 2000, false_alarm=0.01)


@pytest.mark.parametrize("fault, severity", [("c1", 0.3), ("c2", 0.6), ("k2", 0.5)])
def test_the_true_fault_passes_its_fit_test_and_its_interval_covers(dg_bearing, fault, severity):
    """Without probe noise the healthy fit's D0 absorbs a faulted machine's misfit and lifts directions
    of the 1x bins that the faulted model does not know; judged there, the true fault's fit failed
    (12 machines: 3 "unknown" for c1 at 0.3, 5 for c2 at 0.6, fit p-values near 0.03; in the paper's
    full setting nearly every c1 machine from 0.3 to 0.6).  The isolated fault is judged in the
    directions its own covariance trusts: at most 2 of 12 "unknown" (nominal 1 %), fit p-values with a
    median above 0.15 (uniform: 0.5), at least 9 intervals covering the true severity (nominal 95 %)."""
    p = rotorlib.apply_fault(rotorlib.Parameters(), fault, severity)
    recs = independent_records(p, 12, 31, dofs=("y1", "z1"), speeds=(20.0, 200.0), fs=1000.0, duration=2.0)
    ds = [dg_bearing.diagnose(r, intervals="best") for r in recs]
    assert all(d.detected for d in ds)
    names = [d.fault for d in ds]
    assert names.count("unknown") <= 2 and set(names) <= {fault, "unknown"}, [d.evidence for d in ds]
    assert np.median([d.gof["p_value"] for d in ds]) > 0.15, [d.gof for d in ds]
    covered = sum(d.interval[0] <= severity <= d.interval[1] for d in ds if d.fault == fault)
    assert covered >= 9, [(d.severity, d.interval) for d in ds]


def test_a_peak_far_narrower_than_the_grid_is_found():
    """The bracket passes place a maximum to a fraction of the last cell; on a coarse grid (or with
    the paper's 10 s at ten speeds, where the unbalance's width is ~1e-6 against a cell of ~1e-3)
    its parabola missed the peak by ~1e-3 and every machine came out "unknown".  Newton steps whose
    spacing follows the measured width find it: the unbalance (its 1x covariance does not change with
    e, so a grid of 5 interpolates it exactly) sized to its interval, which covers, and the fit passes."""
    coarse = Diagnoser(rotorlib.Parameters(), "paper", DOFS, SPEEDS, FS, N, false_alarm=0.01, grid=5)
    p = rotorlib.apply_fault(rotorlib.Parameters(), "unbalance", 0.3)
    ds = [coarse.diagnose(r, intervals="best") for r in independent_records(p, 8, 31)]
    assert [d.fault for d in ds] == ["unbalance"] * 8, [d.evidence for d in ds]
    assert sum(d.interval[0] <= 0.3 <= d.interval[1] for d in ds) >= 6, [(d.severity, d.interval) for d in ds]
    assert all(abs(d.severity - 0.3) < 3 * (d.interval[1] - d.interval[0]) for d in ds)


def test_unbalance_is_sized_to_a_few_percent(dg):
    p = rotorlib.apply_fault(rotorlib.Parameters(), "unbalance", 0.2)
    d = dg.diagnose(independent_records(p, 1, 3)[0])
    assert d.fault == "unbalance"
    assert abs(d.severity - 0.2) < 0.01 * 0.2 + 0.002
    assert d.interval[1] - d.interval[0] < 0.01


def test_two_faults_at_once_are_not_forced_onto_one(dg):
    p = rotorlib.apply_fault(rotorlib.apply_fault(rotorlib.Parameters(), "k2", 0.5), "c1", 0.5)
    d = dg.diagnose(independent_records(p, 1, 5)[0])
    assert d.detected and d.fault == "unknown", d.evidence
    assert math.isnan(d.severity) and d.gof["p_value"] < 0.01


def test_a_wrong_baseline_is_reported_as_unknown(dg):
    """A 5 % heavier disk (a parameter that no fault changes) fits no single fault of the baseline model."""
    p = rotorlib.Parameters(m2=10.5)
    d = dg.diagnose(independent_records(p, 1, 8)[0])
    assert d.detected and d.fault == "unknown", d.evidence


def test_records_of_rotorlib_simulate_are_diagnosed(dg):
    p = rotorlib.apply_fault(rotorlib.Parameters(), "k2", 0.5)
    rec = np.stack(
        [
            rotorlib.simulate(rotorlib.assemble(p, 2 * np.pi * f), duration=DURATION, fs=FS, seed=i).q[:, [0, 1, 3, 4]]
            for i, f in enumerate(SPEEDS)
        ]
    )
    d = dg.diagnose(rec)
    assert d.detected and max(d.candidates.values(), key=lambda c: c.statistic).fault == "k2"
    c = d.candidates["k2"]
    assert c.interval[0] - 0.02 <= 0.5 <= c.interval[1] + 0.02


def test_top_level_diagnose_matches_the_diagnoser(dg):
    p = rotorlib.apply_fault(rotorlib.Parameters(), "unbalance", 0.3)
    rec = independent_records(p, 1, 11)[0]
    a = rotorlib.diagnose(rec, fs=FS, speeds_hz=list(SPEEDS), dofs=DOFS, params=rotorlib.Parameters())
    b = dg.diagnose(rec)
    assert a.fault == b.fault and a.statistic == pytest.approx(b.statistic, rel=1e-9)
    assert a.candidates["unbalance"].estimate == pytest.approx(b.candidates["unbalance"].estimate, rel=1e-9)


# --------------------------------------------------------------------------- the exact bin covariance
def test_window_covariances_match_the_records_in_every_direction():
    """window_covariances against the empirical covariance of Hann bins of 3000 independent records
    (noise only), whitened by the model: every trusted direction, the weak ones that carry the 1x
    lines' information without probe noise included, has variance 1 to sampling error.  The rank-one
    model a g g^H at the bin centre (what the continuous spectral density gives) is 10^3 - 10^6 off
    there: the test fails without the exact finite-record covariance."""
    from rotorlib.diagnosis import MODEL_RANGE, _hann, _layout, _noise_systems, window_covariances

    fs, dur, speed = 250.0, 2.0, 60.0
    p = rotorlib.Parameters(e=0.0)
    n = 3000
    rec = independent_records(p, n, 17, speeds=(speed,), fs=fs, duration=dur)[:, 0]
    Nn = rec.shape[1]
    w = _hann(Nn)
    X = np.fft.rfft(rec * w[None, :, None], axis=1) / math.sqrt(np.sum(w**2))
    lay = _layout((speed,), fs, Nn, DOFS)
    bins = np.array([[60, 140, 200]])  # 30 Hz, 70 Hz (near a mode), 100 Hz
    Phi, Q, rows, _ = _noise_systems([p], "paper", lay, "zoh")
    M = p.noise_intensity * fs * window_covariances(Phi, Q, rows, bins, Nn)[0]
    for i, j in enumerate(bins[0]):
        emp = X[:, j].T @ np.conj(X[:, j]) / n
        lam, V = np.linalg.eigh(M[i])
        keep = lam >= MODEL_RANGE * lam[-1]
        assert keep.sum() >= 2  # at least one weak direction is checked
        Wm = V[:, keep] / np.sqrt(lam[keep])
        white = np.conj(Wm.T) @ emp @ Wm
        assert np.abs(white - np.eye(keep.sum())).max() < 0.12, (j, np.round(np.real(np.diag(white)), 3))
        # the rank-one model at the bin centre misses the weak directions by orders of magnitude
        g = V[:, -1] * math.sqrt(lam[-1])
        weak = np.real(np.conj(V[:, keep][:, 0]) @ (np.outer(g, np.conj(g))) @ V[:, keep][:, 0])
        assert weak < 1e-3 * lam[keep][0]


# --------------------------------------------------------------------------- detection
def _false_alarm_rate(dgx, recs):
    out = [dgx.diagnose(r, intervals="best") for r in recs]
    k = sum(d.detected for d in out)
    W = np.mean([d.noise_intensity for d in out])
    return k, scipy.stats.binomtest(k, len(out)).proportion_ci(0.95), W


@pytest.mark.slow
def test_false_alarm_rate_on_1000_healthy_machines_without_probe_noise_is_calibrated():
    """The GLRT threshold from false_alarm: on 1000 healthy machines with no probe noise (the hard case:
    the 1x lines are then known far better in the weak noise directions than in the main one) the rate
    has a binomial 95 % interval covering the nominal 5 %, and the noise intensity is estimated without
    bias.  20 Hz (weak directions down to 1e-6 of the main one) and 200 Hz (far above the modes, where
    rounding limits what the exact covariance knows: trusting those directions gave 0/150 false alarms
    and W 10 % low) x 2 s at 1 kHz keep this near a minute; notebook 05 measures the full setting."""
    speeds, fs, dur = (20.0, 200.0), 1000.0, 2.0
    small = Diagnoser(rotorlib.Parameters(), "paper", DOFS, speeds, fs, int(fs * dur), false_alarm=0.05)
    recs = independent_records(rotorlib.Parameters(), 1000, 2024, speeds=speeds, fs=fs, duration=dur)
    k, ci, W = _false_alarm_rate(small, recs)
    assert ci.low <= 0.05 <= ci.high, (k, ci)
    assert W == pytest.approx(rotorlib.Parameters().noise_intensity, rel=0.03)


@pytest.mark.slow
@pytest.mark.parametrize("measurement_noise", [1e-16, 1e-14])
def test_false_alarm_rate_with_probe_noise_is_calibrated(measurement_noise):
    """With probe noise of unknown level (0.01 and 0.1 um rms), estimated from the records: 400 healthy
    machines at three speeds, nominal 5 %."""
    speeds, fs, dur = (20.0, 60.0, 100.0), 500.0, 2.0
    small = Diagnoser(rotorlib.Parameters(), "paper", DOFS, speeds, fs, int(fs * dur), false_alarm=0.05)
    recs = independent_records(
        rotorlib.Parameters(), 400, 7, speeds=speeds, fs=fs, duration=dur, measurement_noise=measurement_noise
    )
    k, ci, W = _false_alarm_rate(small, recs)
    assert ci.low <= 0.05 <= ci.high, (k, ci)
    assert W == pytest.approx(rotorlib.Parameters().noise_intensity, rel=0.03)


@pytest.mark.slow
def test_continuous_white_noise_is_diagnosed_with_its_noise_model():
    """noise_model="continuous": records driven by ideal white noise (the test simulator's Van Loan
    increments) give a calibrated rate on 400 healthy machines and a clear fault isolated and sized."""
    speeds, fs, dur = (20.0, 60.0), 250.0, 2.0
    cont = Diagnoser(
        rotorlib.Parameters(), "paper", DOFS, speeds, fs, int(fs * dur), false_alarm=0.05, noise_model="continuous"
    )
    recs = independent_records(rotorlib.Parameters(), 400, 31, speeds=speeds, fs=fs, duration=dur, noise="continuous")
    k, ci, W = _false_alarm_rate(cont, recs)
    assert ci.low <= 0.05 <= ci.high, (k, ci)
    assert W == pytest.approx(rotorlib.Parameters().noise_intensity, rel=0.05)
    p = rotorlib.apply_fault(rotorlib.Parameters(), "k2", 0.5)
    rec = independent_records(p, 1, 32, speeds=speeds, fs=fs, duration=dur, noise="continuous")[0]
    d = cont.diagnose(rec)
    assert d.fault == "k2" and d.interval[0] - 0.01 <= 0.5 <= d.interval[1] + 0.01, d.evidence


# --------------------------------------------------------------------------- identifiability
def test_fisher_information_is_symmetric_positive_semidefinite():
    I = fisher_information("k1", 0.2, dofs=("y2",), speeds_hz=SPEEDS, duration=DURATION, fs=FS)
    assert I.shape == (5, 5)
    np.testing.assert_allclose(I, I.T, rtol=1e-10, atol=1e-12 * np.abs(I).max())
    assert np.linalg.eigvalsh(I).min() > -1e-8 * np.abs(I).max()


def test_cramer_rao_falls_with_the_record_length():
    # with probe noise well above the noise force's response the 1x lines carry the information and it
    # grows with N: the sd falls as 1 / sqrt(N)
    kw = dict(speeds_hz=SPEEDS, fs=FS, measurement_noise=1e-14)
    a = cramer_rao("unbalance", 0.2, duration=2.0, **kw)
    b = cramer_rao("unbalance", 0.2, duration=8.0, **kw)
    assert b == pytest.approx(a / 2, rel=0.03)


@pytest.mark.slow
def test_cramer_rao_bound_matches_the_spread_of_the_estimates(dg):
    """The CRB (nuisance projected out) against the empirical sd of s_hat over 30 simulated machines."""
    mn = 1e-14  # 0.1 um rms probe noise: the bound is then set by the data, not by the floor on D
    p = rotorlib.apply_fault(rotorlib.Parameters(), "k2", 0.5)
    recs = independent_records(p, 30, 99, measurement_noise=mn)
    est = np.array([dg.diagnose(r, intervals="best").candidates["k2"].estimate for r in recs])
    crb = cramer_rao("k2", 0.5, dofs=DOFS, speeds_hz=SPEEDS, duration=DURATION, fs=FS, measurement_noise=mn)
    assert abs(est.mean() - 0.5) < 3 * crb
    assert 0.7 < est.std(ddof=1) / crb < 1.4, (est.std(ddof=1), crb)


def test_fisher_information_is_the_curvature_of_the_expected_log_likelihood(dg):
    """Two routes to the information of l_1x in s: the curvature of the expected log-likelihood
    E l(s) = -sum_k [log det S(s) + tr(S(s)^-1 S0) + dm^H S(s)^-1 dm] built from the Diagnoser's
    interpolated model (second differences in s), against fisher_information's trace formula on exact
    finite-difference derivatives; with probe noise and without."""
    from rotorlib.diagnosis import _basis

    f = rotorlib.FAULTS.index("k2")
    s0, h = 0.4, 2e-3
    a = rotorlib.Parameters().noise_intensity * FS
    for mn in (1e-15, 0.0):
        D = np.full(4, mn)
        M1, m = dg._model_1x([f] * 3, [s0 - h, s0, s0 + h])
        S = a * M1 + np.diag(D)[None, None]
        B, pad = _basis(S[1], dg.model_range)
        P = [np.conj(np.swapaxes(B, -1, -2)) @ Sk @ B + np.eye(4) * pad[:, None, :] for Sk in S]
        mp = np.einsum("kpr,hkp->hkr", np.conj(B), m)
        El = []
        for i in range(3):
            Si = np.linalg.inv(P[i])
            dmu = mp[1] - mp[i]
            El.append(
                -np.sum(
                    np.linalg.slogdet(P[i])[1]
                    + np.real(np.einsum("kij,kji->k", Si, P[1]))
                    + np.real(np.einsum("kp,kpq,kq->k", np.conj(dmu), Si, dmu))
                )
            )
        curvature = -(El[0] - 2 * El[1] + El[2]) / h**2
        I = fisher_information("k2", s0, dofs=DOFS, speeds_hz=SPEEDS, duration=DURATION, fs=FS, measurement_noise=mn)
        # fisher_information projects the nuisance out (a few per cent here); the curvature holds it fixed
        assert I[f, f] == pytest.approx(curvature, rel=0.05), mn


@settings(max_examples=60, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), p=hst.integers(2, 5), rank=hst.integers(1, 5), q=hst.integers(1, 4))
@example(seed=290700164, p=3, rank=1, q=1)  # rank one: an innovation 1e-6 of its probe, near the floor
def test_a_set_of_probes_trusts_every_direction_its_quieter_probes_trust(seed, p, rank, q):
    """_basis keeps the innovations of the probes taken quietest first: the trusted directions of
    the q quietest probes alone (embedded with zeros) lie in the span of the whole set's -- for any
    covariance, however coherent (rank 1 .. p) and whatever the probes' scales (six decades)."""
    q = min(q, p - 1)
    rng = np.random.default_rng(seed)
    G = rng.standard_normal((p, min(rank, p))) + 1j * rng.standard_normal((p, min(rank, p)))
    G *= 10.0 ** rng.uniform(-3, 0, p)[:, None]
    S = G @ G.conj().T + 1e-9 * np.diag(rng.uniform(0, 1, p)) * np.abs(np.diag(G @ G.conj().T)).max()
    quiet = np.argsort(np.real(np.diag(S)))[:q]
    Bq, padq = _basis(S[np.ix_(quiet, quiet)], 1e-6)
    B, pad = _basis(S, 1e-6)
    kept = B[:, pad == 0]
    Q, _ = np.linalg.qr(kept)
    for v in Bq[:, padq == 0].T:
        full = np.zeros(p, complex)
        full[quiet] = v
        resid = full - Q @ (Q.conj().T @ full)
        assert np.linalg.norm(resid) <= 1e-8 * np.linalg.norm(full)
    # and the kept directions are S-orthonormal (v^H S v = 1, the rest zero) up to the eigenvalue
    # floor of 1e-14 lambda_max that _basis adds before its Cholesky factor: |v_i| |v_j| times that
    dev = np.abs(kept.conj().T @ S @ kept - np.eye(kept.shape[1]))
    norms = np.linalg.norm(kept, axis=0)
    assert np.all(dev <= 1e-14 * np.linalg.eigvalsh(S)[-1] * np.outer(norms, norms) + 1e-9), dev


def test_all_four_probes_see_at_least_what_the_bearing_probes_see():
    """The CRB with y1, y2, z1, z2 is no worse than with the bearing probes y1, z1 alone, for every
    fault (pt-BR, the paper's ten speeds, 10 s at 1 kHz).  With the trusted directions judged against
    each bin's strongest (the disk's motion) it was 9-50 times worse for k1, k2, c1, c2."""
    kw = dict(speeds_hz=rotorlib.Parameters().speeds_hz, duration=10.0, fs=1000.0)
    for f in rotorlib.FAULTS:
        two = cramer_rao(f, 0.1, dofs=("y1", "z1"), **kw)
        four = cramer_rao(f, 0.1, dofs=DOFS, **kw)
        assert four <= 1.01 * two, (f, four, two)


def test_k1_is_unobservable_at_the_disk_in_the_pt_br_reading():
    """C3 of the paper: the journal's damper (c1 Omega >> k1) hides k1 from the disk probe y2; the
    journal probes y1, z1 see it."""
    kw = dict(speeds_hz=SPEEDS, duration=DURATION, fs=FS)
    assert detectable_severity("k1", dofs=("y2",), **kw) == math.inf
    assert detectable_severity("k1", dofs=("y1", "z1"), **kw) < 0.1
    assert detectable_severity("c1", dofs=("y2",), **kw) < 0.1
    one = Diagnoser(rotorlib.Parameters(), "paper", ("y2",), SPEEDS, FS, N, false_alarm=0.01)
    assert "k1" in one.unobservable and "k1" not in one.observable
    p = rotorlib.apply_fault(rotorlib.Parameters(), "k1", 0.5)
    d = one.diagnose(independent_records(p, 1, 4, dofs=("y2",))[0])
    assert "k1" in d.unobservable and not d.candidates["k1"].observable
    assert d.fault != "k1"


def test_detectable_severity_is_finite_for_the_unbalance():
    s = detectable_severity("unbalance", dofs=("y2",), speeds_hz=SPEEDS, duration=DURATION, fs=FS)
    assert 0 < s < 0.01


# --------------------------------------------------------------------------- bad input (item 7)
@pytest.mark.parametrize(
    "change, name",
    [
        (dict(records=np.zeros((3, N))), "records"),
        (dict(records=np.full((3, N, 4), np.nan)), "records"),
        (dict(records=np.full((3, N, 4), np.inf)), "records"),
        (dict(fs=-1.0), "fs"),
        (dict(speeds_hz=[20.0, 60.0]), "speeds_hz"),
        (dict(speeds_hz=[20.0, 60.0, 100.3]), "speeds_hz"),
        (dict(dofs=("y1", "y2", "z1", "q9")), "dofs"),
        (dict(dofs=("y1", "y2")), "dofs"),
        (dict(false_alarm=0.0), "false_alarm"),
        (dict(false_alarm=1.0), "false_alarm"),
        (dict(false_alarm=float("nan")), "false_alarm"),
        (dict(records=np.zeros((3, 20, 4))), "too short"),
    ],
)
def test_bad_input_names_the_argument(change, name):
    kw = dict(records=np.zeros((3, N, 4)), fs=FS, speeds_hz=list(SPEEDS), dofs=DOFS, false_alarm=0.01)
    kw.update(change)
    with pytest.raises(ValueError, match=name):
        rotorlib.diagnose(**kw)
