#!/usr/bin/env python3
"""End-to-end test of tools/farm.py on a local two-worker Dask cluster.

  python3 tests/farm/farm_test.py --vsl build/vsl --farm tools/farm.py

Checks that a 2x2-tile VSL frame and a 2-range path-traced frame merge to the
one-machine render, that a frame survives a worker killed mid-part, and that a
failing part leaves the output untouched. Exit 0 = pass.

The workers run with --no-nanny: a worker is then one process whose group
holds it and its vsl child, so killing the group kills both, and the
surviving worker re-runs the lost part. (A nanny shares the worker's process
group, so the group kill would take it too, and killing the worker process
alone would leave its vsl running as an orphan.)
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

VSL_SETTINGS = ["--res", "64x48", "--lights", "2000", "--cols", "100",
                "--rows", "100"]
PT_SETTINGS = ["--method", "pt", "--spp", "8", "--res", "48x36"]
# About 1 s per tile on 2 cores, so the kill lands inside a part.
SLOW_SETTINGS = ["--method", "pt", "--spp", "1024", "--res", "64x48"]
# The weighted mean of two 4-pass means differs from the 8-pass mean by a few
# float32 roundings per pixel (relative error <~1e-6), so relmse <~1e-12; a
# lost or doubled pass of pt noise is orders of magnitude above the bound.
PT_RELMSE_BOUND = 1e-10


class Fail(Exception):
    pass


class Cluster:
    """A scheduler and workers on 127.0.0.1, each in its own process group."""

    def __init__(self, tmp):
        self.tmp, self.procs = tmp, []
        self.file = os.path.join(tmp, "scheduler.json")

    def spawn(self, name, argv):
        log = open(os.path.join(self.tmp, name + ".log"), "w")
        p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                             cwd=self.tmp, start_new_session=True)
        self.procs.append((name, p))
        return p

    def start(self, workers):
        self.spawn("scheduler", ["dask-scheduler", "--host", "127.0.0.1",
                                 "--port", "0", "--no-dashboard",
                                 "--scheduler-file", self.file])
        deadline = time.monotonic() + 30
        while not os.path.exists(self.file):
            if time.monotonic() > deadline:
                raise Fail("scheduler wrote no scheduler file in 30 s")
            time.sleep(0.1)
        time.sleep(0.2)  # the JSON may still be being written
        self.workers = [self.add_worker(i) for i in range(workers)]
        self.client().wait_for_workers(workers, timeout=30)

    def add_worker(self, i):
        return self.spawn(f"worker{i}", [
            "dask-worker", "--scheduler-file", self.file, "--nthreads", "1",
            "--no-nanny", "--no-dashboard", "--host", "127.0.0.1",
            "--local-directory", os.path.join(self.tmp, "dask")])

    def client(self):
        if not hasattr(self, "_client"):
            import logging
            from distributed import Client
            logging.getLogger("distributed").setLevel(logging.ERROR)
            self._client = Client(self.address(), timeout=30)
        return self._client

    def address(self):
        with open(self.file) as f:
            return json.load(f)["address"]

    def worker_count(self):
        return len(self.client().scheduler_info()["workers"])

    def stop(self):
        if hasattr(self, "_client"):
            self._client.close()
        for _, p in self.procs:
            kill_group(p, signal.SIGTERM)
        deadline = time.monotonic() + 5
        for _, p in self.procs:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                kill_group(p, signal.SIGKILL)
                p.wait()

    def logs(self):
        for name, _ in self.procs:
            with open(os.path.join(self.tmp, name + ".log")) as f:
                tail = f.read().splitlines()[-5:]
            print(f"--- {name} log (tail)\n" + "\n".join(tail))


def kill_group(p, sig):
    try:
        os.killpg(p.pid, sig)
    except ProcessLookupError:
        pass


def children(pid):
    """Child pids, from /proc (no procps on a bare Debian)."""
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                stat = f.read()
        except OSError:
            continue  # gone meanwhile
        # "pid (comm) state ppid ...": comm may hold spaces and parentheses.
        if int(stat[stat.rindex(")") + 2:].split()[1]) == pid:
            out.append(int(d))
    return out


def render(vsl, out, settings):
    r = subprocess.run([vsl, "render", "cornell-glossy", *settings, "--quiet",
                        "-o", out], capture_output=True, text=True)
    if r.returncode != 0:
        raise Fail(f"vsl render failed: {r.stderr.strip()}")


def farm_argv(ctx, out, flags, settings, where=None):
    where = where or ["--scheduler-file", ctx.cluster.file]
    return [sys.executable, ctx.farm, *where, "cornell-glossy", "-o", out,
            "--vsl", ctx.vsl, *flags, "--", *settings]


def farm(ctx, out, flags, settings, where=None):
    r = subprocess.run(farm_argv(ctx, out, flags, settings, where),
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise Fail(f"farm.py failed ({r.returncode}): {r.stderr.strip()}")
    return r.stderr


def compare(vsl, image, ref):
    j = image + ".json"
    r = subprocess.run([vsl, "compare", image, ref, "--json", j],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise Fail(f"vsl compare failed: {r.stderr.strip()}")
    with open(j) as f:
        return json.load(f)


def timed(label, fn):
    t = time.monotonic()
    result = fn()
    print(f"  {label}: {time.monotonic() - t:.2f} s")
    return result


def test_tiles(ctx):
    print("VSL, 2x2 tiles vs one render:")
    ref, out = ctx.path("vsl_ref.exr"), ctx.path("vsl_farm.exr")
    timed("one-machine render", lambda: render(ctx.vsl, ref, VSL_SETTINGS))
    timed("farm, 4 parts", lambda: farm(ctx, out, ["--tiles", "2x2"], VSL_SETTINGS))
    m = compare(ctx.vsl, out, ref)
    print(f"  rmse {m['rmse']!r}  relmse {m['relmse']!r}")
    if m["rmse"] != 0.0:
        raise Fail(f"tiled VSL image differs from the one render (rmse {m['rmse']})")


def test_passes(ctx):
    print("pt, pass ranges vs one render (scheduler given by address):")
    ref = ctx.path("pt_ref.exr")
    timed("one-machine render", lambda: render(ctx.vsl, ref, PT_SETTINGS))
    address = [ctx.cluster.address()]
    for flags in (["--passes", "2"], ["--tiles", "2x1", "--passes", "2"]):
        out = ctx.path("pt_farm.exr")
        timed(f"farm {' '.join(flags)}",
              lambda: farm(ctx, out, flags, PT_SETTINGS, address))
        m = compare(ctx.vsl, out, ref)
        print(f"  rmse {m['rmse']!r}  relmse {m['relmse']!r}  "
              f"(bound {PT_RELMSE_BOUND})")
        if not m["relmse"] < PT_RELMSE_BOUND:
            raise Fail(f"farm {' '.join(flags)}: pt image relmse "
                       f"{m['relmse']} >= {PT_RELMSE_BOUND}")


def test_killed_worker(ctx):
    print("pt, 2x2 tiles, one worker killed mid-part:")
    ref, out = ctx.path("slow_ref.exr"), ctx.path("slow_farm.exr")
    timed("one-machine render", lambda: render(ctx.vsl, ref, SLOW_SETTINGS))
    with open(ctx.path("slow_farm.err"), "w+") as err:
        rc = kill_during_farm(ctx, out, err)
        err.seek(0)
        stderr = err.read()
    print("\n".join("    | " + line for line in stderr.splitlines()))
    if rc != 0:
        raise Fail(f"farm.py failed after the kill ({rc}): {stderr.strip()}")
    workers = ctx.cluster.worker_count()
    print(f"  workers left on the scheduler: {workers}")
    if workers != 1 or " left" not in stderr:
        raise Fail(f"scheduler did not see the lost worker "
                   f"({workers} workers; farm said: {stderr.strip()})")
    m = compare(ctx.vsl, out, ref)
    print(f"  rmse {m['rmse']!r}")
    if m["rmse"] != 0.0:
        raise Fail(f"image after the kill differs (rmse {m['rmse']})")
    # Back to two workers for anything after this.
    ctx.cluster.workers.append(ctx.cluster.add_worker(len(ctx.cluster.workers)))
    ctx.cluster.client().wait_for_workers(2, timeout=30)


def kill_during_farm(ctx, out, err):
    """Runs the farm; SIGKILLs the first worker seen running vsl; farm's rc."""
    t = time.monotonic()
    p = subprocess.Popen(farm_argv(ctx, out, ["--tiles", "2x2"], SLOW_SETTINGS),
                         stdout=subprocess.DEVNULL, stderr=err)
    try:
        victim = None
        while victim is None:
            if p.poll() is not None or time.monotonic() - t > 30:
                raise Fail("no worker started a vsl part before the farm ended")
            busy = [w for w in ctx.cluster.workers if children(w.pid)]
            if busy:
                time.sleep(0.3)  # well inside the part, not at its start
                victim = next((w for w in busy if children(w.pid)), None)
            time.sleep(0.05)
        print(f"  killed worker pid {victim.pid} and its running vsl "
              f"{time.monotonic() - t:.2f} s in")
        kill_group(victim, signal.SIGKILL)
        victim.wait()
        rc = p.wait(60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    print(f"  farm with the kill: {time.monotonic() - t:.2f} s")
    return rc


def test_failure_keeps_output(ctx):
    print("a failing part leaves the output as it was:")
    out = ctx.path("kept.exr")
    with open(out, "wb") as f:
        f.write(b"old")
    r = subprocess.run(farm_argv(ctx, out, ["--tiles", "2x1", "--retries", "1"],
                                 ["--method", "no-such-method"]),
                       capture_output=True, text=True)
    lines = r.stderr.strip().splitlines()
    print(f"  rc {r.returncode}: {lines[-1] if lines else ''}")
    if r.returncode != 1 or not lines or not lines[-1].startswith("farm: error:"):
        raise Fail(f"expected exit 1 and 'farm: error:', got {r.returncode}: {r.stderr}")
    if "Traceback" in r.stderr:
        raise Fail("farm.py printed a traceback")
    with open(out, "rb") as f:
        if f.read() != b"old":
            raise Fail("a failed farm run changed the output file")


class Context:
    def __init__(self, vsl, farm, tmp):
        self.vsl, self.farm, self.tmp = vsl, farm, tmp
        self.cluster = Cluster(tmp)

    def path(self, name):
        return os.path.join(self.tmp, name)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vsl", default="build/vsl")
    p.add_argument("--farm", default="tools/farm.py")
    a = p.parse_args()
    vsl, farm_py = os.path.abspath(a.vsl), os.path.abspath(a.farm)
    for f in (vsl, farm_py):
        if not os.path.exists(f):
            print(f"farm_test: FAIL: {f} not found")
            return 1
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="vsl-farm-test-") as tmp:
        # Workers', farm's and vsl's temp files (and a killed part's
        # leftovers) all land here, and go with it.
        os.environ["TMPDIR"] = tmp
        ctx = Context(vsl, farm_py, tmp)
        try:
            timed("cluster start (scheduler + 2 workers)", lambda: ctx.cluster.start(2))
            for test in (test_tiles, test_passes, test_killed_worker,
                         test_failure_keeps_output):
                test(ctx)
        except Exception as e:
            ctx.cluster.logs()
            print(f"farm_test: FAIL: {e if isinstance(e, Fail) else repr(e)}")
            return 1
        finally:
            ctx.cluster.stop()
    print(f"farm_test: PASS ({time.monotonic() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
