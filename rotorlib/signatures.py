"""Fault signatures: spectral peak amplitudes of a fault sweep and their variation from normal.

The paper (Section 4) reads its spectra at a few frequencies -- about 20 Hz for the unbalance
fault, 80 and 120 Hz for "unbalance conditions 2, 4 and 6", and 20, 40, 120 and 140 Hz for the k1
fault -- and reports how the amplitude there varies from the normal machine.  For one fault of a
:class:`~rotorlib.faults.SweepResult`, :func:`fault_signature` tabulates, at every severity and
speed condition:

* the 1x peak (the unbalance line at the rotation frequency),
* the amplitude at each of the paper's frequencies of interest (:data:`PAPER_FREQUENCIES_HZ`),
* the strongest resonance peaks of the normal machine's spectrum, each *tracked* through the
  severities (:func:`track_peaks`: a fault that moves a mode moves its peak, so a fixed bin would
  read the flank of the peak, not the peak),

and the variation of each from the normal machine at the same speed, in percent:
``100 (A_fault - A_normal) / A_normal``.  A sweep draws the same noise record for every fault at one
speed (common random numbers), so the variation is the fault's effect, not a different noise draw.

What is measured
----------------
A sweep's spectra are single-sided peak-amplitude spectra of one record per case
(:func:`rotorlib.spectra.amplitude_spectrum`: a sine of amplitude a on a bin reads a; Hann window
by default); :func:`spectrum_note` says so in words for axis labels.  The 1x line is a sine and reads
well from one record; a resonance peak is the response to noise, whose single-record spectrum
scatters by its own size from bin to bin.  :func:`sweep_psd` gives the Welch-averaged PSD of every
case (from the kept records, ``sweep(..., keep_time_series=True)``), and :func:`fault_signature`
reads the resonance peaks on its square root, the amplitude spectral density [m/sqrt(Hz)], when
given one.  :func:`measured_at` reads the same sweep at another DOF (e.g. the bearing journal in
the fault's direction, :data:`JOURNAL_DOF`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.signal

from .checks import check_choice, check_int, check_real
from .faults import SweepResult
from .spectra import amplitude_spectrum, peak_amplitudes, welch_psd

__all__ = [
    "PAPER_FREQUENCIES_HZ",
    "JOURNAL_DOF",
    "FaultSignature",
    "fault_signature",
    "resonance_peaks",
    "track_peaks",
    "SweepPSD",
    "sweep_psd",
    "measured_at",
    "spectrum_note",
    "largest_changes",
    "percent",
]

#: Frequencies the paper's Section 4 discusses [Hz].
PAPER_FREQUENCIES_HZ: tuple[float, ...] = (20.0, 40.0, 80.0, 120.0, 140.0)

#: The bearing journal's DOF in the direction a bearing fault acts on (Table 2.3: k1 and c1 hold
#: the journal in y, k2 and c2 in z).
JOURNAL_DOF: dict[str, str] = {"k1": "y1", "c1": "y1", "k2": "z1", "c2": "z1"}


def resonance_peaks(
    freqs: np.ndarray,
    amplitude: np.ndarray,
    count: int = 4,
    exclude_hz: tuple[float, ...] = (),
    min_separation_hz: float = 2.0,
    dynamic_range: float = 1e6,
) -> np.ndarray:
    """Frequencies [Hz] of the ``count`` highest peaks of a spectrum (``scipy.signal.find_peaks``).

    Peaks within ``min_separation_hz`` of a frequency in ``exclude_hz`` (e.g. the 1x line) are
    skipped, as are the DC bin, peaks narrower than the separation and peaks more than
    ``dynamic_range`` below the spectrum's maximum (rounding noise, not resonances).  Sorted by
    frequency; fewer than ``count`` when fewer qualify.
    """
    df = freqs[1] - freqs[0]
    distance = max(1, int(round(min_separation_hz / df)))
    smooth = _smooth_log(amplitude, distance)
    idx, _ = scipy.signal.find_peaks(smooth, distance=distance, prominence=_PROMINENCE)
    # refine each smoothed peak to the highest raw bin near it (a narrow line is flattened by smoothing)
    lows = [max(i - distance, 0) for i in idx]
    idx = np.unique([lo + int(np.argmax(amplitude[lo : i + distance + 1])) for lo, i in zip(lows, idx)]).astype(int)
    floor = amplitude.max() / dynamic_range
    keep = [
        i
        for i in idx
        if freqs[i] > min_separation_hz
        and amplitude[i] > floor
        and all(abs(freqs[i] - f) > min_separation_hz for f in exclude_hz)
    ]
    keep = sorted(keep, key=lambda i: -amplitude[i])[:count]
    return np.sort(freqs[keep])


#: Prominence of a resonance peak in the smoothed log spectrum (natural log: a factor 1.65).
_PROMINENCE = 0.5


def _smooth_log(amplitude: np.ndarray, distance: int) -> np.ndarray:
    """The log of a noisy spectrum averaged over ``distance`` bins (its peaks, not its scatter)."""
    return np.convolve(np.log(np.maximum(amplitude, 1e-300)), np.ones(distance) / distance, mode="same")


def track_peaks(
    freqs: np.ndarray,
    spectra: np.ndarray,
    start_hz,
    exclude_hz: tuple[float, ...] = (),
    min_separation_hz: float = 2.0,
    max_shift: float = 0.25,
) -> tuple[np.ndarray, np.ndarray]:
    """Follow resonance peaks through a sequence of spectra (the normal machine, then each severity).

    Parameters
    ----------
    freqs : (F,) array
        Bin frequencies [Hz], evenly spaced.
    spectra : (K, F) array
        Amplitude-like spectra (amplitude, or the square root of a PSD), in the order to follow:
        row 0 is where the peaks start, each later row a small step further (increasing severity).
    start_hz : (R,) array_like
        Frequencies of the peaks in ``spectra[0]`` (:func:`resonance_peaks`); NaN for none.
    exclude_hz : tuple of float
        Frequencies whose ``min_separation_hz`` neighbourhood is never a peak (the 1x line).
    min_separation_hz : float
        Smoothing length and refinement window, as in :func:`resonance_peaks`.
    max_shift : float
        Largest move of a peak from one row to the next, as a fraction of its frequency.

    Returns
    -------
    freqs_hz, values : (K, R) arrays
        Where each peak is in each row, and the spectrum there.

    Each peak of row k - 1 is followed into row k uphill: from its frequency, step by step to the
    higher neighbouring bin of row k's log spectrum averaged over ``min_separation_hz`` (a noisy
    single record's highest bin is scatter), until neither neighbour is higher; then to the highest
    raw bin within ``min_separation_hz`` of there (as :func:`resonance_peaks` does).  A peak that
    does not move stays where it is; one that moves by less than its width per row is followed.
    The climb never leaves a window of half-width ``max_shift`` f, never passes half the way to a
    neighbouring start peak (so two peaks do not swap) and never enters the excluded bands.  A
    peak that moves faster (a mode changing a lot in one step) leaves only a flank behind: when the
    window's highest point was below the followed peak in row k - 1 and now stands above where the
    climb ended by more than the prominence of :func:`resonance_peaks` (a factor e^0.5 = 1.65),
    the peak is taken to have moved there.  A window that is the same in both rows never jumps.
    """
    freqs = np.asarray(freqs, dtype=float)
    spectra = np.atleast_2d(np.asarray(spectra, dtype=float))
    if freqs.ndim != 1 or freqs.size < 2 or spectra.shape[-1] != freqs.size:
        raise ValueError(f"freqs {freqs.shape} and spectra {spectra.shape} do not match; need spectra[K, len(freqs)]")
    check_real("min_separation_hz", min_separation_hz, positive=True)
    check_real("max_shift", max_shift, positive=True)
    start = np.atleast_1d(np.asarray(start_hz, dtype=float))
    df = freqs[1] - freqs[0]
    distance = max(1, int(round(min_separation_hz / df)))
    found = np.sort(start[np.isfinite(start)])
    out_f = np.full((spectra.shape[0], start.size), np.nan)
    out_v = np.full_like(out_f, np.nan)
    excluded = np.zeros(freqs.size, dtype=bool)
    for f in exclude_hz:
        excluded |= np.abs(freqs - f) <= min_separation_hz
    for r, f0 in enumerate(start):
        if not np.isfinite(f0):
            continue
        others = found[np.abs(found - f0) > 0.5 * df]
        below = others[others < f0]
        above = others[others > f0]
        lo_lim = 0.5 * (f0 + below.max()) if below.size else 0.0
        hi_lim = 0.5 * (f0 + above.min()) if above.size else np.inf
        i = int(np.argmin(np.abs(freqs - f0)))
        for k in range(spectra.shape[0]):
            if k > 0:
                f = freqs[i]
                allowed = (np.abs(freqs - f) <= max(max_shift * f, min_separation_hz)) & ~excluded
                allowed &= (freqs > lo_lim) & (freqs < hi_lim)
                smooth = _smooth_log(spectra[k], distance)
                before = _smooth_log(spectra[k - 1], distance)
                start_i = i
                while True:
                    steps = [n for n in (i - 1, i + 1) if 0 <= n < freqs.size and allowed[n]]
                    best = max(steps, key=lambda n: smooth[n], default=i)
                    if smooth[best] <= smooth[i]:
                        break
                    i = best
                # overtaken: a point of the window that was below the peak in row k - 1 now stands
                # clearly above where the climb ended -> the peak moved there faster than its width
                top = int(np.flatnonzero(allowed)[np.argmax(smooth[allowed])]) if allowed.any() else i
                if smooth[top] - smooth[i] > _PROMINENCE and before[top] < before[start_i]:
                    i = top
                near = np.flatnonzero((np.abs(freqs - freqs[i]) <= min_separation_hz + 1e-9 * df) & allowed)
                if near.size:
                    i = int(near[np.argmax(spectra[k][near])])
            out_f[k, r], out_v[k, r] = freqs[i], spectra[k][i]
    return out_f, out_v


@dataclass(frozen=True)
class FaultSignature:
    """Peak amplitudes of one fault and of the normal machine, and their variation.

    Arrays are indexed [severity, speed] (and [..., target] for the frequency lists); row 0 of the
    amplitude arrays is the normal machine, rows 1.. the ``severities``; the variation arrays have
    one row per severity.
    """

    fault: str
    dof: str
    severities: np.ndarray  # (S,)
    speeds_hz: np.ndarray  # (V,)
    targets_hz: np.ndarray  # (T,) the paper's frequencies of interest
    resonances_hz: np.ndarray  # (V, R) resonance peaks of the normal spectrum at each speed
    one_x: np.ndarray  # (S+1, V) amplitude of the 1x line [m or rad]
    at_targets: np.ndarray  # (S+1, V, T)
    at_resonances: np.ndarray  # (S+1, V, R) at the tracked peaks, on ``resonance_spectrum``
    tracked_hz: np.ndarray  # (S+1, V, R) where each resonance peak is at each severity [Hz]
    resonance_spectrum: str = "amplitude"  # what at_resonances is read on (spectrum_note / SweepPSD.note)
    spectrum: str = ""  # what one_x and at_targets are read on (spectrum_note)

    @staticmethod
    def _variation(a: np.ndarray) -> np.ndarray:
        return 100.0 * (a[1:] - a[:1]) / a[:1]

    @property
    def variation_1x(self) -> np.ndarray:
        """(S, V) variation of the 1x amplitude from normal [%]."""
        return self._variation(self.one_x)

    @property
    def variation_targets(self) -> np.ndarray:
        """(S, V, T) variation at the paper's frequencies of interest [%]."""
        return self._variation(self.at_targets)

    @property
    def variation_resonances(self) -> np.ndarray:
        """(S, V, R) variation at the normal machine's resonance peaks [%]."""
        return self._variation(self.at_resonances)

    def to_dict(self) -> dict:
        """JSON-friendly key numbers: peak frequencies, amplitudes and variations.

        Amplitudes carry 6 significant digits, variations 3 decimals; a peak that does not exist
        (fewer resonances than asked for) is ``null``.
        """
        return {
            "fault": self.fault,
            "dof": self.dof,
            "severities": _json(self.severities, ".6g"),
            "speeds_hz": _json(self.speeds_hz, ".6g"),
            "paper_frequencies_hz": _json(self.targets_hz, ".6g"),
            "resonance_peaks_hz": _json(self.resonances_hz, ".6g"),
            "resonance_peaks_tracked_hz": _json(self.tracked_hz[1:], ".6g"),
            "amplitude_units": "m (rad for rotations), 0-peak",
            "spectrum": self.spectrum or "single-sided peak amplitude spectrum",
            "resonance_spectrum": self.resonance_spectrum,
            "normal": {
                "amplitude_1x": _json(self.one_x[0], ".6g"),
                "amplitude_at_paper_frequencies": _json(self.at_targets[0], ".6g"),
                "amplitude_at_resonances": _json(self.at_resonances[0], ".6g"),
            },
            "faulted": {
                "amplitude_1x": _json(self.one_x[1:], ".6g"),
                "variation_1x_percent": _json(self.variation_1x, ".3f"),
                "variation_at_paper_frequencies_percent": _json(self.variation_targets, ".3f"),
                "variation_at_resonances_percent": _json(self.variation_resonances, ".3f"),
            },
        }


