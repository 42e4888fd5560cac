#!/usr/bin/env python3
"""Per-kernel GPU time of a porosph-bench run profiled by Nsight Compute (run_gpu.sh part `kernels`).

Reads ncu's CSV (--metrics gpu__time_duration.sum --csv, demangled names) and prints, for each kernel, how
often it ran, its mean duration and its time per step, taking the number of fluid sweeps as the number
of steps (setup kernels are spread over the steps too, so runs of a few steps overstate them). Standard
library only: the GPU machine has no pip.
"""
import argparse
import collections
import csv
import re
import sys

UNITS = {"ns": 1e-3, "nsecond": 1e-3, "us": 1.0, "usecond": 1.0, "ms": 1e3, "msecond": 1e3, "s": 1e6, "second": 1e6}

# Names that say which stage of a step a kernel belongs to (Stepper's stages), checked in order.
STAGES = [
    ("neighbours", re.compile(r"CellKey|XOrderKey|Radix|Onesweep|binary_search|lower_bound|iota|shift_right|"
                              r"key_ends|DeviceScan|gather|Histogram|ExclusiveSum|transform|_kernel_agent|Pilot|"
                              r"SmoothingLength")),
    ("walls", re.compile(r"Wall")),
    # the fluid's pressures from its densities, once after an upload or a restore (sph/fluid_pressure.hpp)
    ("other", re.compile(r"FluidPressure")),
    ("fluid sweep", re.compile(r"Fluid|Continuity|Momentum")),
    # the step's end (sph/step_end.hpp): integration, cell keys and statistics in one pass
    ("integrate", re.compile(r"Advance|Verlet|DensityUpdate|Symplectic|Xsph|StepEnd")),
    ("reductions", re.compile(r"reduce|Stats|Totals")),
]


def short_name(name):
    """The functor of a for_each or reduce kernel, else the kernel's own name without its arguments."""
    m = re.search(r"for_each_kernel<(?:porosph::)?([A-Za-z0-9_]+)", name)
    if m:
        return m.group(1)
    m = re.search(r"reduce_kernel<[^,]*, (?:porosph::)?([A-Za-z0-9_]+)", name)
    if m:
        return "reduce: " + m.group(1)
    base = re.sub(r"\(.*$", "", name)
    base = re.sub(r"<.*$", "", base)
    return base.replace("void ", "").split("::")[-1]


def stage_of(name):
    for stage, pattern in STAGES:
        if pattern.search(name):
            return stage
    return "other"


def read(path):
    """(kernel name, microseconds) per launch, in launch order."""
    with open(path, newline="") as f:
        lines = [line for line in f if line.startswith('"')]
    rows = []
    for row in csv.DictReader(lines):
        if row.get("Metric Name") != "gpu__time_duration.sum":
            continue
        value = float(row["Metric Value"].replace(",", ""))
        rows.append((row["Kernel Name"], value * UNITS.get(row["Metric Unit"], 1.0)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("csv")
    args = ap.parse_args()
    rows = read(args.csv)
    if not rows:
        sys.exit(f"{args.csv}: no gpu__time_duration rows (did ncu run?)")
    steps = sum(1 for name, _ in rows if re.search(r"Fluid[A-Za-z]*Pass|FluidSweep", name)) or 1
    per = collections.OrderedDict()
    for name, us in rows:
        key = short_name(name)
        n, t, full = per.get(key, (0, 0.0, name))
        per[key] = (n + 1, t + us, full)
    total = sum(t for _, t, _ in per.values())
    print(f"{args.csv}: {len(rows)} launches, {steps} fluid sweeps (taken as steps), {total / steps:.1f} us of kernels per step")
    print(f"{'kernel':48s} {'stage':12s} {'launches':>8s} {'mean us':>9s} {'us/step':>9s}")
    by_stage = collections.Counter()
    for key, (n, t, full) in sorted(per.items(), key=lambda kv: -kv[1][1]):
        stage = stage_of(key)
        if stage == "other":
            stage = stage_of(full)
        by_stage[stage] += t
        print(f"{key[:48]:48s} {stage:12s} {n:8d} {t / n:9.2f} {t / steps:9.2f}")
    print("per stage (us/step): " + ", ".join(f"{s} {t / steps:.1f}" for s, t in by_stage.most_common()))


if __name__ == "__main__":
    main()
