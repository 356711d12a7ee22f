#!/usr/bin/env bash
# Regenerates the README's pictures (docs/images/*.png) with the built vsl:
# the default render, and the indirect light alone by VSL, unclamped VPL and
# clamped VPL, from one light set, so the difference is the method alone;
# and the caustics that virtual lights miss (the demonstration scene of
# tools/scenes/caustic.py, against the path tracer; a few minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
vsl=build/vsl
out=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common="cornell-glossy --quiet --res 256x256 --lights 10000"
$vsl render $common -o "$tmp/full.exr" --png "$out/cornell-glossy.png"
for m in vsl vpl vpl-clamped; do
  $vsl render $common --indirect-only --exposure 1 --method $m -o "$tmp/$m.exr" --png "$out/indirect-$m.png"
done
$vsl render gallery --quiet --res 384x384 -o "$tmp/gallery.exr" --png "$out/gallery.png"
python3 tools/make_scenes.py --demos "$tmp" > /dev/null
$vsl render "$tmp/caustic.gltf" --quiet --res 128x128 --exposure 2 --method pt --spp 8192 -o "$tmp/c-pt.exr" --png "$tmp/c-pt.png"
$vsl render "$tmp/caustic.gltf" --quiet --res 128x128 --exposure 2 -o "$tmp/c-vsl.exr" --png "$tmp/c-vsl.png"
/usr/bin/python3 tools/side_by_side.py "$out/caustic.png" "path tracer, 8192 passes" "$tmp/c-pt.png" \
  "VSL (10,000 lights, MRCS)" "$tmp/c-vsl.png" > /dev/null
echo "wrote $out/cornell-glossy.png, $out/indirect-{vsl,vpl,vpl-clamped}.png, $out/gallery.png and $out/caustic.png"