def _json(a, fmt: str):
    """Nested lists of rounded floats, ``None`` for NaN (JSON has no NaN)."""
    a = np.asarray(a, dtype=float)
    if a.ndim == 0:
        return float(format(float(a), fmt)) if np.isfinite(a) else None
    return [_json(x, fmt) for x in a]


def fault_signature(
    result: SweepResult,
    fault: str,
    targets_hz=PAPER_FREQUENCIES_HZ,
    resonances: int = 4,
    tol_hz: float | None = None,
    psd: SweepPSD | None = None,
) -> FaultSignature:
    """Tabulate the peaks of ``fault`` against the normal machine in a sweep ``result``.

    ``result`` must hold the ``"none"`` case at every speed of the fault.  ``tol_hz`` is the
    half-width of the band searched around the 1x line and the paper's frequencies (default: 2
    bins, enough for the Hann window's main lobe).  For ``fault="none"`` the severity axis is empty.

    The ``resonances`` strongest peaks of the normal machine's spectrum at each speed (the 1x line
    left out, :func:`resonance_peaks`) are followed through the severities in increasing order
    (:func:`track_peaks`); ``tracked_hz`` says where each one is, ``at_resonances`` how high it is.
    With ``psd`` (the Welch PSD of the same sweep and DOF, :func:`sweep_psd`) the resonance peaks
    are found, tracked and read on its square root, the amplitude spectral density [m/sqrt(Hz)];
    otherwise on the single-record amplitude spectra.
    """
    resonances = check_int("resonances", resonances, minimum=1)
    speeds, severities = result.conditions(fault)
    targets = np.asarray(targets_hz, dtype=float)
    df = result.freqs[1] - result.freqs[0]
    tol = 2.0 * df if tol_hz is None else tol_hz  # peak_amplitudes validates it
    if psd is not None:
        if not isinstance(psd, SweepPSD):
            raise ValueError(f"psd={psd!r} is not allowed; need a rotorlib.signatures.SweepPSD (sweep_psd) or None")
        if psd.psd.shape[0] != len(result) or psd.dof != result.dof:
            raise ValueError(
                f"psd of {psd.psd.shape[0]} cases at {psd.dof!r} is not allowed with a sweep of {len(result)} cases "
                f"at {result.dof!r}; need sweep_psd() of this sweep"
            )
        r_freqs, r_spectra, r_note = psd.freqs, psd.asd, psd.note
    else:
        r_freqs, r_spectra, r_note = result.freqs, result.amplitude, spectrum_note(result)

    rows = [("none", None)] + [(fault, s) for s in severities]
    res = np.full((len(speeds), resonances), np.nan)
    tracked = np.full((len(rows), len(speeds), resonances), np.nan)
    at_r = np.full_like(tracked, np.nan)
    for j, sp in enumerate(speeds):
        one_x_hz = (sp / (2 * np.pi),)
        cases = [result.index(f, s, sp) for f, s in rows]
        peaks = resonance_peaks(r_freqs, r_spectra[cases[0]], count=resonances, exclude_hz=one_x_hz)
        res[j, : peaks.size] = peaks
        tracked[:, j], at_r[:, j] = track_peaks(r_freqs, r_spectra[cases], res[j], exclude_hz=one_x_hz)

    one_x = np.empty((len(rows), len(speeds)))
    at_t = np.empty((len(rows), len(speeds), targets.size))
    for i, (f, s) in enumerate(rows):
        for j, sp in enumerate(speeds):
            _, amp = result.spectrum(f, s, sp)
            one_x[i, j] = peak_amplitudes(result.freqs, amp, [sp / (2 * np.pi)], tol)[0]
            if targets.size:
                at_t[i, j] = peak_amplitudes(result.freqs, amp, targets, tol)
    return FaultSignature(
        fault=fault,
        dof=result.dof,
        severities=severities,
        speeds_hz=speeds / (2 * np.pi),
        targets_hz=targets,
        resonances_hz=res,
        one_x=one_x,
        at_targets=at_t,
        at_resonances=at_r,
        tracked_hz=tracked,
        resonance_spectrum=r_note,
        spectrum=spectrum_note(result),
    )


