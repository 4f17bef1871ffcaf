#!/usr/bin/env python3
"""The scaling of the parallel search, measured as docs/performance.md does.

Runs the parallel benchmarks of ascat_bench (bench/parallel_bench.cpp) one
process at a time, one thread and two threads interleaved, for several
rounds, and prints each benchmark's median wall time and the scaling: the
one-thread median over the two-thread median, and the ratio of each round's
pair.  The project's machine is a virtual machine whose speed drifts by tens
of per cent within minutes, so a single pair of runs says little; medians of
interleaved rounds are what the figures in docs/performance.md are.

With --control, each round also runs two one-thread processes of the same
search at once: twice the lone one-thread time over their mean time is what
two independent searches gain from the second core at that moment -- the
machine's own ceiling for that search, which drifts with the host's load --
and it is printed next to the scaling of each round.  Two independent
processes share no memory, though, and the parallel search does: --control
also measures, each round, the round trip of a cache line between the two
cores (BM_CoreToCoreRoundTrip), which the host's placement of the two
virtual processors changes.

    bench/parallel_scaling.py [--bench build/bench/ascat_bench] [--rounds 5] [--control]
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


def run_pair(bench, name):
    """Wall milliseconds of two one-thread runs started together."""
    cmd = [bench, f"--benchmark_filter=^{re.escape(name)}/1/"]
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True) for _ in range(2)]
    walls = []
    for p in procs:
        out, _ = p.communicate()
        if p.returncode != 0:
            raise RuntimeError(f"{bench} failed for {name}/1")
        walls += [float(line.split()[1]) for line in out.splitlines() if line.startswith(f"{name}/1/")]
    if len(walls) != 2:
        raise RuntimeError(f"{bench} printed no result for {name}/1")
    return statistics.mean(walls)


def round_trip(bench):
    """Nanoseconds of one round trip of a cache line between two cores."""
    out = subprocess.run([bench, "--benchmark_filter=^BM_CoreToCoreRoundTrip"],
                         check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        if line.startswith("BM_CoreToCoreRoundTrip"):
            return float(re.search(r"ns/round trip=([0-9.]+)", line).group(1))
    raise RuntimeError(f"{bench} printed no core-to-core round trip")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default="build/bench/ascat_bench")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--control", action="store_true",
                        help="also run two one-thread processes at once in each round")
    args = parser.parse_args()
    times = {(s, t): [] for s in SEARCHES for t in (1, 2)}
    pair = {s: [] for s in SEARCHES}
    trips = []
    for r in range(args.rounds):
        if args.control:
            trips.append(round_trip(args.bench))
        for search, name in SEARCHES.items():
            for threads in (1, 2):
                times[(search, threads)].append(run_once(args.bench, name, threads))
            if args.control:
                pair[search].append(run_pair(args.bench, name))
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr)
    if args.control:
        print(f"core-to-core round trip of each round: {' '.join(f'{t:.0f}' for t in trips)} ns")
    for search in SEARCHES:
        one, two = times[(search, 1)], times[(search, 2)]
        pairs = " ".join(f"{a / b:.2f}" for a, b in zip(one, two))
        print(f"{search}: 1 thread {statistics.median(one):.0f} ms, 2 threads {statistics.median(two):.0f} ms, "
              f"scaling {statistics.median(one) / statistics.median(two):.2f} (rounds: {pairs})")
        print(f"  1 thread: {' '.join(f'{t:.0f}' for t in one)} ms; 2 threads: {' '.join(f'{t:.0f}' for t in two)} ms")
        if args.control:
            ceiling = [2 * a / p for a, p in zip(one, pair[search])]
            print(f"  two one-thread runs at once: {' '.join(f'{t:.0f}' for t in pair[search])} ms; "
                  f"ceiling of each round: {' '.join(f'{c:.2f}' for c in ceiling)} "
                  f"(median {statistics.median(ceiling):.2f})")


if __name__ == "__main__":
    main()
