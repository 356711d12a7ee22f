#!/usr/bin/env python3
"""Render one vsl frame on a Dask distributed cluster.

Usage:
  python3 tools/farm.py SCHEDULER SCENE -o OUT.exr [--tiles CxR] [--passes K]
                        [--vsl PATH] [--retries N] [--timeout S]
                        -- [vsl render settings...]
  python3 tools/farm.py --scheduler-file FILE SCENE -o OUT.exr ...

The image is split into a C-by-R grid of crop windows (--tiles) and, for
--method pt or vsl-progressive with --spp N, into K contiguous pass ranges
(--passes). Each part is one Dask task that runs
`vsl render SCENE settings --crop ... --passes A:B --quiet -o TMP` on a worker
and sends the EXR's bytes back, so no shared file system is needed. The parts
are then joined by `vsl merge OUT.exr parts...`, which writes OUT.exr
atomically: a failed run leaves OUT.exr as it was.

A part whose worker dies is run again on another worker (Dask does that by
itself); a part that fails is re-run up to --retries times.

On your own cluster (vsl must be built at the same absolute path on every
worker, the --vsl path; scene files given by path must exist there too):
  dask-scheduler                                      # on one host
  dask-worker tcp://HOST:8786 --nthreads 1            # on each machine
  python3 tools/farm.py tcp://HOST:8786 kitchen -o kitchen.exr --tiles 4x4 \\
      -- --res 1920x1080
--nthreads 1 because one vsl render already uses every core of its machine.
"""

import argparse
import json
import os
import sys
import tempfile
import time
import uuid

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PASS_METHODS = ("pt", "vsl-progressive")
# The farm sets these per part; settings that would clash are refused.
OWNED = ("-o", "--output", "--png", "--crop", "--passes", "--stats",
         "--checkpoint", "--time-limit", "--budget")


class FarmError(Exception):
    pass


