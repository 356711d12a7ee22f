#!/usr/bin/env bash
# Regenerates the speed/accuracy sweep of the README: every method's error
# against time on the shipped scenes, against cached path-traced references
# (build/tradeoff/reference-*.exr; delete them to recompute), then the plot
# and tables in docs/ (docs/images/tradeoff-*.png, docs/tradeoff.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
# VSL_TRADEOFF_SCENES and VSL_TRADEOFF_RES choose others (the README's
# figures: the defaults); references are cached per scene and resolution.
scenes=${VSL_TRADEOFF_SCENES:-cornell-glossy tableau hall}
res=${VSL_TRADEOFF_RES:-128}
out=build/tradeoff images=docs/images table=docs/tradeoff.md
if [ "$res" != 128 ]; then
  out=build/tradeoff-$res images=docs/images/tradeoff-$res table=docs/tradeoff-$res.md
fi
for s in $scenes; do
  build/vsl-tradeoff "$s" --res "$res" --ref-spp 4096 --out "$out"
done
/usr/bin/python3 tools/plot_tradeoff.py "$out"/tradeoff-*.csv --out "$images" --table "$table"
