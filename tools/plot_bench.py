#!/usr/bin/env python3
"""Scaling curves and tables from `vsl bench --json` (docs/bench.md and
docs/images/bench-scaling.png): column-shading cost against lights, pixels
and samples, each with the linear prediction from its smallest case, plus
the shadow-map and row cases.

Usage: tools/plot_bench.py BENCH.json [--out docs/images] [--doc docs/bench.md]
"""
import argparse, json, math, os, re, statistics, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def cases(path):
    with open(path) as f:
        j = json.load(f)
    runs, medians = {}, {}
    for b in j["benchmarks"]:
        name = b.get("run_name", b["name"]).replace("/manual_time", "")
        name = re.sub(r"/iterations:\d+", "", name)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b
        else:
            runs.setdefault(name, []).append(b)
    out = {}
    for name, bs in runs.items():
        if name in medians:
            out[name] = medians[name]
        else:  # no repetitions: the mean of what ran
            keys = [k for k, v in bs[0].items() if isinstance(v, (int, float))]
            out[name] = {k: statistics.mean(b[k] for b in bs if k in b) for k in keys}
    return j["context"], out


def series(data, prefix, axis):
    pts = []
    for name, b in data.items():
        m = re.fullmatch(prefix + r"(\d+)", name)
        if m:
            pts.append((axis(b, int(m.group(1))), b["real_time"], b))
    return sorted(pts, key=lambda p: p[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--out", default="docs/images")
    ap.add_argument("--doc", default="docs/bench.md")
    a = ap.parse_args()
    context, data = cases(a.json)
    panels = [
        ("lights", series(data, "scaling/lights:", lambda b, n: n), "lights (96x96 pixels)"),
        ("pixels", series(data, "scaling/pixels:", lambda b, n: n), "pixels (32 lights)"),
        ("samples", series(data, "scaling/samples:x", lambda b, n: b["samples"] / (b["pixels"] * b["lights"])),
         "estimator iterations per (pixel, light)"),
    ]
    panels = [p for p in panels if p[1]]
    if not panels:
        sys.exit("plot_bench: no scaling/ cases in " + a.json)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6))
    if len(panels) == 1:
        axes = [axes]
    rows = []
    for ax, (key, pts, label) in zip(axes, panels):
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        ax.loglog(xs, ys, "o-", label="measured")
        ax.loglog(xs, [ys[0] * x / xs[0] for x in xs], "--", color="gray", label="linear from the first")
        ax.set_xlabel(label)
        ax.set_ylabel("column shading, ms (GPU)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        for x, y, b in pts:
            rows.append(f"| {key} | {x:.4g} | {y:.3f} | {b['ns_per_pair']:.1f} | {b['ns_per_sample']:.1f} | "
                        f"{b['ratio_to_calibration']:.2f} |")
    fig.suptitle(f"vsl bench scaling on {context.get('vsl_device', '?')}", fontsize=9)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    png = os.path.join(a.out, "bench-scaling.png")
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)

    # Scale: shadow-map time per view against triangles, per configuration.
    scale = {}
    for n, b in data.items():
        m = re.fullmatch(r"scale/tableau/triangles:(\d+)/shadows:(\w+)", n)
        if m:
            scale.setdefault(m.group(2), []).append((b["triangles"], b["ms_per_view"], b["triangles_per_view"]))
    scale_rows, scale_png = [], None
    if scale:
        fig2, ax = plt.subplots(figsize=(5.6, 4.0))
        labels = {"all": "every triangle, every view", "culled": "culled per view",
                  "simplified": "culled + simplified (default)"}
        for cfg in ("all", "culled", "simplified"):
            pts = sorted(scale.get(cfg, []))
            if len(pts) < 2:
                continue
            xs, ys = [p[0] for p in pts], [p[1] for p in pts]
            slope = (math.log(ys[-1]) - math.log(ys[0])) / (math.log(xs[-1]) - math.log(xs[0]))
            ax.loglog(xs, ys, "o-", label=f"{labels[cfg]} (slope {slope:.2f})")
            for x, y, t in pts:
                scale_rows.append(f"| {cfg} | {x:.0f} | {t:.0f} | {y:.3f} |")
            scale_rows.append(f"| {cfg}: log-log slope | | | {slope:.2f} |")
        xs = sorted({p[0] for v in scale.values() for p in v})
        y0 = min(p[1] for p in scale.get("all", scale[next(iter(scale))]) if p[0] == xs[0])
        ax.loglog(xs, [y0 * x / xs[0] for x in xs], "--", color="gray", label="linear")
        ax.set_xlabel("scene triangles (tableau, midpoint-split)")
        ax.set_ylabel("shadow-map ms per view (GPU)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig2.tight_layout()
        scale_png = os.path.join(a.out, "bench-scale.png")
        fig2.savefig(scale_png + ".tmp.png", dpi=110)
        os.replace(scale_png + ".tmp.png", scale_png)
    passes = [f"| {n.rsplit(':', 1)[1]} | {b['real_time']:.2f} | {b['ns_per_pair']:.1f} | {b['ratio_to_calibration']:.2f} |"
              for n, b in sorted(data.items()) if n.startswith("columns/glossy/vsl/pass:")]
    shadow = [f"| {n.split('/', 1)[1]} | {b['real_time']:.2f} | {b['shadow_maps']:.0f} | "
              f"{b['shadow_maps_per_second']:.0f} | {b['ns_per_triangle_view']:.1f} |"
              for n, b in sorted(data.items()) if n.startswith("shadow_maps/")]
    rws = [f"| {n.split('/', 1)[1]} | {b['real_time']:.2f} | {b['ns_per_entry']:.1f} |"
           for n, b in sorted(data.items()) if n.startswith("rows/")]
    calib = next((b for n, b in data.items() if n.startswith("calibration/")), None)
    doc_dir = os.path.dirname(os.path.abspath(a.doc))
    rel_png = os.path.relpath(os.path.abspath(png), doc_dir)
    text = f"""# Shader benchmarks: scaling

Made by `bash tools/bench_figures.sh` (`vsl bench --filter '^(calibration|scaling|shadow_maps|rows|scale)/|pass:'
--repetitions 3`, medians; then `tools/plot_bench.py`). Device: {context.get('vsl_device', '?')};
{context.get('num_cpus', '?')} CPUs. Times are GPU timestamps around the stage (manual time).
"""
    if calib:
        text += f"""
Calibration (`calibration/fma288_gather1`: 288 FLOP of FMA chains and one 2x2 compare gather per
sample): {calib['ns_per_sample']:.2f} ns per sample, {calib['gflops']:.1f} GFLOP/s. Every shading
figure below is also given as `ratio_to_calibration` = ns per estimator iteration / that.
"""
    text += f"""
![column shading against lights, pixels and samples]({rel_png})

| axis | value | ms | ns per (pixel, light) | ns per iteration | ratio to calibration |
|---|---|---|---|---|---|
""" + "\n".join(rows) + "\n"
    if shadow:
        text += """
## Shadow maps

| case | ms | views | views per second | ns per (triangle, view) |
|---|---|---|---|---|
""" + "\n".join(shadow) + "\n"
    if passes:
        text += """
## Column pass: compute or full-screen fragment pass

`columns/glossy/vsl/pass:*` (64 lights, 128x128, glossy plane). The fragment pass is the default
where the device blends RGBA32F; see the notes below.

| pass | ms | ns per (pixel, light) | ratio to calibration |
|---|---|---|---|
""" + "\n".join(passes) + "\n"
    if scale_rows:
        rel_scale = os.path.relpath(os.path.abspath(scale_png), doc_dir)
        text += f"""
## Scale: shadow maps against triangle count

`scale/tableau/triangles:N/shadows:*`: the tableau midpoint-split to N triangles (`--subdivide N`,
the same surfaces), 64 representatives' shadow maps at 256x256, each configuration once per
repetition.

![shadow-map time per view against triangles]({rel_scale})

| configuration | triangles | triangles drawn per view | ms per view |
|---|---|---|---|
""" + "\n".join(scale_rows) + "\n"
    if rws:
        text += """
## MRCS rows

| case | ms | ns per (row, light) |
|---|---|---|
""" + "\n".join(rws) + "\n"
    notes_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench_notes.md")
    if os.path.exists(notes_path):
        with open(notes_path) as f:
            text += "\n" + f.read()
    with open(a.doc + ".tmp", "w") as f:
        f.write(text)
    os.replace(a.doc + ".tmp", a.doc)
    print(text)


if __name__ == "__main__":
    main()
