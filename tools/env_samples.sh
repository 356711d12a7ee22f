#!/usr/bin/env bash
# How many environment samples direct light needs (issue 13): the courtyard
# demonstration (tools/scenes/courtyard.py, no light of its own) under the
# procedural sun and sky (tools/scenes/sky.py), rendered by direct light with
# --env-samples M for M = 4 .. 4096 (three seeds each, and M = 1024 with 8
# samples per pixel), against a path-traced
# reference of direct light alone (--max-depth 1; cached in build/env-samples).
# Writes docs/env-samples.md and docs/images/env-samples.png. About 3 minutes.
#   bash tools/env_samples.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh > /dev/null
out=build/env-samples
res=${VSL_ENV_RES:-192x144}
ref_spp=${VSL_ENV_REF_SPP:-4096}
mkdir -p "$out"
python3 tools/make_scenes.py --demos "$out" > /dev/null
[ -f "$out/sky.hdr" ] || python3 tools/scenes/sky.py "$out/sky.hdr" 1024 > /dev/null
scene=("$out/courtyard.gltf" --env "$out/sky.hdr" --res "$res" --quiet)
ref="$out/reference-$ref_spp.exr"
if [ ! -f "$ref" ]; then
  echo "reference: path tracer, direct light only, $ref_spp samples per pixel"
  build/vsl render "${scene[@]}" --method pt --max-depth 1 --spp "$ref_spp" -o "$ref" --png "$out/reference.png" \
    --stats "$out/reference.json"
fi
csv="$out/env-samples.csv"
echo "samples,spp,seed,seconds,relmse,luminance_ratio" > "$csv"
# M, spp: one sample per pixel for the sweep; then M = 1024 with 8, to show
# how much of the error floor is the pixel sampling at silhouettes.
runs="4,1 16,1 64,1 256,1 1024,1 4096,1 1024,8"
for run in $runs; do
  m=${run%,*} spp=${run#*,}
  for seed in 1 2 3; do
    base="$out/direct-$m-$spp-$seed"
    build/vsl render "${scene[@]}" --method direct --env-samples "$m" --spp "$spp" --seed "$seed" -o "$base.exr" \
      --png "$base.png" --stats "$base.json"
    build/vsl compare "$base.exr" "$ref" > "$out/compare.txt"
    python3 - "$base.json" "$out/compare.txt" "$m" "$spp" "$seed" >> "$csv" <<'PY'
import json, sys
stats = json.load(open(sys.argv[1]))
metrics = dict(line.split() for line in open(sys.argv[2]) if line.strip())
print(f"{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{stats['seconds']['render']:.4f},{metrics['relmse']},{metrics['luminance_ratio']}")
PY
  done
  echo "M=$m spp=$spp done"
done
/usr/bin/python3 tools/plot_env_samples.py "$csv" --dir "$out" --ref-spp "$ref_spp" --res "$res" \
  --doc docs/env-samples.md --figure docs/images/env-samples.png
