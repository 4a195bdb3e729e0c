"""Tests of rotorlib.spectra: amplitude scaling, scalloping, PSD density scaling and Parseval."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotorlib.spectra import HANN_WORST_SCALLOP, amplitude_spectrum, peak_amplitudes, welch_psd


@settings(max_examples=40, deadline=None)
@given(
    a=st.floats(1e-9, 1e3),
    k=st.integers(3, 240),
    phi=st.floats(-math.pi, math.pi),
    window=st.sampled_from(["hann", "hamming", "flattop", "boxcar", "blackman"]),
    n=st.sampled_from([500, 512, 1001]),
)
def test_sine_on_a_bin_reads_its_amplitude(a, k, phi, window, n):
    fs = 1000.0
    t = np.arange(n) / fs
    x = a * np.cos(2 * np.pi * (k * fs / n) * t + phi)
    f, amp = amplitude_spectrum(x, fs, window=window)
    assert f[k] == pytest.approx(k * fs / n)
    assert amp[k] == pytest.approx(a, rel=1e-9)


@settings(max_examples=30, deadline=None)
@given(d=st.floats(0.0, 0.5), a=st.floats(0.1, 10.0))
def test_off_bin_hann_scalloping(d, a):
    """A line d bins off reads a sinc(d) / (1 - d^2) in its nearest bin: never below 0.8488 a."""
    n, fs, k = 2000, 1000.0, 100
    x = a * np.cos(2 * np.pi * (k + d) * fs / n * np.arange(n) / fs + 0.4)
    _, amp = amplitude_spectrum(x, fs)
    expected = a * np.sinc(d) / (1 - d**2)
    assert amp[k] == pytest.approx(expected, rel=2e-3)  # leakage of the negative-frequency image
    assert amp.max() >= HANN_WORST_SCALLOP * a * (1 - 2e-3)
    assert amp.max() <= a * (1 + 2e-3)


def test_dc_nyquist_and_batch_axis():
    n, fs = 64, 64.0
    k = np.arange(n)
    x = 2.0 + 0.5 * (-1.0) ** k
    f, amp = amplitude_spectrum(x, fs, window="boxcar")
    assert amp[0] == pytest.approx(2.0) and amp[-1] == pytest.approx(0.5) and f[-1] == 32.0
    X = np.stack([np.cos(2 * np.pi * 4 * k / n), 3 * np.sin(2 * np.pi * 8 * k / n)])
    _, A = amplitude_spectrum(X, fs)
    _, A0 = amplitude_spectrum(X.T, fs, axis=0)
    assert A.shape == (2, 33) and np.allclose(A, A0.T)
    assert A[0, 4] == pytest.approx(1.0) and A[1, 8] == pytest.approx(3.0)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(16, 3000), fs=st.floats(1.0, 1e4))
def test_parseval_one_boxcar_segment(seed, n, fs):
    """Integral of the one-sided density over 0..fs/2 equals the mean square, to rounding."""
    x = np.random.default_rng(seed).standard_normal(n) * 3.0 + 0.5
    f, p = welch_psd(x, fs, nperseg=n, window="boxcar")
    assert np.sum(p) * (f[1] - f[0]) == pytest.approx(np.mean(x**2), rel=1e-10)


def test_welch_of_white_noise_reads_two_sigma2_over_fs():
    fs, sigma = 500.0, 0.7
    x = np.random.default_rng(1).standard_normal(400_000) * sigma
    f, p = welch_psd(x, fs, nperseg=1000)
    inner = p[1:-1]
    assert np.mean(inner) == pytest.approx(2 * sigma**2 / fs, rel=0.01)
    assert np.sum(p) * (f[1] - f[0]) == pytest.approx(np.var(x), rel=0.01)  # Parseval with Hann segments


def test_peak_amplitudes():
    fs, n = 1000.0, 10000
    t = np.arange(n) / fs
    x = 1e-6 * np.cos(2 * np.pi * 20.0 * t) + 3e-7 * np.sin(2 * np.pi * 40.0 * t)
    f, amp = amplitude_spectrum(x, fs)
    assert peak_amplitudes(f, amp, 20.0) == pytest.approx(1e-6, rel=1e-9)
    assert np.allclose(peak_amplitudes(f, amp, [20.0, 40.0]), [1e-6, 3e-7], rtol=1e-9)
    both = peak_amplitudes(f, np.stack([amp, 2 * amp]), [40.0])
    assert both.shape == (2, 1) and both[1, 0] == pytest.approx(6e-7, rel=1e-9)
    with pytest.raises(ValueError, match="targets=600"):
        peak_amplitudes(f, amp, [600.0])
    with pytest.raises(ValueError, match="tol=-1"):
        peak_amplitudes(f, amp, [20.0], tol=-1)
    with pytest.raises(ValueError, match="do not match"):
        peak_amplitudes(f[:-1], amp, [20.0])


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: amplitude_spectrum(np.ones(8), 0.0), "fs=0.0"),
        (lambda: amplitude_spectrum(np.ones(8), float("nan")), "fs=nan"),
        (lambda: amplitude_spectrum([1.0, np.nan, 2.0], 10.0), "non-finite"),
        (lambda: amplitude_spectrum([1.0], 10.0), "at least 2 samples"),
        (lambda: amplitude_spectrum(np.ones(8), 10.0, window="nonsense"), "window='nonsense'"),
        (lambda: welch_psd(np.ones(8), 10.0, nperseg=9), "nperseg=9"),
        (lambda: welch_psd(np.ones(8), -1.0), "fs=-1.0"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()
