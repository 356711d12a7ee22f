#!/usr/bin/env python3
"""The viewer's figures in docs/viewer.md, measured under Xvfb: the preview
frame time at 1280x720 while the camera orbits (median of runs), the time
to a converged view of cornell-glossy (estimated relative error <= 2 %),
and the README's window screenshot (docs/images/viewer.png).

Usage: tools/viewer_figures.py [--vsl build/vsl] [--runs 3] [--frames 30]
"""
import argparse, json, os, statistics, subprocess, tempfile

XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24"]


def view(vsl, args, stats):
    subprocess.run(XVFB + [vsl, "view", "cornell-glossy", "--quiet", "--stats", stats] + args, check=True)
    with open(stats) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vsl", default="build/vsl")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--threshold", type=float, default=0.02)
    ap.add_argument("--out", default="docs/viewer.md")
    ap.add_argument("--image", default="docs/images/viewer.png")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "orbit.txt")
        with open(path, "w") as f:
            f.write("orbit 2 0\n" * 12)
        stats = os.path.join(tmp, "s.json")
        previews = [view(a.vsl, ["--frames", "12", "--camera-path", path], stats)["median_preview_seconds"]
                    for _ in range(a.runs)]
        conv = view(a.vsl, ["--frames", str(a.frames), "--window-shot", a.image], stats)
    points = conv["convergence"]
    # Converged: from the first batch after which the estimate stays within the
    # threshold (an early estimate from a few batches can dip under it and rise again).
    valid = [p for p in points if p["relative_error"] >= 0]
    reached = None
    for i, p in enumerate(valid):
        if all(q["relative_error"] <= a.threshold for q in valid[i:]):
            reached = p
            break
    rows = "\n".join(f"| {p['batches']} | {p['seconds']:.1f} | {100 * p['relative_error']:.2f} |"
                     for p in points if p["relative_error"] >= 0)
    conv_text = (f"{reached['seconds']:.0f} s ({reached['batches']} batches)" if reached
                 else f"not within {a.frames} batches ({points[-1]['seconds']:.0f} s, "
                      f"{100 * points[-1]['relative_error']:.2f} %)")
    text = f"""# The viewer: measured

Made by `python3 tools/viewer_figures.py` (`--runs {a.runs} --frames {a.frames}`), lavapipe under
Xvfb on the project's 2-core machine, `vsl view cornell-glossy` at its default 1280x720 with the
default settings (a batch: 10,000 lights, 100 rows, 32 columns; the preview: a quarter of the
resolution, 1,000 lights, 16 rows, 8 columns).

| figure | value |
|---|---|
| preview frame while orbiting, median of {a.runs} runs (goal: at most 100 ms) | {1e3 * statistics.median(previews):.0f} ms |
| one refinement batch, median | {conv['median_batch_seconds']:.2f} s |
| time to a converged view (estimated relative error at most {100 * a.threshold:.0f} % from then on) | {conv_text} |

The estimate is the median over pixels of each pixel's standard error of the mean, relative to
the mean (the panel shows it from the fourth batch on). MRCS noise is heavy-tailed, so it falls
more slowly than 1/sqrt(batches) at first:

| batches | seconds | estimated relative error (%) |
|---|---|---|
{rows}
"""
    tmp_out = a.out + ".tmp"
    with open(tmp_out, "w") as f:
        f.write(text)
    os.replace(tmp_out, a.out)
    print(text)


if __name__ == "__main__":
    main()
