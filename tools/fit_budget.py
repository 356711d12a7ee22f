#!/usr/bin/env python3
"""Fits the --budget model (src/render/budget_model.h) to the sweeps.

    python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv \
        --cost build/budget-cost/cost-*.csv --pilot build/budget-cost/pilot-*.csv \
        [--doc docs/budget-model.md]

Cost of one VSL pass, in the machine's calibration samples, fitted to the
progressive passes of `vsl-budget-cost` (the model's own configurations,
at three resolutions: at one, the per-(pixel, column) and per-column terms
are nearly collinear):
    seconds * 1e9 = gpu_ns * (G0 + Gc[config] * pixels * cols + (Gk + Gv * triangles^0.3) * cols)
                  + cpu_ns / threads * C0
                  + 1e9 * R[config] * row_light_seconds * rows * lights
row_light_seconds the probe's (--budget's tiny first VSL render: its rows'
host seconds per (row, light), the scene's own shading cost), R one scale
per configuration (their lights' widths differ); a non-negative least-squares fit to each (scene, resolution,
configuration)'s median pass (the first, which also sets up the shadow maps
the later passes reuse, left out: its excess over the median pass, the
median over them, is the first pass's setup), weighted by 1 / time so that small passes count as much
as large ones. Error: the one-pass relMSE of
each configuration (less the reference's own noise) is a V^b, V the
scene's one-pass path-traced relMSE (which --budget's pilot measures; taken
from the longest path-traced runs, relMSE n / (1 + n / 4096), since one
pass's relMSE is heavy-tailed), fitted in log-log over the scenes, and
checked scene by scene against the fit to the other scenes. Where the
budget affords the VSL pilot (vsl-budget-cost --pilot), one pass's relMSE
is p_c P instead, P the pilot's relative pass variance: p_c fitted to the
log-mean of the pilot's 2-pass estimates (what --budget measures), checked
held out the same way, and against each single estimate (what one run
sees); the pass exponent k is the mean over scenes and configurations of the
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

TRI_EXP = 0.3
CONFIGS = [(1000, 300, 100), (2500, 300, 300), (10000, 300, 300), (10000, 300, 1000), (40000, 300, 1000)]  # lights, rows, cols


def nnls(a, b):
    """Least squares with x >= 0, by dropping negative terms and refitting.
    The columns are scaled to unit norm first: they span nine orders of
    magnitude, and lstsq's singular-value cutoff otherwise drops real terms."""
    norm = np.linalg.norm(a, axis=0)
    norm[norm == 0] = 1.0
    a = a / norm
    active = list(range(a.shape[1]))
    while True:
        x = np.zeros(a.shape[1])
        sol, *_ = np.linalg.lstsq(a[:, active], b, rcond=None)
        x[active] = sol / norm[active]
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
    ap.add_argument("--cost", nargs="+", required=True, help="vsl-budget-cost's CSVs")
    ap.add_argument("--pilot", nargs="+", required=True, help="vsl-budget-cost --pilot's CSVs")
    ap.add_argument("--doc")
    args = ap.parse_args()
    rows = []
    for p in args.csv:
        with open(p, newline="") as f:
            rows.extend(csv.DictReader(f))
    if not rows or "gpu_calibration_ns" not in rows[0]:
        sys.exit("fit_budget: the CSVs lack calibration columns; rerun bash tools/tradeoff.sh")

    # Cost: the median pass of each (scene, resolution, configuration).
    cost_rows = []
    for p in args.cost:
        with open(p, newline="") as f:
            cost_rows.extend(csv.DictReader(f))
    if not cost_rows:
        sys.exit("fit_budget: no cost rows; run build/vsl-budget-cost (bash tools/budget.sh does)")
    groups = defaultdict(list)
    first = {}
    for r in cost_rows:
        key = (r["scene"], int(r["pixels"]), int(r["lights"]), int(r["rows"]), int(r["cols"]))
        if int(r["pass"]) > 1:
            groups[key].append(r)
        else:
            first[key] = r
    # The first pass's setup (its shadow maps' first allocation and touch):
    # its time over the median pass, in GPU samples, the median over them.
    setups = sorted((float(first[k]["seconds"]) - statistics.median(float(x["seconds"]) for x in rs)) * 1e9 /
                    float(first[k]["gpu_calibration_ns"]) for k, rs in groups.items() if k in first)
    setup = statistics.median(setups) if setups else 0.0
    feats, ys, keys = [], [], []
    for key, rs in sorted(groups.items()):
        _, px, lights, nrows, cols = key
        g = statistics.median(float(x["gpu_calibration_ns"]) for x in rs)
        c = statistics.median(float(x["cpu_calibration_ns"]) for x in rs) / float(rs[0]["threads"])
        tri = float(rs[0]["triangles"])
        if "row_light_seconds" not in rs[0]:
            sys.exit("fit_budget: the cost CSVs lack the probe's row_light_seconds; delete them and rerun "
                     "bash tools/budget.sh")
        rl = statistics.median(float(x["row_light_seconds"]) for x in rs) * 1e9
        t = statistics.median(float(x["seconds"]) for x in rs) * 1e9
        w = 1.0 / t
        ys.append(t * w)
        # One per-(pixel, column) cost per configuration: their lights'
        # widths differ, and so do the culling and the balance heuristic's
        # iterations (cornell-glossy at 512x512: 2.5k lights, 300 columns
        # cost more than 10k, 300).
        per_config = [g * px * cols * (key[2:] == cfg) for cfg in CONFIGS]
        # The rows: the probe's measure, one scale per configuration. No
        # per-pixel term apart from these (it is collinear with them), and
        # no per-light one apart from the rows': every configuration has 300.
        per_rows = [rl * nrows * lights * (key[2:] == cfg) for cfg in CONFIGS]
        feats.append([w * f for f in [g] + per_config + [g * cols, g * cols * tri ** TRI_EXP, c] + per_rows])
        keys.append((key, t, g, c, px, tri, rl))
    x = nnls(np.array(feats), np.array(ys))
    n_ = len(CONFIGS)
    g0, gk, gv, c0 = x[0], *x[1 + n_:4 + n_]
    gc = {cfg: x[1 + i] for i, cfg in enumerate(CONFIGS)}
    rsc = {cfg: x[4 + n_ + i] for i, cfg in enumerate(CONFIGS)}

    def predict(g, c, px, tri, rl, lights, nrows, cols):
        cfg = (lights, nrows, cols)
        return 1e-9 * (g * (g0 + gc[cfg] * px * cols + (gk + gv * tri ** TRI_EXP) * cols) + c * c0 +
                       rsc[cfg] * rl * nrows * lights)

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

    # The VSL pilot: P per scene, its 2- and 4-pass estimates.
    pilot = defaultdict(lambda: defaultdict(list))
    for p_ in args.pilot:
        with open(p_, newline="") as f:
            for r in csv.DictReader(f):
                pilot[r["scene"]][int(r["passes"])].append(float(r["vsl_pass_variance"]))
    if any(s_ not in pilot or 2 not in pilot[s_] for s_ in scenes):
        sys.exit("fit_budget: no VSL pilot on every scene; run build/vsl-budget-cost SCENE --pilot 16")
    p_pilot = {s_: math.exp(statistics.fmean(math.log(x) for x in pilot[s_][2])) for s_ in scenes}

    def fit_pilot(train):
        """relMSE = p_c P (slope 1: the pilot measures the same kind of error)."""
        return {c: math.exp(statistics.fmean(math.log(one_pass(c, s_) / p_pilot[s_]) for s_ in train)) for c in CONFIGS}

    per_p, single = {}, {2: [], 4: []}
    for s_ in scenes:
        p_c = fit_pilot([t for t in scenes if t != s_])
        per_p[s_] = [math.log(one_pass(c, s_) / (p_c[c] * p_pilot[s_])) for c in CONFIGS]
        for n in single:
            single[n] += [math.log(one_pass(c, s_) / (p_c[c] * x)) for x in pilot[s_].get(n, []) for c in CONFIGS]
    loo_p = math.sqrt(statistics.fmean(e * e for v in per_p.values() for e in v))
    loo_single = {n: math.sqrt(statistics.fmean(e * e for e in v)) for n, v in single.items() if v}
    p_all = fit_pilot(scenes)
    table = [(c[0], c[1], c[2], a_v[c], p_all[c], gc[c], rsc[c]) for c in CONFIGS]
    print(f"held out: V model {math.exp(loo_v):.2f}x; pilot {math.exp(loo_p):.2f}x (one run's estimate: "
          + ", ".join(f"{n} passes {math.exp(v):.2f}x" for n, v in sorted(loo_single.items())) + ")")

    print("inline constexpr VslPass kVslPasses[] = {")
    for lights, nrows, cols, av, pc, gcc, rs_ in table:
        print(f"    {{{lights}, {nrows}, {cols}, {av:.4g}, {pc:.4g}, {gcc:.4g}, {rs_:.4g}}},")
    print("};")
    print(f"inline constexpr double kPassExponent = {k:.3f};")
    print(f"inline constexpr double kPtVarianceExponent = {b:.3f};")
    print(f"inline constexpr double kGpuFixed = {g0:.4g};")
    print(f"inline constexpr double kGpuPerColumn = {gk:.4g};")
    print(f"inline constexpr double kGpuPerColumnView = {gv:.4g};")
    print(f"inline constexpr double kCpuFixed = {c0:.4g};")
    print(f"inline constexpr double kFirstPassSetup = {setup:.2g};")

    def held_out_table(per, loo):
        out = ["| held-out scene | error factor | bias |", "|---|---|---|"]
        for s_ in scenes:
            rv = math.sqrt(statistics.fmean(e * e for e in per[s_]))
            out.append(f"| {s_} | {math.exp(rv):.2f}x | {math.exp(statistics.fmean(per[s_])):.2f}x |")
        return out + [f"| all | {math.exp(loo):.2f}x | |"]

    if args.doc:
        lines = ["# The --budget model", "",
                 "Fitted by `python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --cost build/budget-cost/cost-*.csv --pilot build/budget-cost/pilot-*.csv "
                 "--doc docs/budget-model.md` (`bash tools/budget.sh`): the cost to `build/vsl-budget-cost`'s passes, "
                 "the error to the sweeps of `bash tools/tradeoff.sh` (128x128); the constants are in "
                 "`src/render/budget_model.h`.", "",
                 "## Cost of a VSL pass", "",
                 f"GPU samples: {g0:.4g} per pass + "
                 + " / ".join(f"{gc[cfg]:.4g}" for cfg in CONFIGS)
                 + " per (pixel, column) for " + " / ".join(f"{cfg[0]} lights, {cfg[2]} columns" for cfg in CONFIGS)
                 + f" (each configuration its own: their lights' widths, and so the culling and the balance heuristic's iterations, differ) + ({gk:.4g} + {gv:.4g} x triangles^{TRI_EXP}) per column; "
                 f"CPU samples per thread: {c0:.4g} per pass; the rows: "
                 + " / ".join(f"{rsc[cfg]:.3g}" for cfg in CONFIGS)
                 + " times the probe's seconds per (row, light), the scene's own (the same configurations' order; "
                 "probe per scene, ns: " + ", ".join(
                     f"{s_} {statistics.median(k_[6] for k_ in keys if k_[0][0] == s_):.0f}"
                     for s_ in sorted({k_[0][0] for k_ in keys})) + "). "
                 "Fitted to the median progressive pass (the first left out) of each of the model's configurations, "
                 "measured by `build/vsl-budget-cost SCENE --res N` at "
                 + " and ".join(f"{int(math.isqrt(p))}x{int(math.isqrt(p))}" for p in sorted({k[0][1] for k in keys}))
                 + f"; calibration on that machine: GPU {statistics.median(k[2] for k in keys):.3g} ns, "
                 f"CPU {statistics.median(k[3] for k in keys) * float(cost_rows[0]['threads']):.3g} ns "
                 f"per sample ({cost_rows[0]['threads']} threads), medians.", "",
                 f"The first pass after the probe costs {setup:.2g} GPU samples more than the others (the median of "
                 f"its excess over the median pass; quartiles {setups[len(setups) // 4]:.2g} and "
                 f"{setups[3 * len(setups) // 4]:.2g}): it allocates and first touches the shadow maps that later "
                 "passes reuse. --budget plans for it, and predicts the second pass as the first less it.", "",
                 "| scene | pixels | lights | rows | cols | measured (s) | predicted (s) | predicted / measured |",
                 "|---|---|---|---|---|---|---|---|"]
        by_scene = [(predict(g, c, px, tri, rl, key[2], key[3], key[4]) / (t * 1e-9), key[0])
                    for (key, t, g, c, px, tri, rl) in keys]
        ratios = sorted(r for r, _ in by_scene)
        under = min(by_scene)
        lines[-2:-2] = [f"Predicted over measured: {ratios[0]:.2f} to {ratios[-1]:.2f}, median "
                        f"{statistics.median(ratios):.2f}; the scene's own shading cost is in the model only through its rows (the "
                        f"{under[1]}'s passes cost up to {1 / under[0]:.1f}x its prediction).", ""]
        for (key, t, g, c, px, tri, rl) in keys:
            p = predict(g, c, px, tri, rl, key[2], key[3], key[4])
            lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]} | {key[4]} | {t * 1e-9:.2f} | {p:.2f} | "
                         f"{p / (t * 1e-9):.2f} |")
        lines += ["", "## Error", "",
                  f"Running mean of progressive passes: relMSE ~ passes^{k:.3f} (mean of {len(slopes)} fitted slopes, "
                  f"{', '.join(f'{s:.2f}' for s in slopes)}).", "",
                  f"One pass: relMSE = a V^{b:.3f} (less the reference's own noise), V the path tracer's one-pass "
                  f"relMSE on the scene, from its longest runs ("
                  + ", ".join(f"{s_} {v_pt[s_]:.3g}" for s_ in scenes) + "; --budget's pilot estimates it).", "",
                  "| lights | rows | cols | a | one-pass relMSE measured / predicted, per scene |", "|---|---|---|---|---|"]
        for lights, nrows, cols, a, _, _, _ in table:
            ps = ", ".join(f"{s_} {one_pass((lights, nrows, cols), s_):.4f} / {a * v_pt[s_] ** b:.4f}" for s_ in scenes)
            lines.append(f"| {lights} | {nrows} | {cols} | {a:.4g} | {ps} |")
        lines += ["", "Held out: each scene's one-pass relMSE predicted by the same fit to the other scenes, as the "
                  "factor e^(rms log error) over the configurations, and its bias, the geometric mean of measured over "
                  "predicted (above 1: the model under-predicts). This is what a scene outside the sweep can expect.", "",
                  ] + held_out_table(per_v, loo_v)
        lines += ["", "### With the VSL pilot", "",
                  "Where the budget affords it (budget_model.h: from "
                  "kVslPilotMinSeconds on), --budget renders small independent VSL images (about 1,024 pixels, "
                  "1,000 lights, 100 rows and columns, 128^2 shadow maps) and measures P, their relative pass "
                  "variance (the path tracer's pilot's measure). One pass's relMSE is then p_c P. P per scene, "
                  "the log-mean of `vsl-budget-cost SCENE --pilot 16`'s eight 2-pass estimates (their range in "
                  "brackets): " + ", ".join(f"{s_} {p_pilot[s_]:.4f} ({min(pilot[s_][2]):.4f}-{max(pilot[s_][2]):.4f})"
                                            for s_ in scenes) + ".", "",
                  "| lights | rows | cols | p | one-pass relMSE measured / predicted, per scene |", "|---|---|---|---|---|"]
        for lights, nrows, cols, _, pc, _, _ in table:
            ps = ", ".join(f"{s_} {one_pass((lights, nrows, cols), s_):.4f} / {pc * p_pilot[s_]:.4f}" for s_ in scenes)
            lines.append(f"| {lights} | {nrows} | {cols} | {pc:.4g} | {ps} |")
        lines += ["", "Held out as above:", ""] + held_out_table(per_p, loo_p)
        lines += ["", "What one run sees, its own estimate of P in place of the scene's log-mean, held out: " + ", ".join(
            f"{n} passes {math.exp(v):.2f}x" for n, v in sorted(loo_single.items())) + " (the V model: "
            f"{math.exp(loo_v):.2f}x)."]
        with open(args.doc + ".tmp", "w") as f:
            f.write("\n".join(lines) + "\n")
        import os
        os.replace(args.doc + ".tmp", args.doc)
        print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