def render_part(vsl, argv):
    """Runs on a worker: one vsl render into a private temp dir; EXR bytes."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory(prefix="vsl-farm-") as d:
        out = os.path.join(d, "part.exr")
        try:
            p = subprocess.run([vsl, "render", *argv, "--quiet", "-o", out],
                               stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
        except OSError as e:
            raise RuntimeError(f"cannot run {vsl} on this worker: {e.strerror}")
        if p.returncode != 0:
            lines = p.stderr.strip().splitlines()
            raise RuntimeError(lines[-1] if lines else
                               f"vsl exited with status {p.returncode}")
        with open(out, "rb") as f:
            return f.read()


def option(settings, name, default=None):
    """Last value of `name VALUE` in the settings (vsl's last one wins)."""
    value = default
    for i, s in enumerate(settings):
        if s == name:
            if i + 1 >= len(settings):
                raise FarmError(f"{name} needs a value")
            value = settings[i + 1]
    return value


def parse_grid(text):
    try:
        c, r = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise FarmError(f"bad --tiles '{text}' (want CxR, e.g. 4x4)")
    if c < 1 or r < 1:
        raise FarmError(f"bad --tiles '{text}' (both counts must be >= 1)")
    return c, r


def edges(n, size):
    """Crop fractions for n near-equal pixel spans of `size` pixels.

    vsl takes pixel bound ceil(x * size); writing boundary pixel b as
    x = (b - 0.5) / size puts x * size half a pixel from any integer, so the
    ceil lands on b whatever the float rounding. 0 and 1 stay exact.
    """
    bounds = [round(i * size / n) for i in range(n + 1)]
    return [0.0 if b == 0 else 1.0 if b == size else (b - 0.5) / size
            for b in bounds]


def plan(args, settings):
    """List of (key suffix, extra vsl args) for every part."""
    for s in settings:
        if s.split("=")[0] in OWNED:
            raise FarmError(f"{s} is set by the farm; leave it out")
    res = option(settings, "--res", "512x512")
    try:
        w, h = (int(v) for v in res.lower().split("x"))
    except ValueError:
        raise FarmError(f"bad --res '{res}'")
    cols, rows = parse_grid(args.tiles)
    if cols > w or rows > h:
        raise FarmError(f"--tiles {args.tiles} has more tiles than pixels ({res})")
    ranges = [None]
    if args.passes is not None:
        method = option(settings, "--method", "vsl")
        spp = option(settings, "--spp")
        if method not in PASS_METHODS:
            raise FarmError(f"--passes needs --method pt or vsl-progressive, "
                            f"not {method}")
        if spp is None:
            raise FarmError("--passes needs --spp N in the render settings")
        n = int(spp) if spp.isdigit() else 0
        if not 1 <= args.passes <= n:
            raise FarmError(f"--passes {args.passes} must be 1..{spp} (the --spp)")
        cut = [k * n // args.passes for k in range(args.passes + 1)]
        ranges = list(zip(cut, cut[1:]))
    xs, ys = edges(cols, w), edges(rows, h)
    parts = []
    for j in range(rows):
        for i in range(cols):
            for r in ranges:
                name, extra = f"tile{i}.{j}", []
                if (cols, rows) != (1, 1):
                    extra += ["--crop", f"{xs[i]!r},{xs[i + 1]!r},"
                                        f"{ys[j]!r},{ys[j + 1]!r}"]
                if r is not None:
                    name += f"-passes{r[0]}to{r[1]}"
                    extra += ["--passes", f"{r[0]}:{r[1]}"]
                parts.append((name, extra))
    return parts


def connect(args):
    import logging
    from distributed import Client
    # Dask logs its retries and shutdown chatter (distributed.client has its
    # own level); farm reports for itself.
    for name in ["distributed", *logging.root.manager.loggerDict]:
        if name.startswith("distributed"):
            logging.getLogger(name).setLevel(logging.CRITICAL)
    # Errors logged under other modules' names would reach logging's
    # last-resort stderr handler; a root handler that drops them stops that.
    logging.getLogger().addHandler(logging.NullHandler())
    address = args.scheduler
    if args.scheduler_file:
        # Client(scheduler_file=) waits forever for a missing file.
        try:
            with open(args.scheduler_file) as f:
                address = json.load(f)["address"]
        except (OSError, ValueError, KeyError):
            raise FarmError(f"cannot read scheduler file {args.scheduler_file}")
    try:
        client = Client(address, timeout=args.timeout)
    except (OSError, TimeoutError, ValueError):
        raise FarmError(f"cannot reach scheduler {address} "
                        f"within {args.timeout:g} s")
    try:
        client.wait_for_workers(1, timeout=args.timeout)
    except Exception:
        client.close()
        raise FarmError(f"no worker joined scheduler {address} "
                        f"within {args.timeout:g} s")
    return client


def run(args, settings):
    from distributed import CancelledError, TimeoutError, wait
    parts = plan(args, settings)
    vsl = os.path.abspath(args.vsl)
    if not os.access(vsl, os.X_OK):
        raise FarmError(f"vsl binary not found: {vsl}")
    out = os.path.abspath(args.output)
    if not os.path.isdir(os.path.dirname(out)):
        raise FarmError(f"output directory does not exist: {os.path.dirname(out)}")
    # Workers have other working directories: a scene file needs its full path.
    scene = os.path.abspath(args.scene) if os.path.exists(args.scene) else args.scene
    client = connect(args)
    try:
        workers = set(client.scheduler_info()["workers"])
        log(f"{len(parts)} parts on {len(workers)} workers")
        token = uuid.uuid4().hex[:8]
        futures = {}
        for name, extra in parts:
            f = client.submit(render_part, vsl, [scene, *settings, *extra],
                              key=f"vsl-part-{name}-{token}", pure=False,
                              retries=args.retries)
            futures[f] = name
        start, done, alone = time.monotonic(), 0, None
        with tempfile.TemporaryDirectory(prefix="vsl-farm-") as tmp:
            files, pending = [], set(futures)
            while pending:
                try:
                    finished, pending = wait(pending, timeout=1.0,
                                             return_when="FIRST_COMPLETED")
                except TimeoutError:
                    finished = set()  # nothing new this second
                except CancelledError:
                    raise FarmError("lost the scheduler (parts cancelled)")
                # A dead worker's parts are re-run elsewhere; say so.
                now = set(client.scheduler_info()["workers"])
                for gone in sorted(workers - now):
                    log(f"worker {gone} left; its parts run elsewhere")
                workers = now
                if workers:
                    alone = None
                elif alone is None:
                    alone = time.monotonic()
                elif time.monotonic() - alone > args.timeout:
                    raise FarmError(f"every worker left; none came back "
                                    f"within {args.timeout:g} s")
                for f in finished:
                    if f.status != "finished":
                        client.cancel(list(pending))
                        why = (error_text(f.exception())
                               if f.status == "error" else f.status)
                        raise FarmError(f"part {futures[f]} failed: {why}")
                    path = os.path.join(tmp, futures[f] + ".exr")
                    with open(path, "wb") as fh:
                        fh.write(f.result())
                    files.append(path)
                    f.release()
                    done += 1
                    log(f"{done}/{len(parts)} parts done "
                        f"({time.monotonic() - start:.1f} s)")
            merge(vsl, out, sorted(files))
    finally:
        client.close()
    log(f"wrote {out} ({time.monotonic() - start:.1f} s)")


def merge(vsl, out, files):
    import subprocess
    p = subprocess.run([vsl, "merge", out, *files], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        lines = p.stderr.strip().splitlines()
        raise FarmError("merge failed: " + (lines[-1] if lines else
                                            f"status {p.returncode}"))


def error_text(e):
    text = str(e).strip().splitlines()
    if isinstance(e, RuntimeError) and text:
        return text[0]  # render_part's own message: vsl's error line
    return f"{type(e).__name__}: {text[0]}" if text else type(e).__name__


def log(msg):
    print(f"farm: {msg}", file=sys.stderr, flush=True)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        # One line in the farm's own format, not argparse's usage block.
        print(f"farm: error: {message} (see --help)", file=sys.stderr)
        sys.exit(1)


def parse(argv):
    p = Parser(
        prog="farm.py", description="Render one vsl frame on a Dask cluster "
        "(vsl render settings follow a '--').")
    p.add_argument("scheduler", nargs="?", help="e.g. tcp://127.0.0.1:8786")
    p.add_argument("scene")
    p.add_argument("-o", dest="output", required=True, help="EXR to write")
    p.add_argument("--scheduler-file", help="Dask scheduler file instead of an address")
    p.add_argument("--tiles", default="1x1", help="CxR grid of crop windows")
    p.add_argument("--passes", type=int, help="split --spp passes into K ranges")
    p.add_argument("--vsl", default=os.path.join(REPO, "build", "vsl"),
                   help="vsl binary, same path on every worker")
    p.add_argument("--retries", type=int, default=2,
                   help="re-runs of a failed part (default 2)")
    p.add_argument("--timeout", type=float, default=10.0,
                   help="seconds to wait for the scheduler, and for a worker "
                   "when there is none (default 10)")
    if "--" in argv:
        cut = argv.index("--")
        argv, settings = argv[:cut], argv[cut + 1:]
    else:
        settings = []
    args = p.parse_args(argv)
    if args.scheduler_file and args.scheduler:
        # With a scheduler file the one positional is the scene.
        p.error("give a scheduler address or --scheduler-file, not both")
    if not args.scheduler_file and not args.scheduler:
        p.error("give a scheduler address or --scheduler-file")
    if args.retries < 0 or args.timeout <= 0:
        p.error("--retries must be >= 0 and --timeout > 0")
    return args, settings


def main(argv):
    args, settings = parse(argv)
    try:
        run(args, settings)
    except (FarmError, OSError) as e:
        print(f"farm: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("farm: error: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
