"""The numerical stability stress suite: scenes built to break float arithmetic, each checked
against a closed form, and written as STABILITY.md.

    .venv/bin/python -m nusselt_harness.bench_stability [--fast] [--out STABILITY.md]

Every case runs the real command line (`nusselt import` for meshes of hand-made triangles,
`nusselt irradiance` for the kernel) on a scene written to a temporary folder, and compares the
irradiance of one probe point with a closed form computed here in float64 from the intended
geometry (Lambert's formula for a polygon of uniform radiance; the furnace's geometric series).
A case either gives a finite table whose probe is within the row's tolerance, or is refused with
the message the row expects; anything else fails. `--fast` runs the subset the tests run.

The tolerances follow from the method: the kernel integrates an unoccluded emitter's projected
solid angle exactly, so what is left is float32 rounding (a few 1e-6 per sum), the view origin's
offset of 1e-5 m along the normal (relative effect about 1e-5 m over the emitter's distance) and,
far from the origin, the rounding of the positions themselves.
"""
from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import tempfile
import time
import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import bench_report
from .layout import CONSTANTS, VIEW_RESOLUTIONS
from .paths import REPO_ROOT

VIEW_ORIGIN_OFFSET = CONSTANTS["NU_VIEW_ORIGIN_OFFSET"]  # metres


# ---- Closed forms ------------------------------------------------------------------------------

def polygon_irradiance(point, normal, vertices, radiance=1.0) -> float:
    """Irradiance at `point` (unit `normal`) from a planar polygon of uniform radiance wholly
    above the point's horizon: Lambert's formula, E = L/2 * sum over edges of the angle they
    subtend times the normal's component along the edge's plane normal."""
    x, n = np.asarray(point, float), np.asarray(normal, float)
    r = [np.asarray(v, float) - x for v in vertices]
    total = 0.0
    for a, b in zip(r, r[1:] + r[:1]):
        cross = np.cross(a, b)
        length = np.linalg.norm(cross)
        if length == 0.0:
            continue
        angle = math.atan2(length, float(np.dot(a, b)))
        total += angle * float(np.dot(n, cross)) / length
    return radiance * abs(total) / 2.0


def regular_polygon(centre, radius, sides, height_axis=1):
    """The boundary of the disk generator: a regular polygon inscribed in the circle (in the
    plane normal to the y axis here; the phase does not matter on the axis)."""
    c = np.asarray(centre, float)
    return [c + radius * np.array([math.cos(2 * math.pi * k / sides), 0.0, math.sin(2 * math.pi * k / sides)])
            for k in range(sides)]


# ---- Scenes ------------------------------------------------------------------------------------

def material(mid, albedo=0.0, emission=0.0):
    return {"id": mid, "albedo": [albedo] * 3, "emission": [emission] * 3}


def quad(name, corners, mat, subdivisions=1):
    """A quad mesh; `corners` counter-clockwise seen from its front."""
    return {"name": name, "generator": "quad",
            "params": {**{f"p{i}": list(map(float, c)) for i, c in enumerate(corners)},
                       "subdivisions": float(subdivisions), "material": mat}}


def facing(corners, towards):
    """`corners` ordered so that their front faces the point `towards`."""
    p = [np.asarray(c, float) for c in corners]
    n = np.cross(p[1] - p[0], p[2] - p[0])
    return corners if float(np.dot(n, np.asarray(towards, float) - p[0])) > 0 else corners[::-1]


def scene(materials, meshes, nodes=None):
    return {"format": "nusselt-scene", "version": 1, "materials": materials, "meshes": meshes,
            "nodes": nodes if nodes is not None else [{"name": m["name"], "mesh": m["name"]} for m in meshes]}


RECEIVER = quad("receiver", [(-2, 0, 2), (2, 0, 2), (2, 0, -2), (-2, 0, -2)], "receiver", subdivisions=8)


