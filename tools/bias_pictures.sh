#!/usr/bin/env bash
# Where the VSL departs from the path tracer, pictured (docs/bias.md): for
# each scene, `vsl compare --diff-png` of one default VSL render and of 16
# progressive passes at radius scale 2 (the default) and 1 against the
# sweep's 128x128 reference (build/tradeoff/, made here if missing: a few
# minutes a scene), side by side in docs/images/bias-SCENE.png; prints each
# image's relMSE less the reference's own noise. About 4 minutes with the
# references cached.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh > /dev/null
scenes=${VSL_BIAS_SCENES:-tableau hall cornell-glossy kitchen}
vsl=build/vsl
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in $scenes; do
  ref=build/tradeoff/reference-$s-128-4096.exr
  # Made or read from the cache; its own noise from its two halves, as the sweep subtracts it.
  noise=$(build/vsl-tradeoff "$s" --res 128 --ref-spp 4096 --out build/tradeoff --ref-only 2>&1 |
    awk '/own noise/{print $NF}')
  args=()
  for cfg in "vsl|--method vsl" "p2|--method vsl-progressive --spp 16" "p1|--method vsl-progressive --spp 16 --radius-scale 1"; do
    name=${cfg%%|*} flags=${cfg#*|}
    # shellcheck disable=SC2086
    $vsl render "$s" --res 128x128 --pixel-centres --quiet $flags -o "$tmp/$name.exr"
    e=$($vsl compare "$tmp/$name.exr" "$ref" --diff-png "$tmp/$name-diff.png" --diff-range 0.5 | awk '/^relmse/{print $2}')
    printf '%s %-50s relMSE %.4f\n' "$s" "$flags" "$(awk -v e="$e" -v n="$noise" 'BEGIN{print e - n}')"
    case $name in
      vsl) title="VSL, one render" ;;
      p2) title="16 progressive passes" ;;
      p1) title="16 passes, radius scale 1" ;;
    esac
    args+=("$title: $(awk -v e="$e" -v n="$noise" 'BEGIN{printf "%.4f", e - n}')" "$tmp/$name-diff.png")
  done
  # The scene itself: the reference is an EXR, so a shorter path-traced render's PNG.
  $vsl render "$s" --res 128x128 --pixel-centres --method pt --spp 1024 --quiet -o "$tmp/pt.exr"
  /usr/bin/python3 tools/side_by_side.py "docs/images/bias-$s.png" "$s (path tracer, 1024 passes)" "$tmp/pt.png" \
    "${args[@]}" > /dev/null
  echo "wrote docs/images/bias-$s.png"
done
