# The full campaign of notebook 05 (`make figures` writes figures/diagnosis_*.png, identifiability.png
# and diagnosis.json from it): 1000 machines -- a random fault of Table 2.3 or none, the severity
# log-uniform in [1e-6, 0.9) (the detectable sizes span six decades), their own noise records --
# each diagnosed with three sensor sets from the same records; 200 machines per model-error campaign.
# Records: the paper's setting, ten speed conditions 20..200 Hz, 10 s at 1 kHz (benchmarks/
# bench_diagnosis.py times one machine's diagnosis at it). Floats written as 1.0e-4 (YAML 1.1).
reading: pt-BR
model: paper
dofs: [y1, y2, z1, z2]
sensor_sets: [[y2], [y1, z1], [y1, y2, z1, z2]]
n_machines: 1000
severity_range: [1.0e-6, 0.9]
severity_law: log-uniform
speeds_hz: [20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0, 160.0, 180.0, 200.0]
duration: 10.0
fs: 1000.0
noise_intensity: 1.0e-4
measurement_noise: 0.0
false_alarm: 0.01
seed: 0
robustness_machines: 200
true_models: [derived, fe]
parameter_error: 0.05
readings: [pt-BR, en, mixed]
reference_severity: 0.1
n_workers: 2
output_dir: figures