def coaxial_disk(emission=1.0, sides=128):
    """The built-in coaxial disk: a unit disk (128-gon, 4 rings) at height 1 over a black floor."""
    disk = {"name": "emitter", "generator": "disk",
            "params": {"centre": [0.0, 1.0, 0.0], "normal": [0.0, -1.0, 0.0], "radius": 1.0,
                       "segments": float(sides), "rings": 4.0, "material": "emitter"}}
    return scene([material("receiver"), material("emitter", emission=emission)], [RECEIVER, disk])


def coaxial_disk_closed_form(sides=128):
    return polygon_irradiance((0, 0, 0), (0, 1, 0), regular_polygon((0, 1, 0), 1.0, sides))


def write_obj(path: Path, triangles, material_name="emitter"):
    """An OBJ of loose triangles (each its own three vertices) with one material."""
    lines = [f"mtllib {path.stem}.mtl", f"usemtl {material_name}"]
    for k, t in enumerate(triangles):
        lines += [f"v {float(v[0])!r} {float(v[1])!r} {float(v[2])!r}" for v in t]
        lines.append(f"f {3 * k + 1} {3 * k + 2} {3 * k + 3}")
    path.write_text("\n".join(lines) + "\n")
    path.with_suffix(".mtl").write_text(f"newmtl {material_name}\nKd 0 0 0\nKe 1 1 1\n")


# ---- Running -----------------------------------------------------------------------------------

@dataclass
class Row:
    case: str
    variant: str
    expected: float | None      # closed form at the probe; None: a refusal is expected
    measured: float | None = None
    error: float | None = None  # relative
    tolerance: float | None = None
    finite: bool | None = None
    seconds: float = 0.0
    outcome: str = ""
    ok: bool = False


class Runner:
    def __init__(self, binary: Path, folder: Path, res: int = 32):
        self.binary, self.folder, self.res = binary, folder, res
        self.count = 0

    def nusselt(self, *args, check=True):
        done = subprocess.run([str(self.binary), *map(str, args)], capture_output=True, text=True, timeout=3600)
        if check and done.returncode != 0:
            raise RuntimeError(f"nusselt {' '.join(map(str, args))} failed:\n{done.stdout}{done.stderr}")
        return done

    def import_triangles(self, name, triangles) -> str:
        obj = self.folder / f"{name}.obj"
        write_obj(obj, triangles)
        meta = self.folder / f"{name}.numeta"
        self.nusselt("import", obj, "-o", meta, "--levels", "1")
        return meta.name

    def irradiance(self, row: Row, scene_json: dict, probe, normal=(0, 1, 0), extra=(), tolerance=1e-4,
                   refusal: str | None = None, stride: int = 1, probe_radius: float | None = None) -> Row:
        """Runs `nusselt irradiance` on the scene and fills `row` from the probe point's E: the
        rendered point nearest `probe` with a normal near `normal`, which must be the probe itself
        (or lie within `probe_radius` of it, for a closed form that holds everywhere)."""
        self.count += 1
        path = self.folder / f"case{self.count}.json"
        path.write_text(json.dumps(scene_json))
        out = self.folder / f"case{self.count}.npy"
        start = time.perf_counter()
        done = self.nusselt("irradiance", path, "--res", self.res, "--out", out, "--stride", stride, *extra, check=False)
        row.seconds = time.perf_counter() - start
        row.tolerance = tolerance if refusal is None else None
        text = done.stdout + done.stderr
        if refusal is not None:
            refused = done.returncode != 0 and refusal in text and not out.exists()
            row.outcome = "refused, as expected" if refused else f"expected a refusal ('{refusal}'), got exit {done.returncode}"
            row.ok = refused
            return row
        if done.returncode != 0:
            row.outcome = "failed: " + text.strip().splitlines()[-1]
            return row
        table = np.load(out).astype(np.float64)
        row.finite = bool(np.isfinite(table).all())
        offset = np.linalg.norm(table[:, 0:3] - np.asarray(probe, float), axis=1)
        # Points that coincide (a crease) are told apart by their normals.
        score = offset + 1e3 * np.linalg.norm(table[:, 3:6] - np.asarray(normal, float), axis=1)
        score[np.arange(len(table)) % stride != 0] = np.inf  # points a stride leaves out have E = 0
        at = int(np.argmin(score))
        if offset[at] > (probe_radius if probe_radius is not None else 1e-6 * (1.0 + float(np.abs(probe).max()))):
            row.outcome = f"no point at the probe {tuple(probe)} (nearest {tuple(table[at, 0:3])})"
            return row
        row.measured = float(table[at, 6])
        row.error = abs(row.measured / row.expected - 1.0)
        row.ok = row.finite and row.error <= tolerance
        row.outcome = "ok" if row.ok else ("non-finite output" if not row.finite else "beyond tolerance")
        return row


