# ---
# jupyter:
#   kernelspec:
#     display_name: Python (rotorlib)
#     language: python
#     name: rotorlib
# ---

# %% [markdown]
# # 05 · Diagnosis: detecting, isolating and sizing a fault from the records, with measured error rates
#
# The paper's abstract promises "a model-based approach to the detection of mechanical faults", and
# its conclusion says that "fault in the rotor can be detected by monitoring the variation of the
# physical parameters due to a comparison of the responses obtained". It never does it: it shows
# spectra. This notebook does it, and measures how well it works:
#
# 1. **what the probes can see** -- the identifiability map: for each fault of Table 2.3, each
#    sensor set (the disk's y2 alone; the journal's y1, z1; all four translations) and each reading
#    of Table 2.1, the smallest severity a test can detect and the Cramér–Rao bound (CRB) of the
#    severity: the physics of why the paper's claim C3 (the k1 fault at the disk) cannot hold under
#    the default reading;
# 2. **a Monte-Carlo campaign** (`rotorlib.campaign.run_campaign`): machines drawn at random --
#    a random fault of Table 2.3 or none, a random severity, their own noise records -- simulated
#    exactly and diagnosed by `rotorlib.diagnose`: the confusion matrix, the false-alarm rate against
#    its nominal value, the detection probability against severity per fault and sensor set, and the
#    severity error against the CRB (the efficiency);
# 3. **robustness to model error**: records made with another model of the same rotor ("derived",
#    "fe") or with a ±5 % error in a parameter that did not fault, diagnosed with the paper's model.

# %% tags=["parameters"]
# Parameters (papermill): literals only. Small defaults so that nbval runs fast;
# notebooks/params/05_diagnosis/campaign.yaml holds the full campaign (>= 1000 machines).
reading = "pt-BR"  # a name in rotorlib.READINGS: how Table 2.1's bearing entries are read
model = "paper"  # the baseline model the diagnosis uses
dofs = ["y1", "y2", "z1", "z2"]  # the probes simulated
sensor_sets = [["y2"], ["y1", "z1"], ["y1", "y2", "z1", "z2"]]  # each diagnosed from the same records
n_machines = 12  # machines of the campaign
severity_range = [1.0e-4, 0.9]  # severity drawn in [lo, hi)
severity_law = "log-uniform"  # "uniform" or "log-uniform" (detectable sizes span decades)
speeds_hz = [20.0, 60.0, 100.0]  # speed conditions [Hz] (paper: 20 ... 200 Hz)
duration = 1.0  # record length [s] (1x lines on bins: speed x duration an integer)
fs = 500.0  # sample rate [Hz]
noise_intensity = 1.0e-4  # two-sided PSD of u(t) [N^2 s]
measurement_noise = 0.0  # variance of each probe's white measurement noise [m^2]
false_alarm = 0.01  # nominal false-alarm rate of the detection test
seed = 0  # root seed of the campaign
robustness_machines = 6  # machines of each model-error campaign
true_models = ["derived"]  # models the model-error records are generated with ("derived", "fe")
parameter_error = 0.05  # relative error of one parameter that did not fault
readings = ["pt-BR", "en"]  # readings of the identifiability map ("pt-BR", "en", "mixed")
reference_severity = 0.1  # severity at which the map quotes the CRB
n_workers = 0  # worker processes of the campaign (0: in this process)
output_dir = "build/figures"  # `make figures` passes "figures"

# %%
from rotorlib.tools.nbparams import validate

validate(
    globals(),
    "reading model dofs sensor_sets n_machines severity_range severity_law speeds_hz duration fs noise_intensity "
    "measurement_noise false_alarm seed robustness_machines true_models parameter_error readings "
    "reference_severity n_workers output_dir",
    notebook="05_diagnosis",
)

# %%
import concurrent.futures
import warnings

import matplotlib.pyplot as plt
import numpy as np

import rotorlib
from rotorlib import campaign, diagnosis, output, plots
from rotorlib.tools.nbparams import shown_path, variant

