#!/usr/bin/env python3
"""Alternated A/B runs of Google Benchmark binaries, medians of each counter.

On a shared, noisy machine one run of each build says little: the host's speed drifts
by tens of per cent within minutes. This runs the builds in turn, ROUNDS times, each
with the same filter, and prints the median (and the minimum) of the processor time and
of every user counter per build, and each build's median against the first one's.

  bench/alternate.py --filter 'BM_FluidLegSegment/1400/100' --rounds 6 \\
      /tmp/old/bench/bench_fluid build/bench/bench_fluid

Per-stage milliseconds are derived for the fluid benchmarks (share_* × cpu_s_per_control_step).
OMP_NUM_THREADS defaults to 1 (set it to override). Pause other work first where you can
(`kill -STOP` / `kill -CONT` a long run); docs/benchmarks.md says how figures were taken.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run_once(binary, flt, env):
    out = subprocess.run(
        [binary, "--benchmark_filter=" + flt, "--benchmark_format=json"],
        capture_output=True, text=True, env=env)
    if out.returncode != 0:
        sys.exit(f"alternate: {binary} exited {out.returncode}: {out.stderr.strip()[-400:]}")
    data = json.loads(out.stdout)
    runs = [b for b in data.get("benchmarks", []) if b.get("run_type", "iteration") == "iteration"]
    if len(runs) != 1:
        sys.exit(f"alternate: --filter '{flt}' matched {len(runs)} benchmarks in {binary}; "
                 "make it match exactly one")
    b = runs[0]
    if b.get("error_occurred"):
        sys.exit(f"alternate: {binary}: {b.get('error_message')}")
    skip = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
            "repetitions", "repetition_index", "threads", "iterations", "time_unit",
            "real_time", "error_occurred", "error_message"}
    values = {k: float(v) for k, v in b.items() if k not in skip and isinstance(v, (int, float))}
    if "cpu_s_per_control_step" in values:
        step_ms = 1e3 * values["cpu_s_per_control_step"]
        for k in list(values):
            if k.startswith("share_"):
                values["ms_" + k[len("share_"):]] = values[k] * step_ms
    return values


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--filter", required=True, help="benchmark filter matching exactly one benchmark")
    ap.add_argument("--rounds", type=int, default=5, help="alternations (default 5)")
    ap.add_argument("binaries", nargs="+", help="benchmark binaries, the first is the reference")
    a = ap.parse_args()
    if a.rounds < 1:
        sys.exit("alternate: --rounds must be at least 1")
    for b in a.binaries:
        if not os.access(b, os.X_OK):
            sys.exit(f"alternate: {b} is not an executable file")
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    results = {b: [] for b in a.binaries}
    for r in range(a.rounds):
        for b in a.binaries:
            results[b].append(run_once(b, a.filter, env))
            print(f"round {r + 1}/{a.rounds}: {b} done", file=sys.stderr)
    keys = sorted(set().union(*[set(v) for runs in results.values() for v in runs]))
    ref = a.binaries[0]
    med = {b: {k: statistics.median([v[k] for v in runs if k in v]) for k in keys}
           for b, runs in results.items()}
    print(f"{a.filter}: median (min) of {a.rounds} alternated rounds, OMP_NUM_THREADS={env['OMP_NUM_THREADS']}")
    for k in keys:
        print(f"  {k}")
        for b in a.binaries:
            vals = [v[k] for v in results[b] if k in v]
            ratio = ""
            if b != ref and med[ref][k] not in (0.0,):
                ratio = f"  ×{med[b][k] / med[ref][k]:.3f}"
            print(f"    {med[b][k]:12.6g} ({min(vals):.6g}){ratio}  {b}")


if __name__ == "__main__":
    main()