# ---- Cases -------------------------------------------------------------------------------------

def case_scale(r: Runner, fast: bool):
    """The coaxial disk scaled as a whole (node scale) from 1 mm to 100 km: E does not change.
    The view origin sits 1e-5 m off the surface whatever the scale, so at a disk height h the
    probe is that much nearer the emitter: a relative change of about 1e-5 m / h."""
    expected = coaxial_disk_closed_form()
    for s in ([1e-3, 1.0, 1e5] if fast else [1e-3, 1e-2, 1e-1, 1.0, 1e2, 1e4, 1e5]):
        sc = coaxial_disk()
        for n in sc["nodes"]:
            n["scale"] = [s] * 3
        yield r.irradiance(Row("scene scale", f"{s:g} x (disk radius {s:g} m)", expected), sc, (0, 0, 0),
                           tolerance=1e-4 + 2 * VIEW_ORIGIN_OFFSET / s)


def case_offset(r: Runner, fast: bool):
    """The coaxial disk moved d metres along (1, 1, 1). float32 rounds positions by d * 2^-24;
    flattening refuses an instance once that is a quarter of its typical edge (0.0245 m here,
    about 1.03e5 m out). Accepted rows: the disk's boundary moves by up to that rounding, which
    changes E by at most about 2 * rounding / radius (1 m) relative."""
    expected = coaxial_disk_closed_form()
    for d in ([0.0, 1e5, 1e7] if fast else [0.0, 1e3, 1e4, 3e4, 1e5, 2e5, 1e6, 1e7, 1e9]):
        sc = coaxial_disk()
        for n in sc["nodes"]:
            n["translation"] = [d] * 3
        row = Row("offset from the origin", f"{d:g} m", expected)
        if d * 2.0 ** -24 > 0.25 * 0.0245:
            row.expected = None
            yield r.irradiance(row, sc, (d, d, d), refusal="move the scene nearer the origin")
        else:
            yield r.irradiance(row, sc, (d, d, d), tolerance=1e-4 + 2 * d * 2.0 ** -24)


SQUARE = [(-0.5, 1.0, -0.5), (0.5, 1.0, -0.5), (0.5, 1.0, 0.5), (-0.5, 1.0, 0.5)]  # at height 1, facing down


def emitter_scene(r: Runner, name, triangles, extra_meshes=()):
    meta = r.import_triangles(name, triangles)
    return scene([material("receiver"), material("emitter", emission=1.0)],
                 [RECEIVER, {"name": name, "file": meta}, *extra_meshes])


def down(t):
    """Triangle `t` wound to face -y (towards the floor)."""
    return facing(list(t), (0.0, -10.0, 0.0))


