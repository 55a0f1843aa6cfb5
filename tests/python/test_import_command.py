"""`nusselt import`: every supported format in, a mesh set with a valid LOD hierarchy out
(`--check` passes: total and unique parent map, coarse levels on finest points), the sample
shipped in tests/data/import, several files merged, the result usable as a scene's mesh, and
clear errors with nothing left behind for unreadable, empty or non-finite input."""
import base64
import json
import struct
import subprocess

import numpy as np
import pytest

from nusselt_harness.paths import REPO_ROOT

SAMPLE = REPO_ROOT / "tests" / "data" / "import" / "torus_lamp.obj"


def torus(nu=48, nv=24, major=1.0, minor=0.35):
    u = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False)
    a, b = np.meshgrid(u, v, indexing="ij")
    p = np.stack([(major + minor * np.cos(b)) * np.cos(a), minor * np.sin(b), (major + minor * np.cos(b)) * np.sin(a)],
                 axis=-1).reshape(-1, 3)
    idx = lambda i, j: (i % nu) * nv + (j % nv)
    tris = []
    for i in range(nu):
        for j in range(nv):
            tris += [(idx(i, j), idx(i, j + 1), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i + 1, j))]
    return p, np.array(tris)


def write_ply(path, p, t):
    head = f"ply\nformat ascii 1.0\nelement vertex {len(p)}\nproperty float x\nproperty float y\nproperty float z\n" \
           f"element face {len(t)}\nproperty list uchar int vertex_indices\nend_header\n"
    path.write_text(head + "".join("%f %f %f\n" % tuple(x) for x in p) + "".join("3 %d %d %d\n" % tuple(x) for x in t))


def write_off(path, p, t):
    path.write_text(f"OFF\n{len(p)} {len(t)} 0\n" + "".join("%f %f %f\n" % tuple(x) for x in p)
                    + "".join("3 %d %d %d\n" % tuple(x) for x in t))


def write_stl(path, p, t):
    out = ["solid torus"]
    for tri in t:
        a, b, c = p[tri]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        out += [f"facet normal {n[0]} {n[1]} {n[2]}", "outer loop"] + [f"vertex {x} {y} {z}" for x, y, z in (a, b, c)] + \
               ["endloop", "endfacet"]
    path.write_text("\n".join(out + ["endsolid torus"]) + "\n")


def write_gltf(path, p, t):
    positions = p.astype("<f4").tobytes()
    indices = t.astype("<u4").tobytes()
    data = positions + indices
    gltf = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0, "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
            "materials": [{"name": "lamp", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]},
                           "emissiveFactor": [1, 0.5, 0.25], "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
            "extensionsUsed": ["KHR_materials_emissive_strength"],
            "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(p), "type": "VEC3",
                           "min": p.min(axis=0).tolist(), "max": p.max(axis=0).tolist()},
                          {"bufferView": 1, "componentType": 5125, "count": t.size, "type": "SCALAR"}]}
    path.write_text(json.dumps(gltf))


def run(nusselt_bin, *args):
    return subprocess.run([str(nusselt_bin), *map(str, args)], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("kind", ["obj", "ply", "off", "stl", "gltf"])
def test_every_format_imports_to_a_valid_hierarchy(nusselt_bin, tmp_path, kind):
    p, t = torus()
    source = tmp_path / f"torus.{kind}"
    if kind == "obj":
        source.write_text("".join("v %f %f %f\n" % tuple(x) for x in p) + "".join("f %d %d %d\n" % tuple(x + 1) for x in t))
    else:
        {"ply": write_ply, "off": write_off, "stl": write_stl, "gltf": write_gltf}[kind](source, p, t)
    done = run(nusselt_bin, "import", source, "-o", tmp_path / "out" / "torus.numeta")
    assert done.returncode == 0, done.stderr
    assert "OpenVDB level set" in done.stdout  # a closed torus is remeshed (STL's facets weld by position)
    check = run(nusselt_bin, "import", "--check", tmp_path / "out" / "torus.numeta")
    assert check.returncode == 0, check.stdout + check.stderr
    assert "every LOD invariant holds" in check.stdout
    levels = [line for line in check.stdout.splitlines() if line.startswith("| ") and line[2].isdigit()]
    assert len(levels) == 4
    counts = [int(line.split("|")[2]) for line in levels]
    assert counts == sorted(counts) and counts[-1] == len(t)


def test_shipped_sample_with_materials_and_emission(nusselt_bin, tmp_path):
    done = run(nusselt_bin, "import", SAMPLE, "-o", tmp_path / "lamp.numeta")
    assert done.returncode == 0, done.stderr
    assert "2 materials" in done.stdout
    # The set lights a scene: its emissive band reaches a floor below it.
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"format": "nusselt-scene", "version": 1,
                                 "materials": [{"id": "floor", "albedo": [0.5, 0.5, 0.5]}],
                                 "meshes": [{"name": "lamp", "file": "lamp.numeta"},
                                            {"name": "floor", "generator": "quad", "params": {
                                                "p0": [-3, -1, 3], "p1": [3, -1, 3], "p2": [3, -1, -3], "p3": [-3, -1, -3],
                                                "subdivisions": 4, "material": "floor"}}],
                                 "nodes": [{"mesh": "lamp"}, {"mesh": "floor"}]}))
    lit = run(nusselt_bin, "irradiance", scene, "--res", "16", "--out", tmp_path / "e.npy")
    assert lit.returncode == 0, lit.stderr
    table = np.load(tmp_path / "e.npy")
    floor = table[:, 4] > 0.99
    assert (table[floor, 6] > 0).any() and np.isfinite(table).all()