run = variant(globals(), notebook="05_diagnosis")  # what differs from notebooks/params/05_diagnosis/campaign.yaml

params = rotorlib.Parameters.for_reading(
    reading, speeds_hz=tuple(map(float, speeds_hz)), duration=duration, fs=fs, noise_intensity=noise_intensity
)
sets = [tuple(s) for s in sensor_sets]
set_names = [campaign.CampaignResult.set_name(s) for s in sets]
setting = dict(
    params=params,
    model=model,
    dofs=tuple(dofs),
    sensor_sets=sets,
    measurement_noise=measurement_noise,
    false_alarm=false_alarm,
    severity_range=tuple(severity_range),
    severity_law=severity_law,
    progress=False,
)
lo, hi = severity_range
if severity_law == "log-uniform":  # severity bins: decades, or tenths
    bins = tuple(np.geomspace(lo, hi, 8).tolist())
else:
    bins = (0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)
executor = concurrent.futures.ProcessPoolExecutor(n_workers) if n_workers else None
# rotorlib.diagnosis divides by zero inside an np.where whose other branch it keeps (harmless here)
warnings.filterwarnings("ignore", "(divide by zero|invalid value) encountered", RuntimeWarning, "rotorlib.diagnosis")

# %% [markdown]
# ## The method in words
#
# Each record is one steady run at a speed condition, t = 0 at the keyphasor. Its Hann-windowed
# spectrum holds two things the model predicts exactly: the **1x line**, the unbalance response
# (`rotorlib.unbalance_response`), and the **response to the noise force** of Eq 2.9 plus each
# probe's own measurement noise. One scalar force drives every probe, so the probes' noise is
# coherent: at each frequency it lies almost entirely in one direction of the probe space, and the
# other directions hold only what the finite, windowed record adds -- orders of magnitude less.
# `rotorlib.diagnose` computes the covariance of every bin it uses *exactly* for the finite record
# (`rotorlib.diagnosis.window_covariances`: the lag sum of the sampled system's autocovariance
# against the window's), keeps the directions the model is trusted in (each probe's part not
# predicted by the quieter probes, down to 1e-6 of that probe's own noise: `MODEL_RANGE`), and
#
# * estimates the noise intensity and the probes' noise from the bins beside each 1x line, under
#   each hypothesis (the faulted machine's own noise covariance, not the healthy one's);
# * **detects** with the generalised likelihood-ratio statistic T = max over faults of
#   2 (l_f(ŝ_f) − l_0) of the 1x lines' complex Gaussian likelihood, its threshold set from
#   `false_alarm` by the asymptotic null distribution (the maximum of correlated one-sided normals);
# * **isolates** the fault with the largest statistic, or answers "unknown" when even the best single
#   fault leaves residuals on the 1x lines that a goodness-of-fit test rejects;
# * **sizes** the fault by ŝ and its 95 % profile-likelihood interval.
#
# The Fisher information of the same likelihood gives the CRB: the smallest standard deviation any
# unbiased estimator of s can have with these probes and records, and the minimal detectable
# severity (50 % power at the false-alarm rate).

# %% [markdown]
# ## 1 · What the probes can see: the identifiability map

# %%
faults = list(rotorlib.FAULTS)
mds = np.full((len(readings), len(faults), len(sets)), np.nan)
crb = np.full_like(mds, np.nan)
for r, name in enumerate(readings):
    p_r = rotorlib.Parameters.for_reading(name, speeds_hz=params.speeds_hz, noise_intensity=noise_intensity)
    for j, s_set in enumerate(sets):
        common = dict(
            params=p_r,
            model=model,
            dofs=s_set,
            speeds_hz=list(params.speeds_hz),
            duration=duration,
            fs=fs,
            noise_intensity=noise_intensity,
            measurement_noise=measurement_noise,
        )
        for i, f in enumerate(faults):
            mds[r, i, j] = diagnosis.detectable_severity(f, false_alarm=false_alarm, **common)
            crb[r, i, j] = diagnosis.cramer_rao(f, reference_severity, **common)
