#!/usr/bin/env python3
"""Compares two `vsl bench --json` results (Google Benchmark JSON) case by
case and flags regressions.

Usage: tools/bench_compare.py BASELINE.json CONTENDER.json [--threshold 0.10]
                              [--metric real_time|ns_per_sample|...]

For each case in both files (the median aggregate when --repetitions gave
one, else the mean of the iterations), prints baseline, contender and their
ratio. A ratio above 1 + threshold is a regression (slower, for times). When
both runs carry a calibration entry, the ratios are also given after
dividing by the calibration ratio ("normalised", GPU cases only): what
remains once the device's own speed change is taken out. Exit status 1 when any case
regressed (by the normalised ratio when available), 2 for bad input.
"""
import argparse, json, statistics, sys

CALIBRATION = "calibration/"


def bad(message):
    print(f"bench_compare: {message}", file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
        runs = j["benchmarks"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        bad(f"{path}: not a Google Benchmark JSON file ({e})")
    by_name, medians = {}, {}
    for b in runs:
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b
        else:
            by_name.setdefault(name, []).append(b)
    return by_name, medians


def value(by_name, medians, name, metric):
    if name in medians and metric in medians[name]:
        return float(medians[name][metric])
    vals = [float(b[metric]) for b in by_name.get(name, []) if metric in b]
    return statistics.mean(vals) if vals else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("baseline")
    ap.add_argument("contender")
    ap.add_argument("--threshold", type=float, default=0.10)
    ap.add_argument("--metric", default="real_time")
    a = ap.parse_args()
    base, base_med = load(a.baseline)
    cont, cont_med = load(a.contender)
    names = [n for n in base if n in cont] + [n for n in base_med if n in cont_med and n not in base]
    if not names:
        bad("the two files share no case")
    calib = [n for n in names if n.startswith(CALIBRATION)]
    calib_ratio = None
    if calib:
        b, c = value(base, base_med, calib[0], "real_time"), value(cont, cont_med, calib[0], "real_time")
        if b and c:
            calib_ratio = c / b
    regressions = []
    width = max(len(n) for n in names)
    print(f"{'case':<{width}}  {'baseline':>12}  {'contender':>12}  {'ratio':>7}  {'normalised':>10}")
    for n in names:
        b, c = value(base, base_med, n, a.metric), value(cont, cont_med, n, a.metric)
        if b is None or c is None or b <= 0:
            continue
        r = c / b
        # Only GPU cases (manual time) scale with the calibration kernel.
        gpu = n.endswith("/manual_time")
        norm = r / calib_ratio if calib_ratio and gpu and not n.startswith(CALIBRATION) else None
        judged = norm if norm is not None else r
        # The calibration row is the device's own speed: shown, never judged.
        flag = "  REGRESSION" if judged > 1.0 + a.threshold and not n.startswith(CALIBRATION) else ""
        if flag:
            regressions.append(n)
        norm_text = f"{norm:10.3f}" if norm is not None else f"{'':>10}"
        print(f"{n:<{width}}  {b:12.4g}  {c:12.4g}  {r:7.3f}  {norm_text}{flag}")
    if calib_ratio:
        print(f"calibration ratio (contender / baseline): {calib_ratio:.3f}")
    if regressions:
        print(f"{len(regressions)} regression(s) over {100 * a.threshold:.0f} %: " + ", ".join(regressions))
        return 1
    print(f"no regression over {100 * a.threshold:.0f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
