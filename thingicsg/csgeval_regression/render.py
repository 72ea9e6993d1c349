"""The pictures of report.html, drawn by OpenSCAD itself (`openscad -o x.png`, preview mode, one
camera for the pair), under a private Xvfb display: OpenSCAD 2021.01 draws PNGs through GLX only,
so it needs an X server even with nothing on screen.

- ours.png, reference.png: csgeval's result and OpenSCAD's reference, each import()ed alone, from
  the same eye point (fitted to the union of the two bounding boxes).
- diff.png, for a model that differs: csgeval's faces coloured by their distance to the
  reference's surface (meshdiff --face-distances), and the reference's faces that are far from
  csgeval's surface in translucent blue (the surface only the reference has). A 2D model's diff
  is the symmetric difference of the two SVGs, which OpenSCAD computes (Clipper) in preview.
"""

import math
import os
import shutil
import struct
import subprocess
from array import array

from . import children, judge

SIZE = 320
TIMEOUT = 120.0
# A face within the Hausdorff tolerance of the other surface (DESIGN.md: 1e-5 of the
# reference's diagonal) is where the surfaces agree, drawn translucent so that the surface only
# the reference has shows through (inside csgeval's solid, as a self-intersecting reference's
# inner faces are); beyond it, three opaque bands of distance.
BANDS = [(1e-5, "[0.82, 0.82, 0.82, 0.3]"), (1e-4, "[1.0, 0.85, 0.1]"), (1e-3, "[1.0, 0.5, 0.0]"),
         (math.inf, "[0.85, 0.0, 0.0]")]
ONLY_REFERENCE = "[0.1, 0.35, 1.0, 0.8]"
LEGEND = [("within 1e-5 of the diagonal", "#d1d1d1"), ("to 1e-4", "#ffd91a"), ("to 1e-3", "#ff8000"),
          ("farther", "#d90000"), ("only OpenSCAD's surface", "#5a82ff")]
# Past this many triangles a mesh is not drawn (OpenSCAD takes tens of seconds to import it, and
# a thumbnail shows nothing more) nor its face distances written (80 bytes a triangle).
MAX_TRIANGLES = 2_000_000
VIEW_3D = (0.35, -0.74, 0.57)  # OpenSCAD's default view direction (rotation 55, 0, 25)
VIEW_2D = (0.0, -1e-3, 1.0)  # from above; not exactly, or OpenSCAD's up vector is undefined


def available(openscad):
    return shutil.which(openscad) is not None and shutil.which("Xvfb") is not None


class Display:
    """A private Xvfb server for the duration of a model's pictures (about 0.2 s to start)."""

    def __enter__(self):
        read, write = os.pipe()
        self.proc = children.popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24",
                                    "-nolisten", "tcp"], pass_fds=[write],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        number = b""
        while not number.endswith(b"\n"):
            chunk = os.read(read, 16)
            if not chunk:
                break
            number += chunk
        os.close(read)
        if not number.strip():
            self.proc.kill()
            raise RuntimeError("Xvfb did not start")
        self.env = dict(os.environ, DISPLAY=":" + number.decode().strip())
        return self

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait()


def union_box(*boxes):
    boxes = [b for b in boxes if b]
    return [[min(b[0][i] for b in boxes) for i in range(3)], [max(b[1][i] for b in boxes) for i in range(3)]]


def camera(box, two_d):
    """An eye point looking at the box's centre from OpenSCAD's default direction (from above
    for 2D), far enough that the box's bounding sphere fits OpenSCAD's 22.5 degree field of
    view (with a 5 % margin)."""
    centre = [(box[0][i] + box[1][i]) / 2 for i in range(3)]
    diagonal = math.dist(box[0], box[1]) or 1.0
    direction = VIEW_2D if two_d else VIEW_3D
    length = math.sqrt(sum(d * d for d in direction))
    distance = 0.525 * diagonal / math.sin(math.radians(11.25))
    eye = [centre[i] + distance * direction[i] / length for i in range(3)]
    return "--camera=" + ",".join(f"{x:.9g}" for x in eye + centre)