def case_aspect(r: Runner, fast: bool):
    """A unit square at height 1 as three triangles, one of them a sliver of aspect ratio A (its
    apex 1/A above the middle of an edge): the union is the square, E its closed form."""
    expected = polygon_irradiance((0, 0, 0), (0, 1, 0), SQUARE)
    a, b, c, d = (np.array(v) for v in SQUARE)
    for aspect in ([1e3, 1e7] if fast else [1.0, 1e1, 1e3, 1e5, 1e6, 1e7]):
        apex = (a + b) / 2 + (d - a) / aspect  # 1/aspect from the edge a-b
        tris = [down((a, b, apex)), down((b, c, apex)), down((c, d, apex)), down((d, a, apex))]
        yield r.irradiance(Row("triangle aspect ratio", f"{aspect:g}", expected),
                           emitter_scene(r, f"aspect{aspect:g}", tris), (0, 0, 0), tolerance=1e-4)


def case_degenerate(r: Runner, fast: bool):
    """The square as two triangles plus zero-area ones (a repeated corner, three collinear
    points, a triangle of one point): they cover nothing, E is the square's."""
    expected = polygon_irradiance((0, 0, 0), (0, 1, 0), SQUARE)
    a, b, c, d = (np.array(v) for v in SQUARE)
    junk = {"repeated corner": [(a, a, b)], "collinear": [(a, (a + b) / 2, b)], "a point": [(c, c, c)]}
    for label, extra in junk.items():
        if fast and label != "collinear":
            continue
        tris = [down((a, b, c)), down((a, c, d))] + [tuple(t) for t in extra]
        row = Row("degenerate triangles", label, expected)
        try:
            sc = emitter_scene(r, f"degenerate{len(label)}", tris)
        except RuntimeError as e:  # the importer may refuse instead: then it must say why
            row.outcome = "import failed: " + str(e).strip().splitlines()[-1]
            yield row
            continue
        yield r.irradiance(row, sc, (0, 0, 0), tolerance=1e-4)


def case_coplanar(r: Runner, fast: bool):
    """Coplanar overlaps: the square twice in the same place, and two unit squares overlapping by
    half whose union is a 1.5 x 1 rectangle. Each surface point is counted once."""
    sq = facing(SQUARE, (0, 0, 0))
    twice = scene([material("receiver"), material("emitter", emission=1.0)],
                  [RECEIVER, quad("a", sq, "emitter", 4), quad("b", sq, "emitter", 3)])
    yield r.irradiance(Row("coplanar overlap", "the same square twice", polygon_irradiance((0, 0, 0), (0, 1, 0), SQUARE)),
                       twice, (0, 0, 0), tolerance=1e-4)
    if fast:
        return
    left = [(-0.75, 1, -0.5), (0.25, 1, -0.5), (0.25, 1, 0.5), (-0.75, 1, 0.5)]
    right = [(-0.25, 1, -0.5), (0.75, 1, -0.5), (0.75, 1, 0.5), (-0.25, 1, 0.5)]
    union = [(-0.75, 1, -0.5), (0.75, 1, -0.5), (0.75, 1, 0.5), (-0.75, 1, 0.5)]
    halves = scene([material("receiver"), material("emitter", emission=1.0)],
                   [RECEIVER, quad("a", facing(left, (0, 0, 0)), "emitter", 2),
                    quad("b", facing(right, (0, 0, 0)), "emitter", 2)])
    yield r.irradiance(Row("coplanar overlap", "two squares overlapping by half", polygon_irradiance((0, 0, 0), (0, 1, 0), union)),
                       halves, (0, 0, 0), tolerance=1e-4)


def case_t_junction(r: Runner, fast: bool):
    """The square's left half as two triangles, its right half as four around a vertex in the
    middle of the shared edge (a T-junction): no crack may open along that edge."""
    expected = polygon_irradiance((0, 0, 0), (0, 1, 0), SQUARE)
    a, b, c, d = (np.array(v) for v in SQUARE)
    ab, dc = (a + b) / 2, (d + c) / 2
    mid = (ab + dc) / 2  # on the shared edge ab-dc
    tris = [down((a, ab, dc)), down((a, dc, d)),
            down((ab, b, mid)), down((b, c, mid)), down((c, dc, mid))]
    # The probe under the junction itself, and off it (both points of the receiver's grid).
    for probe in ([(0.0, 0.0, 0.0)] if fast else [(0.0, 0.0, 0.0), (0.5, 0.0, 0.5)]):
        row = Row("T-junction", f"probe at x = z = {probe[0]:g}", polygon_irradiance(probe, (0, 1, 0), SQUARE))
        yield r.irradiance(row, emitter_scene(r, "tjunction", tris), probe, tolerance=1e-4)


