#!/usr/bin/env python3
"""Runs `vsl render --budget T` on the sweep's scenes and compares each run
with the tradeoff sweep at that time (tools/budget.sh; docs/budget.md).

For each scene and T: the run's wall time (process start to exit) against
T; its relMSE against the sweep's cached reference; and the best fixed
configuration of the sweep at T: the path tracer's relMSE interpolated
log-log at T (extrapolated 1/t past its runs), every other configuration
whose median time is at most T (the path tracer's first point is one pass,
whose relMSE over 4,096 is the reference's own noise), with the sweep's
times scaled by the run's own calibration samples over the sweep's (the
median over its scenes' CSVs; at_speed), so that a machine faster or
slower today than on the sweep's day does not move the verdict. "Within
noise": the run's relMSE is at most the best's plus twice the best's standard error over the sweep's seeds
(at least 10 % of it).
"""
import argparse
import csv
import glob
import json
import math
import os
import re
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


def calibrations(path):
    """The sweep's calibration samples (GPU, CPU ns), medians over its rows."""
    with open(path, newline="") as f:
        rs = list(csv.DictReader(f))
    med = lambda k: statistics.median(float(r[k]) for r in rs if r.get(k)) if any(r.get(k) for r in rs) else 0.0
    return med("gpu_calibration_ns"), med("cpu_calibration_ns")


def sweep_calibrations(sweeps):
    """The sweep's hour's calibration samples (GPU, CPU ns): the median over
    its scenes' CSVs. One scene's sample, taken right after its path tracer
    ran, read 6.9 ns where the other five gave 4.4-5.1 (their renders as
    fast as each other's)."""
    cals = [calibrations(p) for p in sorted(glob.glob(os.path.join(sweeps, "tradeoff-*.csv")))]
    med = lambda i: statistics.median(c[i] for c in cals) if any(c[i] > 0 for c in cals) else 0.0
    return (med(0), med(1)) if cals else (0.0, 0.0)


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
                    "relmse": statistics.fmean(e), "se": se, "n": len(e)})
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


def process_overhead(scene, method, tmp, runs=3):
    """What running a configuration as a command adds to the sweep's time,
    which is render() inside one process (vsl-tradeoff, its Vulkan device
    and compiled pipelines shared by all its renders): the median whole
    process time of a tiny render: start-up, scene load, the pipelines'
    compilation, a few milliseconds of rendering, and writing its outputs
    (an 8x8 image's, less than a large one's)."""
    extra = ["--method", "pt", "--spp", "1"] if method == "pt" else ["--method", "vsl", "--lights", "100", "--rows", "16",
                                                                      "--cols", "10"]
    times = []
    for _ in range(runs):
        t0 = time.monotonic()
        subprocess.run(["build/vsl", "render", scene, "--res", "8x8", "--quiet", "-o", os.path.join(tmp, "o.exr")] + extra,
                       check=True)
        times.append(time.monotonic() - t0)
    return statistics.median(times)


def at_speed(pts, gpu_ratio, cpu_ratio):
    """The sweep's points timed as on a machine whose calibration samples
    take these multiples of the sweep's: the path tracer's times (the host's
    threads) by the CPU ratio, the others' (mostly the GPU's columns and
    shadow maps) by the GPU ratio. A ratio of 0 or less leaves them."""
    def scale(p):
        r = cpu_ratio if p["method"] == "pt" else gpu_ratio
        return dict(p, seconds=p["seconds"] * r) if r > 0 else p
    return [scale(p) for p in pts]


def speed_ratios(run, swept):
    """(GPU, CPU) calibration ns of a run over the sweep's; 0 where unknown."""
    return tuple(r / s if r > 0 and s > 0 else 0.0 for r, s in zip(run, swept))


def best_fixed(pts, T, oh, noise):
    """The sweep's best configuration in T seconds as a command (oh: what a
    command adds, per method): (name, relMSE, its SE, seeds)."""
    e_pt, rel_pt = pt_at(pts, T - oh["pt"], 4096, noise > 0)
    best = ("pt at T", e_pt, rel_pt * e_pt, next(p["n"] for p in pts if p["method"] == "pt"))
    for p in pts:
        if p["method"] != "pt" and p["seconds"] + oh["vsl"] <= T and p["relmse"] < best[1]:
            best = (f"{p['method']} {p['label']}", p["relmse"], p["se"], p["n"])
    return best


