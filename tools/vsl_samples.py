#!/usr/bin/env python3
"""The VSL integral's iteration count against its error (docs/vsl-samples.md).

Renders each scene with the default VSL settings at several --vsl-samples
multipliers (the factor on vsl_sample_count's iterations per pixel and light)
and seeds, and compares each render with the tradeoff sweep's path-traced
reference, less the reference's own noise (`reference_relmse` of the sweep's
CSV). The column stage's GPU time comes from --stats. Needs the sweep at the
same resolution first (VSL_TRADEOFF_RES=512 bash tools/tradeoff.sh).

    python3 tools/vsl_samples.py --res 512 --sweeps build/tradeoff-512
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from budget_eval import noise_of  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=512)
    ap.add_argument("--sweeps", default="build/tradeoff-512")
    ap.add_argument("--scenes", default="kitchen hall tableau")
    ap.add_argument("--multipliers", default="0.25 0.5 1 2")
    ap.add_argument("--seeds", default="1 2")
    ap.add_argument("--out", default="docs/vsl-samples.md")
    args = ap.parse_args()
    lines = ["# The VSL integral's iteration count against its error", "",
             f"Made by `python3 tools/vsl_samples.py --res {args.res} --sweeps {args.sweeps}` "
             f"(the default VSL render, {args.res}x{args.res}, at each `--vsl-samples` multiplier; seeds "
             f"{args.seeds.replace(' ', ', ')}; relMSE against the sweep's 4,096-pass path-traced reference less "
             "that reference's own noise; times from `--stats`, medians over the seeds).", "",
             "| scene | --vsl-samples | relMSE per seed | mean relMSE | columns (s) | render (s) |",
             "|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for scene in args.scenes.split():
            csv_path = os.path.join(args.sweeps, f"tradeoff-{scene}.csv")
            ref = os.path.join(args.sweeps, f"reference-{scene}-{args.res}-4096.exr")
            if not (os.path.exists(csv_path) and os.path.exists(ref)):
                sys.exit(f"vsl_samples: error: {csv_path} or {ref} missing (run the sweep at {args.res} first)")
            noise = noise_of(csv_path)
            for m in args.multipliers.split():
                errs, cols, totals = [], [], []
                for seed in args.seeds.split():
                    exr, js, cj = (os.path.join(tmp, n) for n in ("v.exr", "v.json", "c.json"))
                    subprocess.run(["build/vsl", "render", scene, "--res", f"{args.res}x{args.res}", "--vsl-samples", m,
                                    "--seed", seed, "--pixel-centres", "--quiet", "-o", exr, "--stats", js], check=True)
                    subprocess.run(["build/vsl", "compare", exr, ref, "--json", cj], check=True,
                                   stdout=subprocess.DEVNULL)
                    errs.append(json.load(open(cj))["relmse"] - noise)
                    st = json.load(open(js))
                    cols.append(st["gpu_seconds"]["columns"])
                    totals.append(st["seconds"]["render"])
                lines.append(f"| {scene} | {m} | {', '.join(f'{e:.4f}' for e in errs)} | {statistics.mean(errs):.4f} | "
                             f"{statistics.median(cols):.2f} | {statistics.median(totals):.2f} |")
                print(lines[-1], flush=True)
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
