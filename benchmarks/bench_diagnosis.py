"""Benchmark: model-based diagnosis of one machine, the Monte-Carlo campaign at scale, and the
obvious alternative on the same machines.

Run ``python benchmarks/bench_diagnosis.py`` (``--quick`` for a short run; ``--machines 10000`` sets
the largest campaign; ``--dask`` runs the campaigns on a 2-worker ``dask.distributed.LocalCluster``
instead of a ``ProcessPoolExecutor``).  It prints, measured in one run:

* diagnosing one machine -- 10 speeds x 10 s at 1 kHz x 4 probes (y1, y2, z1, z2), the paper's
  machine with a random fault -- with a prebuilt :class:`rotorlib.diagnosis.Diagnoser`: the median
  time per machine on one core (target <= 20 ms), and the time to build the Diagnoser once;
* the obvious alternative on the same machines: for each of the five faults,
  ``scipy.optimize.least_squares`` fits the severity to the records with full time-domain
  simulations of the model's response (``rotorlib.simulation.run_batch``, exact, noise off, steady
  start) at every speed, and the fault with the smallest residual wins; its time per machine, its
  severity error and the speed ratio;
* the campaign (:func:`rotorlib.campaign.run_campaign`: draw, simulate, diagnose) for a growing
  number of machines on the 2 cores, the wall time and the cost per machine (how it grows), the
  10 000-machine run against its target (<= 2 min).

``OPENBLAS_NUM_THREADS=1`` is set (the process re-executes itself if it was not): on 12 x 12
matrices threads only add noise.  The load average is printed before and after, since other jobs on
a shared machine change every number here.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import os
import sys
import time


def _ensure_single_thread() -> None:
    if os.environ.get("OPENBLAS_NUM_THREADS") != "1" and not os.environ.get("_ROTORLIB_BENCH_CHILD"):
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", _ROTORLIB_BENCH_CHILD="1")
        os.execve(sys.executable, [sys.executable, os.path.abspath(__file__), *sys.argv[1:]], env)


def _load() -> str:
    with open("/proc/loadavg", encoding="ascii") as fh:
        return " ".join(fh.read().split()[:3])


def _least_squares_diagnosis(records, params, speeds_hz, dofs, spec):
    """The alternative: per fault, least_squares on s of the time-domain residual; best fault wins.

    Returns (fault, severity, per-fault estimates, number of simulations)."""
    import numpy as np
    import scipy.optimize

    import rotorlib
    from rotorlib.simulation import RecordSpec, run_batch

    quiet = RecordSpec(spec.n_samples, spec.fs, spec.noise_intensity, noise=False)
    speeds = [2 * np.pi * f for f in speeds_hz]
    base = rotorlib.assemble(params, speeds[0])
    rows = [base.dof_index(d) for d in dofs]
    seeds = [np.random.SeedSequence(0)] * len(speeds)
    calls = [0]

    def response(fault, s):
        p = rotorlib.apply_fault(params, fault, float(np.clip(s, 0.0, 0.98)))
        systems = [rotorlib.assemble(p, sp) for sp in speeds]
        calls[0] += 1
        out, _ = run_batch(systems, quiet, seeds, list(range(len(speeds))), rows)
        return out

    scale = float(np.std(records))
    estimates, costs = {}, {}
    for fault in rotorlib.FAULTS:
        fit = scipy.optimize.least_squares(
            lambda x, f=fault: ((records - response(f, x[0])) / scale).ravel(),
            x0=[0.3],
            bounds=([0.0], [0.98]),
            diff_step=1e-3,
            xtol=1e-6,
        )
        estimates[fault], costs[fault] = float(fit.x[0]), float(fit.cost)
    best = min(costs, key=costs.get)
    return best, estimates[best], estimates, calls[0]


def run(quick: bool = False, machines: int = 10000, use_dask: bool = False) -> dict:
    import numpy as np

    import rotorlib
    from rotorlib import campaign
    from rotorlib.diagnosis import Diagnoser
    from rotorlib.simulation import RecordSpec

    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}; load average before: {_load()}")
    params = rotorlib.Parameters()
    dofs = ("y1", "y2", "z1", "z2")
    speeds_hz = tuple(params.speeds_hz)
    spec = RecordSpec.build(params)  # 10 s at 1 kHz
    out: dict = {}

    # ---- one machine, prebuilt Diagnoser, one core
    t0 = time.perf_counter()
    dg = Diagnoser(params, "paper", dofs, speeds_hz, spec.fs, spec.n_samples, false_alarm=0.01)
    build = time.perf_counter() - t0
    n_one = 10 if quick else 40
    ms = campaign.draw_machines(n_one, seed=2026, faults=campaign.LABELS, severity_range=(0.1, 0.9))
    chunk = campaign.CampaignChunk(params, "paper", "paper", dofs, (dofs,), speeds_hz, spec, 0.0, 0.01, ms)
    records = campaign.simulate_chunk(chunk)
    dg.diagnose(records[0])  # warm
    times, ours = [], []
    for r in records:
        t0 = time.perf_counter()
        d = dg.diagnose(r)
        times.append(time.perf_counter() - t0)
        ours.append(d)
    one = float(np.median(times))
    best_times = []
    for r in records:
        t0 = time.perf_counter()
        dg.diagnose(r, intervals="best")
        best_times.append(time.perf_counter() - t0)
    healthy = [t for t, m in zip(times, ms) if m.fault == "none"]
    print(f"\ndiagnose one machine (10 speeds x 10 s at 1 kHz x 4 probes), one core, median of {n_one}:")
    print(
        f"  {1e3 * one:.1f} ms per machine with every candidate's interval (target <= 20 ms); "
        f"{1e3 * float(np.median(best_times)):.1f} ms with intervals='best'"
        + (f"; healthy machines {1e3 * float(np.median(healthy)):.1f} ms" if healthy else "")
    )
    print(f"  the Diagnoser is built once in {build:.1f} s")
    out["diagnose_ms"] = 1e3 * one
    out["diagnose_best_ms"] = 1e3 * float(np.median(best_times))
    out["diagnoser_build_s"] = build

    # ---- the obvious alternative on the same machines
    n_alt = 1 if quick else 3
    alt_times, alt_err, our_err, alt_right, our_right, sims = [], [], [], 0, 0, 0
    faulty = [j for j, m in enumerate(ms) if m.fault != "none"][:n_alt]
    n_alt = len(faulty)
    for j in faulty:
        t0 = time.perf_counter()
        fault, sev, est, calls = _least_squares_diagnosis(records[j], params, speeds_hz, dofs, spec)
        alt_times.append(time.perf_counter() - t0)
        sims += calls
        m = ms[j]
        alt_err.append(abs(est[m.fault] - m.severity))
        our_err.append(abs(ours[j].candidates[m.fault].estimate - m.severity))
        alt_right += fault == m.fault
        our_right += ours[j].fault == m.fault
    alt = float(np.median(alt_times))
    print(
        f"\nthe alternative: scipy.optimize.least_squares per fault on full time-domain simulations, {n_alt} machines"
    )
    print(
        f"  {alt:.2f} s per machine ({sims / n_alt:.0f} simulations of 10 speeds each): "
        f"{alt / one:.3g} x the time of ours"
    )
    print(
        f"  |severity error| of the true fault's fit: least_squares median {np.median(alt_err):.4f}, "
        f"ours {np.median(our_err):.4f}; fault named right: least_squares {alt_right}/{n_alt}, ours {our_right}/{n_alt}"
    )
    out["alternative_s"] = alt
    out["ratio_alternative"] = alt / one

    # ---- the campaign at scale, 2 cores
    if quick:
        sizes = sorted({max(2, machines // 4), max(2, machines // 2), machines})
    else:
        sizes = [n for n in (250, 1000, 2500) if n < machines] + [machines]
    print(
        "\ncampaign (draw + simulate + diagnose), "
        f"{'Dask LocalCluster' if use_dask else 'ProcessPoolExecutor'}, 2 workers:"
    )
    rows = []
    if use_dask:
        from dask.distributed import Client, LocalCluster

        cluster = LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        )
        pool = Client(cluster)
    else:
        pool = concurrent.futures.ProcessPoolExecutor(2)
    try:
        campaign.run_campaign(4, executor=pool, chunk_size=2, progress=False)  # warm the workers' Diagnosers
        for n in sizes:
            t0 = time.perf_counter()
            res = campaign.run_campaign(n, executor=pool, seed=1, progress=False)
            wall = time.perf_counter() - t0
            rows.append((n, wall))
            fa = res.false_alarm_rate()
            print(
                f"  {n:6d} machines: {wall:7.1f} s, {1e3 * wall / n:5.1f} ms per machine; false alarms "
                f"{fa['k']}/{fa['n']}"
            )
    finally:
        if use_dask:
            pool.close()
            cluster.close()
        else:
            pool.shutdown()
    n_big, wall_big = rows[-1]
    print(f"  {n_big} machines in {wall_big:.1f} s (target: 10 000 in <= 120 s)")
    print(f"  serial cost of one machine on one core ~ {1e3 * one:.1f} ms diagnosis + the simulation's share")
    out["campaign"] = rows
    print(f"\nload average after: {_load()}")
    return out


def main() -> None:
    _ensure_single_thread()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="a short run")
    parser.add_argument("--machines", type=int, default=10000, help="the largest campaign (default 10000)")
    parser.add_argument("--dask", action="store_true", help="run the campaigns on a 2-worker Dask LocalCluster")
    args = parser.parse_args()
    run(quick=args.quick, machines=args.machines, use_dask=args.dask)


if __name__ == "__main__":
    main()
