"""Fault signatures, the reproduction claims and the fault figures, on sweeps whose answers are known."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotorlib import reproduction, signatures
from rotorlib.faults import SweepResult
from rotorlib.spectra import amplitude_spectrum

FS, N = 1000.0, 4000
SPEEDS_HZ = np.array([20.0, 40.0, 80.0, 120.0, 140.0])


def synthetic_sweep(gain, severities=(0.1, 0.2, 0.3, 0.4, 0.5, 0.6), fault="unbalance", extra=None, dof="y2"):
    """A SweepResult whose spectra are sines: the 1x line of amplitude gain(fault, s, f) * 1e-6,
    and a 'resonance' at 33 Hz of amplitude 2e-7 that no fault changes, over a broadband floor that
    is the same record in every case (as a sweep's common random numbers are).  ``extra(fault, s,
    f)`` -> {frequency [Hz]: amplitude / 1e-6} adds more lines to the spectrum at speed f."""
    t = np.arange(N) / FS
    floor = 1e-10 * np.random.default_rng(1).standard_normal(N)
    rows, faults_, sev, spd = [], [], [], []
    for f_name, s in [("none", 0.0)] + [(fault, s) for s in severities]:
        for f in SPEEDS_HZ:
            a = gain(f_name, s, f) * 1e-6
            x = a * np.cos(2 * np.pi * f * t) + 2e-7 * np.cos(2 * np.pi * 33.0 * t + 0.3) + floor
            for g, b in ({} if extra is None else extra(f_name, s, f)).items():
                x = x + b * 1e-6 * np.cos(2 * np.pi * g * t + 1.1)
            rows.append(x)
            faults_.append(f_name), sev.append(s), spd.append(2 * np.pi * f)
    freqs, amp = amplitude_spectrum(np.array(rows), FS)
    return SweepResult(
        faults=tuple(faults_),
        severities=np.array(sev),
        speeds=np.array(spd),
        freqs=freqs,
        amplitude=amp,
        dof=dof,
        dofs=("y1", "y2", "psi2"),
    )


def linear(f_name, s, f):
    return 1.0 + s if f_name == "unbalance" else 1.0


def test_signature_reads_the_planted_amplitudes_and_variations():
    sig = signatures.fault_signature(synthetic_sweep(linear), "unbalance")
    np.testing.assert_allclose(sig.speeds_hz, SPEEDS_HZ)
    np.testing.assert_allclose(sig.one_x[0], 1e-6, rtol=1e-3)
    np.testing.assert_allclose(sig.variation_1x, 100 * sig.severities[:, None] * np.ones((1, 5)), rtol=1e-3)
    # the untouched 33 Hz line is found as a resonance of the normal spectrum and does not vary
    assert np.any(np.isclose(sig.resonances_hz, 33.0, atol=0.3))
    assert np.nanmax(np.abs(sig.variation_resonances)) < 1e-6
    d = sig.to_dict()
    assert d["fault"] == "unbalance" and len(d["faulted"]["variation_1x_percent"]) == 6


def test_signature_refuses_an_unknown_or_absent_fault():
    r = synthetic_sweep(linear)
    with pytest.raises(ValueError, match=r"fault='bogus' is not allowed; choose one of \('none', 'k1'"):
        signatures.fault_signature(r, "bogus")
    with pytest.raises(ValueError, match=r"fault='k1' is not in this sweep"):
        signatures.fault_signature(r, "k1")


def test_claims_follow_their_definitions():
    verdicts = {v.claim: v for v in reproduction.evaluate_claims(synthetic_sweep(linear))}
    assert verdicts["C1"].verdict == "reproduced"  # proportional 1x growth at 20 Hz
    assert verdicts["C2"].verdict == "not reproduced"  # 20/40/60 %, not 60-90 %
    assert "[20.0, 40.0, 60.0]" in verdicts["C2"].evidence
    assert verdicts["C3"].verdict == "cannot tell"  # no k1 fault in this sweep

    def paper_like(f_name, s, f):  # what the paper describes for C2
        return 1.75 if f_name == "unbalance" and f in (80.0, 120.0) else linear(f_name, s, f)

    assert {v.claim: v for v in reproduction.evaluate_claims(synthetic_sweep(paper_like))}["C2"].verdict == "reproduced"


def test_claim_1_is_not_reproduced_when_another_paper_frequency_changes():
    """C1's "the other frequencies did not occur": a proportional 1x growth at 20 Hz is not enough
    when one other paper frequency in that spectrum (here 80 Hz, whose line grows by half the
    severity: up to 30 %) varies beyond the threshold, even though 40, 120 and 140 Hz do not."""

    def other_line(f_name, s, f):
        return {80.0: 0.5 * (1.0 + (0.5 * s if f_name == "unbalance" else 0.0))} if f == 20.0 else {}

    verdict = {v.claim: v for v in reproduction.evaluate_claims(synthetic_sweep(linear, extra=other_line))}["C1"]
    assert verdict.verdict == "not reproduced"
    assert "vary by at most 30.00 %" in verdict.evidence
    # the same sweep without that line reproduces C1, and a change below the threshold keeps it so
    assert reproduction.evaluate_claims(synthetic_sweep(linear))[0].verdict == "reproduced"

    def small(f_name, s, f):
        return {80.0: 0.5 * (1.0 + (0.1 * s if f_name == "unbalance" else 0.0))} if f == 20.0 else {}

    assert reproduction.evaluate_claims(synthetic_sweep(linear, extra=small))[0].verdict == "reproduced"


def test_claim_3_needs_change_at_20_40_120_140_and_none_at_80():
    def k1_like(f_name, s, f, at=(20.0, 40.0, 120.0, 140.0)):
        return 1.0 - 0.5 * s if f_name == "k1" and f in at else 1.0

    v = reproduction.evaluate_claims(synthetic_sweep(k1_like, fault="k1"))[-1]
    assert v.claim == "C3" and v.verdict == "reproduced"
    v = reproduction.evaluate_claims(synthetic_sweep(lambda *a: k1_like(*a, at=SPEEDS_HZ), fault="k1"))[-1]
    assert v.verdict == "not reproduced"  # 80 Hz changes too


def test_verdict_table_lists_every_row():
    rows = [("paper", "pt-BR", v) for v in reproduction.evaluate_claims(synthetic_sweep(linear))]
    table = reproduction.verdict_table_markdown(rows)
    assert table.count("\n") == 1 + len(rows) and "**not reproduced**" in table


# --------------------------------------------------------------------------- tracked resonance peaks
F = np.arange(0, 100.0001, 0.1)


def _mode(f0, zeta=0.01, height=1.0):
    """|H| of a single mode: a resonance peak at about f0 [Hz]."""
    r = F / f0
    return height * 2 * zeta / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


def _scatter(seed):
    """The bin-to-bin scatter of one record's amplitude spectrum (a fixed draw, as common random numbers)."""
    return np.exp(0.3 * np.random.default_rng(seed).standard_normal(F.size))


