#!/usr/bin/env python3
"""Fits the --budget model (src/render/budget_model.h) to the tradeoff sweeps.

    python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv [--doc docs/budget-model.md]

Cost of one VSL pass, in the machine's calibration samples:
    seconds * 1e9 = gpu_ns * (G0 + Gc * pixels * cols + Gv * cols * triangles^0.3)
                  + cpu_ns / threads * (C0 + Cl * lights + Cr * rows * lights)
Gc is fixed from `vsl bench`'s column cases (it cannot be told apart from
Gv at the sweep's one resolution); the rest is a non-negative least-squares
fit to the plain VSL renders' median times. Error: the one-pass relMSE of
each configuration is a V^b, V the scene's one-pass path-traced relMSE
(which --budget's pilot measures; taken from the longest path-traced runs,
relMSE n / (1 + n / 4096), since one pass's relMSE is heavy-tailed),
fitted in log-log over the scenes;
the pass exponent k is the mean over scenes and configurations of the
log-log slope of the progressive runs' relMSE against their passes.
Prints the C++ table; --doc writes the fit against the measurements.
"""
import argparse
import csv
import math
import statistics
import sys
from collections import defaultdict

import numpy as np

GC = 17.5          # GPU samples per (pixel, column): keep in step with budget_model.h
TRI_EXP = 0.3
CONFIGS = [(1000, 300, 100), (2500, 300, 300), (10000, 300, 300)]  # lights, rows, cols


def nnls(a, b):
    """Least squares with x >= 0, by dropping negative terms and refitting."""
    active = list(range(a.shape[1]))
    while True:
        x = np.zeros(a.shape[1])
        sol, *_ = np.linalg.lstsq(a[:, active], b, rcond=None)
        x[active] = sol
        neg = [i for i in active if x[i] < 0]
        if not neg:
            return x
        active.remove(min(neg, key=lambda i: x[i]))


