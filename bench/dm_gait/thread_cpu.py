#!/usr/bin/env python3
"""Runs a command and reports the CPU time of each of its threads (issue 17, Measure: what a kneesim --threads N run
hands to its workers), for machines whose other jobs keep the wall clock from showing it.

    python3 bench/dm_gait/thread_cpu.py [--every S] -- COMMAND [ARGS...]

Polls /proc/PID/task/*/stat of the command's process every S seconds (default 0.2; a thread's last reading before it
ends is kept, so up to S of a thread's time may be missed) and prints, when the command ends, its wall time, and per
thread its user+system CPU [s], the main thread first. The command's exit status is returned. Linux only; standard
library only."""
import os
import subprocess
import sys
import time


def main():
    args = sys.argv[1:]
    every = 0.2
    if args[:1] == ["--every"]:
        every, args = float(args[1]), args[2:]
    if args[:1] == ["--"]:
        args = args[1:]
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    tick = os.sysconf("SC_CLK_TCK")
    start = time.monotonic()
    proc = subprocess.Popen(args)
    seen = {}  # tid -> CPU ticks (utime + stime) at its last reading
    while proc.poll() is None:
        try:
            for tid in os.listdir(f"/proc/{proc.pid}/task"):
                try:
                    with open(f"/proc/{proc.pid}/task/{tid}/stat") as f:
                        fields = f.read().rsplit(")", 1)[1].split()
                    seen[int(tid)] = int(fields[11]) + int(fields[12])  # utime, stime (fields 14, 15 of stat)
                except OSError:
                    pass
        except OSError:
            pass
        time.sleep(every)
    wall = time.monotonic() - start
    threads = sorted(seen.items(), key=lambda kv: (kv[0] != proc.pid, kv[0]))
    total = sum(t for _, t in threads) / tick
    print(f"thread_cpu: wall {wall:.2f} s, CPU {total:.2f} s over {len(threads)} threads: " +
          ", ".join(f"{'main' if tid == proc.pid else tid} {t / tick:.2f}" for tid, t in threads), file=sys.stderr)
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
