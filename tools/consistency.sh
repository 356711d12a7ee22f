#!/usr/bin/env bash
# Regenerates docs/consistency.md and docs/images/consistency-*.png: on every
# shipped scene, the energy and relMSE of the path tracer, brute-force VPLs,
# brute-force VSLs (with and without the crease normalisation) and the
# default MRCS VSL render against a converged path-traced reference, with an
# image row per scene. References are cached per build in build/consistency/.
#   bash tools/consistency.sh            (VSL_CONSISTENCY_SCENES to choose)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh > /dev/null
out=build/consistency
res=${VSL_CONSISTENCY_RES:-128}
spp=${VSL_CONSISTENCY_REF_SPP:-4096}
scenes=${VSL_CONSISTENCY_SCENES:-cornell cornell-glossy tableau hall kitchen furnace}
for s in $scenes; do
  ev=0
  case $s in kitchen) ev=1.5 ;; furnace) ev=-1 ;; esac
  build/vsl-consistency "$s" --res "$res" --ref-spp "$spp" --exposure "$ev" --out "$out"
done
/usr/bin/python3 tools/plot_consistency.py "$out" --res "$res" --ref-spp "$spp" --doc docs/consistency.md --images docs/images
