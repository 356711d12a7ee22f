#!/usr/bin/env python3
"""Plots error against time per method, and writes the equal-time and
time-to-equal-error tables, from the CSVs of build/vsl-tradeoff.

    python3 tools/plot_tradeoff.py build/tradeoff/tradeoff-*.csv --out docs/images --table docs/tradeoff.md

Per configuration the seeds are averaged (median of time, mean of relMSE).
Equal time: the path tracer's relMSE at the VSL configuration's time,
interpolated log-log between its runs (or extrapolated with its 1/t slope).
Time to equal error: the path-tracer time that reaches the VSL's relMSE, by
the same interpolation; the ratio is PT time / VSL time.
"""
import argparse
import csv
import math
import os
import statistics
import sys
from collections import defaultdict


def load(paths):
    rows = []
    for p in paths:
        with open(p, newline="") as f:
            rows.extend(csv.DictReader(f))
    return rows


def ref_noise(r):
    """The reference's own noise in relMSE (its two halves' difference),
    which every relMSE against it carries; 0 where not measured."""
    v = r.get("reference_relmse") or ""
    return float(v) if v else 0.0


def summarise(rows):
    groups = defaultdict(list)
    for r in rows:
        groups[(r["scene"], r["method"], r["label"])].append(r)
    out = []
    for (scene, method, label), rs in groups.items():
        out.append({
            "scene": scene, "method": method, "label": label,
            "seconds": statistics.median(float(r["seconds"]) for r in rs),
            # Less the reference's own noise where the sweep measured it.
            "relmse": statistics.fmean(float(r["relmse"]) - ref_noise(r) for r in rs),
            "energy": statistics.fmean(float(r["luminance_ratio"]) for r in rs),
            "device": rs[0].get("device", ""),
        })
    return out


def pt_curve(points):
    pts = sorted((p["seconds"], p["relmse"]) for p in points if p["relmse"] > 0)
    return pts


