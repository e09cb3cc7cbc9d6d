#!/usr/bin/env python3
"""The table of bench/dm_gait/cycle_sensitivity.sh (read its header): one row per setting of OUT_FOLDER.

    python3 bench/dm_gait/cycle_table.py OUT_FOLDER TRIAL_NAME REFERENCE [SETTING ...]

Each setting's folder OUT_FOLDER/NAME holds a run_trial.sh run and times.txt (one line per timed kneesim call:
user sys wall [s], the subcommand, its last argument). The differences are taken against REFERENCE's
tibiofemoral_forces.csv on the coarser of the two settings' times within both (the finer one interpolated linearly).
Standard library only (the machine has no numpy)."""
import math
import os
import re
import sys


def read_sto(path):
    with open(path) as f:
        for line in f:
            if line.startswith("endheader"):
                break
        labels = next(f).split()
        rows = [[float(x) for x in line.split()] for line in f if line.strip()]
    return labels, rows


def read_forces(path):
    with open(path) as f:
        labels = f.readline().strip().split(",")
        rows = [[float(x) for x in line.strip().split(",")] for line in f if line.strip()]
    return {name: [r[j] for r in rows] for j, name in enumerate(labels)}


def interpolate(ts, ys, t):
    if t <= ts[0]:
        return ys[0]
    if t >= ts[-1]:
        return ys[-1]
    lo, hi = 0, len(ts) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ts[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - ts[lo]) / (ts[hi] - ts[lo])
    return ys[lo] + w * (ys[hi] - ys[lo])


def difference(a, b, column):
    """RMS and largest |a - b| of a column on the coarser grid of the two, within both time ranges."""
    coarse, fine = (a, b) if len(a["time"]) <= len(b["time"]) else (b, a)
    t0, t1 = max(a["time"][0], b["time"][0]), min(a["time"][-1], b["time"][-1])
    d = [(y - interpolate(fine["time"], fine[column], t)) for t, y in zip(coarse["time"], coarse[column]) if t0 - 1e-9 <= t <= t1 + 1e-9]
    if not d:
        return None
    return math.sqrt(sum(x * x for x in d) / len(d)), max(abs(x) for x in d), len(d)


def read_text(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return ""


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: cycle_table.py OUT_FOLDER TRIAL_NAME REFERENCE [SETTING ...]")
    out, trial, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    ref_forces = None
    ref_path = os.path.join(out, names[0], "tibiofemoral_forces.csv")
    if os.path.exists(ref_path):
        ref_forces = read_forces(ref_path)
    print("| T [s] | tolerance | windows (failed) | CPU CMC / pipeline [s] | CMC wall: optimisation + excitations + integration [s] "
          "| CVODE steps (rhs) | tracking RMS hip_flex, hip_add, knee, ankle [deg] | contact RMS vs measured: total, medial, lateral [BW] "
          "| peaks 1st, 2nd [BW] | total - reference: RMS [N] (BW), largest [N] | medial, lateral - reference: RMS [N] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in names:
        m = re.match(r"T(.*)_tol(.*)", name)
        T, tol = (m.group(1), m.group(2)) if m else (name, "")
        d = os.path.join(out, name)
        cells = [T + (" (ref.)" if name == names[0] else ""), tol]
        log = read_text(os.path.join(d, trial + "_log.txt"))
        w = re.search(r"windows: (\d+), failed: (\d+)", log)
        stopped = re.search(r"stopped \(on_failure stop\): results up to t = ([0-9.]+)", log)
        failed_at = re.search(r"FAILED: (.*)", log)
        if w:
            cells.append(f"{w.group(1)} ({w.group(2)})")
        elif stopped:
            cells.append(f"stopped at t = {float(stopped.group(1)):.4f} s")
        elif failed_at:
            cells.append("integration failed: " + failed_at.group(1)[:60])
        else:
            cells.append("no log")
        cmc_cpu = total_cpu = 0.0
        for line in read_text(os.path.join(d, "times.txt")).splitlines():
            parts = line.split()
            if len(parts) >= 3 and re.match(r"^[0-9.]+$", parts[0]) and re.match(r"^[0-9.]+$", parts[1]):
                cpu = float(parts[0]) + float(parts[1])
                total_cpu += cpu
                if len(parts) >= 5 and parts[3] == "run" and parts[4].endswith("_Setup_CMC.xml"):
                    cmc_cpu += cpu
        cells.append(f"{cmc_cpu:.1f} / {total_cpu:.1f}")
        wt = re.search(r"wall time: ([0-9.]+) s \(optimisation ([0-9.]+) s, excitations ([0-9.]+) s, integration ([0-9.]+) s\)", log)
        cells.append(f"{float(wt.group(1)):.0f}: {float(wt.group(2)):.1f} + {float(wt.group(3)):.1f} + {float(wt.group(4)):.1f}" if wt else "-")
        integ = re.search(r"integrator: \S+, (\d+) steps, (\d+) right-hand sides", log)
        cells.append(f"{int(integ.group(1)):,} ({int(integ.group(2)):,})" if integ else "-")
        perr = os.path.join(d, trial + "_pErr.sto")
        if os.path.exists(perr):
            labels, rows = read_sto(perr)
            rms = [math.degrees(math.sqrt(sum(r[j] ** 2 for r in rows) / len(rows))) for j in range(1, len(labels))]
            cells.append(", ".join(f"{x:.2f}" for x in rms))
        else:
            cells.append("-")
        plog = read_text(os.path.join(d, "pipeline_log.txt"))
        agreement = []
        for side in ("total", r"medial \(recomputed split\)", r"lateral \(recomputed split\)"):
            a = re.search(side + r": RMS ([0-9.]+) BW", plog)
            agreement.append(a.group(1) if a else "-")
        cells.append(", ".join(agreement))
        peaks = re.search(r"total: RMS [0-9.]+ BW, R\^2 [-0-9.]+, peaks ([0-9.]+)/[0-9.]+ and ([0-9.]+)/[0-9.]+ BW", plog)
        cells.append(f"{peaks.group(1)}, {peaks.group(2)}" if peaks else "-")
        bw = re.search(r"body weight ([0-9.]+) N", read_text(os.path.join(d, "knee_report.html")))
        bw = float(bw.group(1)) if bw else float("nan")
        forces_path = os.path.join(d, "tibiofemoral_forces.csv")
        if name != names[0] and ref_forces and os.path.exists(forces_path):
            forces = read_forces(forces_path)
            tot = difference(forces, ref_forces, "total_N")
            med = difference(forces, ref_forces, "medial_N")
            lat = difference(forces, ref_forces, "lateral_N")
            cells.append(f"{tot[0]:.1f} ({tot[0] / bw:.3f}), {tot[1]:.0f} at {tot[2]} times" if tot else "-")
            cells.append(f"{med[0]:.1f}, {lat[0]:.1f}" if med and lat else "-")
        else:
            cells += ["-", "-"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
