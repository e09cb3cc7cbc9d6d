#!/usr/bin/env python3
"""Compares the force histories of two forward runs of one setup (.sto files written by `kneesim run`).

    compare_forward.py CPU_forces.sto GPU_forces.sto --prefix knee_contact [--prefix ...] [--rtol 1e-6]
                       [--reference CPU_tight_forces.sto]

For every column whose name starts with a prefix: the largest difference over the reported rows, relative
to the largest magnitude of that column in the first file (columns that stay below --floor are compared in
absolute terms). A column passes when that difference is within --rtol.

Why --reference: an error-controlled integrator picks its steps from the state, so contact totals that differ
in the last bit (the GPU sums in another order) give other steps, and the two histories then differ by the
integrator's own error, not by the contact. The reference is the same setup with the CPU at a tighter
integrator tolerance; its difference from the first file estimates the first run's integration error e. Each
run is then within about e of the exact history, so by the triangle inequality the two runs may differ by up
to 2e: with a reference, a column also passes when the CPU-GPU difference is at most 2e.

Exits 1 when a column fails, or when the files differ in their times.
"""
import argparse
import sys


def read_sto(path):
    with open(path) as f:
        lines = f.read().splitlines()
    try:
        start = lines.index("endheader") + 1
    except ValueError:
        sys.exit(f"{path}: no 'endheader' line (not a .sto file?)")
    labels = lines[start].split("\t")
    rows = [[float(v) for v in line.split("\t")] for line in lines[start + 1:] if line.strip()]
    return labels, rows


def largest_difference(rows_a, rows_b, k):
    return max(abs(a[k] - b[k]) for a, b in zip(rows_a, rows_b))


def check_times(name, rows_a, rows_b):
    if len(rows_a) != len(rows_b):
        print(f"{name}: row counts differ: {len(rows_a)} and {len(rows_b)}")
        return False
    worst = max(abs(a[0] - b[0]) for a, b in zip(rows_a, rows_b))
    if worst > 1e-12:
        print(f"{name}: times differ by up to {worst:.1e} s")
        return False
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--prefix", action="append", required=True)
    parser.add_argument("--rtol", type=float, default=1e-6)
    parser.add_argument("--floor", type=float, default=1e-9, help="magnitudes below this are compared absolutely")
    parser.add_argument("--reference", help="the first run's setup at a tighter integrator tolerance")
    args = parser.parse_args()
    labels_a, rows_a = read_sto(args.first)
    labels_b, rows_b = read_sto(args.second)
    if labels_a != labels_b:
        sys.exit("the files have different columns")
    ok = check_times("second", rows_a, rows_b)
    rows_r = None
    if args.reference:
        labels_r, rows_r = read_sto(args.reference)
        if labels_r != labels_a:
            sys.exit("the reference has different columns")
        ok &= check_times("reference", rows_a, rows_r)
    if not ok:
        print("FAIL: the runs did not report at the same times")
        sys.exit(1)
    print(f"{len(rows_a)} rows, t = {rows_a[0][0]:g} .. {rows_a[-1][0]:g} s")
    header = f"{'column':40s} {'max |first|':>12s} {'|2nd-1st|':>10s} {'relative':>9s}"
    if rows_r:
        header += f" {'|ref-1st|':>10s} {'relative':>9s}"
    print(header)
    worst = worst_error = 0.0
    failures = 0
    for k, label in enumerate(labels_a):
        if k == 0 or not any(label.startswith(p) for p in args.prefix):
            continue
        scale = max(abs(r[k]) for r in rows_a)
        relative = (lambda d: d / scale) if scale > args.floor else (lambda d: d)
        diff = largest_difference(rows_a, rows_b, k)
        line = f"{label:40s} {scale:12.6g} {diff:10.3e} {relative(diff):9.2e}"
        passed = relative(diff) <= args.rtol
        worst = max(worst, relative(diff))
        if rows_r:
            error = largest_difference(rows_a, rows_r, k)
            line += f" {error:10.3e} {relative(error):9.2e}"
            passed |= diff <= 2 * error
            worst_error = max(worst_error, relative(error))
        failures += not passed
        print(line + ("" if passed else "  FAILS"))
    summary = f"largest relative CPU-GPU difference {worst:.2e}"
    if rows_r:
        summary += f", largest relative integration error of the CPU run {worst_error:.2e}"
    rule = "within twice the CPU's integration error or" if rows_r else "within"
    summary += f"; {failures} columns not {rule} rtol {args.rtol:g}: {'FAIL' if failures else 'ok'}"
    print(summary)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