def test_a_moving_peak_is_followed_and_a_still_one_stays_put():
    path = [40.0, 39.4, 38.8, 38.1, 37.3, 36.4]  # a mode softening step by step (less than its width)
    noise = _scatter(3)
    rows = np.array([(_mode(f) + _mode(70.0, height=0.5) + 1e-3) * noise for f in path])
    start = signatures.resonance_peaks(F, rows[0], count=2)
    np.testing.assert_allclose(start, [40.0, 70.0], atol=0.6)
    where, value = signatures.track_peaks(F, rows, start)
    np.testing.assert_allclose(where[:, 0], path, atol=0.6)  # within the half-power band 2 zeta f = 0.8 Hz
    assert np.all(where[:, 1] == where[0, 1])  # the 70 Hz mode does not move, nor does its reading
    k = np.searchsorted(F, where[-1, 0] - 1e-9)
    assert value[-1, 0] == rows[-1, k]  # the value is the spectrum at the tracked bin


def test_a_peak_that_jumps_further_than_its_width_in_one_step_is_found_where_it_went():
    noise = _scatter(5)
    rows = np.array([(_mode(f) + _mode(70.0) + 1e-3) * noise for f in (40.0, 35.0)])
    start = signatures.resonance_peaks(F, rows[0], count=2)
    where, _ = signatures.track_peaks(F, rows, start)
    np.testing.assert_allclose(where[1], [35.0, start[1]], atol=0.6)  # the 40 Hz flank left behind is not it


def test_the_excluded_1x_line_is_never_taken_for_the_peak():
    rows = np.array([_mode(40.0) + 1e-3, _mode(40.0) + 1e-3 + 50.0 * (np.abs(F - 38.0) < 0.05)])
    where, _ = signatures.track_peaks(F, rows, [40.0], exclude_hz=(38.0,))
    assert where[1, 0] == pytest.approx(40.0, abs=0.15)
    where, _ = signatures.track_peaks(F, rows, [40.0])  # the same line, not excluded, wins
    assert where[1, 0] == pytest.approx(38.0, abs=0.05)