def percent(value: float) -> str:
    """A change in percent, in the one format of every figure and table: a sign, two significant
    digits (three or more for |value| >= 100), no "-0.0".

    >>> [percent(v) for v in (18.04, -0.2949, 621.8, 9.96, 0.004, -0.0)]
    ['+18 %', '-0.29 %', '+622 %', '+10 %', '+0.0040 %', '0 %']
    """
    if not np.isfinite(value):
        return "n/a"
    if value == 0:
        return "0 %"
    rounded = float(f"{value:.2g}")  # two significant digits, so 9.96 reads +10, not +10.0
    digits = max(0, 1 - int(math.floor(math.log10(abs(rounded)))))
    text = f"{value:+.{digits}f}"
    return ("0" if float(text) == 0 else text) + " %"


# --------------------------------------------------------------------------- what is measured
def _kilo(value: float, unit: str) -> str:
    return f"{value / 1e3:g} k{unit}" if value >= 1e3 else f"{value:g} {unit}"


def spectrum_note(result: SweepResult) -> str:
    """What a sweep's spectra are, in words for an axis label or a caption.

    >>> from rotorlib import faults
    >>> r = faults.sweep(faults=("none",), speeds=[125.0], duration=1.0, progress=False)
    >>> spectrum_note(r)
    'single-sided peak amplitude, Hann window, 1 s record at 1 kHz, resolution 1 Hz'
    """
    st = result.settings
    n = result.freqs.size
    fs = float(st.get("fs", 2 * result.freqs[-1]))
    duration = float(st.get("duration", 2 * (n - 1) / fs))
    window = st.get("window", "hann")
    name = window.capitalize() if isinstance(window, str) else str(window)
    df = float(result.freqs[1] - result.freqs[0])
    return (
        f"single-sided peak amplitude, {name} window, {duration:g} s record at {_kilo(fs, 'Hz')}, "
        f"resolution {df:.3g} Hz"
    )


