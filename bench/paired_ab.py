#!/usr/bin/env python3
"""Paired A/B timing of two granclock builds (or settings) on a shared, noisy machine.

The development VM's speed moves by 10-30 % from one minute to the next, in spells of a few
minutes, so medians of interleaved series mix spells and cannot resolve a few per cent. Two runs
made back to back share the spell: the ratio of each such pair is steady even when the rates are
not. This script runs PAIRS pairs of `granclock bench --case CASE --repeat 1 --json`, A then B
and B then A by turns, all pinned to one core, and prints the median ratio B/A, its quartiles and
how many pairs B won.

A side is a path to a granclock binary, optionally preceded by environment settings for that run
("VAR=value,VAR2=value:path"), for experiments that read the environment, and optionally followed
by arguments for `granclock bench` ("path --set md.max_cell_factor=2"), to compare settings.

  python3 bench/paired_ab.py 12 bilayer_n1600_v0.85 /tmp/base/granclock build/release/src/cli/granclock

CASE may also be "CASE_A,CASE_B": side A runs CASE_A, side B runs CASE_B (to compare two cases on
one build, e.g. the compartment cell against the bilayer). Ratios are given for collisions/s and
for events/s.

A difference is real when the quartiles are on one side of 1 and B wins (or loses) nearly every
pair; docs/PERFORMANCE.md quotes results in this form.
"""
import json
import os
import statistics
import subprocess
import sys


def parse_side(side):
    env = dict(os.environ)
    side, *extra = side.split()
    path = side
    if ":" in side:
        settings, path = side.split(":", 1)
        for kv in settings.split(","):
            key, value = kv.split("=", 1)
            env[key] = value
    return path, env, extra


def rate(side, case, core, quick):
    path, env, extra = parse_side(side)
    args = ["taskset", "-c", str(core), path, "bench", "--case", case, "--json"] + extra
    args += ["--quick", "--repeat", "3"] if quick else ["--repeat", "1"]
    out = subprocess.run(args, capture_output=True, text=True, env=env, check=True).stdout
    cases = json.loads(out)["cases"]
    if not cases:
        sys.exit(f"paired_ab: {path} has no bench case {case!r}")
    return cases[0]["collisions_per_s"], cases[0]["events_per_s"]


def main():
    argv = [a for a in sys.argv[1:] if a != "--quick"]
    quick = len(argv) != len(sys.argv) - 1
    if len(argv) != 4 or not argv[0].isdigit() or int(argv[0]) < 1:
        sys.exit("usage: paired_ab.py PAIRS CASE SIDE_A SIDE_B [--quick]   (PAIRS >= 1)")
    pairs, case, a_side, b_side = int(argv[0]), argv[1], argv[2], argv[3]
    case_a, case_b = case.split(",", 1) if "," in case else (case, case)
    core = int(os.environ.get("PAIRED_AB_CORE", "0"))
    rates_a, rates_b = [], []
    for k in range(pairs):
        if k % 2 == 0:
            a = rate(a_side, case_a, core, quick)
            b = rate(b_side, case_b, core, quick)
        else:
            b = rate(b_side, case_b, core, quick)
            a = rate(a_side, case_a, core, quick)
        rates_a.append(a)
        rates_b.append(b)
    for m, metric in enumerate(["collisions/s", "events/s"]):
        ratios = sorted(b[m] / a[m] for a, b in zip(rates_a, rates_b))
        n = len(ratios)
        wins = sum(r > 1.0 for r in ratios)
        print(f"{case} {metric}: B/A median {statistics.median(ratios):.4f}, quartiles [{ratios[n // 4]:.4f}, "
              f"{ratios[(3 * n) // 4]:.4f}], B faster in {wins}/{n} pairs")
        print(f"  A {case_a} {a_side}: median {statistics.median(r[m] for r in rates_a):.4g}, "
              f"best {max(r[m] for r in rates_a):.4g} {metric}")
        print(f"  B {case_b} {b_side}: median {statistics.median(r[m] for r in rates_b):.4g}, "
              f"best {max(r[m] for r in rates_b):.4g} {metric}")


if __name__ == "__main__":
    main()
