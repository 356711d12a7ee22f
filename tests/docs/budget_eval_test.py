"""tools/budget_eval.py scores --budget against the sweep's fixed
configurations at T. A machine slower today than on the sweep's day must
not move the verdict: the sweep's times are scaled by the run's own
calibration samples over the sweep's (the median over its scenes), the
path tracer's by the CPU's, the rest by the GPU's."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(sys.argv[1]) / "tools"))
import budget_eval as be  # noqa: E402


def check(cond, what):
    if not cond:
        sys.exit("budget_eval: " + what)


pts = [{"method": "pt", "label": "spp 1", "seconds": 1.0, "relmse": 1.0, "se": 0.01, "n": 3},
       {"method": "pt", "label": "spp 4", "seconds": 4.0, "relmse": 0.25, "se": 0.01, "n": 3},
       {"method": "vsl", "label": "10000 lights", "seconds": 1.5, "relmse": 0.05, "se": 0.005, "n": 3}]
oh = {"pt": 0.0, "vsl": 0.0}

# At the sweep's speed the VSL fits in 2 s and is the best.
check(be.best_fixed(pts, 2.0, oh, 0.0)[0] == "vsl 10000 lights", "the VSL fits in 2 s at the sweep's speed")
# On a GPU 1.5x slower (its calibration sample 1.5x the sweep's) it takes 2.25 s: the path tracer at 2 s then.
slow = be.at_speed(pts, *be.speed_ratios((9.0, 40.0), (6.0, 40.0)))
check([p["seconds"] for p in slow] == [1.0, 4.0, 2.25], f"GPU times scaled, the path tracer's not: {slow}")
name, e, _, _ = be.best_fixed(slow, 2.0, oh, 0.0)
check(name == "pt at T" and abs(e - 0.5) < 1e-12, f"the path tracer at 2 s, 0.5 (log-log between 1 and 4 s): {name} {e}")
# A CPU 2x slower doubles the path tracer's times: at 2 s it has the error it had at 1 s.
slow_cpu = be.at_speed(pts, *be.speed_ratios((6.0, 80.0), (6.0, 40.0)))
check(abs(be.pt_at(slow_cpu, 2.0, 4096, True)[0] - 1.0) < 1e-12, "the path tracer at half speed")
# Unknown calibrations leave the sweep as it is.
check(be.at_speed(pts, *be.speed_ratios((0.0, 0.0), (6.0, 40.0))) == pts, "unknown calibrations change nothing")
check(be.speed_ratios((6.0, 40.0), (0.0, 0.0)) == (0.0, 0.0), "a sweep without calibrations gives no ratio")

# The sweep's unit is the median over its scenes' CSVs: one scene's sample
# taken at a slow moment (6.9 ns) does not rescale the others.
import tempfile  # noqa: E402
with tempfile.TemporaryDirectory() as d:
    for scene, g, c in [("a", 4.4, 30.0), ("b", 6.9, 31.0), ("c", 4.5, 29.0)]:
        with open(pathlib.Path(d) / f"tradeoff-{scene}.csv", "w") as f:
            f.write("scene,gpu_calibration_ns,cpu_calibration_ns\n" + "".join(f"{scene},{g},{c}\n" for _ in range(3)))
    check(be.sweep_calibrations(d) == (4.5, 30.0), f"the median over the scenes: {be.sweep_calibrations(d)}")
    check(be.sweep_calibrations(str(pathlib.Path(d) / "none")) == (0.0, 0.0), "no sweep, no calibration")
