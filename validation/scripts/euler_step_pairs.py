#!/usr/bin/env python3
"""Paired timing of two builds of the Euler step bench (issue #10), then pyclaw's anchor.

Runs the summary of `solver/benches/euler_step.rs` (one and two threads, cell-updates per
second by wall clock and per CPU-second) alternately from an OLD and a NEW bench binary,
PAIRS times, and prints every run, the median NEW/OLD ratios and the load average before and
after. Then, unless --no-pyclaw, runs `pyclaw_euler_step.py N 3` once (clawpack writes
pyclaw.log into the working directory) so that the figures share one sitting.

Usage:
  python3 euler_step_pairs.py OLD_BINARY NEW_BINARY [--pairs 3] [--n 200] [--no-pyclaw]

The binaries are `target/release/deps/euler_step-*` of the two commits (build each with
`cargo build --release --workspace --bench euler_step` and copy the file aside).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

FIGURES = {
    "w1": r"1 thread : ([0-9.e+]+) cell-updates/s wall, ([0-9.e+]+) per CPU",
    "w2": r"2 threads: ([0-9.e+]+) cell-updates/s wall, ([0-9.e+]+) per CPU",
}


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def run(binary, n):
    env = dict(os.environ, DEBRIS_EULER_BENCH_N=str(n))
    # A filter that matches no criterion benchmark: only the summary runs.
    out = subprocess.run([binary, "--bench", "summary-only"], env=env, capture_output=True,
                         text=True, check=True).stdout
    fig = {}
    m = re.search(r"disturbed ambient .*1 thread: ([0-9.e+]+) cell-updates/s wall", out)
    if m:
        fig["d1"] = float(m.group(1))
    m = re.search(r"disturbed ambient, 2 threads: ([0-9.e+]+) cell-updates/s wall", out)
    if m:
        fig["d2"] = float(m.group(1))
    for key, pattern in FIGURES.items():
        m = re.search(pattern, out)
        if not m:
            sys.exit(f"{binary}: no '{key}' line in its output:\n{out}")
        fig[key] = float(m.group(1))
        fig[key.replace("w", "c")] = float(m.group(2))
    return fig


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("old")
    a.add_argument("new")
    a.add_argument("--pairs", type=int, default=3)
    a.add_argument("--n", type=int, default=200)
    a.add_argument("--no-pyclaw", action="store_true")
    args = a.parse_args()
    print(f"load average before: {load()}")
    runs = {"old": [], "new": []}
    for k in range(args.pairs):
        for which in ("old", "new"):
            f = run(getattr(args, which), args.n)
            runs[which].append(f)
            print(f"pair {k + 1} {which}: 1 thread {f['w1']:.3e}/s wall {f['c1']:.3e}/CPU-s, "
                  f"2 threads {f['w2']:.3e}/s wall ({f['w2'] / f['w1']:.2f}x)   load {load()}",
                  flush=True)
    print(f"{args.n}^3 cells, {args.pairs} pairs, medians:")
    for key, what in [("w1", "1 thread wall"), ("c1", "1 thread per CPU-second"),
                      ("w2", "2 threads wall")]:
        old = statistics.median(r[key] for r in runs["old"])
        new = statistics.median(r[key] for r in runs["new"])
        ratios = [n[key] / o[key] for o, n in zip(runs["old"], runs["new"])]
        print(f"  {what:24s} old {old:.3e}  new {new:.3e}  median pair ratio "
              f"{statistics.median(ratios):.3f} (pairs {', '.join(f'{r:.3f}' for r in ratios)})")
    if all("d1" in r for r in runs["old"] + runs["new"]):
        ratios = [n["d1"] / o["d1"] for o, n in zip(runs["old"], runs["new"])]
        print(f"  {'disturbed, 1 thread wall':24s} old "
              f"{statistics.median(r['d1'] for r in runs['old']):.3e}  new "
              f"{statistics.median(r['d1'] for r in runs['new']):.3e}  median pair ratio "
              f"{statistics.median(ratios):.3f} (pairs {', '.join(f'{r:.3f}' for r in ratios)})")
    elif any("d1" in r for r in runs["new"]):
        print(f"  {'disturbed, 1 thread wall':24s} new "
              f"{statistics.median(r['d1'] for r in runs['new']):.3e} (the old bench has no "
              f"disturbed run)")
    for which in ("old", "new"):
        s = statistics.median(r["w2"] / r["w1"] for r in runs[which])
        print(f"  two-thread speed-up, {which}: median {s:.2f}x")
        if all("d2" in r for r in runs[which]):
            s = statistics.median(r["d2"] / r["d1"] for r in runs[which])
            print(f"  two-thread speed-up, disturbed, {which}: median {s:.2f}x")
    print(f"load average after: {load()}")
    if not args.no_pyclaw:
        here = os.path.dirname(os.path.abspath(__file__))
        py = subprocess.run([sys.executable, os.path.join(here, "pyclaw_euler_step.py"),
                             str(args.n), "3"], capture_output=True, text=True)
        print(py.stdout.strip() or py.stderr.strip())
        m = re.search(r"([0-9.e+]+) cell-updates/s wall", py.stdout)
        if m:
            anchor = float(m.group(1))
            new = statistics.median(r["w1"] for r in runs["new"])
            print(f"  new / pyclaw (1 thread wall): {new / anchor:.3f}; "
                  f"new / 1.83e6 (issue #10): {new / 1.83e6:.3f}")
        print(f"load average after pyclaw: {load()}")


if __name__ == "__main__":
    main()