def per_run_bound(best):
    """A run is within noise of the best at or below this relMSE."""
    return best[1] + 2 * max(best[2], 0.1 * best[1])


def summary(hits, ratios):
    """How many runs were within noise, and their relMSE over the best's."""
    return (f"{hits} of {len(ratios)} runs within the sweep's noise of its best; relMSE over the best's: geometric "
            f"mean {math.exp(statistics.fmean(math.log(max(r, 1e-12)) for r in ratios)):.2f}x, median "
            f"{statistics.median(ratios):.2f}x, worst {max(ratios):.2f}x")


def rescore(path, sweeps, tmp):
    """The runs of an earlier docs/budget.md against the sweep in `sweeps`
    and this machine's command overheads, as main() scores new runs."""
    lines = open(path).read().splitlines()
    rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in lines
            if line.startswith("| ") and not line.startswith("| scene")]
    # The runs' calibration medians, from the check's own line about them.
    run_cal = (0.0, 0.0)
    for line in lines:
        m = re.search(r"these runs' GPU ([0-9.]+) ns, CPU ([0-9.]+) ns", line)
        if m:
            run_cal = (float(m.group(1)), float(m.group(2)))
    cells, hits, ratios, cache = defaultdict(list), 0, [], {}
    sweep_unit = sweep_calibrations(sweeps)
    for r in rows:
        scene, T, e = r[0], float(r[1]), float(r[8])
        if scene not in cache:
            csv_path = os.path.join(sweeps, f"tradeoff-{scene}.csv")
            cache[scene] = (at_speed(sweep(csv_path), *speed_ratios(run_cal, sweep_unit)), noise_of(csv_path),
                            {m: process_overhead(scene, m, tmp) for m in ("pt", "vsl")})
        pts, noise, oh = cache[scene]
        best = best_fixed(pts, T, oh, noise)
        hits += e <= per_run_bound(best)
        ratios.append(e / best[1])
        cells[(scene, T)].append((e, best))
    print(f"{path}: {summary(hits, ratios)}.")
    print(seed_means(cells))


