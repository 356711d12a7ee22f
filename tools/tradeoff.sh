#!/usr/bin/env bash
# Regenerates the speed/accuracy sweep of the README: every method's error
# against time on the shipped scenes, against cached path-traced references
# (build/tradeoff/reference-*.exr; delete them to recompute), then the plot
# and tables in docs/ (docs/images/tradeoff-*.png, docs/tradeoff.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
scenes=${VSL_TRADEOFF_SCENES:-cornell-glossy tableau hall}
for s in $scenes; do
  build/vsl-tradeoff "$s" --res 128 --ref-spp 4096 --out build/tradeoff
done
/usr/bin/python3 tools/plot_tradeoff.py build/tradeoff/tradeoff-*.csv --out docs/images --table docs/tradeoff.md