def test_track_peaks_refuses_mismatched_shapes_and_bad_settings():
    with pytest.raises(ValueError, match=r"freqs \(1001,\) and spectra \(2, 10\) do not match"):
        signatures.track_peaks(F, np.ones((2, 10)), [40.0])
    with pytest.raises(ValueError, match=r"max_shift=0 is not allowed; need a finite real number > 0"):
        signatures.track_peaks(F, np.ones((2, F.size)), [40.0], max_shift=0)


def _model_sweep(fault, severities, speeds_hz, reading="pt-BR", duration=10.0):
    from rotorlib import Parameters, faults

    p = Parameters.for_reading(reading)
    speeds = 2 * np.pi * np.asarray(speeds_hz, float)
    return p, faults.sweep(
        p,
        faults=("none", fault),
        severities=severities,
        speeds=speeds,
        duration=duration,
        progress=False,
        keep_time_series=True,
    )


def test_tracked_resonance_follows_the_mode_the_model_says_moved():
    """Independent route: the Welch-tracked peak against the damped frequency of the mode it belongs to
    (rotorlib.modal_analysis of the faulted machine), as a c1 loss moves it."""
    import rotorlib
    from rotorlib import faults

    p, r = _model_sweep("c1", [0.5, 0.8, 0.9], [60.0])
    psd = signatures.sweep_psd(r)
    sig = signatures.fault_signature(r, "c1", psd=psd)
    f_tracked = sig.tracked_hz[:, 0, 0]
    assert f_tracked[0] == pytest.approx(24.9, abs=0.5) and f_tracked[-1] < f_tracked[0] - 1.0  # it moved
    for k, s in enumerate([0.0, 0.5, 0.8, 0.9]):
        modes = rotorlib.modal_analysis("paper", 2 * np.pi * 60.0, params=faults.apply_fault(p, "c1", s))
        nearest = modes.damped_hz[np.argmin(np.abs(modes.damped_hz - f_tracked[k]))]
        assert abs(nearest - f_tracked[k]) <= 1.5 * (psd.freqs[1] - psd.freqs[0]), (s, f_tracked[k], modes.damped_hz)
    assert sig.resonance_spectrum == psd.note and "Welch PSD" in sig.resonance_spectrum


# --------------------------------------------------------------------------- probes and what is measured
def test_measured_at_another_dof_is_the_sweep_run_at_that_dof():
    from rotorlib import Parameters, faults

    p, r = _model_sweep("k1", [0.5], [20.0, 40.0], duration=2.0)
    journal = signatures.measured_at(r, "y1")
    direct = faults.sweep(
        p, faults=("none", "k1"), severities=[0.5], speeds=r.conditions("k1")[0], duration=2.0, progress=False, dof="y1"
    )
    assert journal.dof == "y1" and journal.settings["dof"] == "y1" and r.dof == "y2"
    np.testing.assert_allclose(journal.amplitude, direct.amplitude, rtol=1e-9, atol=1e-9 * direct.amplitude.max())
    with pytest.raises(ValueError, match=r"dof='q9' is not allowed; choose one of \('y1', 'y2'"):
        signatures.measured_at(r, "q9")
    with pytest.raises(ValueError, match=r"kept no time series; rerun sweep\(..., keep_time_series=True\)"):
        signatures.measured_at(direct, "y2")
    assert isinstance(Parameters(), Parameters)


def test_sweep_psd_is_scipy_welch_of_each_record_and_says_what_it_is():
    import scipy.signal

    _, r = _model_sweep("k1", [0.5], [20.0], duration=10.0)
    psd = signatures.sweep_psd(r)
    assert psd.nperseg == 2048 and psd.psd.shape == (len(r), 1025)
    x = r.time_series[1, :, r.dofs.index("y2")]
    f, expected = scipy.signal.welch(x, fs=1000.0, window="hann", nperseg=2048, detrend=False)
    np.testing.assert_allclose(psd.freqs, f)
    np.testing.assert_allclose(psd.psd[1], expected, rtol=1e-12)
    np.testing.assert_allclose(psd.asd, np.sqrt(psd.psd))
    n_segments = scipy.signal.spectrogram(x, fs=1000.0, nperseg=2048, noverlap=1024)[1].size
    assert psd.segments == n_segments == 8
    assert psd.note == "Welch PSD, Hann window, 2.05 s segments (50 % overlap), 8 averages, resolution 0.488 Hz"
    sig = signatures.fault_signature(r, "k1")
    with pytest.raises(ValueError, match=r"psd of 2 cases at 'y1' is not allowed with a sweep of 2 cases at 'y2'"):
        signatures.fault_signature(r, "k1", psd=signatures.sweep_psd(r, dof="y1"))
    assert sig.resonance_spectrum == signatures.spectrum_note(r)


