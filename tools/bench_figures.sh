#!/usr/bin/env bash
# Regenerates docs/bench.md, docs/images/bench-scaling.png and
# docs/images/bench-scale.png: the scaling cases of `vsl bench` (cost
# against lights, pixels and samples), the column pass's two forms, shadow
# maps, rows, and shadow maps against triangle count, three repetitions each
# (medians), then the plots and tables.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
mkdir -p build/bench
build/vsl bench --filter '^(calibration|scaling|shadow_maps|rows|scale)/|pass:' --repetitions 3 --json build/bench/bench.json
/usr/bin/python3 tools/plot_bench.py build/bench/bench.json --out docs/images --doc docs/bench.md