def case_crease(r: Runner, fast: bool):
    """Creases and corners: the probe on the floor where a wall meets it (and in the corner of
    two walls), the emitter on the open side. The walls pass through the probe edge-on; the view
    origin's nudge into the floor's face (1/1000 of the shortest incident edge, 0.5 m here, along
    the sum of the directions to its triangles' centroids) keeps them from hiding anything, and
    moves the view that far towards the light: the tolerance adds the closed form's change over
    the nudge."""
    emitter = [(0.25, 1, 0.25), (1.25, 1, 0.25), (1.25, 1, 1.25), (0.25, 1, 1.25)]
    expected = polygon_irradiance((0, 0, 0), (0, 1, 0), emitter)

    def nudged(direction):
        step = 5e-4 * np.asarray(direction, float) / np.linalg.norm(direction)
        return 1e-4 + abs(polygon_irradiance(step + (0, VIEW_ORIGIN_OFFSET, 0), (0, 1, 0), emitter) / expected - 1)

    floor = quad("floor", [(0, 0, 2), (2, 0, 2), (2, 0, -2), (0, 0, -2)], "receiver", 4)
    wall_x = quad("wall_x", facing([(0, 0, -2), (0, 0, 2), (0, 2, 2), (0, 2, -2)], (1, 1, 0)), "receiver", 4)
    wall_z = quad("wall_z", facing([(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)], (1, 1, 1)), "receiver", 4)
    light = quad("light", facing(emitter, (0, 0, 0)), "emitter", 2)
    mats = [material("receiver"), material("emitter", emission=1.0)]
    yield r.irradiance(Row("crease and corner", "floor meets a wall", expected),
                       scene(mats, [floor, wall_x, light]), (0, 0, 0), tolerance=nudged((1, 0, 0)))
    if fast:
        return
    floor_quarter = quad("floor", [(0, 0, 2), (2, 0, 2), (2, 0, 0), (0, 0, 0)], "receiver", 4)
    yield r.irradiance(Row("crease and corner", "corner of floor and two walls", expected),
                       scene(mats, [floor_quarter, wall_x, wall_z, light]), (0, 0, 0), tolerance=nudged((1, 0, 1)))


def case_near_tangent(r: Runner, fast: bool):
    """A unit square emitter whose plane passes at angle theta from the probe (seen nearly edge
    on): E falls towards 0 with theta; Lambert's formula holds at every angle."""
    for degrees in ([1.0, 0.01] if fast else [10.0, 1.0, 0.1, 0.01]):
        phi = math.radians(degrees)
        c, u = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])
        w = np.array([0.0, -math.cos(phi), math.sin(phi)])  # in the plane: nearly towards the probe
        corners = [c - u / 2 - w / 2, c + u / 2 - w / 2, c + u / 2 + w / 2, c - u / 2 + w / 2]
        expected = polygon_irradiance((0, 0, 0), (0, 1, 0), corners)
        light = quad("light", facing([tuple(v) for v in corners], (0, 0, 0)), "emitter", 1)
        sc = scene([material("receiver"), material("emitter", emission=1.0)], [RECEIVER, light])
        yield r.irradiance(Row("near-tangent emitter", f"plane {degrees:g} deg from the probe", expected), sc, (0, 0, 0),
                           tolerance=1e-4)


