"""The Python module (python/csgeval) on a corpus model, its booleans and its errors.

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at the built package, CSGEVAL at the
csgeval program and CSGEVAL_CORPUS_DIR at the corpus."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import csgeval

CORPUS = os.environ.get("CSGEVAL_CORPUS_DIR", "")
MODEL = os.path.join(CORPUS, "Basic", "cube_cone_1.csg")


def box(x0, size=2.0):
    """An outward-oriented box [x0, x0 + size] x [0, size]^2."""
    v = np.array([[x0 + size * (i & 1), size * ((i >> 1) & 1), size * ((i >> 2) & 1)] for i in range(8)])
    t = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return v, t


def volume(v, t):
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def test_corpus_model_volume_matches_the_cli():
    if not os.path.exists(MODEL):
        pytest.skip(f"the corpus is not at {CORPUS!r}")
    r = csgeval.evaluate(MODEL)
    cli = subprocess.run([os.environ["CSGEVAL"], "--stats", "-q", MODEL], capture_output=True, text=True, check=True)
    stats = json.loads(cli.stdout.splitlines()[-1])
    assert r.dimension == 3
    assert r.vertices.shape[1] == 3 and r.triangles.shape[1] == 3
    assert r.volume == pytest.approx(stats["volume"], rel=1e-12)
    assert volume(r.vertices, r.triangles) == pytest.approx(r.volume, rel=1e-12)
    assert r.stats["leaves"] == stats["leaves"] == 2
    assert r.stats["same_operands"] == stats["same_operands"] == 0
    assert r.warnings == []


def test_arrays_are_views_of_the_result():
    r = csgeval.evaluate_csg("cube(size = 2);")
    assert not r.vertices.flags.owndata and not r.vertices.flags.writeable
    assert r.vertices.dtype == np.float64 and r.triangles.dtype == np.uint32
    assert r.volume == 8.0


def test_trimesh_takes_a_result():
    trimesh = pytest.importorskip("trimesh")
    m = trimesh.Trimesh(*csgeval.evaluate_csg("difference() { cube(size = 3); cube(size = 1); }"))
    assert m.is_watertight
    assert m.volume == pytest.approx(26.0)


def test_k_of_n_boolean_of_three_meshes():
    boxes = [box(0), box(1), box(2)]  # x in [0,2], [1,3], [2,4]: [1,3] covered twice
    v, t = csgeval.boolean(boxes, 2)
    assert volume(v, t) == pytest.approx(8.0, rel=1e-15)
    assert volume(*csgeval.boolean(boxes, "union")) == pytest.approx(16.0, rel=1e-15)
    assert volume(*csgeval.boolean(boxes, "difference")) == pytest.approx(4.0, rel=1e-15)
    assert len(csgeval.boolean(boxes, "intersection")[1]) == 0
    odd = csgeval.boolean(boxes, lambda w: sum(1 for x in w if x != 0) % 2 == 1)
    assert volume(*odd) == pytest.approx(8.0, rel=1e-15)


def test_boolean_of_an_open_mesh_raises():
    v, t = box(0)
    with pytest.raises(csgeval.Error, match="not closed"):
        csgeval.boolean([(v, t[:-1])], "union")


def test_errors_carry_their_position():
    with pytest.raises(csgeval.Error) as e:
        csgeval.evaluate_csg("cube(size = 1);\n  sphere(r = );", name="bad.csg")
    assert (e.value.file, e.value.line) == ("bad.csg", 2)
    assert e.value.column > 0
    assert str(e.value).startswith("bad.csg:2:")


def test_warnings_have_positions():
    r = csgeval.evaluate_csg('union() {\n  cube(size = 1);\n  import(file = "missing.stl");\n}')
    assert [(w.kind, w.line) for w in r.warnings] == [("warning", 3)]


def test_scad_with_defines():
    r = csgeval.evaluate_scad("size = 1;\ncube(size);\necho(nothing);", defines={"size": 3})
    assert r.volume == 27.0
    assert [(w.kind, w.line) for w in r.warnings if w.kind == "warning"] == [("warning", 3)]
    with pytest.raises(csgeval.Error):
        csgeval.evaluate_scad("echo(nothing);\ncube(1);", strict=True)


def test_scad_through_openscad():
    if not shutil.which("openscad"):
        pytest.skip("openscad is not on PATH")
    assert csgeval.evaluate_scad("cube(size);", defines={"size": 3}, frontend="openscad").volume == 27.0


def test_write_and_encode(tmp_path):
    r = csgeval.evaluate_csg("cube(size = 2);")
    r.write(tmp_path / "cube.stl")
    assert (tmp_path / "cube.stl").read_text().startswith("solid")
    assert len(r.encode("binstl")) == 84 + 50 * 12
    with pytest.raises(csgeval.Error):
        r.encode("svg")