def seed_means(cells):
    """Like with like: each (scene, T)'s runs, their mean over the seeds
    against the best's mean over the sweep's, within twice the standard
    error of the difference. A single run against the best's mean is a
    harder test than the best configuration would pass itself: its own
    runs spread by sqrt(seeds) times its standard error. cells: (scene, T)
    -> each seed's (relMSE, best), best = (name, relMSE, its SE, seeds)."""
    mean_hits, self_misses, self_runs = 0, 0.0, 0
    for v in cells.values():
        es = [e for e, _ in v]
        best = v[0][1]
        se = statistics.stdev(es) / math.sqrt(len(es)) if len(es) > 1 else 0.0
        mean_hits += statistics.fmean(es) <= best[1] + 2 * max(math.hypot(se, best[2]), 0.1 * best[1])
        sd_best = best[2] * math.sqrt(best[3])
        bound = per_run_bound(best)
        self_runs += len(v)
        if sd_best > 0:
            self_misses += len(v) * 0.5 * math.erfc((bound - best[1]) / (sd_best * math.sqrt(2)))
    return (f"Mean over the seeds: {mean_hits} of {len(cells)} (scene, T) within twice the standard error of "
            f"the difference from the best's mean (at least 10 % of it). Runs of the best configuration itself, "
            f"spread normally, would put about {self_misses:.1f} of {self_runs} past the per-run bound above.")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default="cornell-glossy tableau hall")
    ap.add_argument("--budgets", default="2 8 30")
    ap.add_argument("--sweeps", default="build/tradeoff")
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--seeds", default="1", help="each run once per --seed (the sweep's seeds are 1, 2, 3)")
    ap.add_argument("--out", default="docs/budget.md")
    ap.add_argument("--csv", help="also write the runs in the sweep's CSV form (method 'budget'), for the plots")
    ap.add_argument("--rescore", metavar="BUDGET_MD", help="score an earlier check's runs (its docs/budget.md) "
                    "against --sweeps as a new check would, and print the summary; runs nothing else")
    args = ap.parse_args()
    if args.rescore:
        with tempfile.TemporaryDirectory() as tmp:
            rescore(args.rescore, args.sweeps, tmp)
        return 0
    lines = ["# --budget against the tradeoff sweep", "",
             f"Made by `bash tools/budget.sh`: `vsl render SCENE --budget T --res {args.res}x{args.res} --pixel-centres` "
             "on each scene, timed from process start to exit, its relMSE against the sweep's reference "
             f"(`{args.sweeps}/`, `bash tools/tradeoff.sh`; less the reference's own noise where the sweep measured it), "
             "and the best fixed configuration of that sweep at T, run as a command: the sweep times render() in one "
             "process, so each of its times gets what a process adds, measured per scene, and is scaled by the "
             "run's own calibration samples over the sweep's (see tools/budget_eval.py and the lines under the table). The model is in "
             "docs/budget-model.md.", "",
             "| scene | T (s) | seed | choice | predicted relMSE (best other) | passes | time (s) | time / T | relMSE | "
             "best fixed at T | its relMSE | ratio | within noise |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    ratios, fractions, hits = [], [], 0
    ok = True
    runs = []  # the sweep CSV's columns that plot_tradeoff.py reads
    cells = defaultdict(list)  # (scene, T): each seed's (relMSE, best fixed)
    overheads = []  # (scene, pt, Vulkan) seconds a command adds to the sweep's times
    sweep_unit = sweep_calibrations(args.sweeps)  # (GPU, CPU) calibration ns
    run_cal = []  # the budget runs'
    with tempfile.TemporaryDirectory() as tmp:
        for scene in args.scenes.split():
            csv_path = os.path.join(args.sweeps, f"tradeoff-{scene}.csv")
            pts, noise = sweep(csv_path), noise_of(csv_path)
            ref = os.path.join(args.sweeps, f"reference-{scene}-{args.res}-4096.exr")
            # The fixed configurations as commands, as the budget's runs are timed.
            oh = {m: process_overhead(scene, m, tmp) for m in ("pt", "vsl")}
            overheads.append((scene, oh["pt"], oh["vsl"]))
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
                run_cal.append((st["budget"].get("gpu_calibration_ns", 0.0), st["budget"].get("cpu_calibration_ns", 0.0)))
                passes = st.get("progressive", st.get("path_tracer", {})).get("passes", 0)
                # The fixed configurations at the speed this run planned with.
                best = best_fixed(at_speed(pts, *speed_ratios(run_cal[-1], sweep_unit)), T, oh, noise)
                within = e <= per_run_bound(best)
                ok &= within
                cands = st["budget"]["candidates"]
                pred = next(c["relmse"] for c in cands if c["name"] == st["budget"]["chosen"])
                other = min((c["relmse"] for c in cands if c["name"] != st["budget"]["chosen"] and c["relmse"] is not None),
                            default=float("inf"))
                ratios.append(e / best[1])
                cells[(scene, T)].append((e, best))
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
        lines += ["", f"{summary(hits, ratios)}; time / T {min(fractions):.2f} to {max(fractions):.2f}."]
        print(lines[-1])
    if any(len(v) > 1 for v in cells.values()):
        lines.append("")
        lines.append(seed_means(cells))
        print(lines[-1])
    if overheads:
        lines += ["", "What a command adds to the sweep's times (the median process time of an 8x8 render, 3 runs): "
                  + "; ".join(f"{sc} {a:.2f} s (pt), {b:.2f} s (vsl)" for sc, a, b in overheads) + "."]
        print(lines[-1])
    if run_cal:
        # The sweep's times are its machine's: on a faster one every fixed
        # configuration would do better at T than the sweep says.
        med = lambda xs, i: statistics.median(x[i] for x in xs)
        (g_s, c_s), g_r, c_r = sweep_unit, med(run_cal, 0), med(run_cal, 1)
        lines += ["", f"Calibration samples (medians): the sweep's GPU {g_s:.2f} ns, CPU {c_s:.1f} ns; these runs' "
                  f"GPU {g_r:.2f} ns, CPU {c_r:.1f} ns."]
        lines[-1] += (" Each run's best fixed configuration is the sweep's with its times scaled by that run's "
                      "own calibration samples over the sweep's medians (the path tracer's by the CPU's, the others' by "
                      "the GPU's).")
        if g_s > 0 and c_s > 0 and (abs(g_r / g_s - 1) > 0.15 or abs(c_r / c_s - 1) > 0.15):
            lines[-1] += (f" They differ by more than 15 % (GPU {g_r / g_s:.2f}x, CPU {c_r / c_s:.2f}x), so the "
                          "scaling carries much of the comparison; a sweep rerun here (`bash tools/tradeoff.sh`) "
                          "is the firmer check.")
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