def case_albedo(r: Runner, fast: bool):
    """The furnace: a closed box of emission 1 and albedo rho everywhere; after B bounces
    E = pi (1 + rho + ... + rho^B) exactly at any R. Each pass adds float32 rounding."""
    for rho, bounces in ([(0.9, 30)] if fast else [(0.9, 30), (0.99, 300), (0.999, 1000)]):
        box = {"name": "box", "generator": "box",
               "params": {"min": [-1.0, -1.0, -1.0], "max": [1.0, 1.0, 1.0], "subdivisions": 4.0, "inward": True,
                          "material": "wall"}}
        sc = scene([material("wall", albedo=rho, emission=1.0)], [box])
        expected = math.pi * (1 - rho ** (bounces + 1)) / (1 - rho)
        saved, r.res = r.res, 8
        row = r.irradiance(Row("albedo towards 1", f"rho = {rho:g}, {bounces} bounces, R = 8", expected), sc, (0, -1, 0),
                           extra=("--bounces", bounces), tolerance=1e-5 * math.sqrt(bounces) + 1e-4)
        r.res = saved
        yield row


def case_emission(r: Runner, fast: bool):
    """The coaxial disk's emission from 1e-6 to the largest accepted (1e20): E scales with it and
    stays finite; one beyond is refused before anything is computed."""
    base = coaxial_disk_closed_form()
    for e in ([1e-6, 1e20] if fast else [1e-6, 1e-3, 1.0, 1e5, 1e10, 1e15, 1e20]):
        yield r.irradiance(Row("emission", f"{e:g}", base * e), coaxial_disk(emission=e), (0, 0, 0), tolerance=1e-4)
    row = Row("emission", "1e21 (above the largest accepted)", None)
    yield r.irradiance(row, coaxial_disk(emission=1e21), (0, 0, 0), refusal="emission must lie in [0, 1e+20]")


def case_overflow(r: Runner, fast: bool):
    """Views whose cut overflows the LOD list: inside an emitting sphere of five levels, asking for
    100 times the refinement (--lod-pixels 0.01) fills every R = 64 view's list (192 entries; at
    R = 16 the walk's merged child ranges fit since 2026-12-17). The walk keeps the
    refinements nearest the view; what it cannot refine is drawn a level coarser, whose chords
    leave gaps of about their geometric error: E = pi within 0.3 %."""
    sphere = {"name": "shell", "generator": "sphere",
              "params": {"radius": 1.0, "segments": 256.0, "rings": 128.0, "levels": 5.0, "inward": True,
                         "material": "shell"}}
    sc = scene([material("shell", emission=1.0)], [sphere])
    saved, r.res = r.res, 64
    for probe, normal, label in [((0.0, 0.0, 1.0), (0.0, 0.0, -1.0), "equator"),
                                 ((0.0, -1.0, 0.0), (0.0, 1.0, 0.0), "south pole")][: 1 if fast else 2]:
        row = r.irradiance(Row("LOD list overflow", f"R = 64, --lod-pixels 0.01, the rendered point nearest the {label}",
                               math.pi),
                           sc, probe, normal=normal, extra=("--lod-pixels", "0.01"), stride=97, tolerance=3e-3,
                           probe_radius=0.1)
        yield row
    r.res = saved