@dataclass(frozen=True)
class SweepPSD:
    """Welch-averaged PSD of the measured DOF of every case of a sweep (:func:`sweep_psd`).

    ``psd`` (C, F) is one-sided with density scaling [m^2/Hz] (:func:`rotorlib.spectra.welch_psd`),
    its rows the sweep's cases; ``asd`` is its square root, the amplitude spectral density
    [m/sqrt(Hz)], whose peaks vary by the same percentage as an amplitude.
    """

    freqs: np.ndarray
    psd: np.ndarray
    dof: str
    fs: float
    nperseg: int
    n_samples: int
    window: str = "hann"

    @property
    def asd(self) -> np.ndarray:
        """Amplitude spectral density sqrt(psd) [m/sqrt(Hz)]."""
        return np.sqrt(self.psd)

    @property
    def segments(self) -> int:
        """Number of averaged segments (half-overlapping)."""
        step = self.nperseg - self.nperseg // 2
        return 1 + (self.n_samples - self.nperseg) // step

    @property
    def note(self) -> str:
        """What the PSD is, in words: window, segment length, averages, resolution."""
        name = self.window.capitalize() if isinstance(self.window, str) else str(self.window)
        return (
            f"Welch PSD, {name} window, {self.nperseg / self.fs:.3g} s segments (50 % overlap), "
            f"{self.segments} averages, resolution {self.fs / self.nperseg:.3g} Hz"
        )


