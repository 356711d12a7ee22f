#!/usr/bin/env python3
"""Path-tracer throughput on every shipped scene: paths and Embree rays per
second, medians of repeated runs, as a Markdown table (docs/path-tracer.md).

Usage: tools/pt_throughput.py [--vsl build/vsl] [--runs 3] [--spp 64]
                              [--res 256] [--out docs/path-tracer.md]
"""
import argparse, json, os, statistics, subprocess, sys, tempfile

SCENES = ["cornell", "cornell-glossy", "tableau", "hall", "furnace"]


def one_run(vsl, scene, spp, res, tmp):
    stats = os.path.join(tmp, "s.json")
    subprocess.run([vsl, "render", scene, "--method", "pt", "--spp", str(spp), "--res", f"{res}x{res}",
                    "-o", os.path.join(tmp, "x.exr"), "--stats", stats, "--quiet"], check=True)
    with open(stats) as f:
        return json.load(f)["path_tracer"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vsl", default="build/vsl")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--res", type=int, default=256)
    ap.add_argument("--out", default="docs/path-tracer.md")
    a = ap.parse_args()
    rows, threads = [], 1
    with tempfile.TemporaryDirectory() as tmp:
        for scene in SCENES:
            runs = [one_run(a.vsl, scene, a.spp, a.res, tmp) for _ in range(a.runs)]
            threads = runs[0]["threads"]
            paths = statistics.median(r["paths_per_second"] for r in runs)
            rays = statistics.median(r["rays_per_second"] for r in runs)
            per_path = runs[0]["rays"] / runs[0]["paths"]
            rows.append(f"| {scene} | {paths / 1e6:.2f} | {rays / 1e6:.2f} | {per_path:.2f} |")
            print(rows[-1], file=sys.stderr)
    text = f"""# Path-tracer throughput

Made by `python3 tools/pt_throughput.py` (`--runs {a.runs} --spp {a.spp} --res {a.res}`): `vsl render SCENE
--method pt`, {threads} TBB threads, medians of {a.runs} runs. A path is one camera sample to its end
(Russian roulette from the fourth vertex); rays are every Embree query, path segments and
next-event shadow rays together, so rays per second is the figure to hold against other CPU
path tracers, and it includes shading and sampling.

| scene | M paths/s | M rays/s | rays per path |
|---|---|---|---|
""" + "\n".join(rows) + """

Single-ray queries (`rtcIntersect1`, `rtcOccluded1`), one pixel row per TBB task, no shared
writes in the loop (each row adds its ray count once). Packets and streams pay off only for
coherent rays (Embree's maintainers, embree/embree#356); after the first bounce these rays are
not, and primary rays are a fifth of the total or less (the last column).
"""
    tmp_out = a.out + ".tmp"
    with open(tmp_out, "w") as f:
        f.write(text)
    os.replace(tmp_out, a.out)


if __name__ == "__main__":
    main()
