"""Helpers of tools/make_scenes.py: glTF writing, meshes and the scenes (stdlib only)."""
