"""csgeval: exact, OpenSCAD-compatible CSG evaluation (the C++ library's Python module).

    import csgeval, trimesh
    r = csgeval.evaluate("model.csg")          # or a .scad file (csgeval's own interpreter)
    print(r.volume, r.stats["seconds"], [w.text() for w in r.warnings])
    mesh = trimesh.Trimesh(*r)                 # r.vertices (n x 3 float64), r.triangles (m x 3 uint32)
    r = csgeval.evaluate_scad("cube(size);", defines={"size": "3"})
    v, t = csgeval.boolean([(v1, t1), (v2, t2), (v3, t3)], 2)   # inside at least 2 of the 3

A Result's vertices and triangles are read-only NumPy views of its own arrays (no copy).
Errors raise csgeval.Error (a RuntimeError) with .file, .line, .column and .message.
"""
import os

from ._csgeval import Error, Warning, version
from . import _csgeval

__all__ = ["Error", "Result", "Warning", "boolean", "evaluate", "evaluate_csg", "evaluate_scad", "version"]


class Result:
    """An evaluated model: vertices, triangles (3D) or outlines (2D), warnings, stats.

    Iterating gives (vertices, triangles), so trimesh.Trimesh(*result) works."""

    def __init__(self, native):
        self._native = native

    dimension = property(lambda self: self._native.dimension, doc="0 nothing, 2 polygons, 3 a mesh")
    vertices = property(lambda self: self._native.vertices)
    triangles = property(lambda self: self._native.triangles)
    outlines = property(lambda self: self._native.outlines, doc="[(vertices n x 2, positive)] of a 2D result")
    warnings = property(lambda self: self._native.warnings)
    stats = property(lambda self: self._native.stats)
    sources = property(lambda self: self._native.sources, doc="per triangle (node, line, column, rgba) with provenance=True")
    volume = property(lambda self: self._native.volume)
    area = property(lambda self: self._native.area)

    def __iter__(self):
        return iter((self.vertices, self.triangles))

    def write(self, file, format=""):
        """Writes the result (format by OpenSCAD's name: stl, binstl, off, obj, amf, 3mf, svg, dxf; "" by extension)."""
        self._native.write(os.fspath(file), format)

    def encode(self, format):
        """The bytes write() would write."""
        return self._native.encode(format)


def _options(snap_to_grid=True, threads=0, strict=False, range_check=False, provenance=False, frontend="native",
             openscad="", defines=None):
    if frontend not in ("native", "openscad"):
        raise ValueError(f"frontend is 'native' or 'openscad', not {frontend!r}")
    return dict(snap_to_grid=snap_to_grid, threads=threads, strict=strict, range_check=range_check,
                provenance=provenance, through_openscad=frontend == "openscad", openscad=openscad,
                defines={k: str(v) for k, v in (defines or {}).items()})


def evaluate(file, **options):
    """Evaluates a .csg or .scad file (by its extension). Options: snap_to_grid, threads, strict,
    range_check, provenance; for .scad defines (name -> OpenSCAD expression) and frontend ("native":
    csgeval's interpreter; "openscad": converted by openscad, the program `openscad`)."""
    return Result(_csgeval.evaluate_file(os.fspath(file), **_options(**options)))


def evaluate_csg(text, name="<text>", folder=".", **options):
    """Evaluates .csg text; imports are relative to `folder`, messages name the model `name`."""
    return Result(_csgeval.evaluate_text(text, False, name, os.fspath(folder), **_options(**options)))


def evaluate_scad(text, name="<text>", folder=".", defines=None, **options):
    """Evaluates .scad text; defines: {"size": 3, "label": '"a"'} as -D size=3; its relative files are in `folder`."""
    return Result(_csgeval.evaluate_text(text, True, name, os.fspath(folder), **_options(defines=defines, **options)))


def boolean(meshes, op="union", threads=0):
    """The boolean of any number of closed meshes in one exact pass: meshes are (vertices, triangles)
    pairs (or Results, or objects with .vertices and .faces such as trimesh's); op is "union",
    "intersection", "difference", an int k (inside at least k of them) or a predicate on the tuple of
    winding numbers. Returns (vertices, triangles)."""
    import numpy as np

    def pair(m):
        if hasattr(m, "faces") and hasattr(m, "vertices"):
            m = (m.vertices, m.faces)
        v, t = m
        return (np.ascontiguousarray(v, dtype=np.float64), np.ascontiguousarray(t, dtype=np.uint32))

    return _csgeval.boolean([pair(m) for m in meshes], op, threads)
