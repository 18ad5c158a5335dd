#!/usr/bin/env python3
"""Where an MD run's time goes, by event kind: what removing an event kind could gain at most.

Runs a granclock command under `perf record --call-graph dwarf` (sampling, so the run keeps its
speed), then files every sample under the engine routine that handles the event it was taken in:

  transit     Simulation::transit (a cell transit: the move, its faces, the entering cells' scan)
  pair        Simulation::collide_pair (a pair collision and both spheres' new predictions)
  stale       Simulation::rescan_pairs below the event loop, not below transit (a popped prediction
              whose partner had moved on)
  boundary    a wall, floor or partition contact and its new prediction
  calendar    EventCalendar::find_min (the pop of the next event, shared by all kinds)
  loop        the event loop itself (run_until and process, outside the above)
  re-basing   Simulation::rebase / sync / start (time origin, renumbering, every prediction afresh)
  other       everything else (set-up, I/O, the analysis of the run)

and prints each share of the samples with its binomial standard error. The calendar's pop serves
every event alike, and so does the loop: the transits' part of both (by their share of the events,
from the command's output or, for `granclock md --out DIR`, from DIR/summary.json; else give it
with --transit-share) is added to theirs.
The last line is Amdahl's bound: the speed-up if every transit (with its part of the pops and the
loop) cost nothing.

  python3 bench/where_time_goes.py [--freq HZ] [--transit-share S] -- granclock md --set ...
  python3 bench/where_time_goes.py -- build/release/src/cli/granclock bench --case cell3_asy_n1600_v0.6 --repeat 1

Needs `perf` (scripts/install-deps --profile) and permission to sample (root, or
kernel.perf_event_paranoid <= 2).
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

KINDS = ["transit", "pair", "stale", "boundary", "calendar", "loop", "re-basing", "other"]


def kind_of(stack):
    """stack: symbol names from the sampled leaf outwards to main (inlined frames included)."""
    seen_rescan = seen_boundary = False
    for sym in stack:
        if "Simulation7transit" in sym:
            return "transit"
        if "collide_pair" in sym:
            return "pair"
        if "EventCalendar8find_min" in sym:
            return "calendar"
        if re.search(r"Simulation(6rebase|4sync|5start)E", sym):
            return "re-basing"
        if "rescan_pairs" in sym:
            seen_rescan = True
        if re.search(r"Simulation7predictE|Container|WallContact|PlaneWall|PartitionWall", sym):
            seen_boundary = True
        # process() is mostly inlined into run_until: what is below it says which event it handles.
        if "Simulation7processE" in sym or "Simulation9run_untilE" in sym:
            return "stale" if seen_rescan else "boundary" if seen_boundary else "loop"
    return "other"


def samples(script_text):
    stack = []
    for line in script_text.splitlines():
        if not line.strip():
            if stack:
                yield stack
            stack = []
            continue
        if line.startswith((" ", "\t")):
            parts = line.split(None, 1)
            if len(parts) == 2:
                stack.append(parts[1])
    if stack:
        yield stack


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--freq", type=int, default=400, help="samples per second (default 400)")
    ap.add_argument("--transit-share", type=float, default=None,
                    help="transits among all events, if the command does not print it")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not cmd:
        ap.error("no command to run (after --)")
    if shutil.which("perf") is None:
        sys.exit("where_time_goes: perf not found (scripts/install-deps --profile installs it)")
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        run = subprocess.run(["perf", "record", "-q", "-F", str(a.freq), "--call-graph", "dwarf,16384",
                              "-o", data, "--"] + cmd, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"where_time_goes: the command or perf failed (exit {run.returncode}):\n{run.stderr[-2000:]}")
        script = subprocess.run(["perf", "script", "-i", data, "-F", "ip,sym", "--no-demangle"],
                                capture_output=True, text=True, check=True).stdout
    counts = {k: 0 for k in KINDS}
    for st in samples(script):
        counts[kind_of(st)] += 1
    total = sum(counts.values())
    if total == 0:
        sys.exit("where_time_goes: no samples")
    share = a.transit_share
    m = re.search(r"([0-9.]+) % cell transits", run.stdout)
    if share is None and m:
        share = float(m.group(1)) / 100
    m = re.search(r'"transit_share":\s*([0-9.eE+-]+)', run.stdout)
    if share is None and m:
        share = float(m.group(1))
    if share is None and "--out" in cmd[:-1]:  # granclock md --out DIR: the run's own event counts
        summary = os.path.join(cmd[cmd.index("--out") + 1], "summary.json")
        if os.path.exists(summary):
            with open(summary) as f:
                ev = json.load(f)["run"]["events"]
            share = ev["cell_transit"] / sum(v for k, v in ev.items() if k != "system")
    print(f"{' '.join(cmd)}\n{total} samples at {a.freq} Hz")
    for k in KINDS:
        p = counts[k] / total
        print(f"  {k:10s} {100 * p:5.1f} % +- {100 * math.sqrt(p * (1 - p) / total):.1f}")
    engine = total - counts["other"]
    if share is not None and engine > 0:
        tr = (counts["transit"] + share * (counts["calendar"] + counts["loop"])) / engine
        print(f"  of the engine's time: transits, with their part of the pops and loop {100 * tr:.1f} % "
              f"(transits are {100 * share:.1f} % of the events)")
        print(f"  Amdahl: transits at no cost would make the engine {1 / (1 - tr):.2f}x faster")
    else:
        print("  (no transit share: pass --transit-share for the Amdahl bound)")


if __name__ == "__main__":
    main()
