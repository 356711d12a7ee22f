#!/usr/bin/env python3
"""Writes the shipped scenes as single-file glTF 2.0 assets.

    python3 tools/make_scenes.py [outdir]      (default: the repository's assets/)
    python3 tools/make_scenes.py --demos DIR   the figures' demonstration scenes

cornell and cornell-glossy are the published Cornell box (tools/scenes/cornell.py);
tableau, hall, furnace, kitchen and gallery are procedural (tools/scenes/*.py). assets/README.md
says what each one tests.

The output is deterministic (the committed assets are checked against it by
tests/assets/regenerate_test.cpp): insertion-ordered JSON, floats rounded to
6 significant digits before they are packed or printed. Every scene checks its
own windings (glTF front faces are counter-clockwise) before it is written.
"""

import os
import sys

sys.dont_write_bytecode = True  # the regeneration test runs this from the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from scenes import caustic, cornell, courtyard, furnace, gallery, hall, kitchen, sphere_room, tableau  # noqa: E402

SCENES = [
    ("cornell.gltf", cornell.cornell),
    ("cornell-glossy.gltf", cornell.cornell_glossy),
    ("tableau.gltf", tableau.scene),
    ("hall.gltf", hall.scene),
    ("furnace.gltf", furnace.scene),
    ("kitchen.gltf", kitchen.scene),
    ("gallery.gltf", gallery.scene),
]
# Demonstrations for the docs' figures, not built-ins: --demos DIR writes them.
DEMOS = [("caustic.gltf", caustic.scene), ("courtyard.gltf", courtyard.scene), ("sphere_room.gltf", sphere_room.scene)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    args = sys.argv[1:]
    scenes = SCENES
    if args[:1] == ["--demos"]:
        scenes, args = DEMOS, args[1:]
        if not args:
            sys.exit("make_scenes.py: --demos needs an output directory")
    outdir = args[0] if args else os.path.join(here, "..", "assets")
    os.makedirs(outdir, exist_ok=True)
    for name, build in scenes:
        text = build()
        path = os.path.join(outdir, name)
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        print(f"wrote {os.path.normpath(path)}")


if __name__ == "__main__":
    main()