def draw(scad, png, view, display, openscad):
    """One picture; None when OpenSCAD fails (it can crash on a mesh it cannot import)."""
    src = png.with_suffix(".scad")
    src.write_text(scad)
    try:
        proc = children.run([openscad, "-o", str(png), f"--imgsize={SIZE},{SIZE}", view, str(src)], TIMEOUT,
                            env=display.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None
    if proc.returncode != 0 or not png.exists() or png.stat().st_size == 0:
        return None
    return png.read_bytes()


def svg_polygon(path):
    """An OpenSCAD-style SVG as one polygon() in the model's coordinates: OpenSCAD 2021.01's SVG
    import places a document by its own origin rules, so the pictures do not rely on it."""
    points, paths = [], []
    for outline in judge.svg_paths(path):
        paths.append(list(range(len(points), len(points) + len(outline))))
        points += [(x, -y) for x, y in outline]
    text = ",".join(f"[{x!r},{y!r}]" for x, y in points)
    return f"polygon(points=[{text}], paths={paths})"


def shape(mesh):
    return svg_polygon(mesh) if mesh.suffix.lower() == ".svg" else f"import({quoted(mesh)})"


def quoted(path):
    return '"' + str(path).replace("\\", "\\\\").replace('"', '\\"') + '"'


def read_off(path):
    """The triangles of an OFF file (csgeval writes triangles; larger faces become fans)."""
    words = path.read_text().split()
    if not words or words[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    xyz = [float(w) for w in words[4:4 + 3 * nv]]
    flat, k = array("d"), 4 + 3 * nv
    for _ in range(nf):
        n = int(words[k])
        corners = [int(w) for w in words[k + 1:k + 1 + n]]
        k += 1 + n
        for j in range(1, n - 1):
            for c in (corners[0], corners[j], corners[j + 1]):
                flat.extend(xyz[3 * c:3 * c + 3])
            flat.append(0.0)  # the record's distance slot (see read_face_distances)
    return flat


def importable(mesh, folder):
    """A file OpenSCAD 2021.01 imports as it is: its OFF import goes through CGAL's polyhedron
    builder, which rejects a vertex shared by two cones of faces (solids touching at a point),
    so an OFF result is drawn from a binary STL copy."""
    if mesh is None or mesh.suffix.lower() != ".off":
        return mesh
    records = read_off(mesh)
    copy = folder / (mesh.stem + ".stl")
    write_stl(copy, records, range(len(records) // 10))
    return copy


def read_face_distances(path):
    """meshdiff --face-distances: [(triangles as flat coordinates, distances)] for result, reference."""
    meshes = []
    with open(path, "rb") as f:
        for _ in range(2):
            (count,) = struct.unpack("<Q", f.read(8))
            records = array("d")
            records.fromfile(f, 10 * count)
            meshes.append(records)
    return meshes


def write_stl(path, records, indices):
    """Binary STL of the triangles `indices` of a face distances record array."""
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(indices)))
        for i in indices:
            f.write(struct.pack("<12fH", 0, 0, 0, *records[10 * i:10 * i + 9], 0))


def distance_scene(distances_file, diagonal, folder):
    """The diff picture's scene: OpenSCAD's far faces in blue, csgeval's faces by band, the
    translucent agreeing band last (OpenSCAD draws in this order, depth-tested: what is drawn
    first shows through what is translucent over it)."""
    ours, theirs = read_face_distances(distances_file)
    scene = []
    far = [i for i in range(len(theirs) // 10) if theirs[10 * i + 9] / diagonal > BANDS[0][0]]
    if far:
        write_stl(folder / "reference_only.stl", theirs, far)
        scene.append(f"color({ONLY_REFERENCE}) import({quoted(folder / 'reference_only.stl')});")
    bands = [[] for _ in BANDS]
    for i in range(len(ours) // 10):
        d = ours[10 * i + 9] / diagonal
        bands[next(k for k, (limit, _) in enumerate(BANDS) if d <= limit)].append(i)
    for k in reversed(range(len(BANDS))):
        if bands[k]:
            write_stl(folder / f"band{k}.stl", ours, bands[k])
            scene.append(f"color({BANDS[k][1]}) import({quoted(folder / f'band{k}.stl')});")
    return "\n".join(scene) + "\n"


def pictures(row, ours, reference, boxes, folder, meshdiff, openscad):
    """{"ours": png bytes, "reference": ..., "diff": ...} for the meshes that exist (None for
    one that does not), framed on the union of `boxes` (ours, the reference's); the failures
    in row["image_notes"]."""
    two_d = row.get("ref_status") == "2d" or (ours is not None and ours.suffix == ".svg")
    boxes = [b or (judge.svg_box(m) if m is not None and m.suffix == ".svg" else None)
             for b, m in zip(boxes, (ours, reference))]
    if not any(boxes):
        row["image_notes"] = ["no bounding box to frame the pictures"]
        return {}
    box = union_box(*boxes)
    view = camera(box, two_d)
    out, notes = {}, []
    if ours is not None and (row.get("stats", {}).get("triangles") or 0) > MAX_TRIANGLES:
        notes.append(f"csgeval's result not drawn: {row['stats']['triangles']} triangles")
        ours = None
    with Display() as display:
        for name, mesh in (("ours", importable(ours, folder)), ("reference", reference)):
            if mesh is not None:
                png = draw(shape(mesh) + ";\n", folder / f"{name}.png", view, display, openscad)
                if png is None:
                    notes.append(f"OpenSCAD could not draw {name}")
                else:
                    out[name] = png
        if row.get("status") == "differs" and ours is not None and reference is not None:
            scene = diff_scene(row, ours, reference, boxes[1] or box, two_d, folder, meshdiff)
            if scene is None:
                notes.append("no diff picture (too many triangles, or meshdiff failed)")
            else:
                png = draw(scene, folder / "diff.png", view, display, openscad)
                if png is None:
                    notes.append("OpenSCAD could not draw the diff")
                else:
                    out["diff"] = png
    if notes:
        row["image_notes"] = notes
    return out


def diff_scene(row, ours, reference, reference_box, two_d, folder, meshdiff):
    """The scene of the diff picture, None when it would be too large to compute."""
    if two_d:
        a, b = shape(ours), shape(reference)
        return (f"color({BANDS[-1][1]}) difference() {{ {a}; {b}; }}\n"
                f"color({ONLY_REFERENCE}) difference() {{ {b}; {a}; }}\n")
    triangles = row.get("metrics", {}).get("triangles") or [0, 0]
    if max(triangles) > MAX_TRIANGLES:
        return None
    distances = folder / "faces.bin"
    proc = children.run([meshdiff, "--face-distances", str(distances), str(ours), str(reference)], TIMEOUT,
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if proc.returncode not in (0, 1) or not distances.exists():  # 1: the meshes differ
        return None
    return distance_scene(distances, math.dist(*reference_box) or 1.0, folder)
