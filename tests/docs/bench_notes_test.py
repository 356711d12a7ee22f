"""docs/bench.md is tools/plot_bench.py's tables followed by
tools/bench_notes.md. Notes edited in the doc alone are lost the next time
tools/bench_figures.sh regenerates it (93 lines once were)."""
import pathlib
import sys

root = pathlib.Path(sys.argv[1])
doc = (root / "docs" / "bench.md").read_text()
notes = (root / "tools" / "bench_notes.md").read_text()
if not doc.endswith("\n" + notes):
    sys.exit("docs/bench.md: its notes differ from tools/bench_notes.md, from which "
             "tools/bench_figures.sh regenerates them; make the edit in both")
