"""Accuracy and speed of the hemisphere view kernel, reported as Markdown for BENCHMARKS.md.

    .venv/bin/python -m nusselt_harness.bench_kernel [--quick]   (run from harness/ or with it on PYTHONPATH)

Both coverage modes of the kernel (NU_COVERAGE: point-sampled and area-weighted) side by side
(the accuracy tables also with emitters shaded below the pixel lattice, "sharp", R <= 32), next
to the source write-up's first version ("raster": the same views rendered one at a time through
the ordinary GL pipeline, shaders/baseline/, harness/nusselt_harness/raster_baseline.py).
Accuracy: irradiance from emitting polygons against Lambert's closed form (exact for the polygon
the kernel sees), for a coaxial disk (the worst case for a pixel lattice: the silhouette is
symmetric, so lattice errors add up in all eight octants) and for randomly placed quads; a
small sphere crossing the sky (the sun problem). Speed: views per second of the whole dispatch
(upload, dispatch, read-back) on a closed box. Everything is measured in one run on one
context, so ratios between rows are meaningful.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from . import bench_report
from . import scene as sc
from .gl import create_context
from .hemisphere import SHARP_EMITTER_RESOLUTIONS, HemisphereKernel
from .layout import VIEW_RESOLUTIONS
from .raster_baseline import BaselineAsKernel
from .hemisphere import DEFAULT_ORIGIN_OFFSET
from .reference import emulate_view, polygon_irradiance
from .scene import Scene

UP = np.array([0.0, 1.0, 0.0])
MODES = ("raster", "point", "area")
# The accuracy tables add the area-weighted kernel with emitters shaded below the pixel lattice
# (NU_SHARP_EMITTERS), which exists up to R = 32.
ACCURACY_MODES = MODES + ("sharp",)


def accuracy_cases():
    for mode in ACCURACY_MODES:
        for res in SHARP_EMITTER_RESOLUTIONS if mode == "sharp" else VIEW_RESOLUTIONS:
            yield mode, res


def make_kernel(ctx, res, mode):
    if mode == "raster":
        return BaselineAsKernel(ctx, res)
    if mode == "sharp":
        return HemisphereKernel(ctx, res, "area", sharp_emitters=True)
    return HemisphereKernel(ctx, res, mode)


def receiver_scene():
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.5, 2), s.material(albedo=0.5))
    return s, 4


def coaxial_errors(kernel, sin_thetas):
    errors = []
    for st in sin_thetas:
        height = np.sqrt(1 - st * st) / st
        s, point = receiver_scene()
        p, n, t = sc.disk((0, height, 0), -UP, 1.0, 128)
        s.add_mesh(p, n, t, s.material(emission=1.0))
        exact = polygon_irradiance(np.zeros(3), UP, p[1:], 1.0)
        got = kernel.run(s, s.emission(), views=[point]).irradiance[point, 0]
        errors.append((got - exact) / exact)
    return np.array(errors)


def random_quad_errors(kernel, rng, count):
    errors = []
    while len(errors) < count:
        centre = rng.uniform(-1.5, 1.5, 3) * [1, 0, 1] + [0, rng.uniform(0.4, 2.0), 0]
        normal = -centre / np.linalg.norm(centre) + rng.normal(scale=0.3, size=3)
        p, n, t = sc.grid(centre, normal, rng.uniform(0.3, 1.5), 1)
        a, b, c = p[t[0]]
        if (p[:, 1] <= 0.05).any() or np.dot(np.cross(b - a, c - a), centre) >= 0:
            continue  # keep quads entirely above the horizon and facing the receiver
        s, point = receiver_scene()
        s.add_mesh(p, n, t, s.material(emission=1.0))
        corners = p[[0, 1, 3, 2]]
        exact = polygon_irradiance(np.zeros(3), UP, corners, 1.0)
        got = kernel.run(s, s.emission(), views=[point]).irradiance[point, 0]
        errors.append((got - exact) / exact)
    return np.array(errors)


def occluded_scene(rng):
    """A receiver, two emitting disks and a dozen random black blockers between them: every
    view sees emitters partly hidden (the case the closed forms above leave out)."""
    s, point = receiver_scene()
    for _ in range(2):
        centre = rng.uniform(-1.0, 1.0, 3) * [1, 0, 1] + [0, rng.uniform(1.2, 2.0), 0]
        p, n, t = sc.disk(centre, -UP + rng.normal(scale=0.2, size=3), rng.uniform(0.4, 0.9), 32)
        s.add_mesh(p, n, t, s.material(emission=rng.uniform(0.5, 2.0)))
    for _ in range(12):
        centre = rng.uniform(-0.8, 0.8, 3) * [1, 0, 1] + [0, rng.uniform(0.3, 1.0), 0]
        p, n, t = sc.grid(centre, rng.normal(size=3), rng.uniform(0.1, 0.4), 1)
        s.add_mesh(p, n, t, s.material(albedo=0.0))
    return s, point


def occluded_errors(kernel, scenes, references):
    got = np.array([kernel.run(s, s.emission(), views=[point]).irradiance[point, 0] for s, point in scenes])
    return (got - references) / references


def occluded_references(scenes, res):
    """Float64 ray casting through res x res disk pixels (emulate_view): converges to the exact
    value; at res = 256 its own silhouette error is about 0.1 %."""
    return np.array([emulate_view(s, s.emission(), point, res, DEFAULT_ORIGIN_OFFSET)[0][0] for s, point in scenes])


def moving_sun(kernel, steps, angular_radius):
    """A small emitting sphere crossing the sky from 30 to 150 degrees elevation: E relative to
    pi L (r/d)^2 cos(theta), and the largest change between consecutive steps."""
    distance = 50.0
    radius = distance * np.sin(angular_radius)
    ratios = []
    for angle in np.linspace(np.radians(30), np.radians(150), steps):
        direction = np.array([np.cos(angle), np.sin(angle), 0.1])
        direction /= np.linalg.norm(direction)
        s, point = receiver_scene()
        s.add_mesh(*sc.uv_sphere(direction * distance, radius, 8, 16), s.material(emission=1.0))
        exact = np.pi * (radius / distance) ** 2 * direction[1]
        ratios.append(kernel.run(s, s.emission(), views=[point]).irradiance[point, 0] / exact)
    ratios = np.array(ratios)
    return ratios, np.abs(np.diff(ratios)).max()


def views_per_second(kernel, scene, views, repeats):
    kernel.run(scene, scene.emission(), views=views[:16])  # compile and warm up
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        kernel.run(scene, scene.emission(), views=views)
        best = min(best, time.perf_counter() - start)
    return len(views) / best


def measure(args) -> dict:
    ctx = create_context()
    rng = np.random.default_rng(20261213)
    sin_thetas = np.linspace(0.3, 0.95, 6 if args.quick else 27)
    quads = 10 if args.quick else 60
    boxes = [(12, 1728), (32, 12288)] if not args.quick else [(12, 1728)]
    m = {"machine": bench_report.machine(ctx), "disk_sizes": len(sin_thetas), "quads": quads}

    m["closed_forms"] = []
    quad_seed = rng.integers(2**32)
    for mode, res in accuracy_cases():
        kernel = make_kernel(ctx, res, mode)
        disk = np.abs(coaxial_errors(kernel, sin_thetas))
        quad = random_quad_errors(kernel, np.random.default_rng(quad_seed), quads)
        m["closed_forms"].append({"mode": mode, "res": res, "disk_mean_abs": disk.mean(), "disk_max_abs": disk.max(),
                                  "quads_mean_abs": np.abs(quad).mean(), "quads_max_abs": np.abs(quad).max(),
                                  "quads_mean": quad.mean()})
        kernel.release()

    occluded_count = 4 if args.quick else 24
    occluded_rng = np.random.default_rng(rng.integers(2**32))
    occluded = [occluded_scene(occluded_rng) for _ in range(occluded_count)]
    references = occluded_references(occluded, 256)
    m["occluded_scenes"], m["occlusion"] = occluded_count, []
    for mode, res in accuracy_cases():
        kernel = make_kernel(ctx, res, mode)
        err = occluded_errors(kernel, occluded, references)
        m["occlusion"].append({"mode": mode, "res": res, "mean_abs": np.abs(err).mean(), "max_abs": np.abs(err).max(),
                               "mean": err.mean()})
        kernel.release()

    m["sun_steps"], m["sun"] = 30 if args.quick else 120, []
    for mode, res in accuracy_cases():
        kernel = make_kernel(ctx, res, mode)
        ratios, jump = moving_sun(kernel, m["sun_steps"], np.arcsin(1.0 / 32))
        m["sun"].append({"mode": mode, "res": res, "min": ratios.min(), "max": ratios.max(), "largest_step": jump})
        kernel.release()

    scenes = []
    for cells, _ in boxes:
        s = Scene()
        s.add_mesh(*sc.inward_box(2.0, cells), s.material(albedo=0.5, emission=1.0))
        scenes.append(s)
    m["boxes"], m["speed"] = [tris for _, tris in boxes], []
    for mode in MODES:
        for res in VIEW_RESOLUTIONS:
            kernel = make_kernel(ctx, res, mode)
            rates = []
            for s in scenes:
                views = np.arange(min(256 if not args.quick else 64, len(s.point_positions)))
                rates.append(views_per_second(kernel, s, views, 1 if args.quick else 3))
            m["speed"].append({"mode": mode, "res": res, "views_per_s": rates})
            kernel.release()
    return m


def report(m: dict) -> str:
    def pct(x, spec):
        return format(100 * x, spec)
    closed = [[r["mode"], r["res"], pct(r["disk_mean_abs"], ".4f"), pct(r["disk_max_abs"], ".4f"),
               pct(r["quads_mean_abs"], ".4f"), pct(r["quads_max_abs"], ".4f"), pct(r["quads_mean"], "+.4f")]
              for r in m["closed_forms"]]
    occlusion = [[r["mode"], r["res"], pct(r["mean_abs"], ".2f"), pct(r["max_abs"], ".2f"), pct(r["mean"], "+.2f")]
                 for r in m["occlusion"]]
    sun = [[r["mode"], r["res"], f"{r['min']:.3f}", f"{r['max']:.3f}", f"{r['largest_step']:.3f}"] for r in m["sun"]]
    speed = [[r["mode"], r["res"], *(f"{v:,.0f}" for v in r["views_per_s"])] for r in m["speed"]]
    return "\n".join([
        bench_report.machine_line(m["machine"]), "",
        "### Accuracy against closed forms (relative error of E, in %)", "",
        f"Coaxial disk: {m['disk_sizes']} sizes, sin(theta) = 0.30 ... 0.95. "
        f"Random quads: {m['quads']} placements above the horizon.", "",
        bench_report.table(["method", "R", "disk mean abs", "disk max abs", "quads mean abs", "quads max abs",
                            "quads mean (bias)"], closed), "",
        "### Partial occlusion (relative error of E against a 256 x 256 float64 ray cast, in %)", "",
        f"{m['occluded_scenes']} random scenes: a receiver under two emitting disks with 12 random black blockers in "
        "between; the reference casts 51,468 float64 rays (its own error about 0.1 %).", "",
        bench_report.table(["method", "R", "mean abs", "max abs", "mean (bias)"], occlusion), "",
        "### Small moving emitter (the sun problem, docs/coverage.md)", "",
        "An emitting sphere of angular radius asin(1/32) (its image is about one pixel across at "
        f"R = 32) crosses the sky in {m['sun_steps']} steps: E / E_exact over the path (E_exact = pi L (r/d)^2 "
        "cos theta, a true sphere; the 16 x 8 tessellation is about 4 % smaller), and the largest jump "
        "between consecutive steps.", "",
        bench_report.table(["method", "R", "min E/E_exact", "max E/E_exact", "largest step"], sun), "",
        "### Speed (views per second, whole dispatch including upload and read-back)", "",
        bench_report.table(["method", "R", *(f"box {tris} tris" for tris in m["boxes"])], speed)])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer cases (seconds instead of a minute)")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