def any_ref_noise(rows, scene):
    """Whether the sweep subtracted its reference's noise from relMSE."""
    return any(r.get("reference_relmse") for r in rows if r["scene"] == scene)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--doc")
    args = ap.parse_args()
    rows = []
    for p in args.csv:
        with open(p, newline="") as f:
            rows.extend(csv.DictReader(f))
    if not rows or "gpu_calibration_ns" not in rows[0]:
        sys.exit("fit_budget: the CSVs lack calibration columns; rerun bash tools/tradeoff.sh")

    # Cost: plain VSL renders, median time per (scene, lights, cols).
    groups = defaultdict(list)
    for r in rows:
        if r["method"] == "vsl" and float(r["vsl_samples"]) == 1.0:
            groups[(r["scene"], int(r["lights"]), int(r["rows"]), int(r["cols"]))].append(r)
    # Progressive passes: one Renderer keeps the BVH and the GPU scene, so a
    # pass costs less than a one-shot render; the last measurement (most
    # passes) over its passes, median over seeds.
    passes = defaultdict(list)
    for r in rows:
        if r["method"] == "vsl-progressive":
            passes[(r["scene"], int(r["lights"]), int(r["rows"]), int(r["cols"]))].append(r)
    feats, ys, keys = [], [], []
    for one_shot, source in ((1.0, groups), (0.0, passes)):
        for key, rs in sorted(source.items()):
            r0 = rs[0]
            g, c = float(r0["gpu_calibration_ns"]), float(r0["cpu_calibration_ns"]) / float(r0["threads"])
            px, tri = float(r0["pixels"]), float(r0["triangles"])
            lights, nrows, cols = key[1], key[2], key[3]
            if one_shot:
                t = statistics.median(float(x["seconds"]) for x in rs) * 1e9
            else:
                n = max(int(x["spp"]) for x in rs)
                t = statistics.median(float(x["seconds"]) / n for x in rs if int(x["spp"]) == n) * 1e9
            ys.append(t - g * GC * px * cols)
            # The one-shot render's rebuild (BVH, GPU scene, targets): its own term, left out of the model.
            feats.append([g, g * cols * tri ** TRI_EXP, c, c * lights, c * nrows * lights, one_shot * c * tri,
                          one_shot * c])
            keys.append((key, t, g, c, px, tri, one_shot))
    x = nnls(np.array(feats), np.array(ys))
    g0, gv, c0, cl, cr = x[:5]

    def predict(g, c, px, tri, lights, nrows, cols):
        return 1e-9 * (g * (g0 + GC * px * cols + gv * cols * tri ** TRI_EXP) + c * (c0 + cl * lights + cr * nrows * lights))

    # Error: one pass per configuration, and the pass exponent.
    one = defaultdict(dict)
    slopes = []
    prog = defaultdict(list)
    for r in rows:
        lights, cols = int(r["lights"]), int(r["cols"])
        if r["method"] == "vsl-progressive":
            prog[(r["scene"], lights, cols)].append((int(r["spp"]), float(r["relmse"])))
            if int(r["spp"]) == 1:
                one[(lights, cols)].setdefault(r["scene"], []).append(float(r["relmse"]))
        elif r["method"] == "vsl" and float(r["radius_scale"]) == 2.0 and float(r["vsl_samples"]) == 1.0:
            one[(lights, cols)].setdefault(r["scene"], []).append(float(r["relmse"]))
    for key, pts in prog.items():
        by_n = defaultdict(list)
        for n, e in pts:
            by_n[n].append(e)
        xs = [math.log(n) for n in sorted(by_n)]
        ys_ = [math.log(statistics.fmean(by_n[n])) for n in sorted(by_n)]
        if len(xs) >= 2:
            slopes.append(np.polyfit(xs, ys_, 1)[0])
    k = statistics.fmean(slopes) if slopes else -0.5
    # A scene's one-pass VSL error grows with its path tracer's one-pass
    # variance V (the budget's pilot measures V): relMSE = a_c V^b, b shared
    # by the configurations, fitted in log-log with one intercept each.
    # V from the longest path-traced runs: one pass's relMSE is heavy-tailed
    # (the hall's mean of 3 one-pass runs is 0.8x its expectation), and
    # 1,024 passes see its tail as the pilot's variance estimate does.
    # Measured against a 4,096-pass reference: relMSE = V (1/n + 1/4096).
    pt_runs = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r["method"] == "pt":
            pt_runs[r["scene"]][int(r["spp"])].append(float(r["relmse"]))
    v_pt = {}
    for s_, by_n in pt_runs.items():
        n = max(by_n)
        v_pt[s_] = statistics.fmean(by_n[n]) / (1.0 / n + (0.0 if any_ref_noise(rows, s_) else 1.0 / 4096))
    per_config = []
    for lights, nrows, cols in CONFIGS:
        per_scene = one.get((lights, cols), {})
        if not per_scene:
            sys.exit(f"fit_budget: no one-pass runs of {lights} lights, {cols} columns at radius scale 2")
        pts = [(math.log(v_pt[s_]), math.log(statistics.fmean(v))) for s_, v in per_scene.items() if s_ in v_pt]
        per_config.append(pts)
    num = den = 0.0
    for pts in per_config:
        mx = statistics.fmean(p[0] for p in pts)
        my = statistics.fmean(p[1] for p in pts)
        num += sum((p[0] - mx) * (p[1] - my) for p in pts)
        den += sum((p[0] - mx) ** 2 for p in pts)
    b = num / den if den > 0 else 0.0
    table = []
    for (lights, nrows, cols), pts in zip(CONFIGS, per_config):
        a = math.exp(statistics.fmean(p[1] - b * p[0] for p in pts))
        table.append((lights, nrows, cols, a, one[(lights, cols)]))

    print("inline constexpr VslPass kVslPasses[] = {")
    for lights, nrows, cols, gm, _ in table:
        print(f"    {{{lights}, {nrows}, {cols}, {gm:.4g}}},")
    print("};")
    print(f"inline constexpr double kPassExponent = {k:.3f};")
    print(f"inline constexpr double kPtVarianceExponent = {b:.3f};")
    print(f"inline constexpr double kGpuFixed = {g0:.4g};")
    print(f"inline constexpr double kGpuPerColumnView = {gv:.4g};")
    print(f"inline constexpr double kCpuFixed = {c0:.4g};")
    print(f"inline constexpr double kCpuPerLight = {cl:.4g};")
    print(f"inline constexpr double kCpuPerRowLight = {cr:.4g};")

    if args.doc:
        lines = ["# The --budget model", "",
                 "Fitted by `python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --doc docs/budget-model.md` to the "
                 "sweeps of `bash tools/tradeoff.sh` (128x128); the constants are in `src/render/budget_model.h`.", "",
                 "## Cost of a VSL pass", "",
                 f"GPU samples: {g0:.4g} per pass + {GC:g} per (pixel, column) + {gv:.4g} per column x triangles^{TRI_EXP}; "
                 f"CPU samples per thread: {c0:.4g} per pass + {cl:.4g} per light + {cr:.4g} per (row, light). "
                 f"Calibration on the sweep's machine: GPU {keys[0][2]:.3g} ns, CPU {keys[0][3] * float(rows[0]['threads']):.3g} ns "
                 f"per sample ({rows[0]['threads']} threads).", "",
                 "The fit also has one-shot renders' rebuild cost (a term per render and per triangle, "
                 f"{x[6]:.4g} and {x[5]:.4g} CPU samples), which a progressive pass does not pay and the model leaves out.", "",
                 "| scene | lights | rows | cols | render | measured (s) | predicted (s) | ratio |",
                 "|---|---|---|---|---|---|---|---|"]
        for (key, t, g, c, px, tri, one_shot) in keys:
            p = predict(g, c, px, tri, key[1], key[2], key[3]) + 1e-9 * one_shot * c * (x[6] + x[5] * tri)
            kind = "one-shot" if one_shot else "progressive pass"
            lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]} | {kind} | {t * 1e-9:.2f} | {p:.2f} | "
                         f"{p / (t * 1e-9):.2f} |")
        lines += ["", "## Error", "",
                  f"Running mean of progressive passes: relMSE ~ passes^{k:.3f} (mean of {len(slopes)} fitted slopes, "
                  f"{', '.join(f'{s:.2f}' for s in slopes)}).", "",
                  f"One pass: relMSE = a V^{b:.3f}, V the path tracer's one-pass relMSE on the scene, from its longest runs "
                  f"({', '.join(f'{s_} {v:.3g}' for s_, v in sorted(v_pt.items()))}; --budget's pilot estimates it).", "",
                  "| lights | rows | cols | a | one-pass relMSE measured / predicted, per scene |", "|---|---|---|---|---|"]
        for lights, nrows, cols, a, per_scene in table:
            ps = ", ".join(f"{s_} {statistics.fmean(v):.4f} / {a * v_pt[s_] ** b:.4f}" for s_, v in sorted(per_scene.items()))
            lines.append(f"| {lights} | {nrows} | {cols} | {a:.4g} | {ps} |")
        with open(args.doc + ".tmp", "w") as f:
            f.write("\n".join(lines) + "\n")
        import os
        os.replace(args.doc + ".tmp", args.doc)
        print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
