#!/usr/bin/env python3
"""What the first touch of fresh memory costs on this machine, with and
without transparent huge pages (docs/bench.md, gpu/huge_pages.h).

Each trial maps N MiB of fresh anonymous memory, optionally advises it with
MADV_HUGEPAGE (what vsl does for a CPU device's large allocations), and
times writing all of it twice: the first write pays the page faults, the
second is the plain memory traffic. Prints the medians over the trials.

  python3 tools/first_touch.py [--mib 256] [--trials 3]
"""
import argparse
import mmap
import statistics
import sys
import time


def trial(size, huge):
    m = mmap.mmap(-1, size, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
    if huge:
        m.madvise(mmap.MADV_HUGEPAGE)
    block = b"\x01" * (1 << 20)
    times = []
    for _ in range(2):
        t = time.perf_counter()
        for off in range(0, size, len(block)):
            m[off:off + len(block)] = block
        times.append(time.perf_counter() - t)
    m.close()
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mib", type=int, default=256)
    ap.add_argument("--trials", type=int, default=3)
    a = ap.parse_args()
    if a.mib < 1 or a.trials < 1:
        sys.exit("first_touch: --mib and --trials must be at least 1")
    if not hasattr(mmap, "MADV_HUGEPAGE"):
        sys.exit("first_touch: this Python or kernel has no MADV_HUGEPAGE")
    try:
        mode = open("/sys/kernel/mm/transparent_hugepage/enabled").read().strip()
    except OSError:
        mode = "unknown"
    print(f"transparent huge pages: {mode}")
    size = a.mib << 20
    for huge in (False, True):
        runs = [trial(size, huge) for _ in range(a.trials)]
        first = statistics.median(r[0] for r in runs)
        second = statistics.median(r[1] for r in runs)
        label = "MADV_HUGEPAGE" if huge else "4 KiB pages  "
        print(f"{label} {a.mib} MiB: first write {first:.3f} s, second {second:.3f} s "
              f"(medians of {a.trials})")


if __name__ == "__main__":
    main()
