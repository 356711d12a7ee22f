#!/usr/bin/env bash
# Regenerates the README's pictures (docs/images/*.png) with the built vsl:
# the default render, and the indirect light alone by VSL, unclamped VPL and
# clamped VPL, from one light set, so the difference is the method alone.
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
echo "wrote $out/cornell-glossy.png and $out/indirect-{vsl,vpl,vpl-clamped}.png"
