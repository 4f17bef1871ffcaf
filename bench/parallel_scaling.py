#!/usr/bin/env python3
"""The scaling of the parallel search, measured as docs/performance.md does.

Runs the parallel benchmarks of ascat_bench (bench/parallel_bench.cpp) one
process at a time, one thread and two threads interleaved, for several
rounds, and prints each benchmark's median wall time and the scaling: the
one-thread median over the two-thread median, and the ratio of each round's
pair.  The project's machine is a virtual machine whose speed drifts by tens
of per cent within minutes, so a single pair of runs says little; medians of
interleaved rounds are what the figures in docs/performance.md are.

    bench/parallel_scaling.py [--bench build/bench/ascat_bench] [--rounds 5]
"""

import argparse
import re
import statistics
import subprocess
import sys

SEARCHES = {
    "blind": "BM_ParallelBlindAlg1Periodic3/2000000",
    "vision": "BM_ParallelVisionAlg2/1000000",
}


def run_once(bench, name, threads):
    """Wall milliseconds of one benchmark run in a process of its own."""
    out = subprocess.run(
        [bench, f"--benchmark_filter=^{re.escape(name)}/{threads}/"],
        check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        if line.startswith(f"{name}/{threads}/"):
            return float(line.split()[1])
    raise RuntimeError(f"{bench} printed no result for {name}/{threads}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default="build/bench/ascat_bench")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    times = {(s, t): [] for s in SEARCHES for t in (1, 2)}
    for r in range(args.rounds):
        for search, name in SEARCHES.items():
            for threads in (1, 2):
                times[(search, threads)].append(run_once(args.bench, name, threads))
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr)
    for search in SEARCHES:
        one, two = times[(search, 1)], times[(search, 2)]
        pairs = " ".join(f"{a / b:.2f}" for a, b in zip(one, two))
        print(f"{search}: 1 thread {statistics.median(one):.0f} ms, 2 threads {statistics.median(two):.0f} ms, "
              f"scaling {statistics.median(one) / statistics.median(two):.2f} (rounds: {pairs})")
        print(f"  1 thread: {' '.join(f'{t:.0f}' for t in one)} ms; 2 threads: {' '.join(f'{t:.0f}' for t in two)} ms")


if __name__ == "__main__":
    main()
