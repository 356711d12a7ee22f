#!/usr/bin/env python3
"""Runs `vsl render --budget T` on the sweep's scenes and compares each run
with the tradeoff sweep at that time (tools/budget.sh; docs/budget.md).

For each scene and T: the run's wall time (process start to exit) against
T; its relMSE against the sweep's cached reference; and the best fixed
configuration of the sweep at T: the path tracer's relMSE interpolated
log-log at T (extrapolated 1/t past its runs), every other configuration
whose median time is at most T (the path tracer's first point is one pass,
whose relMSE over 4,096 is the reference's own noise). "Within noise": the run's relMSE is at most
the best's plus twice the best's standard error over the sweep's seeds
(at least 10 % of it).
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict


def ref_noise(r):
    """The reference's own noise in relMSE, where the sweep measured it."""
    v = r.get("reference_relmse") or ""
    return float(v) if v else 0.0


def noise_of(path):
    with open(path, newline="") as f:
        return max((ref_noise(r) for r in csv.DictReader(f)), default=0.0)


def sweep(path):
    groups = defaultdict(list)
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            groups[(r["method"], r["label"])].append(r)
    out = []
    for (method, label), rs in groups.items():
        e = [float(r["relmse"]) - ref_noise(r) for r in rs]
        se = statistics.stdev(e) / math.sqrt(len(e)) if len(e) > 1 else 0.0
        out.append({"method": method, "label": label, "seconds": statistics.median(float(r["seconds"]) for r in rs),
                    "relmse": statistics.fmean(e), "se": se})
    return out


def pt_at(points, t, ref_spp, corrected=False):
    """The path tracer's relMSE at t. Past its longest run it falls as 1/t
    down to the reference's own noise (its one-pass relMSE over ref_spp),
    which every measured relMSE includes (unless the sweep subtracted it)."""
    pts = sorted((p["seconds"], p["relmse"], p["se"]) for p in points if p["method"] == "pt")
    floor = pts[0][1] / ref_spp if pts[0][0] < pts[-1][0] and not corrected else 0.0
    if t <= pts[0][0]:
        return pts[0][1] * pts[0][0] / t, pts[0][2] / pts[0][1]
    if t >= pts[-1][0]:
        return (pts[-1][1] - floor) * pts[-1][0] / t + floor, pts[-1][2] / pts[-1][1]
    for a, b in zip(pts, pts[1:]):
        if a[0] <= t <= b[0]:
            u = (math.log(t) - math.log(a[0])) / (math.log(b[0]) - math.log(a[0]))
            return math.exp(math.log(a[1]) + u * (math.log(b[1]) - math.log(a[1]))), max(a[2] / a[1], b[2] / b[1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default="cornell-glossy tableau hall")
    ap.add_argument("--budgets", default="2 8 30")
    ap.add_argument("--sweeps", default="build/tradeoff")
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--seeds", default="1", help="each run once per --seed (the sweep's seeds are 1, 2, 3)")
    ap.add_argument("--out", default="docs/budget.md")
    ap.add_argument("--csv", help="also write the runs in the sweep's CSV form (method 'budget'), for the plots")
    args = ap.parse_args()
    lines = ["# --budget against the tradeoff sweep", "",
             f"Made by `bash tools/budget.sh`: `vsl render SCENE --budget T --res {args.res}x{args.res} --pixel-centres` "
             "on each scene, timed from process start to exit, its relMSE against the sweep's reference "
             f"(`{args.sweeps}/`, `bash tools/tradeoff.sh`; less the reference's own noise where the sweep measured it), "
             "and the best fixed configuration of that sweep at T "
             "(see tools/budget_eval.py). The model is in docs/budget-model.md.", "",
             "| scene | T (s) | seed | choice | predicted relMSE (best other) | passes | time (s) | time / T | relMSE | "
             "best fixed at T | its relMSE | ratio | within noise |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    ratios, fractions, hits = [], [], 0
    ok = True
    runs = []  # the sweep CSV's columns that plot_tradeoff.py reads
    with tempfile.TemporaryDirectory() as tmp:
        for scene in args.scenes.split():
            csv_path = os.path.join(args.sweeps, f"tradeoff-{scene}.csv")
            pts, noise = sweep(csv_path), noise_of(csv_path)
            ref = os.path.join(args.sweeps, f"reference-{scene}-{args.res}-4096.exr")
            for T, seed in [(float(x), int(sd)) for x in args.budgets.split() for sd in args.seeds.split()]:
                exr, js, cj = (os.path.join(tmp, n) for n in ("b.exr", "b.json", "c.json"))
                t0 = time.monotonic()
                subprocess.run(["build/vsl", "render", scene, "--budget", str(T), "--res", f"{args.res}x{args.res}",
                                "--pixel-centres", "--seed", str(seed), "--quiet", "-o", exr, "--stats", js], check=True)
                wall = time.monotonic() - t0
                subprocess.run(["build/vsl", "compare", exr, ref, "--json", cj], check=True, stdout=subprocess.DEVNULL)
                metrics = json.load(open(cj))
                e = metrics["relmse"] - noise
                st = json.load(open(js))
                passes = st.get("progressive", st.get("path_tracer", {})).get("passes", 0)
                e_pt, rel_pt = pt_at(pts, T, 4096, noise > 0)
                best = ("pt at T", e_pt, rel_pt * e_pt)
                for p in pts:
                    if p["method"] != "pt" and p["seconds"] <= T and p["relmse"] < best[1]:
                        best = (f"{p['method']} {p['label']}", p["relmse"], p["se"])
                bound = best[1] + 2 * max(best[2], 0.1 * best[1])
                within = e <= bound
                ok &= within
                cands = st["budget"]["candidates"]
                pred = next(c["relmse"] for c in cands if c["name"] == st["budget"]["chosen"])
                other = min((c["relmse"] for c in cands if c["name"] != st["budget"]["chosen"] and c["relmse"] is not None),
                            default=float("inf"))
                ratios.append(e / best[1])
                fractions.append(wall / T)
                hits += within
                lines.append(f"| {scene} | {T:g} | {seed} | {st['budget']['chosen']} | {pred:.3g} ({other:.3g}) | {passes} | {wall:.2f} | {wall / T:.2f} | "
                             f"{e:.5f} | {best[0]} | {best[1]:.5f} | {e / best[1]:.2f} | {'yes' if within else 'no'} |")
                print(lines[-1], flush=True)
                runs.append({"scene": scene, "method": "budget", "label": f"--budget {T:g}: {st['budget']['chosen']}",
                             "seconds": wall, "relmse": metrics["relmse"],
                             "luminance_ratio": metrics["luminance_ratio"], "device": st.get("device", ""),
                             "reference_relmse": noise if noise > 0 else ""})
    if ratios:
        lines += ["", f"{hits} of {len(ratios)} runs within the sweep's noise of its best; relMSE over the best's: "
                  f"geometric mean {math.exp(statistics.fmean(math.log(max(r, 1e-12)) for r in ratios)):.2f}x, median "
                  f"{statistics.median(ratios):.2f}x, worst {max(ratios):.2f}x; time / T {min(fractions):.2f} to "
                  f"{max(fractions):.2f}."]
        print(lines[-1])
    with open(args.out + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(args.out + ".tmp", args.out)
    print(f"wrote {args.out}")
    if args.csv:
        with open(args.csv + ".tmp", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(runs[0].keys()) if runs else ["scene"])
            w.writeheader()
            w.writerows(runs)
        os.replace(args.csv + ".tmp", args.csv)
        print(f"wrote {args.csv}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
