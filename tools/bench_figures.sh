#!/usr/bin/env bash
# Regenerates docs/bench.md and docs/images/bench-scaling.png: the scaling
# cases of `vsl bench` (cost against lights, pixels and samples), shadow maps
# and rows, three repetitions each (medians), then the plot and tables.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
mkdir -p build/bench
build/vsl bench --filter '^(calibration|scaling|shadow_maps|rows)/' --repetitions 3 --json build/bench/bench.json
/usr/bin/python3 tools/plot_bench.py build/bench/bench.json --out docs/images --doc docs/bench.md