def _dof_column(result: SweepResult, dof: str) -> int:
    if result.time_series is None:
        raise ValueError("the sweep kept no time series; rerun sweep(..., keep_time_series=True)")
    check_choice("dof", dof, result.dofs)
    return result.dofs.index(dof)


def sweep_psd(result: SweepResult, dof: str | None = None, nperseg: int | None = None) -> SweepPSD:
    """Welch PSD of ``dof`` (the sweep's measured DOF by default) for every case of a sweep.

    Needs the records (``sweep(..., keep_time_series=True)``).  ``nperseg`` samples per segment
    (default: the power of two nearest a fifth of the record, at least 256 samples: 2048 for 10 s
    at 1 kHz, 0.49 Hz resolution, 8 averages); Hann window, half-overlapping, no detrending.
    """
    dof = result.dof if dof is None else dof
    col = _dof_column(result, dof)
    n = result.time_series.shape[1]
    fs = float(result.settings.get("fs", 2 * result.freqs[-1]))
    if nperseg is None:
        nperseg = min(n, max(256, 2 ** int(round(np.log2(max(n / 5, 1.0))))))
    freqs, psd = welch_psd(result.time_series[:, :, col], fs, nperseg=nperseg)
    return SweepPSD(freqs=freqs, psd=psd, dof=dof, fs=fs, nperseg=int(nperseg), n_samples=int(n))


