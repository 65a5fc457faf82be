#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer targets into tests/fuzz/corpus/<target>/ (committed;
re-run after changing a format). Small valid files of every reader's variants (the same cases
as tests/io and the docs/formats.md examples) plus a few near-misses, so fuzzing starts deep
inside the parsers. Deterministic: same bytes every run."""
import base64, json, os, random, struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")

CUBE_V = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
CUBE_F = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
          (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def off(V, F, header="OFF"):
    s = "%s\n%d %d 0\n" % (header, len(V), len(F))
    s += "".join("%g %g %g\n" % v for v in V)
    s += "".join("3 %d %d %d\n" % f for f in F)
    return s


def seeds_off():
    put("off", "cube.off", off(CUBE_V, CUBE_F))
    put("off", "tet_comments.off", "# a comment\nOFF\n# another\n4 4 6\n" +
        "".join("%g %g %g\n" % v for v in TET_V) + "".join("3 %d %d %d\n" % f for f in TET_F))
    put("off", "coff.off", "COFF 4 4 0\n" + "".join("%g %g %g 255 0 0 255\n" % v for v in TET_V) +
        "".join("3 %d %d %d 1 2 3\n" % f for f in TET_F))
    put("off", "quads.off", "OFF\n8 6 0\n" + "".join("%g %g %g\n" % v for v in CUBE_V) +
        "4 0 1 3 2\n4 4 6 7 5\n4 0 4 5 1\n4 2 3 7 6\n4 0 2 6 4\n4 1 5 7 3\n")
    put("off", "nan.off", off([(0, 0, 0), (1, 0, 0), (float("nan"), 1, 0), (0, 0, 1)], TET_F))
    put("off", "index.off", off(TET_V, TET_F[:3] + [(1, 2, 9)]))


def seeds_obj():
    s = "# obj\no cube\n" + "".join("v %g %g %g\n" % v for v in CUBE_V)
    s += "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
    for i, f in enumerate(CUBE_F):
        if i % 3 == 0:
            s += "f %d %d %d\n" % tuple(x + 1 for x in f)
        elif i % 3 == 1:
            s += "f %d/1 %d/2 %d/3\n" % tuple(x + 1 for x in f)
        else:
            s += "f %d/1/1 %d//1 %d/3/1\n" % tuple(x + 1 for x in f)
    put("obj", "cube.obj", s)
    s = "".join("v %g %g %g\n" % v for v in TET_V) + "g tet\nusemtl m\ns off\nf -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\n"
    put("obj", "tet_relative.obj", s)
    put("obj", "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")


def stl_binary(V, F):
    b = b"binary stl".ljust(80, b" ") + struct.pack("<I", len(F))
    for f in F:
        b += struct.pack("<3f", 0, 0, 0)
        for i in f:
            b += struct.pack("<3f", *V[i])
        b += b"\0\0"
    return b


def seeds_stl():
    s = "solid tet\n"
    for f in TET_F:
        s += " facet normal 0 0 0\n  outer loop\n"
        s += "".join("   vertex %g %g %g\n" % TET_V[i] for i in f)
        s += "  endloop\n endfacet\n"
    s += "endsolid tet\n"
    put("stl", "tet_ascii.stl", s)
    put("stl", "cube_binary.stl", stl_binary(CUBE_V, CUBE_F))
    b = stl_binary(TET_V, TET_F)
    put("stl", "solid_header_binary.stl", b"solid" + b[5:])
    put("stl", "truncated.stl", b[:84 + 50 + 20])


def ply_header(fmt, nv, nf, extra_vertex="", face="property list uchar int vertex_indices\n"):
    return ("ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\n%selement face %d\n%send_header\n" % (fmt, nv, extra_vertex, nf, face))


def seeds_ply():
    s = ply_header("ascii", 4, 4, "property uchar red\n")
    s += "".join("%g %g %g 200\n" % v for v in TET_V) + "".join("3 %d %d %d\n" % f for f in TET_F)
    put("ply", "tet_ascii.ply", s)
    for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        h = ply_header(fmt, 8, 12, "property double nx\n").encode()
        for v in CUBE_V:
            h += struct.pack(e + "3fd", *v, 0.5)
        for f in CUBE_F:
            h += struct.pack(e + "B3i", 3, *f)
        put("ply", "cube_%s.ply" % fmt, h)
    h = ply_header("binary_little_endian", 4, 1, "", "property list uint short vertex_index\n"
                   ).replace("end_header", "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header").encode()
    for v in TET_V:
        h += struct.pack("<3f", *v)
    h += struct.pack("<I3h", 3, 0, 1, 2) + struct.pack("<2i", 0, 1)
    put("ply", "ushort_list_edges.ply", h)


def gltf_doc(V, F, with_node_matrix=False):
    pos = b"".join(struct.pack("<3f", *v) for v in V)
    idx = b"".join(struct.pack("<3H", *f) for f in F)
    buf = pos + idx
    node = {"mesh": 0}
    if with_node_matrix:
        node = {"children": [1], "matrix": [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1]}
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [node] + ([{"mesh": 0, "translation": [1, 2, 3]}] if with_node_matrix else []),
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(V), "type": "VEC3",
             "min": [min(v[i] for v in V) for i in range(3)], "max": [max(v[i] for v in V) for i in range(3)]},
            {"bufferView": 1, "componentType": 5123, "count": 3 * len(F), "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
        "buffers": [{"byteLength": len(buf)}],
    }
    return doc, buf


def seeds_gltf():
    doc, buf = gltf_doc(CUBE_V, CUBE_F)
    d = json.loads(json.dumps(doc))
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(buf).decode()
    put("gltf", "cube_embedded.gltf", json.dumps(d))
    doc, buf = gltf_doc(TET_V, TET_F, with_node_matrix=True)
    js = json.dumps(doc).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    buf += b"\0" * ((4 - len(buf) % 4) % 4)
    glb = struct.pack("<I", len(js)) + b"JSON" + js + struct.pack("<I", len(buf)) + b"BIN\0" + buf
    glb = b"glTF" + struct.pack("<II", 2, 12 + len(glb)) + glb
    put("gltf", "tet_nodes.glb", glb)
    put("gltf", "truncated.glb", glb[: len(glb) // 2])
    # External URIs against the fuzzer's scratch folder (mesh_reader_fuzzer.cpp): a.bin is one
    # triangle (42 bytes); the others must be refused (folder, links out, devices, sizes).
    doc, _ = gltf_doc([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)])
    for name, uri, length in [("ext_ok", "a.bin", 42), ("ext_space", "a+b.bin", 42),
                              ("ext_inlink", "inlink/a.bin", 42), ("ext_sub", "sub/../a.bin", 42),
                              ("ext_folder", "data", 42), ("ext_nul", "data%%%%%%:x", 42),
                              ("ext_host", "host", 42), ("ext_outdir", "outdir/hostname", 42),
                              ("ext_up", "up/etc/hostname", 42),
                              ("ext_dotdot", "../../../../../../etc/hostname", 42),
                              ("ext_abs", "/etc/hostname", 42), ("ext_zero", "zero", 42),
                              ("ext_urandom", "urandom", 42), ("ext_huge", "a.bin", 2 ** 62),
                              ("ext_short", "a.bin", 41)]:
        d = json.loads(json.dumps(doc))
        d["buffers"][0].update({"uri": uri, "byteLength": length})
        put("gltf", name + ".gltf", json.dumps(d))


def seeds_ssv_json():
    f = {"format": "ssv-approximation", "version": 1,
         "source": {"path": "m.off", "triangles": 4, "vertices": 4},
         "ssvs": [{"type": "point", "radius": 0.1, "points": [[0, 0, 0]]},
                  {"type": "line", "radius": 0.05, "points": [[0, 0, 0], [1, 0, 0]]},
                  {"type": "rectangle", "radius": 0.02, "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}],
         "triangle_region": [0, 1, 2, 2],
         "error": {"epsilon": 0.004, "epsilon1": 0.003, "epsilon2": 0.005, "hausdorff": 0.03,
                   "bbox_diagonal": 1.6, "iou": 0.83},
         "stats": {"method": "medial", "ssvs": 3},
         "medial_axis": {"points": [[0, 0, 0], [0.5, 0, 0]], "radius": [0.1, 0.2], "region": [0, 1]}}
    put("ssv_json", "three_kinds.ssv.json", json.dumps(f))
    u = json.loads(json.dumps(f))  # with the union error keys
    u["error"].update({"union_epsilon": 0.006, "union_mesh_to_ssv": 0.005,
                       "union_ssv_to_mesh": 0.007, "union_hausdorff": 0.03})
    u["stats"] = {"method": "auto", "decomposition": "slabs", "ssvs": 3}
    put("ssv_json", "union_error.ssv.json", json.dumps(u))
    g = dict(f)
    del g["medial_axis"]
    g["ssvs"] = g["ssvs"][:1]
    g["triangle_region"] = [0, 0, 0, 0]
    put("ssv_json", "one_point.ssv.json", json.dumps(g, indent=2))
    h = json.loads(json.dumps(f))
    h["ssvs"][2]["points"] = [[0, 0, 0], [1, 0, 0], [1, 1, 0]]  # not perpendicular
    put("ssv_json", "bad_rect.ssv.json", json.dumps(h))


def seeds_edit_script():
    cam = {"eye": [8, 0, 0], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "aspect": 1.6,
           "near": 0.1, "far": 50}
    put("edit_script", "cut_merge.json", json.dumps([
        {"op": "cut", "camera": cam, "stroke": [[0.0, -0.8], [0.0, 0.8]]},
        {"op": "merge", "camera": cam, "stroke": [[-0.1, 0.0], [0.0, 0.01], [0.1, 0.0]]}]))
    put("edit_script", "grow.json", json.dumps([
        {"op": "cut", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "stroke": [[-0.2, 0.5], [0.3, -0.4]]},
        {"op": "grow", "level": "balanced", "max_ssvs": 4, "grid": 32}]))
    put("edit_script", "empty.json", "[]")
    # Regression (fuzz_edit_script): a merge stroke to y = 1.1e16 NDC asked for 2e18 samples.
    put("edit_script", "merge_far_stroke.json", json.dumps([
        {"op": "merge", "camera": cam, "stroke": [[-0.1, 11111111111111111], [1.1, 0.0]]}]))


def seeds_scene_file():
    put("scene_file", "readme.json", json.dumps({
        "name": "my_scene", "ground": True, "stack": False,
        "walls": [{"half_extents": [3, 0.25, 2], "position": [0, 3.25, 2], "rotation": [0, 0, 0, 1]}],
        "bodies": [{"name": "b0", "mesh": "torus", "position": [0, 0, 0.3]},
                   {"mesh": "../data/meshes/bunny00.off", "size": 1.0, "density": 1000,
                    "position": [0, 0, 2], "rotation": [0, 0, 0, 1], "max_ssvs": 12, "method": "medial"}]}))
    put("scene_file", "stack.json", json.dumps({"stack": True, "bodies": [
        {"mesh": "torus", "method": "kmeans", "max_ssvs": 8}, {"mesh": "torus", "rotation": [0, 0, 0.38, 0.92]}]}))


def seeds_collide():
    rng = random.Random(7)
    for i in range(16):
        put("collide", "random_%02d" % i, bytes(rng.randrange(256) for _ in range(160)))


# The first byte of a fuzz_assimp input picks its importer (asset_import_fuzzer.cpp kExtensions).
ASSIMP_EXTENSIONS = [".3ds", ".ase", ".lwo", ".md5mesh", ".raw", ".smd", ".x", ".xml", ".dae",
                     ".fbx", ".blend", ".b3d", ".md2", ".iqm", ".ms3d", ".ac", ".cob", ".x3d",
                     ".ogex", ".amf", ".nff", ".3mf"]
ASSIMP_MODELS = "/usr/share/assimp/models"  # Debian's assimp-testmodels (examples/scripts/setup.sh)


def seeds_assimp():
    """The package's invalid/ models (its hostile files) and its valid models of at most 4 KiB in
    the fuzzer's formats, each behind its extension byte; a COLLADA tetrahedron written here."""
    def add(path, rel):
        ext = os.path.splitext(path)[1].lower()
        if ext not in ASSIMP_EXTENSIONS or os.path.getsize(path) > 4096:
            return
        with open(path, "rb") as f:
            data = bytes([ASSIMP_EXTENSIONS.index(ext)]) + f.read()
        put("assimp", rel.replace("/", "_").replace(" ", "_"), data)
    for root, _, files in sorted(os.walk(ASSIMP_MODELS)):
        for name in sorted(files):
            path = os.path.join(root, name)
            add(path, os.path.relpath(path, ASSIMP_MODELS))
    pos = " ".join("%g %g %g" % v for v in TET_V)
    idx = " ".join("%d %d %d" % f for f in TET_F)
    dae = ('<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" '
           'version="1.4.1"><library_geometries><geometry id="g"><mesh><source id="p">'
           '<float_array id="a" count="12">%s</float_array><technique_common>'
           '<accessor source="#a" count="4" stride="3"><param name="X" type="float"/>'
           '<param name="Y" type="float"/><param name="Z" type="float"/></accessor>'
           '</technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/>'
           '</vertices><triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/>'
           '<p>%s</p></triangles></mesh></geometry></library_geometries><library_visual_scenes>'
           '<visual_scene id="s"><node name="n"><translate>1 2 3</translate>'
           '<instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>'
           '<scene><instance_visual_scene url="#s"/></scene></COLLADA>\n') % (pos, idx)
    put("assimp", "tet.dae", bytes([ASSIMP_EXTENSIONS.index(".dae")]) + dae.encode())


if __name__ == "__main__":
    for f in (seeds_off, seeds_obj, seeds_stl, seeds_ply, seeds_gltf, seeds_ssv_json,
              seeds_edit_script, seeds_scene_file, seeds_collide, seeds_assimp):
        f()
