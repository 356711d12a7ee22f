#!/usr/bin/env bash
# Regenerates the speed/accuracy sweep of the README: every method's error
# against time on the shipped scenes, against cached path-traced references
# (build/tradeoff/reference-*.exr; delete them to recompute), then the plot
# and tables in docs/ (docs/images/tradeoff-*.png, docs/tradeoff.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
# VSL_TRADEOFF_SCENES and VSL_TRADEOFF_RES choose others (the README's
# figures: the defaults; `VSL_TRADEOFF_SCENES="kitchen hall tableau"
# VSL_TRADEOFF_RES=512` the equal-time table), VSL_TRADEOFF_SET full or
# lean the configurations; references are cached per scene and resolution.
scenes=${VSL_TRADEOFF_SCENES:-cornell-glossy tableau hall kitchen gallery cornell}
res=${VSL_TRADEOFF_RES:-128}
out=build/tradeoff images=docs/images table=docs/tradeoff.md set=full seeds=3
if [ "$res" != 128 ]; then
  # Past 128x128 the lean set, two seeds: the full one takes an hour a scene at 512x512.
  out=build/tradeoff-$res images=docs/images/tradeoff-$res table=docs/tradeoff-$res.md set=lean seeds=2
fi
set=${VSL_TRADEOFF_SET:-$set}
for s in $scenes; do
  build/vsl-tradeoff "$s" --res "$res" --ref-spp 4096 --out "$out" --set "$set" --seeds "$seeds"
done
/usr/bin/python3 tools/plot_tradeoff.py "$out"/tradeoff-*.csv --out "$images" --table "$table"