def test_spectrum_note_reads_the_sweep_settings():
    _, r = _model_sweep("k1", [0.5], [20.0], duration=2.0)
    assert signatures.spectrum_note(r) == (
        "single-sided peak amplitude, Hann window, 2 s record at 1 kHz, resolution 0.5 Hz"
    )


def test_largest_changes_does_not_let_rounding_break_an_exact_tie():
    """An unbalance fault scales every 1x amplitude by the same factor: the tie must keep the lower
    speeds, not fall to the last bits (the orbits of notebook 02 moved to other speeds on another CPU)."""
    rng = np.random.default_rng(4)
    normal = rng.uniform(1e-6, 1e-4, (2, 10))
    for _ in range(20):
        faulted = normal * 1.9 * (1.0 + 4e-16 * rng.standard_normal(normal.shape))
        assert signatures.largest_changes(normal, faulted, count=3).tolist() == [0, 1, 2]


def test_largest_changes_ranks_speeds_by_the_larger_change_of_any_probe_in_db():
    normal = np.array([[1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]])
    faulted = np.array([[1.1, 0.5, 1.0, 1.0], [1.0, 1.0, 1.0, 2.0]])  # a halving and a doubling count alike
    assert signatures.largest_changes(normal, faulted, count=2).tolist() == [1, 3]
    assert signatures.largest_changes(normal, faulted, count=3).tolist() == [0, 1, 3]
    assert signatures.largest_changes(normal[0], faulted[0] * 1j, count=1).tolist() == [1]  # complex: magnitudes
    with pytest.raises(ValueError, match=r"normal \(2, 4\) and faulted \(1, 4\) are not allowed"):
        signatures.largest_changes(normal, faulted[:1])
    with pytest.raises(ValueError, match=r"count=0 is not allowed; need an int >= 1"):
        signatures.largest_changes(normal, faulted, count=0)


@settings(max_examples=200, deadline=None)
@given(st.floats(min_value=-1e4, max_value=1e4, allow_nan=False))
def test_percent_keeps_two_significant_digits_and_the_sign(value):
    text = signatures.percent(value)
    assert text.endswith(" %") and not text.startswith("-0 ")
    number = float(text[:-2])
    if value == 0 or abs(value) < 1e-300:
        return
    assert number == 0 or np.sign(number) == np.sign(value)
    assert abs(number - value) <= 0.051 * abs(value) + 1e-12  # rounded to two significant digits
    digits = text[:-2].lstrip("+-").replace(".", "").lstrip("0")
    assert len(digits) >= 2 or number == 0 or abs(value) < 10


@pytest.mark.parametrize("dof, unit", [("y2", "µm"), ("psi2", "µrad")])
def test_fault_figures_plot_the_amplitudes_in_the_units_they_name(dof, unit):
    """Every plotted spectrum is the sweep's amplitude x 1e6, and the y label names that unit (µm
    for a translation in m, µrad for a rotation in rad): the figure's numbers can be read off it."""
    from rotorlib import plots

    r = synthetic_sweep(linear, dof=dof)
    fig = plots.plot_fault_spectra(r, "unbalance", signatures.PAPER_FREQUENCIES_HZ, severities=(0.1, 0.5))
    speeds, _ = r.conditions("unbalance")
    spectra = fig.axes[0::2]  # each spectrum panel has its dB-change panel below it
    for ax, sp in zip(spectra, speeds):
        curves = [ln for ln in ax.lines if len(ln.get_xdata()) > 2]
        labelled = {ln.get_label(): ln for ln in curves}
        for label, (f_name, s) in {
            "normal": ("none", None),
            "10 %": ("unbalance", 0.1),
            "50 %": ("unbalance", 0.5),
        }.items():
            freqs, amp = r.spectrum(f_name, s, sp)
            line = labelled[label]
            band = np.isin(freqs, line.get_xdata())
            np.testing.assert_allclose(line.get_ydata(), 1e6 * amp[band], rtol=1e-15)
    assert f"[{unit}]" in spectra[0].get_ylabel()
