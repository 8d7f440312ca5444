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
    try:
        data = json.loads(out.stdout)
    except json.JSONDecodeError:
        sys.exit(f"alternate: {binary} did not print Google Benchmark JSON")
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
        if not (os.path.isfile(b) and os.access(b, os.X_OK)):
            sys.exit(f"alternate: {b} is not an executable file")
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    # One slot per argument (the same binary twice is an A/A check); each round runs them
    # in the opposite order of the last (A B, B A, …), so a drift within a round cancels.
    n = len(a.binaries)
    results = [[] for _ in range(n)]
    for r in range(a.rounds):
        for i in (range(n) if r % 2 == 0 else reversed(range(n))):
            path = a.binaries[i] if os.sep in a.binaries[i] else os.path.join(".", a.binaries[i])
            results[i].append(run_once(path, a.filter, env))
            print(f"round {r + 1}/{a.rounds}: {a.binaries[i]} done", file=sys.stderr)
    keys = sorted(set().union(*[set(v) for runs in results for v in runs]))

    def values(i, k):
        return [v[k] for v in results[i] if k in v]

    med = [{k: statistics.median(values(i, k)) for k in keys if values(i, k)} for i in range(n)]
    print(f"{a.filter}: median (min) of {a.rounds} alternated rounds, OMP_NUM_THREADS={env['OMP_NUM_THREADS']}"
          " (cpu_time in the benchmark's time unit)")
    for k in keys:
        print(f"  {k}")
        for i in range(n):
            if k not in med[i]:
                print(f"    {'-':>12}  {a.binaries[i]} (no such counter)")
                continue
            ratio = ""
            if i > 0 and med[0].get(k):
                ratio = f"  ×{med[i][k] / med[0][k]:.3f}"
            print(f"    {med[i][k]:12.6g} ({min(values(i, k)):.6g}){ratio}  {a.binaries[i]}")


if __name__ == "__main__":
    main()