with plots.style():
    fig = plots.plot_identifiability(mds, crb, faults, set_names, readings, reference_severity)
    plots.label_variant(fig, run)
    saved = output.savefig(fig, f"{output_dir}/identifiability{run.suffix}", settings=run.metadata)
    plots.show(fig, saved)

# %% [markdown]
# Why the k1 fault (claim C3 of the reproduction, Figure 4.2) is invisible at the disk under the
# pt-BR reading: the journal is held by the bearing's impedance k1 + iΩ c1 in parallel with the
# motor span, 12 EI / L1³ ≈ 755 kN/m. With c1 = 30 kN s/m the damper's part Ω c1 is 40–400 times
# k1 = 90 kN/m over the speed conditions, so k1 is 0.5–2.4 % of the journal's support and losing
# even 90 % of it barely moves the journal; the disk, beyond a further shaft span, sees a fraction
# of that, below the noise. The journal probes (y1, z1) still see it: the map gives its minimal
# detectable loss there. Under the English reading (90 N/m, 30 N s/m) the bearing is ~1e-4 of the
# motor span and nothing sees k1; under the mixed reading (90 kN/m, 30 N s/m) k1 is ~11 % of the
# support and becomes visible.

# %%
i_k1 = faults.index("k1")
for r, name in enumerate(readings):
    p_r = rotorlib.Parameters.for_reading(name)
    span = 12 * p_r.E * p_r.I / p_r.L1**3  # the motor span's stiffness at the journal [N/m]
    ratio = [p_r.k1 / abs(p_r.k1 + 1j * 2 * np.pi * f * p_r.c1 + span) for f in params.speeds_hz]
    print(
        f"{name:6s}: k1 / |k1 + i Ω c1 + 12 EI/L1³| = {min(ratio):.2g} .. {max(ratio):.2g};  "
        "minimal detectable k1 loss: "
        + ", ".join(f"{n} {100 * v:.3g} %" if v < 1 else f"{n} not detectable" for n, v in zip(set_names, mds[r, i_k1]))
    )

# %% [markdown]
# ## 2 · The campaign: machines drawn at random, simulated, diagnosed

# %%
# NBVAL_CHECK_OUTPUT
drawn = campaign.draw_machines(n_machines, seed=seed, severity_range=tuple(severity_range), severity_law=severity_law)
labels = [m.fault for m in drawn]
print(f"{n_machines} machines, seed {seed}: " + ", ".join(f"{f} {labels.count(f)}" for f in campaign.LABELS))

# %%
crb_grid = sorted({0.0, *np.geomspace(max(lo, 1e-6), 0.9, 7).round(8).tolist(), 0.3, 0.6})
result = campaign.run_campaign(n_machines, seed=seed, executor=executor, crb_grid=crb_grid, **setting)
summary = result.summary()
for name in set_names:
    fa, iso = summary[name]["false_alarm"], summary[name]["isolation"]
    print(
        f"probes {name:12s}: false alarms {fa['k']}/{fa['n']} = {fa['rate']:.3f} "
        f"(95 % interval {fa['ci'][0]:.3f}-{fa['ci'][1]:.3f}, nominal {false_alarm}); "
        f"isolation {iso['k']}/{iso['n']} of the faulty machines detected, {iso['unknown']} 'unknown'"
    )

# %%
with plots.style():
    fig, axes = plt.subplots(1, len(sets), figsize=(7.4 * len(sets), 4.6))
    for ax, s_set, name in zip(np.atleast_1d(axes), sets, set_names):
        plots.plot_confusion(
            result.confusion_matrix(s_set), campaign.LABELS, campaign.DIAGNOSED_LABELS, title=f"probes {name}", ax=ax
        )
    fig.suptitle(f"confusion matrix over {n_machines} machines (reading {reading})", fontsize=10)
    plots.label_variant(fig, run)
    saved = output.savefig(fig, f"{output_dir}/diagnosis_confusion{run.suffix}", settings=run.metadata)
    plots.show(fig, saved)

# %% [markdown]
# Detection probability against severity: where the curve of a sensor set stays at the
# false-alarm rate, those probes cannot see the fault (compare the identifiability map above).

