#!/usr/bin/env python3
"""Whole-process start-up of two builds side by side: `manip plan`, `check-config` and `run`
of one scene, the builds taking turns, ROUNDS rounds; prints the medians and their ratio.

    scripts/startup-ab.py BEFORE_BUILD AFTER_BUILD [--rounds 21] [--scene FILE] [--config FILE]

Each BUILD is a build tree (its bin/manip is run). Run it on an idle machine: the two builds
alternate, so load that comes and goes falls on both alike.
"""
import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("before")
parser.add_argument("after")
parser.add_argument("--rounds", type=int, default=21)
parser.add_argument("--scene", default="benchmarks/scenarios/square4.yaml")
parser.add_argument("--config", default="config/handeye_sim.yaml")
args = parser.parse_args()

tools = {"before": Path(args.before) / "bin/manip", "after": Path(args.after) / "bin/manip"}
for name, tool in tools.items():
    if not tool.is_file():
        sys.exit(f"startup-ab: {name}: no {tool}")
commands = {
    "plan": ["plan", args.scene, "--config", args.config],
    "check-config": ["check-config", args.config],
    "run": ["run", args.scene, "--config", args.config],
}
times = {(build, command): [] for build in tools for command in commands}
for _ in range(args.rounds):
    for command, command_args in commands.items():
        for build, tool in tools.items():
            started = time.perf_counter()
            done = subprocess.run([str(tool)] + command_args, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
            times[(build, command)].append(time.perf_counter() - started)
            if done.returncode != 0:
                sys.exit(f"startup-ab: {build}: manip {command} exited {done.returncode}")
print(f"{'command':14s} {'before':>10s} {'after':>10s} {'ratio':>6s}  (medians of {args.rounds})")
for command in commands:
    before = statistics.median(times[("before", command)]) * 1e3
    after = statistics.median(times[("after", command)]) * 1e3
    print(f"{command:14s} {before:7.1f} ms {after:7.1f} ms {before / after:5.2f}x")