def test_several_files_merge_into_one_set(nusselt_bin, tmp_path):
    p, t = torus()
    write_ply(tmp_path / "a.ply", p, t)
    write_off(tmp_path / "b.off", p + (3, 0, 0), t)
    done = run(nusselt_bin, "import", tmp_path / "a.ply", tmp_path / "b.off", SAMPLE, "-o", tmp_path / "all.numeta")
    assert done.returncode == 0, done.stderr
    check = run(nusselt_bin, "import", "--check", tmp_path / "all.numeta")
    assert check.returncode == 0 and "every LOD invariant holds" in check.stdout


@pytest.mark.parametrize("content, message", [
    ("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "vertex coordinate 'nan' is not a finite number"),
    ("v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "is not a finite number"),
    ("# nothing at all\n", "an empty mesh (no vertices, no faces)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n", "no faces: 3 vertices in 1 lines and 0 points"),
    ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no triangle with a non-zero area: all 1 are degenerate"),
    ("v 0 0 0\nv 1 0 0\nf 1 2 7\n", "vertex"),
])
def test_bad_input_is_a_clear_error_and_leaves_nothing(nusselt_bin, tmp_path, content, message):
    (tmp_path / "bad.obj").write_text(content)
    done = run(nusselt_bin, "import", tmp_path / "bad.obj", "-o", tmp_path / "out" / "bad.numeta")
    assert done.returncode != 0 and message in done.stdout + done.stderr, done.stdout + done.stderr
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


@pytest.mark.parametrize("library, message", [
    ("newmtl a\nKd nan 0.5 0.5\n", "lib.mtl:2: Kd value 'nan' is not a finite number"),
    ("newmtl a\nKd 0.5 0.5 0.5\nKe 1e39 0 0\n", "lib.mtl:3: Ke value '1e39' is not a finite number"),  # beyond float
    ("newmtl a\nKd 0.5 0.5 0.5\nKe 1e25 0 0\n", "material 'a': emission must lie in [0, 1e+20] per channel"),
])
def test_bad_numbers_in_a_material_library_are_clear_errors(nusselt_bin, tmp_path, library, message):
    """tinyobjloader turns 'nan' into 0 and 1e39 into infinity without a word: the importer checks
    the library's numbers first, and the emission against the scene's bound."""
    (tmp_path / "lib.mtl").write_text(library)
    (tmp_path / "m.obj").write_text("mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    done = run(nusselt_bin, "import", tmp_path / "m.obj", "-o", tmp_path / "out" / "m.numeta")
    assert done.returncode != 0 and message in done.stdout + done.stderr, done.stdout + done.stderr
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


@pytest.mark.parametrize("voxel", ["1e-6", "5e-5"])
def test_a_voxel_size_whose_level_set_cannot_fit_is_refused_before_allocating(nusselt_bin, tmp_path, voxel):
    """OpenVDB's allocation failure used to escape through its destructors (exit 134): the
    importer now estimates the grid from the surface area first and names a size that fits."""
    done = run(nusselt_bin, "import", SAMPLE, "-o", tmp_path / "out" / "lamp.numeta", "--voxel-size", voxel)
    text = done.stdout + done.stderr
    assert done.returncode == 1, text
    assert f"torus_lamp.obj: a level set at voxel size {float(voxel):.3g} m would need about" in text, text
    assert "use a voxel size of at least" in text and "GiB available" in text, text
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


def test_check_refuses_a_damaged_set_and_bad_arguments(nusselt_bin, tmp_path):
    assert run(nusselt_bin, "import", SAMPLE, "-o", tmp_path / "lamp.numeta").returncode == 0
    (lod,) = tmp_path.glob("lamp.*.nulod")
    data = bytearray(lod.read_bytes())
    data[-1] ^= 0xFF
    lod.write_bytes(bytes(data))
    check = run(nusselt_bin, "import", "--check", tmp_path / "lamp.numeta")
    assert check.returncode != 0 and "CRC" in check.stderr + check.stdout
    for args, message in [(["import", tmp_path / "missing.obj", "-o", tmp_path / "x.numeta"], "no such file"),
                          (["import", SAMPLE, "-o", tmp_path / "x.json"], ".numeta"),
                          (["import", SAMPLE], "-o")]:
        done = run(nusselt_bin, *args)
        assert done.returncode != 0 and message in done.stdout + done.stderr, (args, done.stdout + done.stderr)