def measured_at(result: SweepResult, dof: str) -> SweepResult:
    """The same sweep with its amplitude spectra taken at another DOF of its kept records.

    Needs ``sweep(..., keep_time_series=True)``; the window is the sweep's.  The cases, records
    and settings are shared (``settings["dof"]`` names the new DOF), so a journal probe and the
    disk probe of one sweep see the same noise record.
    """
    col = _dof_column(result, dof)
    fs = float(result.settings.get("fs", 2 * result.freqs[-1]))
    window = result.settings.get("window", "hann")
    freqs, amp = amplitude_spectrum(result.time_series[:, :, col], fs, window=window, axis=-1)
    return dataclasses.replace(result, freqs=freqs, amplitude=amp, dof=dof, settings={**result.settings, "dof": dof})


def largest_changes(normal, faulted, count: int = 3) -> np.ndarray:
    """Indices of the ``count`` columns where a fault changes an amplitude most, in column order.

    ``normal`` and ``faulted`` are (D, V) arrays of amplitudes (or complex responses) of D probes
    at V speeds; a column's change is the largest |20 log10(|faulted| / |normal|)| over its probes
    (a halving and a doubling count alike).  Ties keep the lower column: changes are compared to
    1e-9 dB, so that an exact tie (an unbalance fault scales every 1x amplitude alike) does not
    fall to rounding, which differs from one CPU to another.
    """
    a = np.atleast_2d(np.abs(np.asarray(normal)))
    b = np.atleast_2d(np.abs(np.asarray(faulted)))
    if a.shape != b.shape:
        raise ValueError(f"normal {a.shape} and faulted {b.shape} are not allowed; need arrays of one shape (D, V)")
    count = check_int("count", count, minimum=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        change = np.nan_to_num(np.abs(20 * np.log10(b / a)), nan=0.0, posinf=np.inf).max(axis=0)
    order = np.argsort(-np.round(change, 9), kind="stable")[:count]
    return np.sort(order)
