#!/usr/bin/env python3
"""docs/consistency.md and its image rows from vsl-consistency's output.

    python3 tools/plot_consistency.py DIR --res N --ref-spp N --doc FILE --images DIR

DIR holds consistency-SCENE.csv and SCENE-METHOD.png for each scene (written
by build/vsl-consistency, run by tools/consistency.sh).
"""

import argparse
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

ORDER = ["pt", "vpl", "vsl", "vsl-crease", "vsl-mrcs"]
TITLES = {"reference": "reference", "pt": "path tracer", "vpl": "VPL (brute force)", "vsl": "VSL (brute force)",
          "vsl-crease": "VSL, crease norm.", "vsl-mrcs": "VSL, MRCS (default)"}


def load(directory):
    scenes = {}
    for path in sorted(glob.glob(os.path.join(directory, "consistency-*.csv"))):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                scenes.setdefault(row["scene"], []).append(row)
    if not scenes:
        sys.exit(f"plot_consistency.py: no consistency-*.csv in {directory}")
    return scenes


def image_row(directory, scene, rows, out):
    by_method = {r["method"]: r for r in rows}
    methods = ["reference"] + [m for m in ORDER if m in by_method]
    fig, axes = plt.subplots(1, len(methods), figsize=(2.2 * len(methods), 2.6))
    for ax, m in zip(axes, methods):
        ax.imshow(mpimg.imread(os.path.join(directory, f"{scene}-{m}.png")))
        ax.set_xticks([])
        ax.set_yticks([])
        label = TITLES[m]
        if m in by_method:
            r = by_method[m]
            label += f"\nenergy {float(r['energy']):.3f}, relMSE {float(r['relmse']):.4f}"
        ax.set_title(label, fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("directory")
    ap.add_argument("--res", type=int, required=True)
    ap.add_argument("--ref-spp", type=int, required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--images", required=True)
    a = ap.parse_args()
    scenes = load(a.directory)
    os.makedirs(a.images, exist_ok=True)
    device = next(iter(scenes.values()))[0]["device"]
    lights = next(iter(scenes.values()))[0]["lights"]
    lines = [
        "# The estimators against ground truth",
        "",
        "Made by `bash tools/consistency.sh` (`build/vsl-consistency` per scene, then",
        "`tools/plot_consistency.py`). Every image is compared with a converged",
        f"path-traced reference ({a.ref_spp} passes at {a.res}x{a.res}, pixel centres, as the GPU samples them).",
        f"Many-light renders use {lights} virtual lights, one light set (seed 1); device: {device}.",
        "",
        "- **energy**: mean Rec. 709 luminance over the reference's;",
        "- **creases**: the same over the crease pixels only (surface points with other",
        "  geometry within 5% of the scene's radius, found with 32 probe rays), where the",
        "  VSL's blur loses most; **crease px**: their share of the image;",
        "- **relMSE**: mean of (x - r)^2 / (r^2 + 0.01) over pixels and RGB (`vsl compare`).",
        "",
        "The path tracer and the VPLs are unbiased: their energy is 1 but for noise (the",
        "VPL's is heavy-tailed: rare bright splotches; the kitchen's reference keeps some",
        "path-tracing noise too, which sets a floor under every method's relMSE there).",
        "The VSL trades the VPL's noise for a",
        "bias that is mostly a loss of light where surfaces meet (README, \"What the",
        "estimators leave out\"), which the crease normalisation partly restores.",
        "",
        "| scene | method | seconds | energy | creases | crease px | relMSE |",
        "|---|---|---|---|---|---|---|",
    ]
    for scene, rows in scenes.items():
        for r in sorted(rows, key=lambda r: ORDER.index(r["method"]) if r["method"] in ORDER else 99):
            name = TITLES.get(r["method"], r["method"])
            if r["method"] in ("pt", "vsl-mrcs"):
                name += f" ({r['label']})"
            lines.append(f"| {scene} | {name} | "
                         f"{float(r['seconds']):.1f} | {float(r['energy']):.3f} | {float(r['crease_energy']):.3f} | "
                         f"{100 * float(r['crease_fraction']):.0f} % | {float(r['relmse']):.5f} |")
    lines.append("")
    # The crease normalisation's measurement, from the same runs.
    cmp = []
    better_e = better_m = 0
    for scene, rows in scenes.items():
        by = {r["method"]: r for r in rows}
        if "vsl" not in by or "vsl-crease" not in by:
            continue
        off, on = by["vsl"], by["vsl-crease"]
        e0, e1 = float(off["crease_energy"]), float(on["crease_energy"])
        m0, m1 = float(off["relmse"]), float(on["relmse"])
        cmp.append(f"{scene} {e0:.3f} -> {e1:.3f} (relMSE {m0:.5f} -> {m1:.5f})")
        better_e += abs(1.0 - e1) < abs(1.0 - e0)
        better_m += m1 < m0
    if cmp:
        lines += ["## The crease normalisation",
                  "",
                  "Brute-force VSLs without and with it, crease pixels' energy (relMSE of the whole image): " +
                  "; ".join(cmp) + ".",
                  "",
                  f"It brings the crease pixels closer to the reference in {better_e} of {len(cmp)} scenes and "
                  f"lowers the relMSE in {better_m}, so it is on by default (`--vsl-crease on`; off for the "
                  "plain pi r^2 normalisation of the method's equations).",
                  ""]
    for scene, rows in scenes.items():
        png = os.path.join(a.images, f"consistency-{scene}.png")
        image_row(a.directory, scene, rows, png)
        rel = os.path.relpath(png, os.path.dirname(os.path.abspath(a.doc)))
        lines += [f"## {scene}", "", f"![{scene}: reference and each estimator]({rel})", ""]
    with open(a.doc, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    print(f"wrote {a.doc}")


if __name__ == "__main__":
    main()
