#!/usr/bin/env python3
"""Fits the --budget model (src/render/budget_model.h) to the tradeoff sweeps.

    python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv [--doc docs/budget-model.md]

Cost of one VSL pass, in the machine's calibration samples:
    seconds * 1e9 = gpu_ns * (G0 + Gc * pixels * cols + Gv * cols * triangles^0.3)
                  + cpu_ns / threads * (C0 + Cl * lights + Cr * rows * lights)
Gc is fixed from `vsl bench`'s column cases (it cannot be told apart from
Gv at the sweep's one resolution); the rest is a non-negative least-squares
fit to the plain VSL renders' median times. Error: the one-pass relMSE of
each configuration (less the reference's own noise) is a V^b, V the
scene's one-pass path-traced relMSE (which --budget's pilot measures; taken
from the longest path-traced runs, relMSE n / (1 + n / 4096), since one
pass's relMSE is heavy-tailed), fitted in log-log over the scenes, and
checked scene by scene against the fit to the other scenes;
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
CONFIGS = [(1000, 300, 100), (2500, 300, 300), (10000, 300, 300), (40000, 300, 1000)]  # lights, rows, cols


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
    # V, the path tracer's one-pass relMSE, from the longest path-traced runs:
    # one pass's relMSE is heavy-tailed (the hall's mean of 3 one-pass runs
    # is 0.8x its expectation). Measured against a 4,096-pass reference:
    # relMSE = V (1/n + 1/4096).
    pt_runs = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r["method"] == "pt":
            pt_runs[r["scene"]][int(r["spp"])].append(float(r["relmse"]))
    v_pt = {}
    for s_, by_n in pt_runs.items():
        n = max(by_n)
        v_pt[s_] = statistics.fmean(by_n[n]) / (1.0 / n + (0.0 if any_ref_noise(rows, s_) else 1.0 / 4096))
    # The reference's own noise, in every relMSE against it: measured by the
    # sweep, or V / 4096.
    ref = {s_: (max(float(r["reference_relmse"]) for r in rows if r["scene"] == s_ and r.get("reference_relmse"))
                if any_ref_noise(rows, s_) else v_pt[s_] / 4096) for s_ in v_pt}
    scenes = sorted(v_pt)

    def one_pass(c, s_):
        return max(statistics.fmean(one[(c[0], c[2])][s_]) - ref[s_], 1e-9)

    for c in CONFIGS:
        if any(s_ not in one.get((c[0], c[2]), {}) for s_ in scenes):
            sys.exit(f"fit_budget: no one-pass runs of {c[0]} lights, {c[2]} columns at radius scale 2 on every scene")

    def fit(cov, train):
        """relMSE = a_c cov^b: b shared, one intercept per configuration (log-log)."""
        num = den = 0.0
        for c in CONFIGS:
            xs = [math.log(cov[s_]) for s_ in train]
            ys_ = [math.log(one_pass(c, s_)) for s_ in train]
            mx, my = statistics.fmean(xs), statistics.fmean(ys_)
            num += sum((x_ - mx) * (y_ - my) for x_, y_ in zip(xs, ys_))
            den += sum((x_ - mx) ** 2 for x_ in xs)
        b_ = num / den if den > 0 else 0.0
        a_ = {c: math.exp(statistics.fmean(math.log(one_pass(c, s_)) - b_ * math.log(cov[s_]) for s_ in train))
              for c in CONFIGS}
        return a_, b_

    def held_out(cov):
        """Each scene predicted by the fit to the others: rms log error, and per scene."""
        per = {}
        for s_ in scenes:
            a_, b_ = fit(cov, [t for t in scenes if t != s_])
            per[s_] = [math.log(one_pass(c, s_) / (a_[c] * cov[s_] ** b_)) for c in CONFIGS]
        allv = [e for v in per.values() for e in v]
        return math.sqrt(statistics.fmean(e * e for e in allv)), per

    a_v, b = fit(v_pt, scenes)
    loo_v, per_v = held_out(v_pt)
    table = [(c[0], c[1], c[2], a_v[c]) for c in CONFIGS]

    print("inline constexpr VslPass kVslPasses[] = {")
    for lights, nrows, cols, av in table:
        print(f"    {{{lights}, {nrows}, {cols}, {av:.4g}}},")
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
                 "Fitted by `python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --doc docs/budget-model.md` "
                 "(`bash tools/budget.sh`) to the sweeps of `bash tools/tradeoff.sh` (128x128); the constants are in "
                 "`src/render/budget_model.h`.", "",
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
                  f"One pass: relMSE = a V^{b:.3f} (less the reference's own noise), V the path tracer's one-pass "
                  f"relMSE on the scene, from its longest runs ("
                  + ", ".join(f"{s_} {v_pt[s_]:.3g}" for s_ in scenes) + "; --budget's pilot estimates it).", "",
                  "| lights | rows | cols | a | one-pass relMSE measured / predicted, per scene |", "|---|---|---|---|---|"]
        for lights, nrows, cols, a in table:
            ps = ", ".join(f"{s_} {one_pass((lights, nrows, cols), s_):.4f} / {a * v_pt[s_] ** b:.4f}" for s_ in scenes)
            lines.append(f"| {lights} | {nrows} | {cols} | {a:.4g} | {ps} |")
        lines += ["", "Held out: each scene's one-pass relMSE predicted by the same fit to the other scenes, as the "
                  "factor e^(rms log error) over the configurations, and its bias, the geometric mean of measured over "
                  "predicted (above 1: the model under-predicts). This is what a scene outside the sweep can expect.", "",
                  "| held-out scene | error factor | bias |", "|---|---|---|"]
        for s_ in scenes:
            rv = math.sqrt(statistics.fmean(e * e for e in per_v[s_]))
            lines.append(f"| {s_} | {math.exp(rv):.2f}x | {math.exp(statistics.fmean(per_v[s_])):.2f}x |")
        lines.append(f"| all | {math.exp(loo_v):.2f}x | |")
        with open(args.doc + ".tmp", "w") as f:
            f.write("\n".join(lines) + "\n")
        import os
        os.replace(args.doc + ".tmp", args.doc)
        print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