# %%
detection = {name: result.detection_probability(bins, s_set) for name, s_set in zip(set_names, sets)}
with plots.style():
    fig = plots.plot_detection(
        detection, faults, false_alarm=false_alarm, xscale="log" if severity_law == "log-uniform" else "linear"
    )
    plots.label_variant(fig, run)
    saved = output.savefig(fig, f"{output_dir}/diagnosis_detection{run.suffix}", settings=run.metadata)
    plots.show(fig, saved)

# %% [markdown]
# ## The severity error against the Cramér–Rao bound
#
# Per fault and severity bin, with every probe: the root-mean-square error of ŝ of the true fault's
# hypothesis, the CRB standard deviation at the bin's machines (`rotorlib.diagnosis.cramer_rao`,
# the information of the same 1x likelihood), the efficiency CRB² / MSE (1 for an efficient
# estimator; above 1 only by chance, or by the boundary s = 0 for the smallest severities) and how
# often the 95 % interval covers the true severity (nominally 95 %).

# %%
full = set_names[-1]
err = result.severity_error(bins, sets[-1])
print(f"probes {full}:  fault, bin, n, RMSE, CRB σ, efficiency, interval coverage")
for f in faults:
    for (a, b), row in zip(zip(bins[:-1], bins[1:]), err[f]["bins"]):
        if not row["n"]:
            continue
        eff = "-" if row["efficiency"] is None else f"{row['efficiency']:.2f}"
        crb_sd = "-" if row["crb_var"] is None else f"{np.sqrt(row['crb_var']):.2e}"
        cov = row["coverage"]
        print(
            f"  {f:9s} [{a:.2g}, {b:.2g}): n={row['n']:3d}  RMSE {row['rmse']:.2e}  CRB {crb_sd}  "
            f"efficiency {eff:>5s}  coverage {cov['k']}/{cov['n']}"
        )

# %% [markdown]
# ## 3 · Robustness to model error
#
# The same campaign setting, records generated with another model of the rotor or with one
# parameter that did not fault off by ±5 %, always diagnosed with the baseline model: how each rate
# degrades.

# %%
variants = {"baseline": result.rates(sets[-1])}
for tm in true_models:
    res = campaign.run_campaign(
        robustness_machines, seed=seed + 1, executor=executor, true_model=tm, **{**setting, "sensor_sets": [sets[-1]]}
    )
    variants[f"records from model {tm!r}"] = res.rates()
if parameter_error > 0:
    res = campaign.run_campaign(
        robustness_machines,
        seed=seed + 1,
        executor=executor,
        parameter_error=parameter_error,
        **{**setting, "sensor_sets": [sets[-1]]},
    )
    variants[f"±{100 * parameter_error:g} % error in a parameter that did not fault"] = res.rates()
for name, v in variants.items():
    fa, iso, det = v["false_alarm"], v["isolation"], v["detection"]
    fa_rate = "-" if fa["rate"] is None else f"{fa['rate']:.3f}"
    iso_rate = "-" if iso["rate"] is None else f"{iso['rate']:.3f}"
    print(
        f"{name:50s} false alarms {fa['k']}/{fa['n']} ({fa_rate}), detected {det['k']}/{det['n']} faulty, "
        f"isolated {iso['k']}/{iso['n']} ({iso_rate}), 'unknown' {iso['unknown']}"
    )
if executor is not None:
    executor.shutdown()

# %% [markdown]
# ## The numbers, to JSON

# %%
record = {
    "campaign": result.to_dict(),
    "identifiability": {
        "readings": list(readings),
        "faults": faults,
        "sensor_sets": set_names,
        "reference_severity": reference_severity,
        "minimal_detectable_severity": np.where(np.isfinite(mds), mds, None).tolist(),
        "crb_std": np.where(np.isfinite(crb), crb, None).tolist(),
    },
    "robustness": variants,
    "run": run.metadata,
}
saved = output.save_json(record, f"{output_dir}/diagnosis{run.suffix}.json")
print(f"wrote into {shown_path(output_dir)}:", saved.name)