# What the suite found when it was written (2026-12-17), and what was changed for it; kept here so
# that the report carries it whenever it is regenerated.
FINDINGS = [
    "What the suite found when it was written (2026-12-17):",
    "",
    "- **LOD list overflow** (fixed): when a round's refinements did not fit in a view's list, the last",
    "  in item order were drawn unrefined; inside an emitting sphere with levels a coarse chord next to",
    "  the view point then covered the view with its back, and E came out at 0.3 % of pi (0 at the",
    "  poles). The walk now decides such a round again at tighter refinement distances (gi/lod_walk.glsl),",
    "  so the nearest triangles keep their refinement: both overflow rows within 3e-8 at R = 16. Since",
    "  the walk joins neighbouring child ranges in one entry those lists fit; the rows now overflow",
    "  R = 64's 192-entry lists, and the cells left a level coarser keep E within 7e-4 of pi.",
    "- **Far from the origin** (fixed): a scene 1e7 m out was accepted and 11 % off (the 2 m disk's",
    "  vertices rounded to 1 m). Flattening now refuses an instance where float32's rounding exceeds a",
    "  quarter of its typical edge, with the distance it must be brought within.",
    "- **Millimetre scenes** (known, within the stated tolerance): the view origin sits 1e-5 m off the",
    "  surface at every scale (scene::kViewOriginOffset), so a 1 mm disk at 1 mm is 1.0 % too bright,",
    "  a 1 cm one 0.1 %. An offset that scales with the local edge length would remove it; it changes",
    "  every result in the last digits, so it is left for a change of its own.",
    "- Slivers of aspect ratio up to 1e7, zero-area triangles, coplanar duplicates, a T-junction, a",
    "  crease and a corner, emitters 0.01 degrees from edge-on, emission from 1e-6 to 1e20 and 1,000",
    "  bounces at albedo 0.999 all hold to float rounding (2e-5 or better).",
]

CASES = [case_scale, case_offset, case_aspect, case_degenerate, case_coplanar, case_t_junction, case_crease,
         case_near_tangent, case_albedo, case_emission, case_overflow]


def run_suite(binary: Path, fast: bool, res: int = 32) -> list[Row]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        runner = Runner(binary, Path(tmp), res)
        for case in CASES:
            rows.extend(case(runner, fast))
    return rows


def fmt(v, spec):
    return "" if v is None else format(v, spec)


def measure(args) -> dict:
    start = time.perf_counter()
    rows = run_suite(args.bin, args.fast, args.res)
    command = "PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_stability" + (" --fast" if args.fast else "") + \
        (f" --out {args.out}" if args.out else "")
    return {"res": args.res, "seconds": time.perf_counter() - start, "command": command,
            "rows": [dataclasses.asdict(w) for w in rows]}


def report(m: dict) -> str:
    rows = [Row(**w) for w in m["rows"]]
    lines = [
        "# Numerical stability: the stress report",
        "",
        f"Regenerate with `{m['command']}` ({m['seconds']:.0f} s here; `--fast` runs the subset the tests run,",
        "tests/python/test_stability.py). Each row is a scene built to stress float arithmetic, run",
        f"through the command line (`nusselt irradiance`, R = {m['res']} unless the row says otherwise) and",
        "compared at one probe point with a closed form computed in float64 from the intended",
        "geometry; the tolerance beside each row follows from the method (the header of",
        "harness/nusselt_harness/bench_stability.py and each case's docstring there).",
        "",
        bench_report.table(["case", "variant", "closed form", "kernel", "relative error", "tolerance", "finite", "s",
                            "outcome"],
                           [[w.case, w.variant, fmt(w.expected, ".7g"), fmt(w.measured, ".7g"), fmt(w.error, ".2e"),
                             fmt(w.tolerance, ".1e"), "" if w.finite is None else ("yes" if w.finite else "NO"),
                             f"{w.seconds:.1f}", w.outcome] for w in rows]),
    ]
    bad = [w for w in rows if not w.ok]
    lines += ["", f"{len(rows) - len(bad)} of {len(rows)} rows pass.", "", *FINDINGS]
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fast", action="store_true", help="the subset the tests run")
    parser.add_argument("--res", type=int, default=32, choices=VIEW_RESOLUTIONS)
    parser.add_argument("--out", type=Path, help="also write the report here")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    args, measured, text = bench_report.run(parser, measure, report, argv)
    if args.out:
        args.out.write_text(text)
    raise SystemExit(0 if all(w["ok"] for w in measured["rows"]) else 1)


if __name__ == "__main__":
    main()