def interp_loglog(pts, x, xi, yi):
    """y at x on the log-log polyline through pts (x index xi, y index yi);
    outside it, extrapolate with the Monte Carlo slope -1."""
    pts = sorted(pts, key=lambda p: p[xi])
    lx = math.log(x)
    if lx <= math.log(pts[0][xi]):
        a = pts[0]
        return a[yi] * (a[xi] / x)
    if lx >= math.log(pts[-1][xi]):
        a = pts[-1]
        return a[yi] * (a[xi] / x)
    for a, b in zip(pts, pts[1:]):
        if math.log(a[xi]) <= lx <= math.log(b[xi]):
            t = (lx - math.log(a[xi])) / (math.log(b[xi]) - math.log(a[xi]))
            return math.exp(math.log(a[yi]) + t * (math.log(b[yi]) - math.log(a[yi])))
    return float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", default="docs/images")
    ap.add_argument("--table", default="docs/tradeoff.md")
    args = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary = summarise(load(args.csv))
    scenes = sorted({s["scene"] for s in summary})
    colors = {"pt": "#444444", "vsl": "#d62728", "vsl-progressive": "#9467bd", "vpl-clamped": "#1f77b4",
              "vpl": "#2ca02c", "budget": "#ff7f0e"}
    names = {"pt": "path tracer (CPU)", "vsl": "VSL (GPU)", "vsl-progressive": "progressive VSL (GPU)",
             "vpl-clamped": "clamped VPL (GPU)", "vpl": "VPL (GPU)", "budget": "--budget T (tools/budget_eval.py)"}
    lines = ["# Speed against accuracy", "",
             "Made by `bash tools/tradeoff.sh`; relMSE against a converged path-traced reference, "
             "time of one render, medians over seeds. Device: " + (summary[0]["device"] if summary else "?") + ".", ""]
    noise = sorted({(r["scene"], ref_noise(r)) for r in load(args.csv) if ref_noise(r) > 0})
    if noise:
        lines += ["The reference's own noise (the relMSE between its two halves' mean and the truth, measured from "
                  "their difference) is subtracted from every relMSE: " +
                  ", ".join(f"{s} {v:.5f}" for s, v in noise) + ".", ""]
    header_end = len(lines)
    os.makedirs(args.out, exist_ok=True)
    best = {}  # (scene, method) -> the row with the largest speed-up
    for scene in scenes:
        rows = [s for s in summary if s["scene"] == scene]
        fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=110)
        for method in ["pt", "vsl", "vsl-progressive", "vpl-clamped", "vpl", "budget"]:
            pts = sorted((r["seconds"], r["relmse"], r["label"]) for r in rows if r["method"] == method)
            if not pts:
                continue
            if method == "vsl-progressive":
                # One curve per per-pass configuration: its passes in order.
                for i, cfg in enumerate(sorted({p[2].rsplit(", ", 1)[0] for p in pts})):
                    c = sorted(p for p in pts if p[2].rsplit(", ", 1)[0] == cfg)
                    ax.plot([p[0] for p in c], [p[1] for p in c], "-s" if i == 0 else "--^", color=colors[method],
                            label=f"{names[method]}: {cfg}", markersize=4)
            elif method == "budget":
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "*", color=colors[method], label=names[method],
                        markersize=11)
            elif method == "pt":
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "-o", color=colors[method], label=names[method])
            else:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=colors[method], label=names[method])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("render time (s)")
        ax.set_ylabel("relMSE against the reference")
        ax.set_title(scene)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        png = os.path.join(args.out, f"tradeoff-{scene}.png")
        fig.savefig(png)
        plt.close(fig)

        pt = [(r["seconds"], r["relmse"]) for r in rows if r["method"] == "pt" and r["relmse"] > 0]
        lines += [f"## {scene}", "", f"![error against time, {scene}]({os.path.relpath(png, os.path.dirname(args.table) or '.')})", "",
                  "| method | configuration | time (s) | relMSE | energy kept | PT relMSE at equal time | ratio | PT time to equal error | speed-up |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in sorted(rows, key=lambda r: (r["method"], r["seconds"])):
            if r["method"] == "pt":
                lines.append(f"| pt | {r['label']} | {r['seconds']:.2f} | {r['relmse']:.5f} | {r['energy']:.3f} | | | | |")
                continue
            if len(pt) >= 2:
                e_pt = interp_loglog(pt, r["seconds"], 0, 1)
                t_pt = interp_loglog([(e, t) for t, e in pt], r["relmse"], 0, 1)
                lines.append(f"| {r['method']} | {r['label']} | {r['seconds']:.2f} | {r['relmse']:.5f} | {r['energy']:.3f} "
                             f"| {e_pt:.5f} | {r['relmse'] / e_pt:.2f} | {t_pt:.1f} | {t_pt / r['seconds']:.1f}x |")
                k = (scene, r["method"])
                if r["relmse"] > 0 and (k not in best or t_pt / r["seconds"] > best[k][2] / best[k][0]["seconds"]):
                    best[k] = (r, e_pt, t_pt)
        lines.append("")
    # The summary first: per scene and method, its configuration with the
    # largest PT time to equal error over its own time.
    summary_lines = ["## Best configuration per method", "",
                     "| scene | method | configuration | time (s) | relMSE | PT relMSE at equal time | PT / method "
                     "| PT time to equal error (s) | speed-up |", "|---|---|---|---|---|---|---|---|---|"]
    for (scene, method), (r, e_pt, t_pt) in sorted(best.items()):
        summary_lines.append(f"| {scene} | {method} | {r['label']} | {r['seconds']:.2f} | {r['relmse']:.5f} | {e_pt:.5f} "
                             f"| {e_pt / r['relmse']:.1f} | {t_pt:.1f} | {t_pt / r['seconds']:.1f}x |")
    lines[header_end:header_end] = summary_lines + [""]
    os.makedirs(os.path.dirname(args.table) or ".", exist_ok=True)
    with open(args.table + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(args.table + ".tmp", args.table)
    print(f"wrote {args.table} and {len(scenes)} plot(s) in {args.out}")


if __name__ == "__main__":
    sys.exit(main())
