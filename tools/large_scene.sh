#!/usr/bin/env bash
# The large-scene figures of the README ("Large scenes"): the sphere room
# (tools/scenes/sphere_room.py, 491k triangles, written to build/demos/) and
# the tableau split to 430k triangles, each rendered at 512x512 with the
# defaults, with full shadow geometry, and as the first round rendered them
# (rows from GPU cube maps, every triangle into every shadow map, the
# compute column pass). Prints seconds per stage and peak memory.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
python3 tools/make_scenes.py --demos build/demos > /dev/null
out=build/large
mkdir -p "$out"
run() {
  local name=$1 scene=$2; shift 2
  /usr/bin/time -f "%M" -o "$out/$name.mem" build/vsl render "$scene" --quiet --stats "$out/$name.json" \
    -o "$out/$name.exr" "$@"
  python3 - "$out/$name.json" "$out/$name.mem" "$name" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
mem = int(open(sys.argv[2]).read().split()[-1]) / 1024
g, h = d["gpu_seconds"], d["host_seconds"]
rows = h.get("rows", g.get("rows", 0.0))
print(f"{sys.argv[3]:32s} {d['counts']['triangles']:7d} tris  total {d['seconds']['total']:6.1f} s  "
      f"rows {rows:5.1f}  shadow maps {g['shadow_maps']:5.1f}  columns {g['columns']:5.1f}  "
      f"{mem:5.0f} MB  shadow triangles/view {d['counts']['shadow_triangles'] / max(d['counts']['shadow_maps'], 1):8.0f}")
PY
}
first_round=(--rows-on gpu --shadow-cull off --shadow-simplify 0 --columns-pass compute --light-cull off)
run sphere_room build/demos/sphere_room.gltf
run sphere_room_full_shadows build/demos/sphere_room.gltf --shadow-simplify 0
run sphere_room_first_round build/demos/sphere_room.gltf "${first_round[@]}"
run tableau_430k tableau --subdivide 400000
run tableau_430k_first_round tableau --subdivide 400000 "${first_round[@]}"
build/vsl compare "$out/sphere_room.exr" "$out/sphere_room_full_shadows.exr" | head -2
