#!/usr/bin/env python3
"""Ratio table from locogen_bench JSON output (the binary prints the same table to stderr).

    build/bin/locogen_bench --benchmark_format=json --benchmark_repetitions=3 > bench.json
    python3 bench/ratios.py bench.json            # or: ... | python3 bench/ratios.py
    python3 bench/ratios.py --markdown bench.json # the table for bench/README.md

Times: the median aggregate when the run has repetitions, else the mean of the runs; CPU time,
except real time for benchmarks run with UseRealTime (the OpenMP grid).
"""
import json
import sys
from collections import defaultdict

KERNELS = [  # (kernel, trig calls of the generated kernel = its floor n)
    ("ConstraintDeterminant", 4),
    ("LocalConnection", 4),
    ("HeightFunction", 4),
    ("LieBracket", 6),
    ("LarcDeterminant", 4),
    ("MassMatrix", 4),
    ("ForwardDynamics", 4),
    ("InverseDynamics", 4),
]
VARIANTS = ["EigenInverse", "EigenLU", "Naive", "Evalf"]
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
THROUGHPUT = [
    ("BM_SimulateKinematic/Circle", "steps/s"),
    ("BM_SimulateKinematic/CircleThroughSingular", "steps/s"),
    ("BM_HeightFunctionGrid/Serial", "points/s"),
    ("BM_HeightFunctionGrid/OpenMP", "points/s"),
]


def fmt_ns(t):
    """ns below 10 us, else us or ms."""
    if t < 1e4:
        return f"{t:.1f}"
    return f"{t / 1e3:.1f} us" if t < 1e6 else f"{t / 1e6:.1f} ms"


def fmt_ratio(x):
    return f"{x:.1f}x" if x < 100 else f"{x:.3g}x".replace("e+0", "e").replace("e+", "e")


def base_name(b):
    """'BM_X/Variant/iterations:10/real_time' -> 'BM_X/Variant' (run_name without arguments)."""
    name = b.get("run_name", b["name"])
    parts = [p for p in name.split("/") if ":" not in p and p != "real_time"]
    return "/".join(parts)


def load(stream):
    data = json.load(stream)
    median, runs = {}, defaultdict(list)
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        real = b["name"].endswith("/real_time") or "/real_time_" in b["name"]
        t = (b["real_time"] if real else b["cpu_time"]) * UNIT_NS[b.get("time_unit", "ns")]
        v = (t, b.get("items_per_second", 0.0))
        name = base_name(b)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                median[name] = v
        else:
            runs[name].append(v)
    values = {k: (sum(x[0] for x in v) / len(v), sum(x[1] for x in v) / len(v)) for k, v in runs.items()}
    values.update(median)
    return data.get("context", {}), values, bool(median)


def main(argv):
    markdown = "--markdown" in argv
    files = [a for a in argv[1:] if not a.startswith("--")]
    with (open(files[0]) if files else sys.stdin) as f:
        context, values, has_median = load(f)
    ns = lambda n: values[n][0] if n in values else None
    rows, verdicts = [], []
    for kernel, n in KERNELS:
        gen = ns(f"BM_{kernel}/Generated")
        if gen is None:
            continue
        floor = ns(f"BM_Floor/{n}")
        row = [kernel, f"{gen:.1f}", f"{floor:.1f} ({n})" if floor else "-", f"{gen / floor:.2f}" if floor else "-"]
        best = None
        for v in VARIANTS:
            t = ns(f"BM_{kernel}/{v}")
            row.append(f"{fmt_ns(t)} ({fmt_ratio(t / gen)})" if t else "-")
            if t and v.startswith("Eigen"):
                best = t if best is None else min(best, t)
        rows.append(row)
        if floor:
            verdicts.append((f"{kernel}: Generated / Floor", gen / floor, 1.25, True))
        if kernel == "LocalConnection":
            for v, target in (("EigenInverse", 2), ("EigenLU", 4)):
                if ns(f"BM_{kernel}/{v}"):
                    verdicts.append((f"{kernel}: {v} / Generated", ns(f"BM_{kernel}/{v}") / gen, target, False))
        if kernel in ("LieBracket", "HeightFunction", "LarcDeterminant", "ConstraintDeterminant") and best:
            verdicts.append((f"{kernel}: best numeric (Eigen*) / Generated", best / gen, 10, False))
    header = ["kernel", "Generated ns", "Floor ns (n)", "Gen/Floor"] + [f"{v} ns (x Gen)" for v in VARIANTS]
    how = "median of repetitions" if has_median else "mean of runs"
    if markdown:
        print(f"ns per evaluation ({how}, CPU time); in parentheses the ratio to Generated.\n")
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        print(f"ns per evaluation ({how}, CPU time) and ratio variant / Generated")
        widths = [max(len(str(x[i])) for x in [header] + rows) for i in range(len(header))]
        for r in [header] + rows:
            print("  ".join(str(c).rjust(w) if i else str(c).ljust(w) for i, (c, w) in enumerate(zip(r, widths))))
    floors = ", ".join(f"{k}: {ns(f'BM_Floor/{k}'):.1f} ns" for k in (4, 6) if ns(f"BM_Floor/{k}"))
    if floors:
        print(f"\nFloors (BM_Floor/<n>): {floors}")
    if verdicts:
        print("\nTargets:" if not markdown else "\n| target | measured | required | |\n|---|---|---|---|")
        for what, ratio, target, at_most in verdicts:
            met = ratio <= target if at_most else ratio >= target
            op = "<=" if at_most else ">="
            if markdown:
                print(f"| {what} | {ratio:.2f} | {op} {target:g} | {'met' if met else '**missed**'} |")
            else:
                print(f"  {what:<58} {ratio:6.2f}  (target {op} {target:g}: {'met' if met else 'MISSED'})")
    lines = []
    for name, unit in THROUGHPUT:
        if name in values and values[name][1]:
            t, items = values[name]
            lines.append((name, items, unit, t * 1e-6))
    if lines:
        print("\n| benchmark | throughput | time per iteration |\n|---|---|---|" if markdown else "\nThroughput:")
        for name, items, unit, ms in lines:
            print(f"| {name} | {items:.3g} {unit} | {ms:.3f} ms |" if markdown else f"  {name:<44} {items:12.4g} {unit}  ({ms:.3f} ms)")
    for key in ("host_name", "num_cpus", "mhz_per_cpu", "locogen_compiler", "locogen_flags"):
        if key in context and not markdown:
            print(f"{key}: {context[key]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
